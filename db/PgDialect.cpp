#include "db/PgDialect.h"

#include "db/Backend.h"
#include "db/Migrations.h"

#include <cctype>
#include <cstring>
#include <map>
#include <regex>
#include <vector>

namespace flutter::db::pg {

namespace {

// The tables of schema version 5 in SQLite's words (as `sqlite3 .schema` prints a file created
// by steps 0 → 5); ddl() gives the server's types.
const char* const kTablesV5 = R"SQL(
CREATE TABLE flutterlab_info (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE materials (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE,
  kind TEXT NOT NULL CHECK (kind IN ('ply', 'isotropic')),
  e_l_pa REAL, e_t_pa REAL, nu_lt REAL, g_lt_pa REAL,       -- ply
  e_pa REAL, nu REAL, g_pa REAL,                            -- isotropic
  density_kg_m3 REAL NOT NULL CHECK (density_kg_m3 > 0),
  ply_thickness_m REAL,
  status TEXT NOT NULL CHECK (status IN ('nominal', 'measured', 'assumed')),
  source TEXT NOT NULL DEFAULT '',
  sw_version TEXT NOT NULL, written_at TEXT NOT NULL
);
CREATE TABLE specimens (
  id INTEGER PRIMARY KEY,
  code TEXT NOT NULL UNIQUE,
  layup TEXT NOT NULL,
  kind TEXT NOT NULL CHECK (kind IN ('plate', 'wing')),
  free_length_m REAL NOT NULL CHECK (free_length_m > 0),
  chord_m REAL NOT NULL CHECK (chord_m > 0),
  plies INTEGER NOT NULL DEFAULT 0,
  ply_material_id INTEGER NOT NULL REFERENCES materials(id),
  fairing TEXT NOT NULL DEFAULT 'none',
  fairing_material_id INTEGER REFERENCES materials(id),
  fairing_start REAL NOT NULL,
  thickness_ratio REAL NOT NULL,
  measured_thickness_m REAL,
  measured_mass_kg REAL,
  k22c REAL,
  k22c_provenance TEXT NOT NULL DEFAULT '',
  notes TEXT NOT NULL DEFAULT '',
  sw_version TEXT NOT NULL, written_at TEXT NOT NULL,
  k22c_std_error REAL CHECK (k22c_std_error IS NULL OR k22c_std_error >= 0), k22c_static_tests TEXT NOT NULL DEFAULT '', k22c_modes INTEGER CHECK (k22c_modes IS NULL OR k22c_modes BETWEEN 2 AND 5));
CREATE TABLE strain_gauges (
  id INTEGER PRIMARY KEY,
  specimen_id INTEGER NOT NULL REFERENCES specimens(id),
  channel TEXT NOT NULL CHECK (channel IN ('bending', 'torsion')),
  model TEXT NOT NULL DEFAULT '', serial TEXT NOT NULL,
  gauge_factor REAL NOT NULL CHECK (gauge_factor > 0 AND gauge_factor <= 10),
  bridge_type TEXT NOT NULL CHECK (bridge_type IN ('quarter', 'half', 'full')),
  excitation_v REAL NOT NULL, amplifier_gain REAL NOT NULL,
  spanwise_position_m REAL NOT NULL, location TEXT NOT NULL DEFAULT '',
  calibration_due TEXT NOT NULL DEFAULT '',
  sw_version TEXT NOT NULL, written_at TEXT NOT NULL,
  UNIQUE (specimen_id, serial)
);
CREATE TABLE static_tests (
  id INTEGER PRIMARY KEY,
  specimen_id INTEGER NOT NULL REFERENCES specimens(id),
  label TEXT NOT NULL, date TEXT NOT NULL DEFAULT '', operator TEXT NOT NULL DEFAULT '',
  load_chord_position REAL NOT NULL,
  output_unit TEXT NOT NULL CHECK (output_unit IN ('mV/V', 'V')),
  notes TEXT NOT NULL DEFAULT '',
  sw_version TEXT NOT NULL, written_at TEXT NOT NULL, simulated INTEGER NOT NULL DEFAULT 0 CHECK (simulated IN (0, 1)), load_kind TEXT NOT NULL DEFAULT 'force' CHECK (load_kind IN ('force', 'couple')),
  UNIQUE (specimen_id, label)
);
CREATE TABLE static_points (
  id INTEGER PRIMARY KEY,
  static_test_id INTEGER NOT NULL REFERENCES static_tests(id) ON DELETE CASCADE,
  sequence INTEGER NOT NULL,
  load_n REAL, weights_kg REAL,
  pointer_leading_m REAL, pointer_trailing_m REAL,
  bending_output REAL NOT NULL, torsion_output REAL NOT NULL,
  deflection_m REAL, twist_rad REAL,
  sw_version TEXT NOT NULL, written_at TEXT NOT NULL,
  UNIQUE (static_test_id, sequence)
);
CREATE TABLE calibrations (
  id INTEGER PRIMARY KEY,
  specimen_id INTEGER NOT NULL REFERENCES specimens(id),
  channel TEXT NOT NULL CHECK (channel IN ('bending', 'torsion')),
  gauge_id INTEGER REFERENCES strain_gauges(id),
  static_test_id INTEGER REFERENCES static_tests(id),
  slope REAL NOT NULL, intercept REAL NOT NULL,
  slope_std_error REAL NOT NULL, intercept_std_error REAL NOT NULL,
  r_squared REAL NOT NULL, n INTEGER NOT NULL, residual_std_error REAL NOT NULL,
  points_json TEXT NOT NULL,
  operator TEXT NOT NULL DEFAULT '', date TEXT NOT NULL DEFAULT '',
  superseded_by INTEGER REFERENCES calibrations(id),
  sw_version TEXT NOT NULL, written_at TEXT NOT NULL,
  simulated INTEGER NOT NULL DEFAULT 0 CHECK (simulated IN (0, 1)));
CREATE TABLE vibration_tests (
  id INTEGER PRIMARY KEY,
  specimen_id INTEGER NOT NULL REFERENCES specimens(id),
  method TEXT NOT NULL CHECK (method IN ('sweep', 'pluck')),
  date TEXT NOT NULL DEFAULT '', operator TEXT NOT NULL DEFAULT '', notes TEXT NOT NULL DEFAULT '',
  sw_version TEXT NOT NULL, written_at TEXT NOT NULL,
  simulated INTEGER NOT NULL DEFAULT 0 CHECK (simulated IN (0, 1)));
CREATE TABLE vibration_modes (
  id INTEGER PRIMARY KEY,
  vibration_test_id INTEGER NOT NULL REFERENCES vibration_tests(id) ON DELETE CASCADE,
  sequence INTEGER NOT NULL,
  label TEXT NOT NULL, frequency_hz REAL NOT NULL CHECK (frequency_hz > 0), damping_ratio REAL,
  sw_version TEXT NOT NULL, written_at TEXT NOT NULL
);
CREATE TABLE node_line_points (
  id INTEGER PRIMARY KEY,
  mode_id INTEGER NOT NULL REFERENCES vibration_modes(id) ON DELETE CASCADE,
  sequence INTEGER NOT NULL, spanwise_m REAL NOT NULL, chordwise_m REAL NOT NULL,
  sw_version TEXT NOT NULL, written_at TEXT NOT NULL
);
CREATE TABLE test_series (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE,
  specimen_id INTEGER REFERENCES specimens(id),
  kind TEXT NOT NULL CHECK (kind IN ('constant_velocity', 'constant_root_angle', 'airfoil_frames')),
  tunnel TEXT NOT NULL DEFAULT '', date TEXT NOT NULL DEFAULT '', operator TEXT NOT NULL DEFAULT '',
  model_options_json TEXT NOT NULL DEFAULT '{}', notes TEXT NOT NULL DEFAULT '',
  sw_version TEXT NOT NULL, written_at TEXT NOT NULL,
  simulated INTEGER NOT NULL DEFAULT 0 CHECK (simulated IN (0, 1)));
CREATE TABLE runs (
  id INTEGER PRIMARY KEY,
  series_id INTEGER NOT NULL REFERENCES test_series(id),
  sequence INTEGER NOT NULL,
  started_at TEXT NOT NULL, ended_at TEXT NOT NULL DEFAULT '',
  status TEXT NOT NULL CHECK (status IN ('running', 'complete', 'aborted')),
  abort_reason TEXT NOT NULL DEFAULT '',
  velocity_mps REAL NOT NULL,
  manometer_reading REAL, manometer_unit TEXT NOT NULL DEFAULT '',
  air_temperature_k REAL, air_pressure_pa REAL, air_density_kg_m3 REAL,
  root_angle_rad REAL NOT NULL,
  output_unit TEXT NOT NULL CHECK (output_unit IN ('mV/V', 'V')),
  zero_bending_before REAL, zero_torsion_before REAL, zero_bending_after REAL, zero_torsion_after REAL,
  mean_bending REAL, mean_torsion REAL, osc_bending REAL, osc_torsion REAL,
  tip_deflection_mean_m REAL, tip_deflection_amplitude_m REAL,
  tip_twist_mean_rad REAL, tip_twist_amplitude_rad REAL,
  flutter_observed INTEGER NOT NULL DEFAULT 0,
  frequency_hz REAL,
  bending_calibration_id INTEGER REFERENCES calibrations(id),
  torsion_calibration_id INTEGER REFERENCES calibrations(id),
  notes TEXT NOT NULL DEFAULT '',
  sw_version TEXT NOT NULL, written_at TEXT NOT NULL, simulated INTEGER NOT NULL DEFAULT 0, divergence_observed INTEGER NOT NULL DEFAULT 0 CHECK (divergence_observed IN (0, 1)), owner TEXT NOT NULL DEFAULT '',
  UNIQUE (series_id, sequence)
);
CREATE INDEX runs_status ON runs(status);
CREATE TABLE airfoil_frames (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE,
  series_id INTEGER REFERENCES test_series(id),
  description TEXT NOT NULL DEFAULT '', source TEXT NOT NULL DEFAULT '',
  chord_m REAL NOT NULL, mach REAL NOT NULL, reduced_frequency REAL NOT NULL,
  alpha_mean_deg REAL NOT NULL, alpha_amplitude_deg REAL NOT NULL,
  sw_version TEXT NOT NULL, written_at TEXT NOT NULL
);
CREATE TABLE airfoil_loop_points (
  frame_id INTEGER NOT NULL REFERENCES airfoil_frames(id) ON DELETE CASCADE,
  quantity TEXT NOT NULL CHECK (quantity IN ('cl', 'cm', 'cd')),
  sequence INTEGER NOT NULL,
  alpha_deg REAL NOT NULL, value REAL NOT NULL,
  sw_version TEXT NOT NULL, written_at TEXT NOT NULL,
  PRIMARY KEY (frame_id, quantity, sequence)
);
CREATE TABLE metadata (
  entity TEXT NOT NULL, entity_id INTEGER NOT NULL, key TEXT NOT NULL,
  value_json TEXT NOT NULL,
  sw_version TEXT NOT NULL, written_at TEXT NOT NULL,
  PRIMARY KEY (entity, entity_id, key)
);
CREATE TABLE predictions (
  input_hash TEXT PRIMARY KEY,
  kind TEXT NOT NULL, inputs_json TEXT NOT NULL, result_json TEXT NOT NULL,
  sw_version TEXT NOT NULL, written_at TEXT NOT NULL
);
CREATE TABLE coefficient_sets (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE,
  model TEXT NOT NULL,
  series_id INTEGER REFERENCES test_series(id),
  coefficients_json TEXT NOT NULL,
  sw_version TEXT NOT NULL, written_at TEXT NOT NULL
);
CREATE TABLE vibration_mode_points (
  id INTEGER PRIMARY KEY,
  mode_id INTEGER NOT NULL REFERENCES vibration_modes(id) ON DELETE CASCADE,
  sequence INTEGER NOT NULL,
  x_m REAL NOT NULL, y_m REAL NOT NULL, amplitude REAL NOT NULL,
  sw_version TEXT NOT NULL, written_at TEXT NOT NULL,
  UNIQUE (mode_id, sequence)
);
CREATE INDEX vibration_mode_points_mode ON vibration_mode_points(mode_id);
CREATE TABLE time_histories (
  id INTEGER PRIMARY KEY,
  run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  channel TEXT NOT NULL, unit TEXT NOT NULL DEFAULT '',
  sample_rate_hz REAL NOT NULL CHECK (sample_rate_hz > 0),
  sample_count INTEGER NOT NULL DEFAULT 0 CHECK (sample_count >= 0),
  origin TEXT NOT NULL DEFAULT 'imported' CHECK (origin IN ('imported', 'recorded')),
  sw_version TEXT NOT NULL, written_at TEXT NOT NULL,
  UNIQUE (run_id, channel)
);
CREATE TABLE time_history_chunks (
  id INTEGER PRIMARY KEY,
  time_history_id INTEGER NOT NULL REFERENCES time_histories(id) ON DELETE CASCADE,
  seq INTEGER NOT NULL CHECK (seq >= 0),
  first_sample INTEGER NOT NULL CHECK (first_sample >= 0),
  sample_count INTEGER NOT NULL CHECK (sample_count > 0),
  samples BLOB NOT NULL CHECK (length(samples) = 8 * sample_count),
  sw_version TEXT NOT NULL, written_at TEXT NOT NULL,
  UNIQUE (time_history_id, seq)
);
)SQL";

// The triggers of schema version 5 (db/Migrations.cpp: steps 1, 3 and 5), in PL/pgSQL. They
// raise check_violation (SQLSTATE 23514) with the SQLite trigger's words.
const char* const kTriggersV5 = R"SQL(
CREATE FUNCTION flutterlab_calibrations_immutable() RETURNS trigger LANGUAGE plpgsql AS $$
BEGIN
  IF OLD.superseded_by IS NOT NULL OR NEW.superseded_by IS NULL
     OR (NEW.slope, NEW.intercept, NEW.slope_std_error, NEW.intercept_std_error, NEW.r_squared,
         NEW.n, NEW.residual_std_error, NEW.points_json, NEW.channel, NEW.specimen_id,
         NEW.gauge_id, NEW.static_test_id, NEW.operator, NEW.date, NEW.simulated)
        IS DISTINCT FROM
        (OLD.slope, OLD.intercept, OLD.slope_std_error, OLD.intercept_std_error, OLD.r_squared,
         OLD.n, OLD.residual_std_error, OLD.points_json, OLD.channel, OLD.specimen_id,
         OLD.gauge_id, OLD.static_test_id, OLD.operator, OLD.date, OLD.simulated) THEN
    RAISE EXCEPTION 'calibration versions are immutable (only superseded_by may be set, once)'
      USING ERRCODE = 'check_violation';
  END IF;
  RETURN NEW;
END $$;
CREATE TRIGGER calibrations_immutable BEFORE UPDATE ON calibrations
  FOR EACH ROW EXECUTE FUNCTION flutterlab_calibrations_immutable();

CREATE FUNCTION flutterlab_calibrations_no_delete() RETURNS trigger LANGUAGE plpgsql AS $$
BEGIN
  IF EXISTS (SELECT 1 FROM runs WHERE bending_calibration_id = OLD.id OR torsion_calibration_id = OLD.id)
     OR EXISTS (SELECT 1 FROM calibrations WHERE superseded_by = OLD.id) THEN
    RAISE EXCEPTION 'calibration versions in use (by a run, or superseding another) cannot be removed'
      USING ERRCODE = 'check_violation';
  END IF;
  RETURN OLD;
END $$;
CREATE TRIGGER calibrations_no_delete BEFORE DELETE ON calibrations
  FOR EACH ROW EXECUTE FUNCTION flutterlab_calibrations_no_delete();

CREATE FUNCTION flutterlab_time_history_chunks_contiguous() RETURNS trigger LANGUAGE plpgsql AS $$
BEGIN
  IF NEW.first_sample IS DISTINCT FROM (SELECT sample_count FROM time_histories WHERE id = NEW.time_history_id)
     OR NEW.seq IS DISTINCT FROM (SELECT coalesce(max(seq) + 1, 0) FROM time_history_chunks
                                   WHERE time_history_id = NEW.time_history_id) THEN
    RAISE EXCEPTION 'a time history chunk must start where the stored samples end (first_sample = the history''s sample_count, seq = the next number)'
      USING ERRCODE = 'check_violation';
  END IF;
  RETURN NEW;
END $$;
CREATE TRIGGER time_history_chunks_contiguous BEFORE INSERT ON time_history_chunks
  FOR EACH ROW EXECUTE FUNCTION flutterlab_time_history_chunks_contiguous();

CREATE FUNCTION flutterlab_time_history_chunks_total() RETURNS trigger LANGUAGE plpgsql AS $$
BEGIN
  UPDATE time_histories SET sample_count = sample_count + NEW.sample_count
   WHERE id = NEW.time_history_id;
  RETURN NULL;
END $$;
CREATE TRIGGER time_history_chunks_total AFTER INSERT ON time_history_chunks
  FOR EACH ROW EXECUTE FUNCTION flutterlab_time_history_chunks_total();

CREATE FUNCTION flutterlab_time_history_chunks_fixed() RETURNS trigger LANGUAGE plpgsql AS $$
BEGIN
  RAISE EXCEPTION 'stored time history chunks are never changed (replace the history)'
    USING ERRCODE = 'check_violation';
END $$;
CREATE TRIGGER time_history_chunks_fixed BEFORE UPDATE ON time_history_chunks
  FOR EACH ROW EXECUTE FUNCTION flutterlab_time_history_chunks_fixed();
)SQL";

// Version 6 (db/Migrations.cpp, migrate5to6): the modes identified from a run's time history,
// removed when the history changes. Tables in SQLite's words (ddl()), triggers in PL/pgSQL.
const char* const kTablesV6 = R"SQL(
CREATE TABLE run_identifications (
  id INTEGER PRIMARY KEY,
  run_id INTEGER NOT NULL UNIQUE REFERENCES runs(id) ON DELETE CASCADE,
  method TEXT NOT NULL CHECK (method IN ('ssi_cov', 'free_decay')),
  status TEXT NOT NULL CHECK (status IN ('converged', 'partial', 'no_solution')),
  status_reason TEXT NOT NULL DEFAULT '',
  channels TEXT NOT NULL CHECK (length(channels) > 0),
  sample_rate_hz REAL NOT NULL CHECK (sample_rate_hz > 0),
  analysis_rate_hz REAL NOT NULL CHECK (analysis_rate_hz > 0),
  decimation INTEGER NOT NULL CHECK (decimation >= 1),
  block_rows INTEGER NOT NULL CHECK (block_rows >= 0),
  segments INTEGER NOT NULL CHECK (segments >= 0),
  coverage REAL NOT NULL CHECK (coverage > 0 AND coverage < 1),
  analysed_start_s REAL NOT NULL CHECK (analysed_start_s >= 0),
  analysed_duration_s REAL NOT NULL CHECK (analysed_duration_s >= 0),
  min_order INTEGER NOT NULL CHECK (min_order >= 1),
  max_order INTEGER NOT NULL CHECK (max_order >= min_order),
  order_step INTEGER NOT NULL CHECK (order_step >= 1),
  max_damping_ratio REAL NOT NULL CHECK (max_damping_ratio > 0 AND max_damping_ratio < 1),
  sw_version TEXT NOT NULL, written_at TEXT NOT NULL
);
CREATE TABLE run_modes (
  id INTEGER PRIMARY KEY,
  identification_id INTEGER NOT NULL REFERENCES run_identifications(id) ON DELETE CASCADE,
  position INTEGER NOT NULL CHECK (position >= 0),
  label TEXT NOT NULL CHECK (length(label) > 0),
  band_min_hz REAL NOT NULL CHECK (band_min_hz >= 0),
  band_max_hz REAL NOT NULL CHECK (band_max_hz > band_min_hz),
  found INTEGER NOT NULL CHECK (found IN (0, 1)),
  reason TEXT NOT NULL DEFAULT '',
  frequency_hz REAL, damping_ratio REAL, frequency_se REAL, damping_se REAL,
  frequency_half_width REAL, damping_half_width REAL, dof INTEGER, model_order INTEGER,
  stable_orders TEXT NOT NULL DEFAULT '',
  min_frequency_hz REAL, max_frequency_hz REAL, min_damping_ratio REAL, max_damping_ratio REAL,
  CHECK (found = 0 OR (frequency_hz > 0 AND damping_ratio IS NOT NULL AND frequency_se >= 0
                       AND damping_se >= 0)),
  UNIQUE (identification_id, position),
  UNIQUE (identification_id, label)
);
CREATE INDEX run_modes_identification ON run_modes(identification_id);
)SQL";
const char* const kTriggersV6 = R"SQL(
CREATE FUNCTION flutterlab_time_histories_identification() RETURNS trigger LANGUAGE plpgsql AS $$
BEGIN
  IF TG_OP = 'DELETE' THEN
    DELETE FROM run_identifications WHERE run_id = OLD.run_id;
  ELSE
    DELETE FROM run_identifications WHERE run_id = NEW.run_id;
  END IF;
  RETURN NULL;
