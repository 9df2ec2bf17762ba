#include "db/Migrations.h"

#include "db/PgDialect.h"

#include <iterator>
#include <string>

namespace flutter::db {

namespace {
// Every row records the software version and UTC time of its last write (sw_version,
// written_at): the repositories bind them on every INSERT/UPDATE.
#define STAMP "sw_version TEXT NOT NULL, written_at TEXT NOT NULL"
// The immutable columns of a calibration version (its trigger, created by steps 1 and 3).
#define CALIBRATION_FIELDS_CHANGED                                                                 \
    "OR NEW.slope IS NOT OLD.slope OR NEW.intercept IS NOT OLD.intercept"                          \
    " OR NEW.slope_std_error IS NOT OLD.slope_std_error OR NEW.intercept_std_error IS NOT "        \
    "OLD.intercept_std_error"                                                                      \
    " OR NEW.r_squared IS NOT OLD.r_squared OR NEW.n IS NOT OLD.n"                                 \
    " OR NEW.residual_std_error IS NOT OLD.residual_std_error OR NEW.points_json IS NOT "          \
    "OLD.points_json"                                                                              \
    " OR NEW.channel IS NOT OLD.channel OR NEW.specimen_id IS NOT OLD.specimen_id"                 \
    " OR NEW.gauge_id IS NOT OLD.gauge_id OR NEW.static_test_id IS NOT OLD.static_test_id"         \
    " OR NEW.operator IS NOT OLD.operator OR NEW.date IS NOT OLD.date"

const char* const kSchemaV1 = R"SQL(
CREATE TABLE flutterlab_info (key TEXT PRIMARY KEY, value TEXT NOT NULL);
INSERT INTO flutterlab_info(key, value) VALUES ('application', 'FlutterLab');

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
  )SQL" STAMP R"SQL(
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
  )SQL" STAMP R"SQL(
);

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
  )SQL" STAMP R"SQL(,
  UNIQUE (specimen_id, serial)
);

CREATE TABLE static_tests (
  id INTEGER PRIMARY KEY,
  specimen_id INTEGER NOT NULL REFERENCES specimens(id),
  label TEXT NOT NULL, date TEXT NOT NULL DEFAULT '', operator TEXT NOT NULL DEFAULT '',
  load_chord_position REAL NOT NULL,
  output_unit TEXT NOT NULL CHECK (output_unit IN ('mV/V', 'V')),
  notes TEXT NOT NULL DEFAULT '',
  )SQL" STAMP R"SQL(,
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
  )SQL" STAMP R"SQL(,
  UNIQUE (static_test_id, sequence)
);

-- Immutable versions: only superseded_by may change, once, from NULL (triggers below).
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
  )SQL" STAMP R"SQL(
);
CREATE TRIGGER calibrations_immutable BEFORE UPDATE ON calibrations
WHEN OLD.superseded_by IS NOT NULL OR NEW.superseded_by IS NULL
  )SQL" CALIBRATION_FIELDS_CHANGED R"SQL(
BEGIN SELECT RAISE(ABORT, 'calibration versions are immutable (only superseded_by may be set, once)'); END;
CREATE TRIGGER calibrations_no_delete BEFORE DELETE ON calibrations
BEGIN SELECT RAISE(ABORT, 'calibration versions are immutable (no delete)'); END;

CREATE TABLE vibration_tests (
  id INTEGER PRIMARY KEY,
  specimen_id INTEGER NOT NULL REFERENCES specimens(id),
  method TEXT NOT NULL CHECK (method IN ('sweep', 'pluck')),
  date TEXT NOT NULL DEFAULT '', operator TEXT NOT NULL DEFAULT '', notes TEXT NOT NULL DEFAULT '',
  )SQL" STAMP R"SQL(
);
CREATE TABLE vibration_modes (
  id INTEGER PRIMARY KEY,
  vibration_test_id INTEGER NOT NULL REFERENCES vibration_tests(id) ON DELETE CASCADE,
  sequence INTEGER NOT NULL,
  label TEXT NOT NULL, frequency_hz REAL NOT NULL CHECK (frequency_hz > 0), damping_ratio REAL,
  )SQL" STAMP R"SQL(
);
CREATE TABLE node_line_points (
  id INTEGER PRIMARY KEY,
  mode_id INTEGER NOT NULL REFERENCES vibration_modes(id) ON DELETE CASCADE,
  sequence INTEGER NOT NULL, spanwise_m REAL NOT NULL, chordwise_m REAL NOT NULL,
  )SQL" STAMP R"SQL(
);

CREATE TABLE test_series (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE,
  specimen_id INTEGER REFERENCES specimens(id),
  kind TEXT NOT NULL CHECK (kind IN ('constant_velocity', 'constant_root_angle', 'airfoil_frames')),
  tunnel TEXT NOT NULL DEFAULT '', date TEXT NOT NULL DEFAULT '', operator TEXT NOT NULL DEFAULT '',
  model_options_json TEXT NOT NULL DEFAULT '{}', notes TEXT NOT NULL DEFAULT '',
  )SQL" STAMP R"SQL(
);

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
  )SQL" STAMP R"SQL(,
  UNIQUE (series_id, sequence)
);
CREATE INDEX runs_status ON runs(status);

