// Subcritical flutter prediction closed on the simulated rig (docs/modal-identification.md,
// "Closed loop"): turbulence-driven runs below flutter, recorded through the rig's bridges with
// their noise, identified output-only, against the model's own modes (LinearisedModes.h) and its
// first instability. The rig's truth is the model, so the identification and the extrapolation
// must recover it.
#include "core/aeroelastic/FirstInstability.h"
#include "core/aeroelastic/LinearisedModes.h"
#include "core/aeroelastic/UgFlutter.h"
#include "core/calibration/AeroelasticResponse.h"
#include "core/calibration/SimulatedRig.h"
#include "core/common/Units.h"
#include "core/correlation/FlutterMargin.h"
#include "core/signal/ModalIdentification.h"

#include <gtest/gtest.h>
#include <memory>

using namespace flutter;

namespace {

struct Run {
    double velocity = 0;
    aeroelastic::LinearisedMode model;  // the torsion-like root
    signal::IdentifiedMode identified;
};

// P-0290 at 0 deg (flutter before divergence) with 6 Gauss points (the modes move by under 0.3%
// against 12; the test's time), turbulence 0.1 deg RMS in 2–60 Hz, 30 s at 500 Hz per run.
std::vector<Run> closedLoop(const std::vector<double>& fractions, double& onset) {
    aeroelastic::AeroelasticConfig cfg;
    cfg.gaussPoints = 6;
    const auto m = std::make_shared<const aeroelastic::AeroelasticModel>(
        structure::bundledSpecimen("P-0290"), cfg);
    const auto fi = aeroelastic::firstInstability(*m, 0.0, aeroelastic::analyzeUg(*m));
    EXPECT_TRUE(fi.first() && fi.first()->hopf);
    if (!fi.first()) return {};
    onset = fi.first()->velocity;
    std::vector<double> us;
    for (double f : fractions) us.push_back(f * onset);
    const auto lm = aeroelastic::linearisedModes(*m, 0.0, us);
    EXPECT_TRUE(lm.status.converged) << lm.status.reason;
    calibration::AeroelasticResponseOptions ao;
    ao.settleS = 1.0;
    ao.perturbationTwistRad = 0;
    ao.march.stepsPerSecond = 2000;
    calibration::TurbulenceOptions t;
    t.rmsAngleRad = units::degToRad(0.1);
    t.minFrequencyHz = 2;
    t.maxFrequencyHz = 60;
    ao.turbulence = t;
    const auto response = calibration::aeroelasticResponse(m, ao);
    const auto ins = calibration::defaultInstrument(m->length(), m->structure().laminate.thickness);
    signal::ModalIdentificationOptions o;
    o.minFrequencyHz = 3;
    o.maxFrequencyHz = 50;
    o.modes = {{"1T", 15, 45}};
    o.coverage = 0.99;
    std::vector<Run> runs;
    for (size_t i = 0; i < us.size() && i < lm.points.size(); ++i) {
        calibration::RunRigOptions ro;
        ro.velocity = us[i];
        ro.durationS = 30;
        ro.sampleRateHz = 500;
        ro.seed = 11 + unsigned(i);
        const auto sim = calibration::simulateRun(response, ins, ro);
        EXPECT_FALSE(sim.aborted) << sim.run.abortReason;
        Run r;
        r.velocity = us[i];
        r.model = lm.points[i].modes.at(1);
        const auto id = signal::identifyOutputOnly(sim.history, o);
        r.identified = id.modes.at(0);
        runs.push_back(r);
    }
    return runs;
}

}  // namespace

