#pragma once
// Static curves per flow condition: one curve set per Mach number at which quasi-static frames
// were measured, and the choice of the set for a dynamic frame or an analysis at another Mach
// number (the nearest one). At one chord and one tunnel the Reynolds number is proportional to
// the Mach number (AirfoilFrame::reynolds), so the nearest Mach number is also the nearest
// Reynolds number; each member records both.
#include "core/aero/AirfoilFrame.h"
#include "core/aero/StaticCurve.h"

#include <string>
#include <vector>

namespace flutter::aero {

struct MachCurves {
    double mach = 0;      // mean Mach number of the quasi-static frames (NaN: not stated)
    double reynolds = 0;  // their mean Reynolds number (AirfoilFrame::reynolds; NaN: not stated)
    std::vector<std::string> frames;  // the quasi-static frames the curves were fitted to
    StaticCurveSet curves;
};

struct StaticCurveFamily {
    std::string name;
    std::string description;
    std::vector<MachCurves> members;  // sorted by increasing Mach number

    // The member whose Mach number is nearest `mach` (the lower one on a tie). A member with
    // no stated Mach number (a plain curve set) serves every Mach number. InputError when
    // the family is empty or `mach` is not finite.
    const MachCurves& nearest(double mach) const;
};

// A family of one member without a stated flow condition: `set` for every Mach number.
StaticCurveFamily singleSetFamily(const StaticCurveSet& set);

// Groups quasi-static frames by flow condition: sorted by Mach number, a new group starts
// where a frame's Mach number exceeds the group's first by more than `machTolerance`. The
// default 0.01 holds the digitised Mach numbers of one nominal tunnel setting together
// (frames 13115 and 13120: 0.068 and 0.072) and keeps the report's settings (0.036, 0.07,
// 0.11, 0.3) apart. InputError for a tolerance < 0 or a frame that is not quasi-static.
std::vector<std::vector<AirfoilFrame>> groupByMach(const std::vector<AirfoilFrame>& quasiStatic,
                                                   double machTolerance = 0.01);

}  // namespace flutter::aero
