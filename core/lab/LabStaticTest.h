#pragma once
// From the lab's static-test record (lab::StaticTest, core/lab/TestRecords.h) to the fit's loads
// and deflections (calibration::StaticReadings, core/calibration/StaticReadings.h). Loads at the
// tip (thesis §3.2, model.md §5):
//   force test: each point's load F (signed `load` [N], else g·`weights`) acts at the record's
//     loadChordPosition p (fraction of chord from the leading edge): tip force F and moment
//     about mid-chord M = F c (1/2 − p) (nose-up positive, the leading edge at η = +1/2);
//   couple (moment) test: equal and opposite thread forces ±F at the leading and trailing
//     edges: no net force, M = F c.
// The kind is the record's loadKind (lab::StaticLoadKind; databases of schema 2 had no such
// field: migration 2 → 3 takes a test whose label or notes say "moment" or "couple" for one).
// Deflection and twist: the derived values when stored, else from the pointers at the leading and
// trailing edges, w = (p_L + p_T)/2, θ = atan((p_L − p_T)/c).
#include "core/calibration/StaticReadings.h"
#include "core/lab/LabRecords.h"

namespace flutter::calibration {

using lab::StaticLoadKind;
inline StaticLoadKind staticLoadKind(const lab::StaticTest& t) { return t.loadKind; }

// The tip force [N] and moment about mid-chord [N·m] that a point load of 1 N gives in test t
// (the rule above): (1, c(1/2 − p)) for a force test, (0, c) for a couple test.
struct TipLoadPerUnit {
    double force = 0, moment = 0;
};
TipLoadPerUnit tipLoadPerUnit(const lab::StaticTest& t, double chordM);

// InputError when a point has neither deflection/twist nor both pointers.
StaticReadings toStaticReadings(const lab::StaticTest& t, double chordM);
// Pools several tests of one specimen (points in order).
StaticReadings toStaticReadings(const std::vector<lab::StaticTest>& tests, double chordM);

}  // namespace flutter::calibration