END $$;
CREATE TRIGGER time_histories_added_identification AFTER INSERT ON time_histories
  FOR EACH ROW EXECUTE FUNCTION flutterlab_time_histories_identification();
CREATE TRIGGER time_histories_removed_identification AFTER DELETE ON time_histories
  FOR EACH ROW EXECUTE FUNCTION flutterlab_time_histories_identification();
CREATE FUNCTION flutterlab_time_history_chunks_identification() RETURNS trigger
LANGUAGE plpgsql AS $$
BEGIN
  DELETE FROM run_identifications
   WHERE run_id = (SELECT run_id FROM time_histories WHERE id = NEW.time_history_id);
  RETURN NULL;
END $$;
CREATE TRIGGER time_history_chunks_identification AFTER INSERT ON time_history_chunks
  FOR EACH ROW EXECUTE FUNCTION flutterlab_time_history_chunks_identification();
)SQL";

// Version 7 (db/Migrations.cpp, migrate6to7, whose SQL the server runs translated): and on a
// server, NOTIFY of every write of a record the views show (the tables ExternalChanges
// watches on a file). A runs row whose only change is its heartbeat notifies nobody: every
// other write of a run sets its written_at or its row version.
#define NOTIFY_ON(table)                                                                           \
    "CREATE TRIGGER " table "_notify AFTER INSERT OR UPDATE OR DELETE OR TRUNCATE ON " table       \
    " FOR EACH STATEMENT EXECUTE FUNCTION flutterlab_notify_change();\n"
