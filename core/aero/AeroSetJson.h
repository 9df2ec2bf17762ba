#pragma once
// Storable named aero data: static curve sets and ONERA coefficient sets as JSON (documented in
// docs/cli/aero.md), plus lookup by name or file for every analysis.
#include "core/aero/OneraCoefficients.h"
#include "core/aero/StaticCurve.h"
#include "core/aero/StaticCurveFamily.h"
#include "core/io/Json.h"

#include <string>
#include <vector>

namespace flutter::aero {

Json toJson(const StaticCurve& c);
Json toJson(const StaticCurveSet& s);
// With "provenance": {"frames", "mach_range", "reduced_frequency_range"} when the set states
// one (an identified set); read back by oneraFromJson.
Json toJson(const OneraCoefficients& c);
// {"kind": "static_curve_family", "name", "description", "members": [{"mach", "reynolds",
// "frames", "curves"}]}; a flow condition that is not stated is null.
Json toJson(const StaticCurveFamily& f);
StaticCurve staticCurveFromJson(const Json& v, const std::string& path = "curve");
StaticCurveSet curveSetFromJson(const Json& v);
OneraCoefficients oneraFromJson(const Json& v);
StaticCurveFamily curveFamilyFromJson(const Json& v);

// Built-in names: "appendix-c-wing", "naca0012-2d", "naca0012-mcalister-static" (curves);
// "appendix-d", "appendix-d-low-re" (Appendix D with its low-Re law at every Reynolds number)
// (coefficients).
std::vector<std::string> builtinCurveSetNames();
// A built-in name, or a path to a JSON file (a curve set, or an object with a "curves" key).
StaticCurveSet resolveCurveSet(const std::string& nameOrFile);
// A built-in name, or a path to a JSON file (a coefficient set, or an object with an
// "onera" key, as `identify onera --out` writes).
OneraCoefficients resolveOnera(const std::string& nameOrFile);
// Static curves per Mach number: a curve family file (or an object with a "curve_family" key,
// as an identification across Mach numbers writes); a built-in name, a curve set file or an
// object with a "curves" key gives a family of one set for every Mach number.
StaticCurveFamily resolveCurveFamily(const std::string& nameOrFile);

void writeTextFile(const std::string& path, const std::string& text);  // InputError on failure
std::string readTextFile(const std::string& path);                     // InputError on failure

}  // namespace flutter::aero
