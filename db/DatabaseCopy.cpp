#include "db/DatabaseCopy.h"

#include "core/common/Error.h"
#include "db/Backend.h"
#include "db/ExportFolder.h"
#include "db/Migrations.h"
#include "db/Sha256.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <unistd.h>

namespace flutter::db {

std::string DatabaseDescription::summary() const {
    const std::string schema = ", schema " + std::to_string(schemaVersion);
    if (backend == Backend::Sqlite) return "SQLite file " + location + schema;
    std::string where = host.empty() ? std::string("the default server") : host;
    if (!port.empty()) where += ":" + port;
    return "PostgreSQL database " + database + " on " + where + schema;
}

DatabaseDescription describe(Database& db) {
    DatabaseDescription d;
    d.backend = db.backend();
    d.location = db.path();
    d.schemaVersion = db.schemaVersion();
    db.connection().impl().serverInfo(d.host, d.port, d.database);
    return d;
}

std::string recordsHash(Connection& c) {
    namespace fs = std::filesystem;
    char tmpl[] = "/tmp/flutterlab_hash_XXXXXX";
    if (!::mkdtemp(tmpl)) throw DbError("records hash: cannot make a temporary folder");
    const fs::path dir = fs::path(tmpl) / "export";
    std::vector<std::string> files;
    try {
        files = exportFolder(c, dir.string());
    } catch (...) {
        fs::remove_all(tmpl);
        throw;
    }
    std::vector<std::string> names;
    for (const auto& f : files) names.push_back(fs::relative(f, dir).generic_string());
    std::sort(names.begin(), names.end());
    Sha256 h;
    for (const auto& n : names) {
        std::ifstream in(dir / n, std::ios::binary);
        std::stringstream ss;
        ss << in.rdbuf();
        const std::string bytes = ss.str();
        h.update(n + '\0' + std::to_string(bytes.size()) + '\0');
        h.update(bytes);
    }
    fs::remove_all(tmpl);
    return h.hex();
}

namespace {

enum class Kind { Int, Real, Text, Blob };

struct Column {
    std::string name;
    Kind kind;
};

// Every record table, parents before children, with the order its rows are copied in. The
// identified modes come after the time histories, whose triggers remove a run's modes.
struct TableOrder {
    const char* table;
    const char* orderBy;
};
constexpr TableOrder kTables[] = {
    {"materials", "id"},
    {"specimens", "id"},
    {"strain_gauges", "id"},
    {"static_tests", "id"},
    {"static_points", "id"},
    {"calibrations", "id"},
    {"vibration_tests", "id"},
    {"vibration_modes", "id"},
    {"node_line_points", "id"},
    {"vibration_mode_points", "id"},
    {"test_series", "id"},
    {"runs", "id"},
    {"time_histories", "id"},
    {"time_history_chunks", "time_history_id, seq"},
    {"airfoil_frames", "id"},
    {"airfoil_loop_points", "frame_id, quantity, sequence"},
    {"metadata", "entity, entity_id, key"},
    {"predictions", "input_hash"},
    {"coefficient_sets", "id"},
    {"run_identifications", "id"},
    {"run_modes", "id"},
};
// Tables of the database itself, not records: each database keeps its own.
const std::set<std::string> kOwnTables = {"flutterlab_info", "schema_version"};

Kind kindOf(std::string type) {
    std::transform(type.begin(), type.end(), type.begin(), ::tolower);
    if (type == "integer" || type == "bigint") return Kind::Int;
    if (type == "real" || type == "double precision") return Kind::Real;
    if (type == "blob" || type == "bytea") return Kind::Blob;
    return Kind::Text;
}

std::vector<std::string> tablesOf(Connection& c) {
    Statement st(c, c.backend() == Backend::Sqlite
                        ? "SELECT name FROM sqlite_schema WHERE type = 'table' AND name NOT "
                          "LIKE 'sqlite_%'"
                        : "SELECT tablename::text FROM pg_catalog.pg_tables WHERE schemaname = "
                          "current_schema()");
    std::vector<std::string> out;
    while (st.step()) out.push_back(st.getText(0));
    return out;
}

std::vector<Column> columnsOf(Connection& c, const std::string& table) {
    Statement st(c, c.backend() == Backend::Sqlite
                        ? "SELECT name, type FROM pragma_table_info(?) ORDER BY cid"
                        : "SELECT column_name::text, data_type::text FROM "
                          "information_schema.columns WHERE table_schema = current_schema() "
                          "AND table_name = ? ORDER BY ordinal_position");
    st.bind(1, table);
    std::vector<Column> out;
    while (st.step()) out.push_back({st.getText(0), kindOf(st.getText(1))});
    return out;
}

std::int64_t rowsOf(Connection& c, const std::string& table) {
    Statement st(c, ("SELECT count(*) FROM " + table).c_str());  // a table of kTables
    st.step();
    return st.getInt(0);
}

// Refuses a source table this program does not know (a newer program's) and a target that
// already holds records.
void checkTables(Connection& from, Connection& to, const std::string& target) {
    std::set<std::string> known(kOwnTables);
    for (const auto& t : kTables) known.insert(t.table);
    for (const auto& t : tablesOf(from))
        if (!known.count(t))
            throw DbError("db copy: the source holds table '" + t +
                          "', which this program does not know how to copy");
    for (const auto& t : kTables)
        if (rowsOf(to, t.table) > 0)
            throw InputError("--to", target,
                             "must be a new database without records (it holds " +
                                 std::to_string(rowsOf(to, t.table)) + " rows of " + t.table + ")");
}

void bindValue(Statement& in, int i, const Statement& out, int col, Kind kind) {
    if (out.isNull(col)) {
        in.bind(i, nullptr);
        return;
    }
    switch (kind) {
    case Kind::Int: in.bind(i, out.getInt(col)); break;
    case Kind::Real: in.bind(i, out.getDouble(col)); break;
    case Kind::Text: in.bind(i, out.getText(col)); break;
    case Kind::Blob: in.bindBlob(i, out.blobData(col), out.blobSize(col)); break;
    }
}

// One table's rows. A calibration's superseded_by is set once all versions are there (it
// names a later version); a time history's sample count is the sum its chunks' trigger keeps.
std::int64_t copyTable(Connection& from, Connection& to, const TableOrder& t,
                       std::vector<std::pair<std::int64_t, std::int64_t>>& supersede) {
    const std::string table = t.table;
    const auto cols = columnsOf(from, table);
    std::string names, marks;
    for (size_t i = 0; i < cols.size(); ++i) {
        names += (i ? ", " : "") + cols[i].name;
        marks += i ? ", ?" : "?";
    }
    Statement read(from, ("SELECT " + names + " FROM " + table + " ORDER BY " + t.orderBy).c_str());
    Statement write(to,
                    ("INSERT INTO " + table + "(" + names + ") VALUES (" + marks + ")").c_str());
    std::int64_t n = 0;
    while (read.step()) {
        for (size_t i = 0; i < cols.size(); ++i) {
            const int p = static_cast<int>(i) + 1;
            if (table == "calibrations" && cols[i].name == "superseded_by") {
                if (!read.isNull(static_cast<int>(i)))
                    supersede.emplace_back(read.getInt(0), read.getInt(static_cast<int>(i)));
                write.bind(p, nullptr);
            } else if (table == "time_histories" && cols[i].name == "sample_count") {
                write.bind(p, std::int64_t{0});
            } else {
                bindValue(write, p, read, static_cast<int>(i), cols[i].kind);
            }
        }
        write.run();
        ++n;
    }
    return n;
}

// A server's identity columns continue after the copied ids.
void advanceIdentities(Connection& to) {
    if (to.backend() != Backend::Postgres) return;
    for (const auto& t : kTables) {
        if (std::string(t.orderBy) != "id") continue;
        const std::string table = t.table;
        Statement st(to, ("SELECT setval(pg_get_serial_sequence('" + table +
                          "', 'id'), max(id)) "
                          "FROM " +
                          table + " HAVING max(id) IS NOT NULL")
                             .c_str());  // fixed table names
        while (st.step()) {
        }
    }
}

void checkSampleCounts(Connection& from, Connection& to) {
    const char* sql = "SELECT id, sample_count FROM time_histories ORDER BY id";
    Statement a(from, sql), b(to, sql);
    while (a.step()) {
        if (!b.step() || b.getInt(0) != a.getInt(0) || b.getInt(1) != a.getInt(1))
            throw DbError("db copy: time history " + std::to_string(a.getInt(0)) +
                          " did not arrive whole");
    }
}

}  // namespace

CopyReport copyDatabase(const std::string& from, const std::string& to) {
    OpenOptions ro;
    ro.readOnly = true;
    Database source(from, ro);
    if (source.schemaVersion() != kLatestSchemaVersion)
        throw DbError("'" + source.path() + "' has schema version " +
                      std::to_string(source.schemaVersion()) + "; migrate it first");
    OpenOptions rw;
    rw.initServer = true;
    rw.recoverInterrupted = false;
    Database target(to, rw);
    if (target.path() == source.path())
        throw InputError("--to", target.path(), "is the source database itself");
    Connection& in = source.connection();
    Connection& out = target.connection();
    // The source read as of one moment, whatever other stations write meanwhile.
    in.exec(in.backend() == Backend::Postgres ? "BEGIN ISOLATION LEVEL REPEATABLE READ READ ONLY"
                                              : "BEGIN");
    checkTables(in, out, target.path());
    CopyReport report;
    Transaction tx(out);
    std::vector<std::pair<std::int64_t, std::int64_t>> supersede;
    for (const auto& t : kTables)
        report.rowCounts.emplace_back(t.table, copyTable(in, out, t, supersede));
    Statement link(out, "UPDATE calibrations SET superseded_by = ? WHERE id = ?");
    for (const auto& [id, by] : supersede) link.bindAll(by, id).run();
    checkSampleCounts(in, out);
    advanceIdentities(out);
    tx.commit();
    in.exec("COMMIT");  // the read snapshot (an exception closes it with the connection)
    return report;
}

}  // namespace flutter::db
