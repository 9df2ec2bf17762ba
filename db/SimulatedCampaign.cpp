#include "db/SimulatedCampaign.h"

#include "core/calibration/AeroelasticResponse.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/structure/StaticSolver.h"
#include "db/MaterialRepository.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenRepository.h"
#include "db/StaticTestRepository.h"
#include "db/VibrationRepository.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace flutter::db {
namespace {

structure::Specimen specimenOf(Connection& c, const std::string& code) {
    auto s = SpecimenRepository(c).find(code);
    if (!s) throw InputError("specimen", code, "must be stored in the database");
    return *s;
}

std::string isoAt(int minutes) {  // runs 10 minutes apart from 10:00 on the rig's date
    char b[32];
    std::snprintf(b, sizeof b, "2026-01-01T%02d:%02d:00Z", 10 + minutes / 60, minutes % 60);
    return b;
}

}  // namespace

RigSetup rigSetup(Connection& c, const std::string& code) {
    const auto spec = specimenOf(c, code);
    structure::StructuralOptions so;
    so.modes = 5;
    RigSetup r{structure::buildStructuralModel(spec, MaterialRepository(c).library(), so), {}, 0};
    r.model.cubicTorsion = 0;
    r.instrument = calibration::defaultInstrument(r.model.length, r.model.laminate.thickness);
    const int t = r.model.torsionIndex;
    Eigen::VectorXd e = Eigen::VectorXd::Zero(r.model.size());
    e(t) = 1;
    const double g = structure::tipTwist(r.model, e);  // tip twist per unit torsion coordinate
    const double qt = units::degToRad(kRigStiffeningTwistDeg) / g;
    r.cubicTorsion = r.model.K(t, t) / (qt * qt);
    return r;
}

SimulatedStatic simulateStaticTests(Connection& c, const std::string& code, unsigned seed,
                                    int number) {
    const RigSetup rig = rigSetup(c, code);
    calibration::StaticRigOptions o;
    o.seed = seed;
    o.cubicTorsion = rig.cubicTorsion;
    const double F1 = o.stepMassKg * units::kStandardGravity;
    auto steps = [](double perStep, double target) {
        return std::clamp(static_cast<int>(std::ceil(target / std::max(perStep, 1e-300))), 4, 20);
    };
    const auto w1 = structure::solveStatic(rig.model, {F1, 0});
    const auto t1 = structure::solveStatic(rig.model, {0, F1 * rig.model.chord});
    SimulatedStatic s;
    o.stepsEachWay = steps(std::abs(w1.tipDeflection), 0.15 * rig.model.length);
    s.force = calibration::simulateForceTest(rig.model, rig.instrument, o, number);
    o.stepsEachWay = steps(std::abs(t1.tipTwist), units::degToRad(10.0));
    s.moment = calibration::simulateMomentTest(rig.model, rig.instrument, o, number);
    StaticTestRepository repo(c);
    Transaction tx(c);
    s.forceTestId = repo.insert(s.force);
    s.momentTestId = repo.insert(s.moment);
    tx.commit();
    s.force.id = s.forceTestId;
    s.moment.id = s.momentTestId;
    return s;
}

std::int64_t simulateVibration(Connection& c, const std::string& code, double scatter,
                               unsigned seed) {
    const RigSetup rig = rigSetup(c, code);
    calibration::VibrationRigOptions o;
    o.relativeScatter = scatter;
    o.seed = seed;
    return VibrationRepository(c).insert(calibration::simulateVibrationTest(rig.model, o));
}

