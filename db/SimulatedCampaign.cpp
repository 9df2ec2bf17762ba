#include "db/SimulatedCampaign.h"

#include "core/correlation/AeroelasticCorrelation.h"

#include "core/io/NumberText.h"

#include "core/calibration/AeroelasticResponse.h"
#include "core/calibration/StiffnessCorrelation.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/lab/LabStaticTest.h"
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
#include <utility>

namespace flutter::db {
namespace {

structure::Specimen specimenOf(Connection& c, const std::string& code) {
    auto s = SpecimenRepository(c).find(code);
    if (!s) throw InputError("specimen", code, "must be stored in the database");
    return *s;
}

// Linear interpolation of y at x along the first segment of (xs, ys) that brackets it.
std::optional<double> along(const std::vector<double>& xs, const std::vector<double>& ys,
                            double x) {
    for (size_t i = 0; i + 1 < xs.size(); ++i) {
        const double a = xs[i], b = xs[i + 1];
        if ((x - a) * (x - b) > 0 || a == b) continue;
        return ys[i] + (ys[i + 1] - ys[i]) * (x - a) / (b - a);
    }
    return std::nullopt;
}

RigPrediction predictRig(const structure::Specimen& spec, const laminate::MaterialLibrary& lib,
                         const aeroelastic::AeroelasticConfig& cfg, double rootAngle,
                         const std::vector<double>& amplitudes,
                         const std::vector<lab::WindTunnelRun>& oscillating,
                         const aeroelastic::HbSettings& hb) {
    const aeroelastic::AeroelasticModel model(spec, lib, cfg);
    RigPrediction p;
    p.cubicTorsion = model.structure().cubicTorsion;
    aeroelastic::OnsetLcoOptions lo;
    lo.hb = hb;
    if (!amplitudes.empty()) lo.twistAmplitudes = amplitudes;
    const auto lines = aeroelastic::lcoLinesFromOnsets(model, rootAngle, lo);
    const auto first =
        aeroelastic::firstInstability(model, rootAngle, aeroelastic::analyzeUg(model));
    if (!first.first()) {
        p.status = first.status;
        return p;
    }
    p.onset = *first.first();
    std::vector<double> u, f, a;
    for (const auto& l : lines)
        if (std::abs(l.onset.velocity - p.onset->velocity) <= 0.01 + 1e-9) {
            p.line = l.points;
            p.status = l.status;
        }
    for (const auto& pt : p.line)
        if (pt.status.converged) {
            u.push_back(pt.state.velocity);
            f.push_back(pt.frequencyHz);
            a.push_back(std::hypot(pt.tipTwist.sin, pt.tipTwist.cos));
        }
    for (const auto& r : oscillating) {
        RigRunComparison x;
        x.velocity = r.velocity;
        x.rigFrequencyHz = r.frequency.value_or(0);
        x.rigTwistAmplitudeRad = r.tipTwistAmplitude.value_or(0);
        x.frequencyHz = along(u, f, r.velocity);
        x.twistAmplitudeRad = along(u, a, r.velocity);
        x.velocityAtRigAmplitude = along(a, u, x.rigTwistAmplitudeRad);
        x.frequencyAtRigAmplitudeHz = along(a, f, x.rigTwistAmplitudeRad);
        if (r.velocity < p.onset->velocity)
            x.note = "predicted steady (below the predicted onset)";
        else if (!x.twistAmplitudeRad)
            x.note = "beyond the predicted line's largest amplitude";
        p.runs.push_back(x);
    }
    return p;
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

namespace {

// The loads of the rig's static tests (see simulateStaticTests): the force test's and the couple
// test's options (step mass, steps each way), with the rig's K22^C and `seed`.
std::pair<calibration::StaticRigOptions, calibration::StaticRigOptions>
staticTestPlan(const RigSetup& rig, unsigned seed, double coupleTwistDeg) {
    requirePositive("couple test twist", coupleTwistDeg);
    calibration::StaticRigOptions o;
    o.seed = seed;
    o.cubicTorsion = rig.cubicTorsion;
    const double F1 = o.stepMassKg * units::kStandardGravity;
    auto steps = [](double perStep, double target) {
        return std::clamp(static_cast<int>(std::ceil(target / std::max(perStep, 1e-300))), 4, 20);
    };
    const auto w1 = structure::solveStatic(rig.model, {F1, 0});
    const auto t1 = structure::solveStatic(rig.model, {0, F1 * rig.model.chord});
    auto force = o;
    force.stepsEachWay = steps(std::abs(w1.tipDeflection), 0.15 * rig.model.length);
    // Twist per 5 g step of the linear model: the cubic stiffening only lowers it, so the
    // largest load of the test twists the tip somewhat less than the target.
    const double target = units::degToRad(coupleTwistDeg), perStep = std::abs(t1.tipTwist);
    const int multiple = std::max(1, static_cast<int>(std::ceil(target / (20 * perStep))));
    auto moment = o;
    moment.stepMassKg *= multiple;
    moment.stepsEachWay = steps(multiple * perStep, target);
    return {force, moment};
}

}  // namespace

double rigCubicTorsion(Connection& c, const std::string& code, int modes) {
    if (modes < 2 || modes > 5)
        throw InputError("rig K22^C modes", std::to_string(modes),
                         "must lie in 2..5 (K22^C acts on the 1st torsion mode)");
    const RigSetup rig = rigSetup(c, code);
    if (modes == rig.model.size()) return rig.cubicTorsion;
    auto [force, moment] = staticTestPlan(rig, 1, kRigCoupleTwistDeg);
    force.pointerNoiseM = moment.pointerNoiseM = 0;
    auto ins = rig.instrument;
    ins.outputNoiseV = 0;
    const auto pts = calibration::toStaticReadings(
        std::vector<lab::StaticTest>{calibration::simulateForceTest(rig.model, ins, force),
                                     calibration::simulateMomentTest(rig.model, ins, moment)},
        rig.model.chord);
    structure::StructuralOptions so;
    so.modes = modes;
    auto lin =
        structure::buildStructuralModel(specimenOf(c, code), MaterialRepository(c).library(), so);
    lin.cubicTorsion = 0;
    const auto f = calibration::correlateStiffness(lin, pts.points);
    if (!f.status.converged)
        throw InputError("rig K22^C in " + std::to_string(modes) + " modes", f.status.reason,
                         "the noise-free fit must converge");
    return f.cubicTorsion;
}

SimulatedStatic simulateStaticTests(Connection& c, const std::string& code, unsigned seed,
                                    int number, double coupleTwistDeg) {
    const RigSetup rig = rigSetup(c, code);
    const auto [force, moment] = staticTestPlan(rig, seed, coupleTwistDeg);
    SimulatedStatic s;
    s.force = calibration::simulateForceTest(rig.model, rig.instrument, force, number);
    s.moment = calibration::simulateMomentTest(rig.model, rig.instrument, moment, number);
    StaticTestRepository repo(c);
    Transaction tx(c);
    s.forceTestId = repo.insert(s.force);
    s.momentTestId = repo.insert(s.moment);
    tx.commit();
    s.force.id = s.forceTestId;
    s.moment.id = s.momentTestId;
    return s;
}

std::int64_t simulateCoupleTest(Connection& c, const std::string& code, unsigned seed, int number,
                                double coupleTwistDeg) {
    const RigSetup rig = rigSetup(c, code);
    const auto plan = staticTestPlan(rig, seed, coupleTwistDeg);
    return StaticTestRepository(c).insert(
        calibration::simulateMomentTest(rig.model, rig.instrument, plan.second, number));
}

std::int64_t simulateVibration(Connection& c, const std::string& code, double scatter,
                               unsigned seed) {
    const RigSetup rig = rigSetup(c, code);
    calibration::VibrationRigOptions o;
    o.relativeScatter = scatter;
    o.seed = seed;
    return VibrationRepository(c).insert(calibration::simulateVibrationTest(rig.model, o));
}

SeriesResponseInputs seriesResponseInputs(Connection& c, const std::string& code,
                                          const SeriesRigOptions& o) {
    SeriesResponseInputs in;
    in.specimen = specimenOf(c, code);
    in.library = MaterialRepository(c).library();
    in.config.modes = o.modes;
    in.config.gaussPoints = o.gaussPoints;
    in.config.cubicStiffening = o.cubicStiffening;
    if (o.cubicStiffening) in.config.cubicTorsion = rigCubicTorsion(c, code, o.modes);
    auto& ao = in.options;
    ao.settleS = o.settleS;
    ao.march.stepsPerSecond = o.stepsPerSecond;
    ao.turbulence = o.turbulence;
    ao.tapImpulseNs = o.tapImpulseNs;
    ao.tapTimeS = o.tapTimeS;
    ao.tapChordPosition = o.tapChordPosition;
    if (o.turbulence || o.tapImpulseNs > 0) ao.perturbationTwistRad = 0;
    return in;
}

calibration::ResponseModel SeriesResponseInputs::build() const {
    return calibration::aeroelasticResponse(
        std::make_shared<aeroelastic::AeroelasticModel>(specimen, library, config), options);
}

SimulatedSeries simulateSeries(Connection& c, const std::string& code, const SeriesRigOptions& o) {
    return simulateSeries(c, code, o, seriesResponseInputs(c, code, o).build());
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
    if (o.turbulence)
        s.notes += ", the wing shaken by a band-limited random gust of " +
                   numtext::significant(units::radToDeg(o.turbulence->rmsAngleRad), 3) +
                   " deg RMS in " + numtext::significant(o.turbulence->minFrequencyHz, 3) + "-" +
                   numtext::significant(o.turbulence->maxFrequencyHz, 3) + " Hz";
    if (o.tapImpulseNs > 0)
        s.notes += ", a tap at the tip of " + numtext::significant(o.tapImpulseNs, 3) + " N s at " +
                   numtext::significant(100 * o.tapChordPosition, 3) + "% chord, " +
                   numtext::significant(o.tapTimeS, 3) + " s into each record";
    s.modelOptionsJson = o.modelOptionsJson.empty() ? "{}" : o.modelOptionsJson;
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

RigComparison compareWithRig(Connection& c, std::int64_t seriesId,
                             const aeroelastic::AeroelasticConfig& predicted,
                             const std::vector<double>& twistAmplitudes,
                             const aeroelastic::HbSettings& hb) {
    const auto series = SeriesRepository(c).find(seriesId);
    if (!series) throw InputError("series id", std::to_string(seriesId), "is not in the database");
    if (!series->simulated)
        throw InputError("series '" + series->name + "'", "not simulated",
                         "the closed loop needs the simulated rig's series (its truth is known)");
    const auto runs = RunRepository(c).forSeries(seriesId);
    if (runs.empty()) throw InputError("series '" + series->name + "' runs", "none", "needs runs");
    RigComparison k;
    k.rootAngleRad = runs.front().rootAngle;
    std::vector<lab::WindTunnelRun> oscillating;
    for (const auto& r : runs) {
        if (r.status != lab::RunStatus::Complete) continue;
        if (!r.flutterObserved && oscillating.empty()) k.lastSteadyVelocity = r.velocity;
        if (r.flutterObserved) oscillating.push_back(r);
    }
    if (!oscillating.empty()) k.firstOscillatingVelocity = oscillating.front().velocity;
    const auto spec = specimenOf(c, series->specimenCode);
    const auto lib = MaterialRepository(c).library();
    std::vector<double> amps = twistAmplitudes;
    if (amps.empty()) {  // the report's grid (one computation of one figure), started small
        amps = correlation::defaultLcoTwistAmplitudes();
        amps.insert(amps.begin(), units::degToRad(0.05));
    }
    k.predicted = predictRig(spec, lib, predicted, k.rootAngleRad, amps, oscillating, hb);
    aeroelastic::AeroelasticConfig truth = predicted;
    truth.cubicStiffening = true;
    truth.cubicTorsion = rigCubicTorsion(c, series->specimenCode, predicted.modes);
    k.rigModel = predictRig(spec, lib, truth, k.rootAngleRad, amps, oscillating, hb);
    return k;
}

SimulatedStatic simulateCampaignStatics(Connection& c, const std::string& code, int coupleTests,
                                        unsigned seed) {
    if (coupleTests < 1 || coupleTests > kMaxCoupleTests)
        throw InputError("couple tests", std::to_string(coupleTests),
                         "must lie in 1.." + std::to_string(kMaxCoupleTests));
    SimulatedStatic s = simulateStaticTests(c, code, seed);
    s.testIds = {s.forceTestId, s.momentTestId};
    for (int i = 2; i <= coupleTests; ++i)
        s.testIds.push_back(simulateCoupleTest(c, code, seed + 7u * static_cast<unsigned>(i), i));
    return s;
}

SimulatedCampaign simulateCampaign(Connection& c, const std::string& code,
                                   const SeriesRigOptions& series, int coupleTests) {
    SimulatedCampaign k;
    k.statics = simulateCampaignStatics(c, code, coupleTests);
    const std::vector<std::int64_t>& ids = k.statics.testIds;
    k.calibration = calibrateFromStaticTests(c, code, ids, "simulated rig", "2026-01-01");
    k.k22c = fitCubicTorsion(c, code, ids, k.calibration.points.points, series.modes);
    k.vibrationTestId = simulateVibration(c, code);
    k.series = simulateSeries(c, code, series);
    return k;
}

}  // namespace flutter::db