const char* const kNotifyV7 =
    "CREATE FUNCTION flutterlab_notify_change() RETURNS trigger LANGUAGE plpgsql AS $$\n"
    "BEGIN PERFORM pg_notify('flutterlab_changes', TG_TABLE_NAME); RETURN NULL; END "
    "$$;\n" NOTIFY_ON("materials") NOTIFY_ON("specimens") NOTIFY_ON("strain_gauges")
        NOTIFY_ON("calibrations") NOTIFY_ON("static_tests") NOTIFY_ON("vibration_tests") NOTIFY_ON(
            "test_series") NOTIFY_ON("airfoil_frames") NOTIFY_ON("coefficient_sets")
            NOTIFY_ON(
                "metadata") "CREATE TRIGGER runs_notify AFTER INSERT OR DELETE OR TRUNCATE ON runs"
                            " FOR EACH STATEMENT EXECUTE FUNCTION flutterlab_notify_change();\n"
                            "CREATE TRIGGER runs_notify_update AFTER UPDATE ON runs FOR EACH ROW"
                            " WHEN (OLD.row_version IS DISTINCT FROM NEW.row_version"
                            " OR OLD.written_at IS DISTINCT FROM NEW.written_at)"
                            " EXECUTE FUNCTION flutterlab_notify_change();\n";
