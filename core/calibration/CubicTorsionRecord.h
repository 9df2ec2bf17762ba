#pragma once
// The fitted cubic torsional stiffening K22^C (2-13) as it is stored with the specimen
// (docs/calibration.md §7, "Stored K22^C"): the value the model uses, its standard error and
// where it came from — the static tests whose pooled points it was fitted to, the number of
// points and the Ritz modes of the fit's model (K22^C acts on the 1st torsion coordinate, whose
// scale is the same for every number of modes; the fit's value differs slightly with the modes
// through the bending–torsion coupling of the static solution).
#include "core/calibration/StiffnessCorrelation.h"

#include <cstdint>
#include <string>
#include <vector>

namespace flutter::calibration {

struct CubicTorsionRecord {
    double value = 0;                       // K22^C [N/m³] (generalised)
    double standardError = 0;               // its standard error [N/m³]
    std::vector<std::int64_t> staticTests;  // ids of the static tests fitted (at least one)
    int modes = 5;                          // Ritz modes of the fit's model (2..5)
    int points = 0;                         // static points in the fit (at least 2)
    // Throws InputError naming the field, value and rule: finite value, finite SE >= 0, at
    // least one static test, positive distinct ids, 2..5 modes, at least 2 points.
    void validate() const;
    // What k22c_provenance says of it, e.g. "fitted to static tests 1, 2 (26 points, 5 Ritz
    // modes): 1.2e+06 +- 3e+04 N/m^3".
    std::string provenance() const;
};

// The record of a converged fit (InputError when it did not converge: a fit that did not
// converge is not stored).
CubicTorsionRecord cubicTorsionRecord(const StiffnessCorrelation& fit,
                                      const std::vector<std::int64_t>& staticTests, int modes);

}  // namespace flutter::calibration
