#include "core/calibration/StiffnessCorrelation.h"

#include "core/common/Error.h"
#include "core/numerics/LevenbergMarquardt.h"

#include <cmath>
#include <limits>

namespace flutter::calibration {
namespace {

structure::StructuralModel withCubic(const structure::StructuralModel& m, double k) {
    structure::StructuralModel c = m;
    c.cubicTorsion = k;
    return c;
}

// Line through (load, response) of the selected points; nullopt if fewer than 3 or no variation.
std::optional<LineFit> lineOf(const std::vector<double>& load, const std::vector<double>& resp) {
    if (load.size() < 3) return std::nullopt;
    double lo = load.front(), hi = load.front();
    for (double v : load) lo = std::min(lo, v), hi = std::max(hi, v);
    if (!(hi > lo)) return std::nullopt;
    return fitLine(load, resp);
}

// Bad input: a model without a torsion mode, a non-finite start or reading.
void checkStiffnessInput(const structure::StructuralModel& lin,
                         const std::vector<StaticReading>& pts,
                         const StiffnessCorrelationOptions& o) {
    if (lin.torsionIndex < 0)
        throw InputError("structural model modes", std::to_string(lin.size()),
                         "needs a torsion mode (at least 2 modes)");
    requireFinite("initial K22^C", o.initialCubicTorsion);
    for (size_t i = 0; i < pts.size(); ++i) {
        const std::string f = "static point " + std::to_string(i + 1) + " ";
        requireFinite(f + "tip force", pts[i].tipForceN);
        requireFinite(f + "tip moment", pts[i].tipMomentNm);
        requireFinite(f + "tip deflection", pts[i].tipDeflectionM);
        requireFinite(f + "tip twist", pts[i].tipTwistRad);
    }
}

// Bending (pure-force points, F against w) or torsion (pure-moment points, M against θ)
// stiffness: 1/slope of the measured points against those of the linear and of the fitted
// model at the same loads; nullopt when any of the three lines cannot be had.
std::optional<StiffnessComparison>
compareStiffness(bool bending, const structure::StructuralModel& fitted,
                 const std::vector<StaticReading>& pts,
                 const std::vector<structure::StaticResult>& linear,
                 const structure::StaticOptions& staticOptions) {
    std::vector<double> load, meas, predLin, predFit;
    for (size_t i = 0; i < pts.size(); ++i) {
        const auto& p = pts[i];
        if (bending ? p.tipMomentNm != 0 : p.tipForceN != 0) continue;
        load.push_back(bending ? p.tipForceN : p.tipMomentNm);
        meas.push_back(bending ? p.tipDeflectionM : p.tipTwistRad);
        predLin.push_back(bending ? linear[i].tipDeflection : linear[i].tipTwist);
        const auto s = structure::solveStatic(fitted, {p.tipForceN, p.tipMomentNm}, staticOptions,
                                              linear[i].q);
        predFit.push_back(bending ? s.tipDeflection : s.tipTwist);
    }
    const auto m = lineOf(load, meas), l = lineOf(load, predLin), f = lineOf(load, predFit);
    if (!m || !l || !f || m->slope == 0 || l->slope == 0 || f->slope == 0) return std::nullopt;
    StiffnessComparison c;
    c.n = static_cast<int>(load.size());
    c.measured = 1 / m->slope;
    c.measuredSE = m->slopeSE / (m->slope * m->slope);
    c.predictedLinear = 1 / l->slope;
    c.predictedFitted = 1 / f->slope;
    c.percentDifferenceLinear = 100 * (c.measured - c.predictedLinear) / c.predictedLinear;
    c.percentDifferenceFitted = 100 * (c.measured - c.predictedFitted) / c.predictedFitted;
    return c;
}

}  // namespace

structure::StaticResult predictStaticPoint(const structure::StructuralModel& m, double k,
                                           const StaticReading& p,
                                           const structure::StaticOptions& o) {
    return structure::solveStatic(withCubic(m, k), {p.tipForceN, p.tipMomentNm}, o);
}

StiffnessCorrelation correlateStiffness(const structure::StructuralModel& lin,
                                        const std::vector<StaticReading>& pts,
                                        const StiffnessCorrelationOptions& o) {
    checkStiffnessInput(lin, pts, o);
    const int t = lin.torsionIndex;
    // Linear predictions and the scale K_ref.
    std::vector<structure::StaticResult> linear;
    double qRef = 0;
    int loaded = 0;
    for (const auto& p : pts) {
        linear.push_back(predictStaticPoint(lin, 0, p, o.staticOptions));
        if (p.tipForceN != 0 || p.tipMomentNm != 0) ++loaded;
        qRef = std::max(qRef, std::abs(linear.back().q(t)));
    }
    if (loaded < 2 || qRef == 0)
        throw InputError("static test points", std::to_string(loaded) + " loaded",
                         "need at least 2 loaded points that twist the tip (a moment test)");
    StiffnessCorrelation r;
    r.n = static_cast<int>(pts.size());
    r.referenceCubicTorsion = lin.K(t, t) / (qRef * qRef);
    const double kRef = r.referenceCubicTorsion;

    auto twists = [&](double k) {
        const structure::StructuralModel m = withCubic(lin, k);
        Eigen::VectorXd th(pts.size());
        for (size_t i = 0; i < pts.size(); ++i)
            th(i) = structure::solveStatic(m, {pts[i].tipForceN, pts[i].tipMomentNm},
                                           o.staticOptions, linear[i].q)
                        .tipTwist;
        return th;
    };
    Eigen::VectorXd measured(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) measured(i) = pts[i].tipTwistRad;

    LmProblem prob;
    prob.residuals = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
        return twists(x(0) * kRef) - measured;
    };
    const double inf = std::numeric_limits<double>::infinity();
    prob.lower = Eigen::VectorXd::Constant(1, -inf);
    prob.upper = Eigen::VectorXd::Constant(1, inf);
    LmOptions lo;
    lo.maxIterations = o.maxIterations;
    lo.costTolerance = 1e-14;
    lo.stepTolerance = 1e-12;
    const LmResult fit =
        levenbergMarquardt(prob, Eigen::VectorXd::Constant(1, o.initialCubicTorsion / kRef), lo);
    r.status = fit.status;
    r.cubicTorsion = fit.x(0) * kRef;
    r.cubicTorsionSE = fit.standardErrors(0) * kRef;
    const Eigen::VectorXd thLin = twists(0), thFit = twists(r.cubicTorsion);
    r.rmsTwistLinearRad = std::sqrt((thLin - measured).squaredNorm() / pts.size());
    r.rmsTwistFittedRad = std::sqrt((thFit - measured).squaredNorm() / pts.size());
    r.predictedTwistRad.assign(thFit.data(), thFit.data() + thFit.size());

    // Stiffness lines.
    const structure::StructuralModel fitted = withCubic(lin, r.cubicTorsion);
    r.bending = compareStiffness(true, fitted, pts, linear, o.staticOptions);
    r.torsion = compareStiffness(false, fitted, pts, linear, o.staticOptions);
    return r;
}

}  // namespace flutter::calibration
