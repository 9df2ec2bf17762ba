#include "db/Acquisition.h"

#include "core/calibration/AeroelasticResponse.h"
#include "core/calibration/RunConversion.h"
#include "core/calibration/StaticCalibration.h"
#include "core/common/Error.h"
#include "core/lab/CalibrationRecord.h"
#include "core/lab/LabStaticTest.h"
#include "core/lab/LabVocabulary.h"
#include "db/CalibrationRepository.h"
#include "db/MaterialRepository.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SimulatedCampaign.h"
#include "db/SpecimenRepository.h"
#include "db/StaticTestRepository.h"
#include "db/TimeHistoryRepository.h"

#include <algorithm>
#include <sqlite3.h>

namespace flutter::db {

StoredCalibration calibrateFromStaticTests(Connection& c, const std::string& code,
                                           const std::vector<std::int64_t>& ids,
                                           const std::string& op, const std::string& date) {
    if (ids.empty()) throw InputError("static test id", "none", "at least one is required");
    const auto spec = SpecimenRepository(c).find(code);
    if (!spec) throw InputError("specimen", code, "must be stored in the database");
    const auto all = StaticTestRepository(c).forSpecimen(code);
    std::vector<lab::StaticTest> tests;
    for (auto id : ids) {
        auto it = std::find_if(all.begin(), all.end(),
                               [&](const lab::StaticTest& t) { return t.id == id; });
        if (it == all.end())
            throw InputError("static test id", std::to_string(id),
                             "must be a static test of " + code);
        tests.push_back(*it);
    }
    StoredCalibration out;
    out.points = calibration::toStaticReadings(tests, spec->chord);
    out.fit = calibration::fitStaticCalibration(out.points);
    auto rec = calibration::toCalibrationRecords(out.fit, out.points);
    const bool simulated = std::any_of(tests.begin(), tests.end(),
                                       [](const lab::StaticTest& t) { return t.simulated; });
    for (auto* r : {&rec.bending, &rec.torsion}) {
        r->simulated = simulated;  // a fit to simulated-rig points is simulated too
        r->staticTestId = ids.front();
        r->operatorName = op;
        r->date = date.empty() ? lab::nowIso() : date;
    }
    CalibrationRepository repo(c);
    Transaction tx(c);
    auto store = [&](lab::Calibration& r, std::int64_t& old) {
        if (auto cur = repo.current(code, r.channel)) {
            old = cur->id;
            r.id = repo.supersede(cur->id, r);
        } else {
            r.id = repo.insert(r);
        }
    };
    store(rec.bending, out.supersededBending);
    store(rec.torsion, out.supersededTorsion);
    tx.commit();
    out.bending = rec.bending;
    out.torsion = rec.torsion;
    return out;
}

std::optional<CalibrationInForce> calibrationInForce(Connection& c, const std::string& code) {
    CalibrationRepository repo(c);
    auto b = repo.current(code, lab::GaugeChannel::Bending);
    auto t = repo.current(code, lab::GaugeChannel::Torsion);
    if (!b || !t) return std::nullopt;
    return CalibrationInForce{*b, *t, calibration::fitFromRecords(*b, *t)};
}

void requireStoredRun(Connection& c, std::int64_t runId) {
    if (!RunRepository(c).find(runId))
        throw InputError("run id", std::to_string(runId),
                         "run " + std::to_string(runId) + " does not exist in this database");
}

void storeRunHistory(Connection& c, std::int64_t runId, const signal::TimeHistory& h,
                     bool replace) {
    h.validate();
    requireStoredRun(c, runId);  // a clear refusal, not SQLite's FOREIGN KEY constraint failed
    TimeHistoryRepository repo(c);
    const auto run = RunRepository(c).find(runId);
    Transaction tx(c);
    for (const auto& ch : h.channels) {
        const auto stored = repo.info(runId, ch.name);
        if (stored && stored->origin == HistoryOrigin::Recorded &&
            run->status == lab::RunStatus::Complete)
            throw InputError("run id " + std::to_string(runId) + " time history '" + ch.name + "'",
                             "recorded",
                             "was recorded with the run, which is complete: a recorded time "
                             "history is immutable (imported ones can be replaced)");
        if (replace) {
            Statement del(c, "DELETE FROM time_histories WHERE run_id = ? AND channel = ?");
            del.bindAll(runId, ch.name).run();
        }
        lab::TimeHistory r;
        r.runId = runId;
        r.channel = ch.name;
        r.unit = ch.unit;
        r.sampleRate = h.sampleRateHz;
        r.samples = ch.samples;
        repo.store(r);
    }
    tx.commit();
}

RecordingWriter::RecordingWriter(Connection& c, std::int64_t runId,
                                 const std::vector<signal::ChannelInfo>& channels,
                                 double sampleRateHz, std::size_t flushFrames)
    : c_(c), runId_(runId), flushFrames_(flushFrames), pending_(channels.size()) {
    requireStoredRun(c, runId);
    // An SQLite file outside a transaction: its synchronous mode may be changed.
    if (c.backend() == Backend::Sqlite && !c.inTransaction()) {
        Statement st(c, "PRAGMA synchronous");
        if (st.step()) synchronous_ = static_cast<int>(st.getInt(0));
        if (synchronous_ > 1) c.exec("PRAGMA synchronous=NORMAL");
    }
    const auto run = RunRepository(c).find(runId);
    if (run->status != lab::RunStatus::Running)
        throw InputError("run id " + std::to_string(runId) + " status", lab::toString(run->status),
                         "must be running to record into it");
    if (channels.empty()) throw InputError("recorded channels", "none", "must be at least one");
    TimeHistoryRepository repo(c);
    Transaction tx(c);
    for (const auto& ch : channels) {
        if (repo.info(runId, ch.name))
            throw InputError("run id " + std::to_string(runId) + " time history '" + ch.name + "'",
                             "stored", "must not be stored before recording it");
        ids_.push_back(repo.beginRecorded(runId, ch.name, ch.unit, sampleRateHz));
    }
    tx.commit();
}

RecordingWriter::~RecordingWriter() {
    if (synchronous_ > 1 && c_.backend() == Backend::Sqlite && !c_.inTransaction())
        sqlite3_exec(c_.handle(), ("PRAGMA synchronous=" + std::to_string(synchronous_)).c_str(),
                     nullptr, nullptr, nullptr);
}

void RecordingWriter::append(const signal::SampleChunk& chunk) {
    if (chunk.channels.size() != ids_.size())
        throw InputError("recorded chunk channels", std::to_string(chunk.channels.size()),
                         "must be the recording's " + std::to_string(ids_.size()));
    const std::size_t n = chunk.frames();
    for (const auto& ch : chunk.channels)
        if (ch.size() != n)
            throw InputError("recorded chunk channel length", std::to_string(ch.size()),
                             "must equal the first channel's " + std::to_string(n));
    for (std::size_t i = 0; i < ids_.size(); ++i)
        pending_[i].insert(pending_[i].end(), chunk.channels[i].begin(), chunk.channels[i].end());
    if (pending_[0].size() >= flushFrames_) flush();
}

void RecordingWriter::flush() {
    const std::size_t n = pending_.empty() ? 0 : pending_[0].size();
    if (n == 0) return;
    TimeHistoryRepository repo(c_);
    Transaction tx(c_);
    for (std::size_t i = 0; i < ids_.size(); ++i) repo.append(ids_[i], pending_[i].data(), n);
    if (!RunRepository(c_).beatRun(runId_))
        throw InputError("recorded run id " + std::to_string(runId_) + " status", "not running",
                         "must be running to record into it (another station recovered it as "
                         "interrupted: its owner's heartbeat had stopped)");
    tx.commit();
    for (auto& p : pending_) p.clear();
    frames_ += static_cast<std::int64_t>(n);
    ++chunks_;
}

namespace {
// The series named by the spec (created for the specimen when it is not stored).
std::int64_t recordedSeries(Connection& c, const RecordedRunSpec& r) {
    SeriesRepository repo(c);
    const std::string name = !r.series.empty() ? r.series
                                               : std::string(r.simulated ? "SIMULATED " : "") +
                                                     r.specimen + " acquisition";
    if (auto s = repo.find(name)) {
        if (s->specimenCode != r.specimen)
            throw InputError("series", name,
                             "belongs to specimen " + s->specimenCode + ", not " + r.specimen);
        return s->id;
    }
    lab::TestSeries s;
    s.name = name;
    s.specimenCode = r.specimen;
    s.kind = lab::SeriesKind::ConstantRootAngle;
    s.date = lab::nowIso().substr(0, 10);
    s.simulated = r.simulated;
    s.notes = std::string(r.simulated ? "SIMULATED (never data): " : "") +
              "runs recorded by FlutterLab's acquisition";
    return repo.insert(s);
}
}  // namespace

lab::WindTunnelRun beginRecordedRun(Connection& c, const RecordedRunSpec& r) {
    RunRepository runs(c);
    if (r.runId > 0) {
        requireStoredRun(c, r.runId);
        auto run = *runs.find(r.runId);
        const auto series = SeriesRepository(c).find(run.seriesId);
        if (!r.specimen.empty() && series && series->specimenCode != r.specimen)
            throw InputError("run id " + std::to_string(r.runId) + " specimen",
                             series->specimenCode, "must be " + r.specimen);
        if (run.status != lab::RunStatus::Running)
            throw InputError("run id " + std::to_string(r.runId) + " status",
                             lab::toString(run.status), "must be running to record into it");
        return run;
    }
    if (r.specimen.empty()) throw InputError("specimen", "", "must name the run's specimen");
    Transaction tx(c);
    lab::WindTunnelRun run;
    run.seriesId = recordedSeries(c, r);
    int last = 0;
    for (const auto& x : runs.forSeries(run.seriesId)) last = std::max(last, x.sequence);
    run.sequence = last + 1;
    run.startedAt = lab::nowIso();
    run.status = lab::RunStatus::Running;
    run.velocity = r.velocity;
    run.rootAngle = r.rootAngleRad;
    run.outputUnit = r.outputUnit;
    run.simulated = r.simulated;
    run.id = runs.insert(run);
    run.rowVersion = 1;  // as stored: the finish is an edit of this version
    tx.commit();
    return run;
}

FinishedRun finishRecordedRun(Connection& c, lab::WindTunnelRun run, const signal::TimeHistory& h,
                              double amplitudeThreshold, const std::string& abortReason) {
    FinishedRun out;
    RunRepository runs(c);
    {
        // The finish applies to the run as stored now (another station may have corrected its
        // notes meanwhile), and only while it is still running: a run recovered as interrupted
        // elsewhere is not made complete again.
        Transaction tx(c);
        const auto stored = runs.find(run.id);
        if (!stored)
            throw InputError("run id " + std::to_string(run.id), "", "is no longer stored");
        if (stored->status != lab::RunStatus::Running)
            throw InputError(
                "run id " + std::to_string(run.id) + " status",
                lab::toString(stored->status) +
                    (stored->abortReason.empty() ? "" : " (" + stored->abortReason + ")"),
                "must still be running to finish its recording (another station "
                "recovered it, or finished it)");
        // What the recorder owns comes from `run` (its zeros, its note), the rest as stored; a
        // note another station wrote meanwhile is kept before the recorder's.
        lab::WindTunnelRun next = *stored;
        for (auto [to, from] : {std::pair{&next.zeroBendingBefore, &run.zeroBendingBefore},
                                {&next.zeroTorsionBefore, &run.zeroTorsionBefore},
                                {&next.zeroBendingAfter, &run.zeroBendingAfter},
                                {&next.zeroTorsionAfter, &run.zeroTorsionAfter}})
            if (*from) *to = *from;
        if (stored->notes.empty() || stored->notes == run.notes || run.notes.empty())
            next.notes = run.notes.empty() ? stored->notes : run.notes;
        else
            next.notes = stored->notes + " | " + run.notes;
        next.simulated = run.simulated || stored->simulated;
        run = next;
        run.endedAt = lab::nowIso();
        run.status = abortReason.empty() ? lab::RunStatus::Complete : lab::RunStatus::Aborted;
        run.abortReason = abortReason;
        run.simulated = run.simulated || h.simulated;
        runs.update(run);
        tx.commit();
    }
    out.reduced.run = *runs.find(run.id);
    if (!abortReason.empty()) return out;
    const auto series = SeriesRepository(c).find(run.seriesId);
    RunReductionSettings s;
    s.amplitudeThreshold = amplitudeThreshold;
    try {
        if (!calibrationInForce(c, series->specimenCode)) {
            out.notReduced = "no calibration of " + series->specimenCode + " in force";
        } else {
            out.reduced = reduceRun(c, run.id, h, s);
            out.isReduced = true;
            return out;
        }
    } catch (const InputError& e) {
        out.notReduced = e.what();
    }
    signal::ReductionOptions ro;  // the record in output units, as reduceRun reduces it
    ro.amplitudeThreshold = amplitudeThreshold;
    ro.referenceChannel = s.torsionChannel;
    ro.windOffZeros = calibration::runWindOffZeros(out.reduced.run);
    try {
        out.reduced.reduction = signal::reduceTimeHistory(h, ro);
    } catch (const InputError& e) {
        out.notReduced += "; the record cannot be reduced: " + std::string(e.what());
    }
    return out;
}

RigSourceSetup rigSourceSetup(Connection& c, const std::string& code, int modes) {
    const auto spec = SpecimenRepository(c).find(code);
    if (!spec) throw InputError("specimen", code, "must be stored in the database");
    const RigSetup rig = rigSetup(c, code);
    aeroelastic::AeroelasticConfig cfg;  // as simulateSeries marches the rig
    cfg.modes = modes;
    cfg.gaussPoints = SeriesRigOptions{}.gaussPoints;
    cfg.cubicStiffening = true;
    cfg.cubicTorsion = rigCubicTorsion(c, code, modes);
    auto model = std::make_shared<aeroelastic::AeroelasticModel>(
        *spec, MaterialRepository(c).library(), cfg);
    RigSourceSetup out;
    out.response = calibration::aeroelasticResponse(model, {});
    out.instrument = rig.instrument;
    out.amplitudeThresholdV = 20 * rig.instrument.outputNoiseV;
    return out;
}

signal::TimeHistory loadRunHistory(Connection& c, std::int64_t runId) {
    TimeHistoryRepository repo(c);
    signal::TimeHistory h;
    for (const auto& name : repo.channels(runId)) {
        auto r = repo.load(runId, name);
        if (!r) continue;
        if (h.channels.empty())
            h.sampleRateHz = r->sampleRate;
        else if (r->sampleRate != h.sampleRateHz)
            throw InputError("run " + std::to_string(runId) + " channel '" + name + "' sample rate",
                             InputError::str(r->sampleRate), "must equal the other channels'");
        h.channels.push_back({r->channel, r->unit, r->samples});
    }
    if (h.channels.empty())
        throw InputError("run " + std::to_string(runId) + " time histories", "none", "are stored");
    h.validate();
    return h;
}

ReducedRun reduceRun(Connection& c, std::int64_t runId, const signal::TimeHistory& h,
                     const RunReductionSettings& s) {
    RunRepository runs(c);
    requireStoredRun(c, runId);
    auto run = runs.find(runId);
    const auto series = SeriesRepository(c).find(run->seriesId);
    if (!series || series->specimenCode.empty())
        throw InputError("run " + std::to_string(runId) + " series", "",
                         "must belong to a specimen's series");
    const auto cal = calibrationInForce(c, series->specimenCode);
    if (!cal)
        throw InputError("calibration of " + series->specimenCode, "none",
                         "a calibration must be in force");
    signal::ReductionOptions ro;
    ro.amplitudeThreshold = s.amplitudeThreshold;
    ro.referenceChannel = s.torsionChannel;  // flutter shows first and clearest in torsion
    ro.windOffZeros = calibration::runWindOffZeros(*run, s.bendingChannel, s.torsionChannel);
    ReducedRun out;
    out.reduction = signal::reduceTimeHistory(h, ro);
    calibration::RunConversionOptions co;
    co.bendingChannel = s.bendingChannel;
    co.torsionChannel = s.torsionChannel;
    calibration::applyReduction(*run, out.reduction, cal->fit, co);
    run->bendingCalibrationId = cal->bending.id;
    run->torsionCalibrationId = cal->torsion.id;
    run->status = lab::RunStatus::Complete;
    // A run logged without its end (the simulated rig) ended when its record did.
    if (run->endedAt.empty())
        run->endedAt = lab::isoPlusSeconds(run->startedAt, h.durationS(), "run started at");
    if (h.simulated) run->simulated = true;
    runs.update(*run);
    out.run = *runs.find(runId);
    return out;
}

ReducedRun reduceStoredRun(Connection& c, std::int64_t runId, const RunReductionSettings& s) {
    auto h = loadRunHistory(c, runId);
    if (auto r = RunRepository(c).find(runId); r && r->simulated) h.simulated = true;
    return reduceRun(c, runId, h, s);
}

}  // namespace flutter::db