// At five speeds from 0.875 to 0.97 of the onset the torsion-like mode is identified from the
// bridges (the bending-like one, ζ ≈ 0.4, is no resonance and is not asked for): frequency and
// damping each within its own 99% interval of the model's root (the intervals are 2–3% of f
// and 0.02–0.035 in ζ wide here: 30 s of a mode with ζ ≈ 0.09); the damping trend
// (quadratic in q, weighted by the identified SEs) extrapolated to ζ = 0 gives the model's first
// instability within 5%, its interval containing it.
TEST(SubcriticalClosedLoop, TorsionDampingTrendPredictsTheFirstInstabilityOfP0290) {
    double onset = 0;
    const auto runs = closedLoop({0.875, 0.9, 0.925, 0.95, 0.97}, onset);
    ASSERT_EQ(runs.size(), 5u);
    std::vector<double> q, z, se;
    for (const auto& r : runs) {
        SCOPED_TRACE("at " + std::to_string(r.velocity) + " m/s");
        ASSERT_TRUE(r.identified.found) << r.identified.reason;
        EXPECT_NEAR(r.identified.frequencyHz, r.model.frequencyHz, r.identified.frequencyHalfWidth);
        EXPECT_NEAR(r.identified.dampingRatio, r.model.dampingRatio, r.identified.dampingHalfWidth)
            << "model " << r.model.dampingRatio;
        q.push_back(0.5 * 1.226 * r.velocity * r.velocity);
        z.push_back(r.identified.dampingRatio);
        se.push_back(r.identified.dampingSE);
    }
    const auto fit = correlation::fitTrend(q, z, se, 2);
    const auto p = correlation::extrapolateToZero(fit, q.front(), 10 * q.back(), 0.95, 1.226);
    ASSERT_NE(p.status.code, SolverReason::NoSolution) << p.status.reason;
    EXPECT_NEAR(p.velocity, onset, 0.05 * onset);
    EXPECT_LE(p.lowerVelocity, onset);
    EXPECT_GE(p.upperVelocity, onset);
}

// The tap at the tip: with no turbulence, a tap at 10% chord after the settling time leaves a
// free decay whose two modes, identified by the free-decay method (ERA + fit, both asked for:
// the bending-like pole at ζ ≈ 0.4 overlaps the torsion band, and a one-pole fit is pulled 1.4%
// low by it), are the model's roots at 0.9 of the onset: torsion-like within 0.2% in f and 2% in
// ζ, bending-like within 0.5% and 2% (the bridges' noise on a 0.4 s decay).
TEST(SubcriticalClosedLoop, TipTapGivesAFreeDecayOfTheModelsTorsionMode) {
    aeroelastic::AeroelasticConfig cfg;
    cfg.gaussPoints = 6;
    const auto m = std::make_shared<const aeroelastic::AeroelasticModel>(
        structure::bundledSpecimen("P-0290"), cfg);
    const auto fi = aeroelastic::firstInstability(*m, 0.0, aeroelastic::analyzeUg(*m));
    ASSERT_TRUE(fi.first());
    const double U = 0.9 * fi.first()->velocity;
    const auto lm = aeroelastic::linearisedModes(*m, 0.0, {U});
    ASSERT_TRUE(lm.status.converged);
    calibration::AeroelasticResponseOptions ao;
    ao.settleS = 0.5;
    ao.perturbationTwistRad = 0;
    ao.march.stepsPerSecond = 4000;
    ao.tapImpulseNs = 2e-3;
    ao.tapTimeS = 0.05;
    const auto ins = calibration::defaultInstrument(m->length(), m->structure().laminate.thickness);
    calibration::RunRigOptions ro;
    ro.velocity = U;
    ro.durationS = 1.0;
    ro.sampleRateHz = 2000;
    const auto sim = calibration::simulateRun(calibration::aeroelasticResponse(m, ao), ins, ro);
    ASSERT_FALSE(sim.aborted);
    signal::ModalIdentificationOptions o;
    o.minFrequencyHz = 10;
    o.maxFrequencyHz = 150;
    o.blockRows = 20;  // the decay lasts about 0.3 s (1/(ζω) = 0.07 s)
    o.modes = {{"1B", 10, 22}, {"1T", 22, 45}};
    o.maxDampingRatio = 0.6;
    o.coverage = 0.99;
    o.decayStartS = 0.06;
    o.decayDurationS = 0.4;
    const auto id = signal::identifyFreeDecay(sim.history, o);
    const auto& md = id.modes.at(1);
    const auto& model = lm.points[0].modes.at(1);
    ASSERT_TRUE(md.found) << md.reason;
    EXPECT_NEAR(md.frequencyHz, model.frequencyHz, 2e-3 * model.frequencyHz);
    EXPECT_NEAR(md.dampingRatio, model.dampingRatio, 0.02 * model.dampingRatio);
    const auto& bending = id.modes.at(0);
    const auto& bendingModel = lm.points[0].modes.at(0);
    ASSERT_TRUE(bending.found) << bending.reason;
    EXPECT_NEAR(bending.frequencyHz, bendingModel.frequencyHz, 5e-3 * bendingModel.frequencyHz);
    EXPECT_NEAR(bending.dampingRatio, bendingModel.dampingRatio, 0.02 * bendingModel.dampingRatio);
}
