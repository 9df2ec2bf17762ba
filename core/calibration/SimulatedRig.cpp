#include "core/calibration/SimulatedRig.h"

#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/structure/FreeVibration.h"
#include "core/structure/ModeShape.h"
#include "core/structure/StaticSolver.h"

#include <cmath>
#include <random>

namespace flutter::calibration {

void SimulatedInstrument::validate() const {
    bendingBridge.validate();
    torsionBridge.validate();
    requirePositive("bending strain per metre", bendingStrainPerM);
    requirePositive("torsion strain per radian", torsionStrainPerRad);
    requireFinite("bending zero", bendingZeroV);
    requireFinite("torsion zero", torsionZeroV);
    if (!(outputNoiseV >= 0))
        throw InputError("output noise", InputError::str(outputNoiseV), "must be >= 0");
}

SimulatedInstrument defaultInstrument(double l, double t) {
    requirePositive("free length", l);
    requirePositive("thickness", t);
    SimulatedInstrument s;
    s.bendingStrainPerM = 1.5 * t / (l * l);  // ε = 3 (t/2) w / l²
    s.torsionStrainPerRad = t / (2 * l);      // ε = γ/2 = t θ / (2 l)
    return s;
}

double bendingVolts(const SimulatedInstrument& s, double w) {
    return s.bendingZeroV + voltsFromStrain(s.bendingStrainPerM * w, s.bendingBridge);
}
double torsionVolts(const SimulatedInstrument& s, double th) {
    return s.torsionZeroV + voltsFromStrain(s.torsionStrainPerRad * th, s.torsionBridge);
}

std::vector<lab::ModeShapePoint> sampledShape(const structure::StructuralModel& model,
                                              const Eigen::VectorXd& q) {
    // The grid runs from the clamp (first column, a node of every mode: not a measuring
    // station) to the tip: kShapeSpanwise + 1 columns give stations at l/5, 2l/5, ..., l.
    const auto g = structure::sampleModeShape(model, q, kShapeSpanwise + 1, kShapeChordwise);
    const double peak = g.w.cwiseAbs().maxCoeff();
    std::vector<lab::ModeShapePoint> pts;
    for (int j = 0; j < kShapeChordwise; ++j)
        for (int i = 1; i <= kShapeSpanwise; ++i)  // y of ModeGrid: from -c/2 (TE) to +c/2 (LE)
            pts.push_back({g.x[i], 0.5 * model.chord - g.y[j], peak > 0 ? g.w(j, i) / peak : 0.0});
    return pts;
}

namespace {

std::vector<int>
stepSequence(int n) {  // 0, 1..n, -1..-n (thesis §3.2: positive first, then negative)
    std::vector<int> v{0};
    for (int i = 1; i <= n; ++i) v.push_back(i);
    for (int i = 1; i <= n; ++i) v.push_back(-i);
    return v;
}

lab::StaticTest simulateStatic(const structure::StructuralModel& lin,
                               const SimulatedInstrument& ins, const StaticRigOptions& o,
                               bool couple, int number) {
    ins.validate();
    requirePositive("static step mass", o.stepMassKg);
    if (o.stepsEachWay < 1)
        throw InputError("static steps", std::to_string(o.stepsEachWay), "must be at least 1");
    if (!(o.pointerNoiseM >= 0))
        throw InputError("pointer noise", InputError::str(o.pointerNoiseM), "must be >= 0");
    requireFinite("rig K22^C", o.cubicTorsion);
    structure::StructuralModel m = lin;
    m.cubicTorsion = o.cubicTorsion;
    std::mt19937_64 rng(o.seed + (couple ? 1000u : 0u) + 7919u * static_cast<unsigned>(number));
    std::normal_distribution<double> n01(0, 1);
    lab::StaticTest t;
    t.specimenCode = lin.specimenCode;
    t.label = std::string("SIMULATED ") + (couple ? "moment " : "force ") + std::to_string(number);
    t.date = o.date;
    t.operatorName = "simulated rig";
    t.loadKind = couple ? lab::StaticLoadKind::Couple : lab::StaticLoadKind::Force;
    t.loadChordPosition = 0.5;
    t.outputUnit = lab::OutputUnit::Volt;
    t.simulated = true;
    t.notes = std::string("Simulated rig (never data): ") +
              (couple ? "couple test, equal weights at the leading and trailing edges (M = m g c)"
                      : "force test, weights at mid-chord") +
              ", Ritz static model with K22^C = " + InputError::str(o.cubicTorsion) + " N/m^3";
    int seq = 0;
    Eigen::VectorXd guess;
    for (int k : stepSequence(o.stepsEachWay)) {
        const double mass = std::abs(k) * o.stepMassKg,
                     F = k * o.stepMassKg * units::kStandardGravity;
        const structure::TipLoad load{couple ? 0.0 : F, couple ? F * lin.chord : 0.0};
        const auto s = structure::solveStatic(m, load, {}, guess);
        if (!s.status.converged)
            throw InputError("simulated static point " + std::to_string(seq + 1), s.status.reason,
                             "the static model must converge");
        guess = s.q;
        lab::StaticTestPoint p;
        p.sequence = ++seq;
        p.load = F;
        p.weights = mass;
        const double half = 0.5 * lin.chord * std::tan(s.tipTwist);
        p.pointerLeading = s.tipDeflection + half + o.pointerNoiseM * n01(rng);
        p.pointerTrailing = s.tipDeflection - half + o.pointerNoiseM * n01(rng);
        p.deflection = 0.5 * (*p.pointerLeading + *p.pointerTrailing);
        p.twist = std::atan((*p.pointerLeading - *p.pointerTrailing) / lin.chord);
        p.bendingOutput = bendingVolts(ins, s.tipDeflection) + ins.outputNoiseV * n01(rng);
        p.torsionOutput = torsionVolts(ins, s.tipTwist) + ins.outputNoiseV * n01(rng);
        t.points.push_back(p);
    }
    t.validate();
    return t;
}

}  // namespace

lab::StaticTest simulateForceTest(const structure::StructuralModel& m,
                                  const SimulatedInstrument& ins, const StaticRigOptions& o,
                                  int number) {
    return simulateStatic(m, ins, o, false, number);
}
lab::StaticTest simulateMomentTest(const structure::StructuralModel& m,
                                   const SimulatedInstrument& ins, const StaticRigOptions& o,
                                   int number) {
    return simulateStatic(m, ins, o, true, number);
}

lab::VibrationTest simulateVibrationTest(const structure::StructuralModel& model,
                                         const VibrationRigOptions& o) {
    if (!(o.relativeScatter >= 0 && o.relativeScatter < 0.2))
        throw InputError("vibration scatter", InputError::str(o.relativeScatter),
                         "must lie in [0, 0.2)");
    if (!(o.shapeNoise >= 0 && o.shapeNoise < 0.5))
        throw InputError("mode shape noise", InputError::str(o.shapeNoise), "must lie in [0, 0.5)");
    const auto vib = structure::freeVibration(model);
    const int n = o.modes > 0 ? std::min<int>(o.modes, vib.frequenciesHz.size())
                              : int(vib.frequenciesHz.size());
    std::mt19937_64 rng(o.seed);
    std::normal_distribution<double> n01(0, 1);
    lab::VibrationTest t;
    t.specimenCode = model.specimenCode;
    t.method = lab::VibrationMethod::Sweep;
    t.date = o.date;
    t.operatorName = "simulated rig";
    t.simulated = true;
    t.notes = "SIMULATED vibration test (never data): Ritz model frequencies with " +
              InputError::str(100 * o.relativeScatter) + "% Gaussian scatter; mode shapes at " +
              std::to_string(kShapeChordwise) + " x " + std::to_string(kShapeSpanwise) +
              " points with Gaussian noise of SD " + InputError::str(o.shapeNoise) + " of the peak";
    for (int k = 0; k < n; ++k) {
        lab::VibrationMode m;
        m.label = "mode " + std::to_string(k + 1);
        m.frequency = vib.frequenciesHz(k) * (1 + o.relativeScatter * n01(rng));
        m.shapePoints = sampledShape(model, vib.shapes.col(k));
        for (auto& p : m.shapePoints) p.amplitude += o.shapeNoise * n01(rng);
        t.modes.push_back(m);
    }
    t.validate();
    return t;
}

SimulatedRun simulateRun(const ResponseModel& response, const SimulatedInstrument& ins,
                         const RunRigOptions& o) {
    ins.validate();
    requirePositive("run velocity", o.velocity);
    requireFinite("run root angle", o.rootAngle);
    requirePositive("run duration", o.durationS);
    requirePositive("run sample rate", o.sampleRateHz);
    if (!response) throw InputError("response model", "none", "is required");
    const TipResponse r = response(o.velocity, o.rootAngle, o.durationS, o.sampleRateHz);
    size_t n = r.tipDeflectionM.size();
    if (r.tipTwistRad.size() != n)
        throw InputError("response model '" + r.model + "' samples", std::to_string(n),
                         "must be equal per channel");
    bool aborted = !r.converged, diverged = false;
    std::string why = r.converged ? "" : "the response model did not converge: " + r.message;
    for (size_t i = 0; i < n; ++i)
        if (!(std::abs(r.tipTwistRad[i]) <= o.maxTwistRad) || !std::isfinite(r.tipDeflectionM[i])) {
            aborted = diverged = true;
            why = "tip twist beyond " + InputError::str(units::radToDeg(o.maxTwistRad)) +
                  " deg at t = " + InputError::str(i / o.sampleRateHz) +
                  " s (the simulated wing diverged)";
            n = i;
            break;
        }
    if (n < 16 && !aborted)
        throw InputError("response model '" + r.model + "' samples", std::to_string(n),
                         "need at least 16");
    if (n < 16) n = 0;
    std::mt19937_64 rng(o.seed);
    std::normal_distribution<double> n01(0, 1);
    SimulatedRun s;
    s.responseModel = r.model;
    s.responseConverged = r.converged;
    auto& h = s.history;
    h.sampleRateHz = o.sampleRateHz;
    h.simulated = true;
    h.notes = {"SIMULATED run (never data), response model: " + r.model};
    h.channels = {{"bending", "V", {}}, {"torsion", "V", {}}};
    s.aborted = aborted;
    for (size_t i = 0; i < n; ++i) {
        h.channels[0].samples.push_back(bendingVolts(ins, r.tipDeflectionM[i]) +
                                        ins.outputNoiseV * n01(rng));
        h.channels[1].samples.push_back(torsionVolts(ins, r.tipTwistRad[i]) +
                                        ins.outputNoiseV * n01(rng));
    }
    if (n > 0) h.validate();
    auto& run = s.run;
    run.simulated = true;
    run.startedAt = o.startedAt;
    run.status = lab::RunStatus::Running;
    run.velocity = o.velocity;
    run.rootAngle = o.rootAngle;
    run.outputUnit = lab::OutputUnit::Volt;
    run.zeroBendingBefore = ins.bendingZeroV + o.windOffNoiseV * n01(rng);
    run.zeroTorsionBefore = ins.torsionZeroV + o.windOffNoiseV * n01(rng);
    run.zeroBendingAfter = ins.bendingZeroV + o.windOffNoiseV * n01(rng);
    run.zeroTorsionAfter = ins.torsionZeroV + o.windOffNoiseV * n01(rng);
    run.notes = "SIMULATED run (never data); response model: " + r.model;
    run.divergenceObserved = diverged;
    if (aborted) {
        run.status = lab::RunStatus::Aborted;
        run.abortReason = "simulated: " + why;
        run.endedAt = o.startedAt;
    }
    return s;
}

ResponseModel sinusoidalResponse(double w0, double th0, double aw, double ath, double f,
                                 double ph) {
    return [=](double, double, double duration, double fs) {
        TipResponse r;
        r.model = "synthetic sinusoid (no physics)";
        const size_t n = static_cast<size_t>(std::llround(duration * fs));
        for (size_t i = 0; i < n; ++i) {
            const double t = i / fs, a = units::hzToRadPerS(f) * t;
            r.tipDeflectionM.push_back(w0 + aw * std::sin(a));
            r.tipTwistRad.push_back(th0 + ath * std::sin(a + ph));
        }
        return r;
    };
}

}  // namespace flutter::calibration