SimulatedSeries simulateSeries(Connection& c, const std::string& code, const SeriesRigOptions& o) {
    const auto spec = specimenOf(c, code);
    const RigSetup rig = rigSetup(c, code);
    aeroelastic::AeroelasticConfig cfg;
    cfg.modes = o.modes;
    cfg.gaussPoints = o.gaussPoints;
    cfg.cubicStiffening = o.cubicStiffening;
    if (o.cubicStiffening) cfg.cubicTorsion = rig.cubicTorsion;
    auto model =
        std::make_shared<aeroelastic::AeroelasticModel>(spec, MaterialRepository(c).library(), cfg);
    calibration::AeroelasticResponseOptions ao;
    ao.settleS = o.settleS;
    ao.march.stepsPerSecond = o.stepsPerSecond;
    return simulateSeries(c, code, o, calibration::aeroelasticResponse(model, ao));
}

SimulatedSeries simulateSeries(Connection& c, const std::string& code, const SeriesRigOptions& o,
                               const calibration::ResponseModel& response) {
    if (o.velocities.empty())
        throw InputError("series velocities", "none", "at least one is required");
    for (size_t i = 1; i < o.velocities.size(); ++i)
        if (!(o.velocities[i] > o.velocities[i - 1]))
            throw InputError("series velocity " + std::to_string(i + 1),
                             InputError::str(o.velocities[i]), "must increase");
    const RigSetup rig = rigSetup(c, code);
    SimulatedSeries out;
    out.amplitudeThresholdV =
        o.amplitudeThresholdV > 0 ? o.amplitudeThresholdV : 20 * rig.instrument.outputNoiseV;
    lab::TestSeries s;
    char deg[32];
    std::snprintf(deg, sizeof deg, "%g", units::radToDeg(o.rootAngleRad));
    s.name = o.name.empty() ? "SIMULATED " + code + " root angle " + deg + " deg" : o.name;
    s.specimenCode = code;
    s.kind = lab::SeriesKind::ConstantRootAngle;
    s.tunnel = "simulated rig";
    s.date = "2026-01-01";
    s.operatorName = "simulated rig";
    s.simulated = true;
    s.notes = "SIMULATED series (never data): runs synthesised by the simulated rig";
    const bool calibrated = calibrationInForce(c, code).has_value();
    Transaction tx(c);
    out.seriesId = SeriesRepository(c).insert(s);
    RunRepository runs(c);
    for (size_t i = 0; i < o.velocities.size(); ++i) {
        if (o.progress &&
            !o.progress(double(i) / o.velocities.size(), "run " + std::to_string(i + 1)))
            throw Cancelled();
        calibration::RunRigOptions ro;
        ro.velocity = o.velocities[i];
        ro.rootAngle = o.rootAngleRad;
        ro.durationS = o.durationS;
        ro.sampleRateHz = o.sampleRateHz;
        ro.seed = o.seed + 101 * static_cast<unsigned>(i);
        ro.startedAt = isoAt(10 * static_cast<int>(i));
        auto sim = calibration::simulateRun(response, rig.instrument, ro);
        out.responseModel = sim.responseModel;
        sim.run.seriesId = out.seriesId;
        sim.run.sequence = static_cast<int>(i + 1);
        const std::int64_t id = runs.insert(sim.run);
        if (sim.history.frames() > 0) storeRunHistory(c, id, sim.history);
        out.runIds.push_back(id);
        if (sim.aborted) {
            out.abortedRunIds.push_back(id);
            break;  // the tunnel is stopped: no faster runs after a diverged one
        } else if (calibrated) {
            RunReductionSettings rs;
            rs.amplitudeThreshold = out.amplitudeThresholdV;
            out.reduced.push_back(reduceRun(c, id, sim.history, rs));
        }
    }
    tx.commit();
    if (o.progress) o.progress(1.0, "done");
    return out;
}

SimulatedCampaign simulateCampaign(Connection& c, const std::string& code,
                                   const SeriesRigOptions& series) {
    SimulatedCampaign k;
    k.statics = simulateStaticTests(c, code);
    k.calibration = calibrateFromStaticTests(
        c, code, {k.statics.forceTestId, k.statics.momentTestId}, "simulated rig", "2026-01-01");
    k.vibrationTestId = simulateVibration(c, code);
    k.series = simulateSeries(c, code, series);
    return k;
}

}  // namespace flutter::db
