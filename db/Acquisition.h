#pragma once
// The acquisition workflow on a database (docs/calibration.md §7–9): static calibration stored as
// immutable calibration versions, and runs reduced and converted through the version in force.
#include "core/calibration/CalibrationFit.h"
#include "core/calibration/SimulatedRig.h"
#include "core/calibration/StaticReadings.h"
#include "core/lab/LabRecords.h"
#include "core/signal/Reduction.h"
#include "core/signal/SampleSource.h"
#include "core/signal/TimeHistory.h"
#include "db/Connection.h"

#include <optional>
#include <string>
#include <vector>

namespace flutter::db {

struct StoredCalibration {
    lab::Calibration bending, torsion;                          // as stored (ids set)
    std::int64_t supersededBending = 0, supersededTorsion = 0;  // previous versions, 0 = none
    calibration::CalibrationFit fit;
    calibration::StaticReadings points;  // the pooled points, in SI
};

// Fits the specimen's static tests `testIds` (pooled; InputError for an id that is not the
// specimen's) and stores the bending and torsion lines as new calibration versions, each
// superseding the current one, in one transaction. static_test_id = the first test's id.
StoredCalibration calibrateFromStaticTests(Connection& c, const std::string& code,
                                           const std::vector<std::int64_t>& testIds,
                                           const std::string& operatorName = "",
                                           const std::string& date = "");

// The current bending and torsion versions and the fit rebuilt from their stored points.
struct CalibrationInForce {
    lab::Calibration bending, torsion;
    calibration::CalibrationFit fit;
};
std::optional<CalibrationInForce> calibrationInForce(Connection& c, const std::string& code);

// InputError "run id = 999: run 999 does not exist in this database" unless the run is stored.
void requireStoredRun(Connection& c, std::int64_t runId);

// Stores a record's channels as the run's time histories (one per channel, its unit); with
// `replace` a stored channel of the same name is replaced (else a duplicate is a DbError).
void storeRunHistory(Connection& c, std::int64_t runId, const signal::TimeHistory& h,
                     bool replace = false);
// A recorded time history (origin recorded) of a completed run is immutable: storing a channel
// of that name is refused (InputError naming the run, the channel and that reason); imported
// ones are replaced as before.

// Writes a recording into a running run's time histories while it runs (docs/database.md,
// "Time histories"): the constructor stores one recorded channel header per channel (the run
// must be stored and `running`, none of the channels stored yet); append() collects frames and
// writes a chunk of every channel in one short transaction once `flushFrames` have come
// (0: at every append), flush() writes what is collected. A crash loses at most the frames
// not yet flushed, and the run, recovered as interrupted on the next opening, holds every chunk
// before them. While it lives the connection commits with PRAGMA synchronous=NORMAL (WAL: a
// commit survives a crash or SIGKILL of the program; only a power cut may lose the last ones,
// never the file's consistency), so a chunk costs no fsync; the setting is restored after.
class RecordingWriter {
public:
    RecordingWriter(Connection& c, std::int64_t runId,
                    const std::vector<signal::ChannelInfo>& channels, double sampleRateHz,
                    std::size_t flushFrames = 0);
    ~RecordingWriter();
    RecordingWriter(const RecordingWriter&) = delete;
    RecordingWriter& operator=(const RecordingWriter&) = delete;
    void append(const signal::SampleChunk& chunk);  // its channels in the constructor's order
    void flush();
    std::int64_t frames() const { return frames_; }  // stored so far
    std::int64_t chunks() const { return chunks_; }
    std::int64_t runId() const { return runId_; }

private:
    Connection& c_;
    std::int64_t runId_;
    std::vector<std::int64_t> ids_;
    std::size_t flushFrames_;
    std::vector<std::vector<double>> pending_;
    std::int64_t frames_ = 0, chunks_ = 0;
    int synchronous_ = -1;  // the connection's setting before, restored by the destructor
};

// The simulated rig of a specimen as an acquisition source needs (daq::RigInputs): its
// response model (the aeroelastic time marching of simulateSeries, `modes` modes with the
// rig's K22^C), instrument, and the steady/unsteady threshold the rig uses (20 output-noise
// SDs).
struct RigSourceSetup {
    calibration::ResponseModel response;
    calibration::SimulatedInstrument instrument;
    double amplitudeThresholdV = 0;
};
RigSourceSetup rigSourceSetup(Connection& c, const std::string& code, int modes = 2);

// Loads the run's stored bending and torsion histories as one record (same rate and length).
signal::TimeHistory loadRunHistory(Connection& c, std::int64_t runId);

struct RunReductionSettings {
    double amplitudeThreshold = -1;  // required: steady/unsteady threshold [output units]
    std::string bendingChannel = "bending", torsionChannel = "torsion";
};

struct ReducedRun {
    lab::WindTunnelRun run;  // as updated in the database
    signal::RunReduction reduction;
};

// Reduces `h` (the run's record), subtracts the run's wind-off zeros, converts through the
// specimen's calibration in force, and updates the run (status complete, end time set when
// empty, calibration ids of the versions used). InputError when no calibration is in force.
ReducedRun reduceRun(Connection& c, std::int64_t runId, const signal::TimeHistory& h,
                     const RunReductionSettings& s);
// The same from the run's stored time histories.
ReducedRun reduceStoredRun(Connection& c, std::int64_t runId, const RunReductionSettings& s);

// A run recorded by FlutterLab (`flutterlab acquire`, the Live panel): the run it records into.
struct RecordedRunSpec {
    std::string specimen;
    std::string series;      // a new run's series ("" = "[SIMULATED ]CODE acquisition"),
                             // created for the specimen when it is not stored
    std::int64_t runId = 0;  // a stored `running` run of the specimen to record into; 0 = new
    double velocity = 0, rootAngleRad = 0;  // a new run's [m/s], [rad]
    lab::OutputUnit outputUnit = lab::OutputUnit::Volt;
    bool simulated = false;  // the source's flag (demo, simulated rig)
};
// The run stored `running` (owned by this process) before the first sample is written: a new
// one (next sequence of its series, started now) or the given one, checked. InputError naming
// the field otherwise; a new run and series are one transaction.
lab::WindTunnelRun beginRecordedRun(Connection& c, const RecordedRunSpec& spec);

struct FinishedRun {
    ReducedRun reduced;      // reduced.run: the run as stored; reduced.reduction: the record's
                             // reduction in output units (empty for an aborted run)
    bool isReduced = false;  // converted through the calibration in force into the run
    std::string notReduced;  // why not ("no calibration in force", the conversion's refusal)
};
// Ends a recorded run: with an abort reason ("interrupted", a device's error) it is stored
// aborted with what it holds; else complete, and `h` (its recorded history) reduced with the
// threshold (output units) and converted through the calibration in force into the run. When
// there is none, or the conversion refuses the values (e.g. a twist beyond 90 deg), the run
// stays complete with its record unconverted and the reason in notReduced. `run` carries the
// zeros and notes to store; its end time is set now.
FinishedRun finishRecordedRun(Connection& c, lab::WindTunnelRun run, const signal::TimeHistory& h,
                              double amplitudeThreshold, const std::string& abortReason = "");

}  // namespace flutter::db