-- samples: little-endian IEEE-754 float64, sample_count * 8 bytes.
CREATE TABLE time_histories (
  id INTEGER PRIMARY KEY,
  run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  channel TEXT NOT NULL, unit TEXT NOT NULL DEFAULT '',
  sample_rate_hz REAL NOT NULL CHECK (sample_rate_hz > 0),
  sample_count INTEGER NOT NULL,
  samples BLOB NOT NULL CHECK (length(samples) = 8 * sample_count),
  )SQL" STAMP R"SQL(,
  UNIQUE (run_id, channel)
);

CREATE TABLE airfoil_frames (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE,
  series_id INTEGER REFERENCES test_series(id),
  description TEXT NOT NULL DEFAULT '', source TEXT NOT NULL DEFAULT '',
  chord_m REAL NOT NULL, mach REAL NOT NULL, reduced_frequency REAL NOT NULL,
  alpha_mean_deg REAL NOT NULL, alpha_amplitude_deg REAL NOT NULL,
  )SQL" STAMP R"SQL(
);
CREATE TABLE airfoil_loop_points (
  frame_id INTEGER NOT NULL REFERENCES airfoil_frames(id) ON DELETE CASCADE,
  quantity TEXT NOT NULL CHECK (quantity IN ('cl', 'cm', 'cd')),
  sequence INTEGER NOT NULL,
  alpha_deg REAL NOT NULL, value REAL NOT NULL,
  )SQL" STAMP R"SQL(,
  PRIMARY KEY (frame_id, quantity, sequence)
);
)SQL";

const char* const kSchemaV2 = R"SQL(
CREATE TABLE metadata (
  entity TEXT NOT NULL, entity_id INTEGER NOT NULL, key TEXT NOT NULL,
  value_json TEXT NOT NULL,
  )SQL" STAMP R"SQL(,
  PRIMARY KEY (entity, entity_id, key)
);
CREATE TABLE predictions (
  input_hash TEXT PRIMARY KEY,
  kind TEXT NOT NULL, inputs_json TEXT NOT NULL, result_json TEXT NOT NULL,
  )SQL" STAMP R"SQL(
);
CREATE TABLE coefficient_sets (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE,
  model TEXT NOT NULL,
  series_id INTEGER REFERENCES test_series(id),
  coefficients_json TEXT NOT NULL,
  )SQL" STAMP R"SQL(
);
ALTER TABLE runs ADD COLUMN simulated INTEGER NOT NULL DEFAULT 0;
)SQL";

// Version 3: a `simulated` column on every record the simulated rig makes (version 2 marked
// them by words, back-filled here), divergence observed and the owner of a running run on
// runs, measured mode-shape points, and calibration versions that may be removed while no
// run uses them and they supersede nothing.
const char* const kSchemaV3 = R"SQL(
ALTER TABLE static_tests ADD COLUMN simulated INTEGER NOT NULL DEFAULT 0 CHECK (simulated IN (0, 1));
ALTER TABLE static_tests ADD COLUMN load_kind TEXT NOT NULL DEFAULT 'force' CHECK (load_kind IN ('force', 'couple'));
ALTER TABLE vibration_tests ADD COLUMN simulated INTEGER NOT NULL DEFAULT 0 CHECK (simulated IN (0, 1));
ALTER TABLE test_series ADD COLUMN simulated INTEGER NOT NULL DEFAULT 0 CHECK (simulated IN (0, 1));
ALTER TABLE calibrations ADD COLUMN simulated INTEGER NOT NULL DEFAULT 0 CHECK (simulated IN (0, 1));
ALTER TABLE runs ADD COLUMN divergence_observed INTEGER NOT NULL DEFAULT 0 CHECK (divergence_observed IN (0, 1));
ALTER TABLE runs ADD COLUMN owner TEXT NOT NULL DEFAULT '';

