// The throw-away PostgreSQL cluster of the db tests, for the GUI tests too (it needs nothing of
// flutter_db: it talks to the server through psql).
#include "db/PgCluster.cpp"