#undef NOTIFY_ON
// Samples are float64 noise to a compressor: stored out of line uncompressed (no pglz attempt
// over megabytes that do not compress), as a file stores its BLOBs.
const char* const kSamplesUncompressedV7 =
    "ALTER TABLE time_history_chunks ALTER COLUMN samples SET STORAGE EXTERNAL";

// The conflict keys of the tables the repositories upsert into (their primary keys).
const std::map<std::string, std::vector<std::string>>& upsertKeys() {
    static const std::map<std::string, std::vector<std::string>> k = {
        {"metadata", {"entity", "entity_id", "key"}},
        {"predictions", {"input_hash"}},
        {"flutterlab_info", {"key"}},
    };
    return k;
}

std::string trim(const std::string& s) {
    size_t a = 0, b = s.size();
    while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
    while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
    return s.substr(a, b - a);
}

// INSERT OR REPLACE INTO t(a, b, c) VALUES (...) → INSERT INTO t(a, b, c) VALUES (...)
// ON CONFLICT (key) DO UPDATE SET (non-key columns) = EXCLUDED's.
std::string rewriteUpsert(const std::string& sql) {
    static const std::regex head(R"(^\s*INSERT\s+OR\s+REPLACE\s+INTO\s+(\w+)\s*\(([^)]*)\))",
                                 std::regex::icase);
    std::smatch m;
    if (!std::regex_search(sql, m, head)) return sql;
    const std::string table = m[1];
    const auto keys = upsertKeys().find(table);
    if (keys == upsertKeys().end())
        throw DbError("PostgreSQL dialect: no conflict key known for INSERT OR REPLACE INTO " +
                      table);
    std::string cols = m[2], set, key;
    for (const auto& k : keys->second) key += (key.empty() ? "" : ", ") + k;
    size_t start = 0;
    while (start <= cols.size()) {
        const size_t comma = cols.find(',', start);
        const std::string col = trim(cols.substr(start, comma - start));
        bool isKey = false;
        for (const auto& k : keys->second) isKey = isKey || k == col;
        if (!col.empty() && !isKey) set += (set.empty() ? "" : ", ") + col + " = EXCLUDED." + col;
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    std::string out = "INSERT INTO " + table + "(" + cols + ")" + sql.substr(m.length(0));
    while (!out.empty() &&
           (out.back() == ';' || std::isspace(static_cast<unsigned char>(out.back()))))
        out.pop_back();
    return out + " ON CONFLICT (" + key + ") DO " + (set.empty() ? "NOTHING" : "UPDATE SET " + set);
}

std::string oneValue(ConnectionImpl& c, const char* sql) {
    auto st = c.prepare(sql);
    return st->step() && !st->isNull(0) ? st->getText(0) : std::string();
}

}  // namespace

