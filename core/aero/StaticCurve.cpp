#include "core/aero/StaticCurve.h"

#include "core/common/Error.h"
#include "core/common/Units.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flutter::aero {
namespace {
double poly(const std::vector<double>& c, double x) {
    double v = 0;
    for (std::size_t j = c.size(); j-- > 0;) v = v * x + c[j];
    return v;
}
double polyDerivative(const std::vector<double>& c, double x) {
    double v = 0;
    for (std::size_t j = c.size(); j-- > 1;) v = v * x + double(j) * c[j];
    return v;
}
}  // namespace

StaticCurve::StaticCurve(double a0, std::vector<StallRegion> regions)
    : a0_(a0), regions_(std::move(regions)) {
    requireFinite("a0", a0);
    for (std::size_t i = 0; i < regions_.size(); ++i) {
        const auto& r = regions_[i];
        const std::string f = "regions[" + std::to_string(i) + "]";
        if (!(r.start > 0) || !std::isfinite(r.start))
            throw InputError(f + ".start", InputError::str(r.start),
                             "must be a finite angle > 0 rad");
        if (i > 0 && !(r.start > regions_[i - 1].start))
            throw InputError(f + ".start", InputError::str(r.start),
                             "regions must be sorted by increasing start angle");
        if (r.coeffs.empty() || r.coeffs.size() > 21)
            throw InputError(f + ".coeffs", std::to_string(r.coeffs.size()) + " coefficients",
                             "a region needs 1 to 21 polynomial coefficients (order ≤ 20)");
        for (double c : r.coeffs) requireFinite(f + ".coeffs", c);
    }
}

StaticCurve StaticCurve::fromTable(double a0, const std::vector<std::pair<double, double>>& pts) {
    if (pts.size() < 2)
        throw InputError("points", std::to_string(pts.size()) + " points",
                         "a table needs at least 2 points");
    std::vector<StallRegion> regions;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        const double a = pts[i].first, b = pts[i + 1].first;
        if (!(b > a))
            throw InputError("points[" + std::to_string(i + 1) + "].alpha", InputError::str(b),
                             "table angles must increase");
        const double dA = a0 * a - pts[i].second, dB = a0 * b - pts[i + 1].second;
        regions.push_back({a, {dA, (dB - dA) / (b - a)}});
    }
    const double d0 = a0 * pts[0].first - pts[0].second;
    if (std::abs(d0) > 1e-9 * std::max(1.0, std::abs(pts[0].second)))
        throw InputError(
            "points[0].value", InputError::str(pts[0].second),
            "the first point is the stall angle: C must equal a0·alpha there (ΔC = 0)");
    regions[0].coeffs[0] = 0.0;
    return StaticCurve(a0, std::move(regions));
}

double StaticCurve::stallAngle() const {
    return regions_.empty() ? std::numeric_limits<double>::infinity() : regions_.front().start;
}

int StaticCurve::regionIndex(double x) const {
    int idx = -1;
    for (std::size_t i = 0; i < regions_.size(); ++i)
        if (x >= regions_[i].start) idx = int(i);
    return idx;
}

double StaticCurve::stallDeviation(double alpha) const {
    const double x = std::abs(alpha);
    const int i = regionIndex(x);
    if (i < 0) return 0.0;
    const double v = poly(regions_[i].coeffs, x - regions_[i].start);
    return alpha < 0 ? -v : v;
}

double StaticCurve::stallDeviationDerivative(double alpha) const {
    // d/dα of sign(α) p(|α| − α_i) = p'(|α| − α_i): even in α.
    const double x = std::abs(alpha);
    const int i = regionIndex(x);
    if (i < 0) return 0.0;
    return polyDerivative(regions_[i].coeffs, x - regions_[i].start);
}

double StaticCurve::value(double alpha) const { return a0_ * alpha - stallDeviation(alpha); }
double StaticCurve::derivative(double alpha) const { return a0_ - stallDeviationDerivative(alpha); }