CREATE TABLE vibration_mode_points (
  id INTEGER PRIMARY KEY,
  mode_id INTEGER NOT NULL REFERENCES vibration_modes(id) ON DELETE CASCADE,
  sequence INTEGER NOT NULL,
  x_m REAL NOT NULL, y_m REAL NOT NULL, amplitude REAL NOT NULL,
  )SQL" STAMP R"SQL(,
  UNIQUE (mode_id, sequence)
);
CREATE INDEX vibration_mode_points_mode ON vibration_mode_points(mode_id);

-- Back-fill: version 2 marked simulated records by words.
UPDATE static_tests SET simulated = 1
 WHERE instr(upper(label), 'SIMULATED') > 0 OR instr(lower(notes), 'simulated = true') > 0
    OR lower(operator) = 'simulated rig';
-- Version 2 told a couple (moment) test from a force test by its words, as the calibration did.
UPDATE static_tests SET load_kind = 'couple'
 WHERE instr(lower(label || ' ' || notes), 'moment') > 0 OR instr(lower(label || ' ' || notes), 'couple') > 0;
UPDATE vibration_tests SET simulated = 1
 WHERE instr(lower(notes), 'simulated = true') > 0 OR lower(operator) = 'simulated rig';
UPDATE test_series SET simulated = 1
 WHERE instr(upper(name), 'SIMULATED') > 0 OR instr(lower(notes), 'simulated = true') > 0
    OR lower(operator) = 'simulated rig';
UPDATE runs SET divergence_observed = 1
 WHERE status = 'aborted' AND instr(abort_reason, 'diverged') > 0;

-- Calibrations: the immutability trigger is recreated around the back-fill (which it would
-- refuse) and now also keeps `simulated` fixed.
DROP TRIGGER calibrations_immutable;
UPDATE calibrations SET simulated = 1
 WHERE lower(operator) = 'simulated rig'
    OR static_test_id IN (SELECT id FROM static_tests WHERE simulated = 1);