std::string translate(const char* sqliteSql) {
    std::string in = sqliteSql;
    if (std::strstr(sqliteSql, "OR REPLACE") || std::strstr(sqliteSql, "or replace"))
        in = rewriteUpsert(in);
    if (std::strstr(sqliteSql, "quote(")) {
        // SQLite's quote(text): the text in single quotes, each quote doubled (a column).
        static const std::regex quote(R"(\bquote\(([A-Za-z_][\w.]*)\))");
        in = std::regex_replace(in, quote, "('''' || replace($1, '''', '''''') || '''')");
    }
    std::string out;
    out.reserve(in.size() + 16);
    int n = 0;
    char quote = 0;
    for (char ch : in) {
        if (quote) {
            if (ch == quote) quote = 0;
            out += ch;
        } else if (ch == '\'' || ch == '"') {
            quote = ch;
            out += ch;
        } else if (ch == '?') {
            out += '$' + std::to_string(++n);
        } else {
            out += ch;
        }
    }
    return out;
}

std::string ddl(const std::string& sqliteDdl) {
    static const std::regex id(R"(\bid INTEGER PRIMARY KEY\b)");
    static const std::regex integer(R"(\bINTEGER\b)"), real(R"(\bREAL\b)"), blob(R"(\bBLOB\b)"),
        text(R"(\bTEXT\b)");
    std::string s = std::regex_replace(sqliteDdl, id, "id IDENTITY_PK");
    s = std::regex_replace(s, integer, "BIGINT");
    s = std::regex_replace(s, real, "DOUBLE PRECISION");
    s = std::regex_replace(s, blob, "BYTEA");
    s = std::regex_replace(s, text, "TEXT COLLATE \"C\"");
    static const std::regex pk(R"(\bIDENTITY_PK\b)");
    return std::regex_replace(s, pk, "BIGINT GENERATED BY DEFAULT AS IDENTITY PRIMARY KEY");
}

