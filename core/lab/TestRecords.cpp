#include "core/lab/TestRecords.h"

#include "core/common/Error.h"
#include "core/lab/FieldRules.h"

#include <cmath>
#include <set>

namespace flutter::lab {

void StaticTest::validate() const {
    const std::string p = "static test '" + label + "' of specimen " + specimenCode + " ";
    requireNonEmpty("static test specimen", specimenCode);
    requireName(p + "specimen", specimenCode);
    requireName(p + "label", label);
    requireName(p + "operator", operatorName, false);
    requireNotes(p + "notes", notes);
    requireTimeOrEmpty(p + "date", date);
    if (!(loadChordPosition >= 0 && loadChordPosition <= 1))  // also rejects NaN
        throw InputError(p + "load chord position", InputError::str(loadChordPosition),
                         "must lie in [0, 1] (fraction of chord from the leading edge)");
    std::set<int> seen;
    for (const auto& pt : points) {
        const std::string q = p + "point " + std::to_string(pt.sequence) + " ";
        if (!seen.insert(pt.sequence).second)
            throw InputError(q + "sequence", std::to_string(pt.sequence),
                             "must be unique in the test");
        if (!pt.load && !pt.weights) throw InputError(q + "load", "", "needs a load or weights");
        requireFiniteOpt(q + "load", pt.load);
        if (pt.weights && !(std::isfinite(*pt.weights) && *pt.weights >= 0))
            throw InputError(q + "weights", InputError::str(*pt.weights),
                             "must be finite and >= 0");
        requireFiniteOpt(q + "pointer leading", pt.pointerLeading);
        requireFiniteOpt(q + "pointer trailing", pt.pointerTrailing);
        requireFinite(q + "bending output", pt.bendingOutput);
        requireFinite(q + "torsion output", pt.torsionOutput);
        requireFiniteOpt(q + "deflection", pt.deflection);
        if (pt.twist) requireAngle(q + "twist", *pt.twist);
    }
}

void VibrationTest::validate() const {
    const std::string p = "vibration test of specimen " + specimenCode + " ";
    requireNonEmpty("vibration test specimen", specimenCode);
    requireName(p + "specimen", specimenCode);
    requireName(p + "operator", operatorName, false);
    requireNotes(p + "notes", notes);
    requireTimeOrEmpty(p + "date", date);
    for (const auto& m : modes) {
        const std::string q = p + "mode '" + m.label + "' ";
        requireNonEmpty(p + "mode label", m.label);
        requireName(p + "mode label", m.label);
        requirePositive(q + "frequency", m.frequency);
        if (m.dampingRatio &&
            !(std::isfinite(*m.dampingRatio) && *m.dampingRatio >= 0 && *m.dampingRatio < 1))
            throw InputError(q + "damping ratio", InputError::str(*m.dampingRatio),
                             "must lie in [0, 1)");
        for (const auto& n : m.nodeLine) {
            requireFinite(q + "node-line spanwise", n.spanwise);
            requireFinite(q + "node-line chordwise", n.chordwise);
        }
        for (const auto& sp : m.shapePoints) {
            requireFinite(q + "shape point x", sp.x);
            requireFinite(q + "shape point y", sp.y);
            requireFinite(q + "shape point amplitude", sp.amplitude);
        }
    }
}

}  // namespace flutter::lab