CREATE TRIGGER calibrations_immutable BEFORE UPDATE ON calibrations
WHEN OLD.superseded_by IS NOT NULL OR NEW.superseded_by IS NULL
  )SQL" CALIBRATION_FIELDS_CHANGED R"SQL( OR NEW.simulated IS NOT OLD.simulated
BEGIN SELECT RAISE(ABORT, 'calibration versions are immutable (only superseded_by may be set, once)'); END;
DROP TRIGGER calibrations_no_delete;
CREATE TRIGGER calibrations_no_delete BEFORE DELETE ON calibrations
WHEN EXISTS (SELECT 1 FROM runs WHERE bending_calibration_id = OLD.id OR torsion_calibration_id = OLD.id)
  OR EXISTS (SELECT 1 FROM calibrations WHERE superseded_by = OLD.id)
BEGIN SELECT RAISE(ABORT, 'calibration versions in use (by a run, or superseding another) cannot be removed'); END;
)SQL";
// Version 4: the fitted cubic torsional stiffening K22^C (2-13) is stored with the specimen
// with what it came from (docs/calibration.md §7): its standard error, the static tests whose
// points it was fitted to (a JSON array of their ids) and the Ritz modes of the fit's model.
// Empty for a K22^C given by hand (k22c_provenance says where it came from).
const char* const kSchemaV4 = R"SQL(
ALTER TABLE specimens ADD COLUMN k22c_std_error REAL CHECK (k22c_std_error IS NULL OR k22c_std_error >= 0);
ALTER TABLE specimens ADD COLUMN k22c_static_tests TEXT NOT NULL DEFAULT '';
ALTER TABLE specimens ADD COLUMN k22c_modes INTEGER CHECK (k22c_modes IS NULL OR k22c_modes BETWEEN 2 AND 5);
)SQL";
// Version 5: a channel's samples are stored in chunks (docs/database.md, "Time histories"),
// so that a recording is written while it runs, one short transaction per chunk: a crash loses
// at most the chunk being written. `time_histories` keeps one row per (run, channel) with the
// total sample count and where the samples came from (`origin`: imported from a file or
// given whole, or recorded by FlutterLab's acquisition); `time_history_chunks` holds the
// samples, little-endian float64, each chunk's length checked against its count. The triggers
// keep the chunks contiguous (a chunk starts where the stored samples end, numbered in order)
// and the header's total equal to the chunks' sum. Version 4's single BLOB of a channel becomes
// its one chunk (none for an empty one), byte for byte.
const char* const kSchemaV5 = R"SQL(
ALTER TABLE time_histories RENAME TO time_histories_v4;
CREATE TABLE time_histories (
  id INTEGER PRIMARY KEY,
  run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  channel TEXT NOT NULL, unit TEXT NOT NULL DEFAULT '',
  sample_rate_hz REAL NOT NULL CHECK (sample_rate_hz > 0),
  sample_count INTEGER NOT NULL DEFAULT 0 CHECK (sample_count >= 0),
  origin TEXT NOT NULL DEFAULT 'imported' CHECK (origin IN ('imported', 'recorded')),
  )SQL" STAMP R"SQL(,
  UNIQUE (run_id, channel)
);
CREATE TABLE time_history_chunks (
  id INTEGER PRIMARY KEY,
  time_history_id INTEGER NOT NULL REFERENCES time_histories(id) ON DELETE CASCADE,
  seq INTEGER NOT NULL CHECK (seq >= 0),
  first_sample INTEGER NOT NULL CHECK (first_sample >= 0),
  sample_count INTEGER NOT NULL CHECK (sample_count > 0),
  samples BLOB NOT NULL CHECK (length(samples) = 8 * sample_count),
  )SQL" STAMP R"SQL(,
  UNIQUE (time_history_id, seq)
);
CREATE TRIGGER time_history_chunks_contiguous BEFORE INSERT ON time_history_chunks
WHEN NEW.first_sample IS NOT (SELECT sample_count FROM time_histories WHERE id = NEW.time_history_id)
  OR NEW.seq IS NOT (SELECT coalesce(max(seq) + 1, 0) FROM time_history_chunks
                      WHERE time_history_id = NEW.time_history_id)
BEGIN SELECT RAISE(ABORT, 'a time history chunk must start where the stored samples end (first_sample = the history''s sample_count, seq = the next number)'); END;
CREATE TRIGGER time_history_chunks_total AFTER INSERT ON time_history_chunks
BEGIN UPDATE time_histories SET sample_count = sample_count + NEW.sample_count
       WHERE id = NEW.time_history_id; END;
CREATE TRIGGER time_history_chunks_fixed BEFORE UPDATE ON time_history_chunks
BEGIN SELECT RAISE(ABORT, 'stored time history chunks are never changed (replace the history)'); END;
INSERT INTO time_histories(id, run_id, channel, unit, sample_rate_hz, sample_count, origin,
                           sw_version, written_at)
  SELECT id, run_id, channel, unit, sample_rate_hz, 0, 'imported', sw_version, written_at
    FROM time_histories_v4;
INSERT INTO time_history_chunks(time_history_id, seq, first_sample, sample_count, samples,
                                sw_version, written_at)
  SELECT id, 0, 0, sample_count, samples, sw_version, written_at
    FROM time_histories_v4 WHERE sample_count > 0;
