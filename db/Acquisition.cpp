#include "db/Acquisition.h"

#include "core/calibration/RunConversion.h"
#include "core/calibration/StaticCalibration.h"
#include "core/common/Error.h"
#include "core/lab/CalibrationRecord.h"
#include "core/lab/LabStaticTest.h"
#include "db/CalibrationRepository.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenRepository.h"
#include "db/StaticTestRepository.h"
#include "db/TimeHistoryRepository.h"

#include <algorithm>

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
    Transaction tx(c);
    for (const auto& ch : h.channels) {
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
    if (run->endedAt.empty()) run->endedAt = run->startedAt;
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