double StaticCurve::continuityDefect() const {
    if (regions_.empty()) return 0.0;
    double d = std::abs(regions_[0].coeffs[0]);
    for (std::size_t i = 1; i < regions_.size(); ++i) {
        const double left = poly(regions_[i - 1].coeffs, regions_[i].start - regions_[i - 1].start);
        d = std::max(d, std::abs(left - regions_[i].coeffs[0]));
    }
    return d;
}

double DragModel::profile(double alpha) const { return poly(coeffs, std::abs(alpha)); }
double DragModel::total(double alpha, double cl) const {
    return profile(alpha) + (aspectRatio > 0 ? cl * cl / (units::kPi * aspectRatio) : 0.0);
}

namespace {
StaticCurveSet appendixCShapes(double a0L, double liftScale) {
    using units::degToRad;
    StaticCurveSet s;
    const double a10 = degToRad(10), a20 = degToRad(20), a375 = degToRad(37.5);
    // Lift: a0L α to 10°, linear to 0.75 (·scale) at 20°, then constant (model.md §6).
    s.lift = StaticCurve::fromTable(
        a0L, {{a10, a0L * a10}, {a20, 0.75 * liftScale}, {a20 + 1.0, 0.75 * liftScale}});
    // Moment: a0M = 0; 0 to 10°, −0.108 at 20°, −0.150 at 37.5°, then constant.
    s.moment = StaticCurve::fromTable(
        0.0, {{a10, 0.0}, {a20, -0.108}, {a375, -0.150}, {a375 + 1.0, -0.150}});
    s.drag.coeffs = {0.014, 0.042, 0.1473, 4.923};  // (C-1)
    return s;
}
}  // namespace

StaticCurveSet appendixCWing(double aspectRatio) {
    StaticCurveSet s = appendixCShapes(0.8 * 5.9, 1.0);
    s.name = "appendix-c-wing";
    s.description = "Dunn (1989) Appendix C NACA 0012 wing curves, Re < 340000, a0L = 0.8*5.9 /rad";
    s.drag.aspectRatio = aspectRatio;
    return s;
}

StaticCurveSet naca0012TwoD() {
    StaticCurveSet s = appendixCShapes(5.9, 1.0 / 0.8);
    s.name = "naca0012-2d";
    s.description =
        "Appendix C shapes without the 0.8 finite-span factor: a0L = 5.9 /rad, CL(20 deg) = 0.9375";
    return s;
}

StaticCurveSet naca0012McAlisterStatic() {
    using units::degToRad;
    StaticCurveSet s;
    s.name = "naca0012-mcalister-static";
    s.description =
        "static curves fitted to quasi-static frames 13205 13217 (NASA TM-84245), Re ~ 5e5";
    const double aL = 6.634150483245831, bL = 0.13839679252815631;
    s.lift = StaticCurve::fromTable(aL, {{bL, aL * bL},
                                         {degToRad(12.5), 0.9152254670203737},
                                         {degToRad(13.5), 0.5997584752645271},
                                         {degToRad(15), 0.556351841483516},
                                         {degToRad(20), 0.5946789574799509},
                                         {degToRad(25), 0.7779885687248438},
                                         {degToRad(30), 0.9718129286558592}});
    const double aM = 0.15563730774308462, bM = 0.16383517030690942;
    s.moment = StaticCurve::fromTable(aM, {{bM, aM * bM},
                                           {degToRad(12.5), -0.04606951660409249},
                                           {degToRad(13.5), -0.07071819884271441},
                                           {degToRad(15), -0.051767878513484154},
                                           {degToRad(20), -0.04668856213378597},
                                           {degToRad(25), -0.08390731132575194},
                                           {degToRad(30), -0.13814316968126394}});
    s.drag.coeffs = {0.014, 0.042, 0.1473, 4.923};  // (C-1); drag was not fitted
    return s;
}

double spanwiseLiftFactor(double xi) { return 1.11 * (1.0 - std::pow(xi, 9)); }

double finiteSpanAngle(double alpha, double a0L, double ar) {
    requirePositive("aspect_ratio", ar);
    return alpha / (1.0 + a0L / (units::kPi * ar));
}

}  // namespace flutter::aero
