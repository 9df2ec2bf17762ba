#include "core/correlation/StaticStiffness.h"

#include "core/calibration/LineFit.h"
#include "core/common/Units.h"
#include "core/lab/LabStaticTest.h"
#include "core/structure/StaticSolver.h"

#include <algorithm>
#include <cmath>

namespace flutter::correlation {

std::optional<double> pointLoad(const lab::StaticTestPoint& p) {
    if (p.load) return *p.load;
    if (p.weights) return *p.weights * units::kStandardGravity;
    return std::nullopt;
}

namespace {

// 1 / slope of y against x, or the reason it cannot be had.
std::optional<double> reciprocalSlope(const std::vector<std::pair<double, double>>& pts,
                                      std::string& why) {
    if (pts.size() < 3) {
        why = "fewer than 3 measured points";
        return std::nullopt;
    }
    std::vector<double> x, y;
    for (const auto& [a, b] : pts) x.push_back(a), y.push_back(b);
    if (*std::max_element(x.begin(), x.end()) == *std::min_element(x.begin(), x.end())) {
        why = "all points at the same load";
        return std::nullopt;
    }
    const auto fit = calibration::fitLine(x, y);
    if (!(fit.slope > 0) || !std::isfinite(fit.slope)) {
        why = "measured slope is not positive";
        return std::nullopt;
    }
    return 1.0 / fit.slope;
}

}  // namespace

StaticCorrelation correlateStaticTest(const structure::StructuralModel& model,
                                      const lab::StaticTest& test) {
    StaticCorrelation r;
    r.testLabel = test.label;
    r.loadChordPosition = test.loadChordPosition;
    r.loadKind = test.loadKind;
    // Tip force and moment per unit point load F (core/lab/LabStaticTest.h): M = F · arm.
    const auto perLoad = calibration::tipLoadPerUnit(test, model.chord);
    const bool couple = test.loadKind == lab::StaticLoadKind::Couple;
    const double forcePerLoad = perLoad.force, arm = perLoad.moment;
    const bool hasArm = std::abs(arm) > 1e-9 * model.chord;
    double fMin = 0, fMax = 0;
    for (const auto& p : test.points) {
        const auto f = pointLoad(p);
        if (!f) continue;
        fMin = std::min(fMin, *f);
        fMax = std::max(fMax, *f);
        if (p.deflection && !couple) r.loadDeflection.emplace_back(*f, *p.deflection);
        if (p.twist && hasArm) r.momentTwist.emplace_back(*f * arm, *p.twist);
    }
    if (!couple)
        r.bending.measured = reciprocalSlope(r.loadDeflection, r.bending.missingReason);
    else
        r.bending.missingReason = "couple test: no tip force";
    if (hasArm)
        r.torsion.measured = reciprocalSlope(r.momentTwist, r.torsion.missingReason);
    else
        r.torsion.missingReason = "load at mid-chord: no tip moment";

    const auto unit = structure::solveStatic(model, structure::TipLoad{forcePerLoad, arm});
    if (!couple) {
        if (unit.status.converged && unit.tipDeflection > 0)
            r.bending.predicted = 1.0 / unit.tipDeflection;
        else if (r.bending.missingReason.empty())
            r.bending.missingReason = "static solution: " + unit.status.reason;
    }
    if (hasArm) {
        if (unit.status.converged && arm / unit.tipTwist > 0)
            r.torsion.predicted = arm / unit.tipTwist;
        else if (r.torsion.missingReason.empty())
            r.torsion.missingReason = "static solution: " + unit.status.reason;
    }
    if (unit.status.converged && fMax > fMin) {
        for (double f : {fMin, fMax}) {
            if (!couple) r.predictedLoadDeflection.emplace_back(f, f * unit.tipDeflection);
            if (hasArm) r.predictedMomentTwist.emplace_back(f * arm, f * unit.tipTwist);
        }
    }
    return r;
}

CubicTorsionStiffness cubicTorsionStiffness(const structure::StructuralModel& model,
                                            const lab::StaticTest& test) {
    CubicTorsionStiffness r;
    const auto unit = calibration::tipLoadPerUnit(test, model.chord);
    if (!(std::abs(unit.moment) > 1e-9 * model.chord)) {
        r.missingReason = "load at mid-chord: no tip moment";
        return r;
    }
    std::vector<double> loads;
    for (const auto& p : test.points)
        if (const auto f = pointLoad(p); f && p.twist) loads.push_back(*f);
    std::sort(loads.begin(), loads.end());
    Eigen::VectorXd guess;  // each solve from the previous one (the loads ascend)
    for (double f : loads) {
        const auto s = structure::solveStatic(model, {f * unit.force, f * unit.moment},
                                              structure::StaticOptions{}, guess);
        if (!s.status.converged) {
            r.missingReason = "static solution with K22^C: " + s.status.reason;
            r.momentTwist.clear();
            return r;
        }
        guess = s.q;
        r.momentTwist.emplace_back(f * unit.moment, s.tipTwist);
    }
    r.predicted = reciprocalSlope(r.momentTwist, r.missingReason);
    return r;
}

}  // namespace flutter::correlation
