// Forward-mode AD through the aerodynamics core (stall Fourier closed forms with their break
// phases, stall-state law, section harmonic balance) against central differences of the
// double versions. The states keep every break away from the swing extremes (kinks).
#include "core/aero/AutoDiff.h"
#include "core/aero/SectionHarmonicBalance.h"
#include "core/aero/StallFourier.h"
#include "core/common/Units.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

using namespace flutter::aero;
using flutter::units::degToRad;

namespace {
// A curve with quadratic and cubic pieces (so the b_m of (2-51) beyond m = 1 are exercised),
// continuous at its breaks.
StaticCurve curvedCurve() {
    const double a1 = degToRad(8), a2 = degToRad(16);
    const std::vector<double> c1{0.0, 0.4, 6.0, -9.0};
    double v = 0, d = 0, x = a2 - a1;
    for (std::size_t j = c1.size(); j-- > 0;) v = v * x + c1[j];
    for (std::size_t j = c1.size(); j-- > 1;) d = d * x + double(j) * c1[j];
    return StaticCurve(5.5, {{a1, c1}, {a2, {v, d, -2.0}}});
}

AdScalar var(double v, int i) { return adVariable(v, i); }

// Central difference with step h of a scalar function of three variables.
template <class F> std::array<double, 3> fd(F f, std::array<double, 3> x, double h) {
    std::array<double, 3> g{};
    for (int i = 0; i < 3; ++i) {
        auto p = x, m = x;
        p[i] += h;
        m[i] -= h;
        g[i] = (f(p) - f(m)) / (2 * h);
    }
    return g;
}
}  // namespace

// ∂(ΔC harmonics)/∂(α0, αs, αc) at swings that cross zero, one or two breaks (both signs).
// Step: the closed forms are analytic between kinks with |f'''| ~ |ΔC|/α_v³ ≈ 1e3, so
// h = 1e-6 rad gives truncation ~1e-9 and round-off ~1e-10 against derivatives of order 1.
TEST(AutoDiff, StallHarmonicsDerivativesMatchCentralDifferences) {
    const StaticCurve curve = curvedCurve();
    const auto pieces = stallPieces(curve);
    const std::array<std::array<double, 3>, 4> states{{{degToRad(12), degToRad(3), degToRad(1)},
                                                       {degToRad(11), degToRad(-4), degToRad(6)},
                                                       {degToRad(2), degToRad(12), degToRad(5)},
                                                       {degToRad(-14), degToRad(2), degToRad(-7)}}};
    for (const auto& x : states) {
        const StallHarmonicsT<AdScalar> a =
            stallHarmonics(pieces, var(x[0], 0), var(x[1], 1), var(x[2], 2));
        for (int comp = 0; comp < 6; ++comp) {
            auto pick = [&](const auto& h) {
                const std::array<decltype(h.mean), 6> v{h.mean, h.v, h.s, h.c, h.s2, h.c2};
                return v[std::size_t(comp)];
            };
            const auto g = fd(
                [&](std::array<double, 3> z) {
                    return pick(stallHarmonics(pieces, z[0], z[1], z[2]));
                },
                x, 1e-6);
            const AdScalar ad = pick(a);
            EXPECT_NEAR(ad.value(), pick(stallHarmonics(pieces, x[0], x[1], x[2])), 1e-15);
            for (int i = 0; i < 3; ++i)
                EXPECT_NEAR(ad.derivatives()[i], g[i], 1e-6 * std::max(1.0, std::abs(g[i])))
                    << "component " << comp << " variable " << i << " at " << x[0] << " " << x[1]
                    << " " << x[2];
        }
    }
}

// Stall-state law: d(a, r, e)/dΔC_L in closed form (a2·2ΔC, 2√r·r2·2ΔC, e2·2ΔC).
TEST(AutoDiff, StallStateLawDerivatives) {
    const StallLaw law = appendixD().liftLowRe;
    const double dcl = 0.31;
    const StallStateT<AdScalar> s = stallStateFrom(law, adVariable(dcl, 0));
    const double sr = law.r0 + law.r2 * dcl * dcl;
    EXPECT_NEAR(s.a.derivatives()[0], 2 * law.a2 * dcl, 1e-15);
    EXPECT_NEAR(s.r.derivatives()[0], 2 * sr * 2 * law.r2 * dcl, 1e-15);
    EXPECT_NEAR(s.e.derivatives()[0], 2 * law.e2 * dcl, 1e-15);
}

// Section harmonics (lift and moment, mean, sin, cos, second harmonic) w.r.t. the mean pitch,
// the sine pitch and k, on a stalled swing of the McAlister curves (linear pieces) and the
// curved set (polynomial pieces), against central differences (h = 1e-6).
TEST(AutoDiff, SectionHarmonicsDerivativesMatchCentralDifferences) {
    const OneraCoefficients on = appendixD();
    for (const StaticCurveSet& base : {naca0012McAlisterStatic(), appendixCWing()}) {
        const StaticCurveSet& cs = base;
        const PreparedCurves pc(cs);
        auto motion = [](const auto& th0, const auto& ths) {
            using T = std::decay_t<decltype(th0)>;
            SectionMotionT<T> m;
            m.theta0 = th0;
            m.thetaS = ths;
            m.thetaC = T(0.3 * ths);
            m.hS = T(0.02);
            m.hC = T(-0.05);
            return m;
        };
        const std::array<double, 3> x{degToRad(13.3), degToRad(4.7), 0.23};
        SectionHarmonicOptions so;
        const AdScalar t0 = var(x[0], 0), ts = var(x[1], 1), k = var(x[2], 2);
        const SectionHarmonicResultT<AdScalar> a = sectionHarmonics(motion(t0, ts), k, pc, on, so);
        for (int comp = 0; comp < 10; ++comp) {
            auto pick = [&](const auto& r) {
                using T = std::decay_t<decltype(r.lift.mean)>;
                const std::array<T, 10> v{r.lift.mean, r.lift.s,      r.lift.c,   r.lift.s2,
                                          r.lift.c2,   r.moment.mean, r.moment.s, r.moment.c,
                                          r.moment.s2, r.moment.c2};
                return v[std::size_t(comp)];
            };
            const auto g = fd(
                [&](std::array<double, 3> z) {
                    return pick(sectionHarmonics(motion(z[0], z[1]), z[2], pc, on, so));
                },
                x, 1e-6);
            for (int i = 0; i < 3; ++i)
                EXPECT_NEAR(pick(a).derivatives()[i], g[i], 1e-6 * std::max(1.0, std::abs(g[i])))
                    << cs.name << " component " << comp << " variable " << i;
        }
    }
}
