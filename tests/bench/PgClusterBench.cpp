// The throw-away PostgreSQL cluster of the db tests, for the side-by-side benchmarks.
#include "db/PgCluster.cpp"