int schemaVersion(ConnectionImpl& c) {
    if (oneValue(c, "SELECT to_regclass('schema_version') IS NOT NULL") != "t") return 0;
    const std::string v = oneValue(c, "SELECT max(version) FROM schema_version");
    return v.empty() ? 0 : std::stoi(v);
}

void setSchemaVersion(ConnectionImpl& c, int v) {
    c.exec(("UPDATE schema_version SET version = " + std::to_string(v)).c_str());  // an int
}

long long applicationId(ConnectionImpl& c) {
    if (oneValue(c, "SELECT to_regclass('flutterlab_info') IS NOT NULL") != "t") return 0;
    const std::string v =
        oneValue(c, "SELECT value FROM flutterlab_info WHERE key = 'application_id'");
    return v.empty() ? 0 : std::stoll(v);
}

int refuseForeignServer(Connection& c, bool allowEmpty) {
    const std::string& p = c.path();
    const std::string tables = oneValue(
        c.impl(), "SELECT count(*) FROM pg_catalog.pg_tables WHERE schemaname = current_schema()");
    if (tables == "0") {
        if (allowEmpty) return 0;
        throw DbError("'" + p +
                      "' is an empty server database, not a FlutterLab database yet; create "
                      "the FlutterLab schema in it with `flutterlab db init --db '" +
                      p + "'`");
    }
    const long long appId = applicationId(c.impl());
    if (appId != kApplicationId)
        throw DbError("'" + p + "' is a PostgreSQL database but not a FlutterLab database (" +
                      (appId ? "application_id " + std::to_string(appId)
                             : std::string("it holds tables but no FlutterLab info table")) +
                      ")");
    if (oneValue(c.impl(), "SELECT value FROM flutterlab_info WHERE key = 'application'") !=
        "FlutterLab")
        throw DbError("'" + p + "' lacks the FlutterLab info row; not a FlutterLab database");
    return c.userVersion();
}

