#include "core/lab/LabStaticTest.h"

#include "core/common/Error.h"
#include "core/common/Units.h"

#include <cmath>

namespace flutter::calibration {

TipLoadPerUnit tipLoadPerUnit(const lab::StaticTest& t, double c) {
    if (staticLoadKind(t) == StaticLoadKind::Couple) return {0.0, c};
    return {1.0, c * (0.5 - t.loadChordPosition)};
}

StaticReadings toStaticReadings(const lab::StaticTest& t, double c) {
    requirePositive("chord", c);
    StaticReadings out;
    out.specimenCode = t.specimenCode;
    out.outputUnit = lab::toString(t.outputUnit);
    const TipLoadPerUnit unit = tipLoadPerUnit(t, c);
    for (const auto& p : t.points) {
        const std::string f =
            "static test '" + t.label + "' point " + std::to_string(p.sequence) + " ";
        if (!p.load && !p.weights) throw InputError(f + "load", "", "needs a load or weights");
        const double F = p.load ? *p.load : units::kStandardGravity * *p.weights;
        StaticReading q;
        q.tipForceN = F * unit.force;
        q.tipMomentNm = F * unit.moment;
        if (p.deflection && p.twist) {
            q.tipDeflectionM = *p.deflection;
            q.tipTwistRad = *p.twist;
        } else if (p.pointerLeading && p.pointerTrailing) {
            q.tipDeflectionM =
                p.deflection ? *p.deflection : 0.5 * (*p.pointerLeading + *p.pointerTrailing);
            q.tipTwistRad =
                p.twist ? *p.twist : std::atan((*p.pointerLeading - *p.pointerTrailing) / c);
        } else {
            throw InputError(f + "deflection", "",
                             "needs the derived deflection and twist or both pointer readings");
        }
        q.bendingOutput = p.bendingOutput;
        q.torsionOutput = p.torsionOutput;
        out.points.push_back(q);
    }
    return out;
}

StaticReadings toStaticReadings(const std::vector<lab::StaticTest>& tests, double c) {
    if (tests.empty()) throw InputError("static tests", "none", "need at least one");
    StaticReadings out;
    for (const auto& t : tests) {
        StaticReadings one = toStaticReadings(t, c);
        if (out.points.empty()) {
            out.specimenCode = one.specimenCode;
            out.outputUnit = one.outputUnit;
        } else if (one.specimenCode != out.specimenCode || one.outputUnit != out.outputUnit) {
            throw InputError("static test '" + t.label + "'",
                             one.specimenCode + " " + one.outputUnit,
                             "must be of the same specimen and output unit as the others");
        }
        out.points.insert(out.points.end(), one.points.begin(), one.points.end());
    }
    return out;
}

}  // namespace flutter::calibration
