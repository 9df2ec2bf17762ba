#include "GaussLegendreForTests.h"

#include "core/aero/StallFourier.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <gtest/gtest.h>
#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>

using namespace flutter::aero;
using flutter::units::degToRad;
using flutter::units::kPi;

namespace {
// Appendix E, one break at α_Δ: ΔC = a11(α − α_Δ) above it (E-2); (E-4), (E-5).
double phiClip(double x) { return x >= 1 ? kPi / 2 : x <= -1 ? -kPi / 2 : std::asin(x); }

// Reference harmonics by Gauss–Legendre quadrature over φ ∈ [−π/2, π/2], split at every
// break phase, using only curve.stallDeviation (an independent route).
PhaseHarmonics byQuadrature(const StaticCurve& c, double a0, double av) {
    std::vector<double> cuts{-kPi / 2, kPi / 2};
    for (const auto& r : c.regions())
        for (double b : {r.start, -r.start}) {
            const double x = (b - a0) / av;
            if (x > -1 && x < 1) cuts.push_back(std::asin(x));
        }
    std::sort(cuts.begin(), cuts.end());
    PhaseHarmonics h;
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
        const double lo = cuts[i], hi = cuts[i + 1];
        if (hi - lo < 1e-15) continue;
        auto f = [&](double p) { return c.stallDeviation(a0 + av * std::sin(p)); };
        h.mean += aerotest::integrate(f, lo, hi) / kPi;
        h.first +=
            2 / kPi * aerotest::integrate([&](double p) { return f(p) * std::sin(p); }, lo, hi);
        h.second +=
            2 / kPi * aerotest::integrate([&](double p) { return f(p) * std::cos(2 * p); }, lo, hi);
    }
    return h;
}
}  // namespace

TEST(StallFourier, AppendixEOneBreak) {
    const double a11 = 3.7, ad = degToRad(10);
    StaticCurve c(5.9, {{ad, {0.0, a11}}});
    for (double a0deg : {0.0, 5.0, 10.0, 14.0, 25.0})
        for (double avdeg : {2.0, 8.0, 10.0}) {
            const double a0 = degToRad(a0deg), av = degToRad(avdeg);
            if (a0 - av < -ad) continue;                      // (E-5) ignores the negative break
            const double x = (ad - a0) / av, p = phiClip(x);  // (E-4)
            double mean = a11 * av / kPi * (-std::sin(p) * (kPi / 2 - p) + std::cos(p));  // (E-5a)
            double v = a11 * av / kPi * (-std::sin(p) * std::cos(p) + kPi / 2 - p);       // (E-5b)
            // (E-5) substitutes sin φ_Δ = (α_Δ − α0)/α_v, which fails once φ_Δ is clipped
            // (E-4b): a swing wholly above the break sees the linear ΔC, mean a11(α0 − α_Δ).
            if (x <= -1) {
                mean = a11 * (a0 - ad);
                v = a11 * av;
            }
            const auto h = phaseHarmonics(stallPieces(c), a0, av);
            EXPECT_NEAR(h.mean, mean, 1e-14) << a0deg << " " << avdeg;
            EXPECT_NEAR(h.first, v, 1e-14);
        }
}

TEST(StallFourier, AppendixETwoBreaks) {
    const double a11 = 2.3, ad = degToRad(12);
    StaticCurve c(5.9, {{ad, {0.0, a11}}});
    for (double a0deg : {-20.0, -5.0, 0.0, 3.0, 12.0, 30.0})
        for (double avdeg : {1.0, 10.0, 20.0, 40.0}) {
            const double a0 = degToRad(a0deg), av = degToRad(avdeg);
            const double p = phiClip((ad - a0) / av), q = phiClip((-ad - a0) / av);  // (E-4), (E-7)
            const double k = a11 * av / kPi;
            double m1 = k * (-std::sin(p) * (kPi / 2 - p) + std::cos(p));  // (E-6a), first term
            double m2 = k * (-std::sin(q) * (kPi / 2 + q) - std::cos(q));  // (E-6a), second term
            double v1 = k * (-std::sin(p) * std::cos(p) + kPi / 2 - p);    // (E-6b)
            double v2 = k * (std::sin(q) * std::cos(q) + kPi / 2 + q);
            // As in (E-5): wholly beyond a break, the terms are the linear ΔC's.
            if ((ad - a0) / av <= -1) {
                m1 = a11 * (a0 - ad);
                v1 = a11 * av;
            }
            if ((-ad - a0) / av >= 1) {
                m2 = a11 * (a0 + ad);
                v2 = a11 * av;
            }
            const double mean = m1 + m2, v = v1 + v2;
            const auto h = phaseHarmonics(stallPieces(c), a0, av);
            EXPECT_NEAR(h.mean, mean, 1e-14) << a0deg << " " << avdeg;
            EXPECT_NEAR(h.first, v, 1e-14) << a0deg << " " << avdeg;
        }
}