namespace {
void createBase(Connection& c) {
    c.exec(ddl(kTablesV5).c_str());
    c.exec(kTriggersV5);
    c.exec("CREATE TABLE schema_version (version INTEGER NOT NULL)");
    c.exec("INSERT INTO schema_version(version) VALUES (0)");
    c.exec("INSERT INTO flutterlab_info(key, value) VALUES ('application', 'FlutterLab')");
    c.exec(("INSERT INTO flutterlab_info(key, value) VALUES ('application_id', '" +
            std::to_string(kApplicationId) + "')")
               .c_str());  // an int, never user text
}
}  // namespace

void migrateStep(Connection& c, int to) {
    Transaction t(c);
    const int from = c.userVersion();
    if (from >= to) return;  // another station migrated while we waited for the lock
    if (from == 0) {
        createBase(c);
        c.setUserVersion(kBaseSchemaVersion);
    } else if (from == 5 && to == 6) {
        c.exec(ddl(kTablesV6).c_str());
        c.exec(kTriggersV6);
        c.setUserVersion(6);
    } else if (from == 6 && to == 7) {
        c.exec(ddl(schemaStep7Sql()).c_str());
        c.exec(kNotifyV7);
        c.exec(kSamplesUncompressedV7);
        c.setUserVersion(7);
    } else {
        throw DbError("'" + c.path() + "': no PostgreSQL migration step from schema " +
                      std::to_string(from) + " to " + std::to_string(to));
    }
    t.commit();
}

}  // namespace flutter::db::pg
