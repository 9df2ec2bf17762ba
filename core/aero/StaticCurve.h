#pragma once
#include <string>
#include <utility>
#include <vector>

namespace flutter::aero {

// One region of the stall deviation (2-29): ΔC = Σ_j coeffs[j] (|α| − start)^j on
// [start, next region's start) (the last region extends to +∞). Angles in rad.
struct StallRegion {
    double start = 0;            // α_i [rad], > 0
    std::vector<double> coeffs;  // a_i0 .. a_iJ (J ≤ 20)
};

// A static force curve C(α) = a0 α − ΔC(α) (2-28a), ΔC odd in α and ≡ 0 for |α| < α_1
// (2-29c). Regions are sorted by start; continuity at each break (2-29b) is checked by
// `continuityDefect`, not imposed (a curve fitted to data may choose to violate it).
class StaticCurve {
public:
    StaticCurve() = default;
    StaticCurve(double a0, std::vector<StallRegion> regions);

    // Piecewise-linear ΔC through table points (α_k, C_k), α in rad, sorted ascending, all
    // α_k > 0 (oddness gives the negative side). The first point is the stall angle α_1,
    // where C must equal a0 α_1 (ΔC = 0); beyond the last point C continues with the slope
    // of the last segment (a single point: C constant beyond it is not possible, so ≥ 2).
    static StaticCurve fromTable(double a0, const std::vector<std::pair<double, double>>& points);

    double a0() const { return a0_; }
    const std::vector<StallRegion>& regions() const { return regions_; }
    double stallAngle() const;  // α_1, or +∞ when there is no region

    double value(double alphaRad) const;                     // C(α)
    double derivative(double alphaRad) const;                // dC/dα
    double stallDeviation(double alphaRad) const;            // ΔC(α)
    double stallDeviationDerivative(double alphaRad) const;  // dΔC/dα

    // max over breaks i ≥ 2 of |ΔC from region i−1 at α_i − ΔC of region i at α_i|, and
    // |a_10| at α_1 (ΔC(α_1) must be 0).
    double continuityDefect() const;

private:
    int regionIndex(double absAlpha) const;  // −1 below stall
    double a0_ = 0;
    std::vector<StallRegion> regions_;
};

// Profile drag C_D0 = Σ_j coeffs[j] |α|^j (α in rad) plus induced drag C_L²/(π AR) (C-1), (C-4);
// aspectRatio = 0 means 2-D (no induced drag).
struct DragModel {
    std::vector<double> coeffs;  // c0, c1, c2, ...
    double aspectRatio = 0;
    double profile(double alphaRad) const;
    double total(double alphaRad, double cl) const;
};

// A named set of static curves: the lift, the moment (about the quarter chord) and the drag.
struct StaticCurveSet {
    std::string name;
    std::string description;
    StaticCurve lift, moment;
    DragModel drag;
};

// Appendix C (model.md §6): the thesis' NACA 0012 wing curves at Re < 340 000, a0L = 0.8·5.9
// /rad (finite span already included). Drag (C-1); aspectRatio is the argument (2l/c).
StaticCurveSet appendixCWing(double aspectRatio = 0.0);
// A 2-D NACA 0012 set: the Appendix C shapes without the finite-span 0.8 factor (a0L = 5.9
// /rad, every lift value divided by 0.8; same stall angles and moment). 2-D drag (C-1).
StaticCurveSet naca0012TwoD();

// NACA 0012 static curves fitted to the quasi-static NASA TM-84245 frames 13205 and 13217
// (M 0.036, Re ≈ 5.1e5) by `flutterlab identify static` / fitStaticCurves with its default
// knots (12.5, 13.5, 15, 20, 25, 30°), stored here as its result (a pinned copy; the test
// OneraIdentification.StaticFitOfQuasiStaticFramesReproducesTheBuiltinSet refits it). Beyond
// 30° it extrapolates the last segment. The default curve set for 2-D analyses of frames.
StaticCurveSet naca0012McAlisterStatic();

// (C-2) spanwise lift drop factor 1.11 (1 − ξ⁹), ξ = x/l.
double spanwiseLiftFactor(double xi);
// (C-3) finite-span corrected angle α / (1 + a0L/(π AR)).
double finiteSpanAngle(double alphaRad, double a0L, double aspectRatio);

}  // namespace flutter::aero