TEST(StallFourier, RandomCurvesAgainstSplitGaussLegendre) {
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(-1, 1);
    int cases = 0;
    for (int curve = 0; curve < 12; ++curve) {
        // 1–4 regions of order 0–20 with random breaks in (0.05, 0.7) rad.
        const int nreg = 1 + curve % 4;
        std::vector<double> starts;
        for (int i = 0; i < nreg; ++i)
            starts.push_back(0.05 + 0.65 * (i + 0.5 + 0.4 * u(rng)) / nreg);
        std::vector<StallRegion> regs;
        for (int i = 0; i < nreg; ++i) {
            const int order = (curve * 7 + i * 5) % 21;
            std::vector<double> cf(std::size_t(order + 1));
            for (auto& x : cf) x = u(rng);
            regs.push_back({starts[std::size_t(i)], cf});
        }
        StaticCurve c(5.0, regs);
        const auto pieces = stallPieces(c);
        for (int t = 0; t < 25; ++t, ++cases) {
            const double a0 = 0.8 * u(rng), av = 0.6 * (0.5 + 0.5 * u(rng)) + 1e-3;
            const auto h = phaseHarmonics(pieces, a0, av);
            const auto q = byQuadrature(c, a0, av);
            EXPECT_NEAR(h.mean, q.mean, 1e-10) << curve << " " << a0 << " " << av;
            EXPECT_NEAR(h.first, q.first, 1e-10) << curve << " " << a0 << " " << av;
            EXPECT_NEAR(h.second, q.second, 1e-10) << curve << " " << a0 << " " << av;
        }
    }
    EXPECT_EQ(cases, 300);
}

TEST(StallFourier, AppendixCCurvesAgainstFft) {
    const int N = 4096;
    Eigen::FFT<double> fft;
    const auto set = appendixCWing();
    for (const StaticCurve* c : {&set.lift, &set.moment})
        for (auto [a0deg, avdeg] : std::vector<std::pair<double, double>>{
                 {10, 10}, {15, 9.9}, {-5, 30}, {25, 5}, {0, 45}}) {
            const double a0 = degToRad(a0deg), av = degToRad(avdeg);
            std::vector<double> x(N);
            for (int n = 0; n < N; ++n)
                x[std::size_t(n)] = c->stallDeviation(a0 + av * std::sin(2 * kPi * n / N));
            std::vector<std::complex<double>> X;
            fft.fwd(X, x);
            const auto h = phaseHarmonics(stallPieces(*c), a0, av);
            EXPECT_NEAR(h.mean, X[0].real() / N, 1e-5);
            EXPECT_NEAR(h.first, -2 * X[1].imag() / N, 1e-5);
            EXPECT_NEAR(h.second, 2 * X[2].real() / N, 1e-5);
            EXPECT_NEAR(X[1].real() / N, 0.0, 1e-12);  // no cos φ term
        }
}

TEST(StallFourier, TimeFormRotatesWithThePhase) {
    const auto c = appendixCWing().lift;
    const double a0 = degToRad(12), as = degToRad(6), ac = degToRad(-7);
    const auto h = stallHarmonics(c, a0, as, ac);
    // Sample ΔC(α(τ)) over kτ and project on sin/cos kτ and 2kτ by quadrature split at kinks.
    const int N = 4096;
    double s = 0, cc = 0, s2 = 0, c2 = 0;
    Eigen::FFT<double> fft;
    std::vector<double> x(N);
    for (int n = 0; n < N; ++n) {
        const double p = 2 * kPi * n / N;
        x[std::size_t(n)] = c.stallDeviation(a0 + as * std::sin(p) + ac * std::cos(p));
    }
    std::vector<std::complex<double>> X;
    fft.fwd(X, x);
    s = -2 * X[1].imag() / N;
    cc = 2 * X[1].real() / N;
    s2 = -2 * X[2].imag() / N;
    c2 = 2 * X[2].real() / N;
    EXPECT_NEAR(h.s, s, 1e-5);
    EXPECT_NEAR(h.c, cc, 1e-5);
    EXPECT_NEAR(h.s2, s2, 1e-5);
    EXPECT_NEAR(h.c2, c2, 1e-5);
    EXPECT_NEAR(std::hypot(h.s, h.c), std::abs(h.v), 1e-15);
}

TEST(StallFourier, ZeroAmplitudeAndDragPieces) {
    const auto set = appendixCWing();
    const auto h0 = phaseHarmonics(stallPieces(set.lift), 0.3, 0.0);
    EXPECT_DOUBLE_EQ(h0.mean, set.lift.stallDeviation(0.3));
    EXPECT_EQ(h0.first, 0.0);
    const auto hd = phaseHarmonics(dragPieces(set.drag), 0.05, 0.2);
    const auto ref =
        aerotest::integrate([&](double p) { return set.drag.profile(0.05 + 0.2 * std::sin(p)); },
                            -kPi / 2, std::asin(-0.25), 48) +
        aerotest::integrate([&](double p) { return set.drag.profile(0.05 + 0.2 * std::sin(p)); },
                            std::asin(-0.25), kPi / 2, 48);
    EXPECT_NEAR(hd.mean, ref / kPi, 1e-13);
    EXPECT_THROW(phaseHarmonics(stallPieces(set.lift), 0.3, -0.1), flutter::InputError);
}