DROP TABLE time_histories_v4;
)SQL";
// Schema version 6: the modes identified from a run's time history, stored with the run
// (lab::RunIdentification; docs/modal-identification.md, "Stored with the run"): one
// identification per run and its modes, each found or with the reason it was not, with the model
// orders at which it was stable. An identification describes the samples it was made from: a
// channel added, replaced or removed, or a chunk appended, removes it (the triggers).
const char* const kSchemaV6 = R"SQL(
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
  )SQL" STAMP R"SQL(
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
CREATE TRIGGER time_histories_added_identification AFTER INSERT ON time_histories
BEGIN DELETE FROM run_identifications WHERE run_id = NEW.run_id; END;
CREATE TRIGGER time_histories_removed_identification AFTER DELETE ON time_histories
BEGIN DELETE FROM run_identifications WHERE run_id = OLD.run_id; END;
CREATE TRIGGER time_history_chunks_identification AFTER INSERT ON time_history_chunks
BEGIN DELETE FROM run_identifications
       WHERE run_id = (SELECT run_id FROM time_histories WHERE id = NEW.time_history_id); END;
)SQL";
// Schema version 7 (docs/database.md, "Several writers"): every record an editor changes carries
// its row version (1 when written first, one more with each update) and the author of its last
// write ("user@host" of the station), so that an edit of a version another station replaced
// meanwhile is refused naming who replaced it and when. A running run's owner beats
// (heartbeat_at, UTC): a run is recovered as interrupted only when its owner has stopped
// beating, on any machine. Runs running now have no beat: their owners (programs before schema
// 7, which do not beat) keep them by the rule of then (RunRepository.h, ownerStopped).
#define VERSIONED(table)                                                                           \
    "ALTER TABLE " table " ADD COLUMN row_version INTEGER NOT NULL DEFAULT 1"                      \
    " CHECK (row_version >= 1);\n"                                                                 \
    "ALTER TABLE " table " ADD COLUMN written_by TEXT NOT NULL DEFAULT '';\n"
const char* const kSchemaV7 = VERSIONED("materials") VERSIONED("specimens")
    VERSIONED("strain_gauges") VERSIONED("static_tests") VERSIONED("vibration_tests")
        VERSIONED("test_series") VERSIONED("runs") R"SQL(
ALTER TABLE runs ADD COLUMN heartbeat_at TEXT NOT NULL DEFAULT '';
)SQL";
#undef VERSIONED
#undef STAMP
#undef CALIBRATION_FIELDS_CHANGED

void step(Connection& c, int to, const char* sql) {
    Transaction t(c);
    if (c.userVersion() >= to) return;  // another process migrated while we waited for the lock
    if (to == 1) c.exec(("PRAGMA application_id=" + std::to_string(kApplicationId)).c_str());
    c.exec(sql);
    c.setUserVersion(to);
    t.commit();
}
}  // namespace

void migrate0to1(Connection& c) { step(c, 1, kSchemaV1); }

void migrate1to2(Connection& c) {
    // Runs stored by version 1 were all real measurements: simulated defaults to 0.
    step(c, 2, kSchemaV2);
}

void migrate2to3(Connection& c) { step(c, 3, kSchemaV3); }

void migrate3to4(Connection& c) { step(c, 4, kSchemaV4); }

void migrate4to5(Connection& c) { step(c, 5, kSchemaV5); }

void migrate5to6(Connection& c) { step(c, 6, kSchemaV6); }

void migrate6to7(Connection& c) { step(c, 7, kSchemaV7); }

const char* schemaStep7Sql() { return kSchemaV7; }

namespace {
// The migration table: kSteps[N] takes a database from schema N to N + 1, so there is one
// step per version up to the one this program writes.
using Step = void (*)(Connection&);
constexpr Step kSteps[] = {&migrate0to1, &migrate1to2, &migrate2to3, &migrate3to4,
                           &migrate4to5, &migrate5to6, &migrate6to7};
static_assert(std::size(kSteps) == kLatestSchemaVersion,
              "one migration step per schema version: kSteps must end at kLatestSchemaVersion");
}  // namespace

int migrateTo(Connection& c, int target) {
    const int from = c.userVersion();
    const bool server = c.backend() == Backend::Postgres;
    if (target > kLatestSchemaVersion || target < from ||
        (server && target < pg::kBaseSchemaVersion))
        throw DbError("cannot migrate '" + c.path() + "' from schema " + std::to_string(from) +
                      " to " + std::to_string(target));
    // A server database's steps are its dialect's (db/PgDialect.h); the first creates the
    // schema of version pg::kBaseSchemaVersion at once.
    for (int v = from; v < target; v = c.userVersion()) {
        if (server)
            pg::migrateStep(c, v + 1);
        else
            kSteps[v](c);
    }
    return from;
}

}  // namespace flutter::db
