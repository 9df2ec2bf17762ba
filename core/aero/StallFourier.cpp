#include "core/aero/StallFourier.h"

#include "core/common/Error.h"
#include "core/common/Units.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flutter::aero {

using units::kPi;

std::vector<PolynomialPiece> stallPieces(const StaticCurve& curve) {
    std::vector<PolynomialPiece> out;
    const auto& r = curve.regions();
    const double inf = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < r.size(); ++i) {
        const double hi = i + 1 < r.size() ? r[i + 1].start : inf;
        out.push_back({r[i].start, hi, r[i].start, r[i].coeffs});
        std::vector<double> neg(r[i].coeffs.size());
        for (std::size_t j = 0; j < neg.size(); ++j)
            neg[j] = (j % 2 == 0 ? -1.0 : 1.0) * r[i].coeffs[j];
        out.push_back({-hi, -r[i].start, -r[i].start, neg});
    }
    return out;
}

std::vector<PolynomialPiece> dragPieces(const DragModel& drag) {
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> neg(drag.coeffs.size());
    for (std::size_t j = 0; j < neg.size(); ++j)
        neg[j] = (j % 2 == 0 ? 1.0 : -1.0) * drag.coeffs[j];
    return {{0.0, inf, 0.0, drag.coeffs}, {-inf, 0.0, 0.0, neg}};
}

namespace {
template <class T> T breakPhase(double alphaBreak, const T& alpha0, const T& alphaV) {
    // (2-44b), clipped to ±π/2 when the break is outside the swing (2-44c); a clipped phase is
    // a constant (zero derivative).
    using std::asin;
    if (alphaBreak == std::numeric_limits<double>::infinity()) return T(kPi / 2);
    if (alphaBreak == -std::numeric_limits<double>::infinity()) return T(-kPi / 2);
    const T x = (alphaBreak - alpha0) / alphaV;
    if (valueOf(x) >= 1.0) return T(kPi / 2);
    if (valueOf(x) <= -1.0) return T(-kPi / 2);
    return asin(x);
}

template <class T> T evalPiece(const PolynomialPiece& p, const T& alpha) {
    T v = 0;
    const T d = alpha - p.anchor;
    for (std::size_t j = p.coeffs.size(); j-- > 0;) v = v * d + p.coeffs[j];
    return v;
}
}  // namespace

template <class T>
PhaseHarmonicsT<T> phaseHarmonics(const std::vector<PolynomialPiece>& pieces, const T& alpha0,
                                  const T& alphaV) {
    using std::cos;
    using std::sin;
    const double a0v = valueOf(alpha0), avv = valueOf(alphaV);
    requireFinite("alpha0", a0v);
    if (!(avv >= 0) || !std::isfinite(avv))
        throw InputError("alpha_v", InputError::str(avv), "the amplitude must be finite and >= 0");
    PhaseHarmonicsT<T> h;
    if (avv == 0) {
        for (const auto& p : pieces)
            if (a0v >= p.lo && a0v < p.hi) h.mean = evalPiece(p, alpha0);
        return h;
    }
    std::vector<T> I, b;
    for (const auto& p : pieces) {
        const T f1 = breakPhase(p.lo, alpha0, alphaV), f2 = breakPhase(p.hi, alpha0, alphaV);
        if (!(valueOf(f2) > valueOf(f1))) continue;
        const int J = int(p.coeffs.size()) - 1;
        // b_m = Σ_{j≥m} C(j,m) c_j D^{j−m} α_v^m, D = α0 − anchor (2-51, without dividing by α_v).
        const T D = alpha0 - p.anchor;
        b.assign(std::size_t(J + 1), T(0));
        T avPow = 1;  // α_v^m
        for (int m = 0; m <= J; ++m) {
            T sum = 0, Dp = 1;   // D^0
            double binomJm = 1;  // C(m,m) = 1
            for (int j = m; j <= J; ++j) {
                sum += binomJm * p.coeffs[std::size_t(j)] * Dp;
                binomJm = binomJm * double(j + 1) / double(j + 1 - m);
                Dp *= D;
            }
            b[std::size_t(m)] = sum * avPow;
            avPow *= alphaV;
        }
        // I_m, m = 0 .. J+2, by (2-52), (2-53).
        I.assign(std::size_t(J + 3), T(0));
        const T s1 = sin(f1), c1 = cos(f1), s2 = sin(f2), c2 = cos(f2);
        I[0] = f2 - f1;
        I[1] = c1 - c2;
        T p1 = s1, p2 = s2;  // sin^{m−1} at both ends, m = 2 first
        for (int m = 2; m <= J + 2; ++m) {
            I[std::size_t(m)] =
                -(p2 * c2 - p1 * c1) / double(m) + double(m - 1) / m * I[std::size_t(m - 2)];
            p1 *= s1;
            p2 *= s2;
        }
        for (int m = 0; m <= J; ++m) {
            const T& bm = b[std::size_t(m)];
            h.mean += bm * I[std::size_t(m)] / kPi;
            h.first += 2.0 * bm * I[std::size_t(m + 1)] / kPi;
            h.second += 2.0 * bm * (I[std::size_t(m)] - 2.0 * I[std::size_t(m + 2)]) / kPi;
        }
    }
    return h;
}

PhaseHarmonics phaseHarmonics(const std::vector<PolynomialPiece>& pieces, double alpha0,
                              double alphaV) {
    return phaseHarmonics<double>(pieces, alpha0, alphaV);
}

template <class T>
StallHarmonicsT<T> stallHarmonics(const std::vector<PolynomialPiece>& pieces, const T& alpha0,
                                  const T& alphaS, const T& alphaC) {
    using std::sqrt;
    requireFinite("alpha_s", valueOf(alphaS));
    requireFinite("alpha_c", valueOf(alphaC));
    const double avv = std::hypot(valueOf(alphaS), valueOf(alphaC));
    T av = 0;
    if (avv > 0) {
        if constexpr (std::is_same_v<T, double>)
            av = avv;  // hypot: no overflow/underflow
        else
            av = sqrt(alphaS * alphaS + alphaC * alphaC);
    }
    const PhaseHarmonicsT<T> ph = phaseHarmonics(pieces, alpha0, av);
    StallHarmonicsT<T> h;
    h.mean = ph.mean;
    h.v = ph.first;
    if (avv > 0) {
        const T cx = alphaS / av, sx = alphaC / av;  // cos ξ, sin ξ
        h.s = ph.first * cx;
        h.c = ph.first * sx;
        h.s2 = -ph.second * 2.0 * sx * cx;
        h.c2 = ph.second * (cx * cx - sx * sx);
    }
    return h;
}

StallHarmonics stallHarmonics(const std::vector<PolynomialPiece>& pieces, double alpha0,
                              double alphaS, double alphaC) {
    return stallHarmonics<double>(pieces, alpha0, alphaS, alphaC);
}

StallHarmonics stallHarmonics(const StaticCurve& curve, double alpha0, double alphaS,
                              double alphaC) {
    return stallHarmonics(stallPieces(curve), alpha0, alphaS, alphaC);
}

#define FLUTTER_INSTANTIATE_STALL_FOURIER(T)                                                       \
    template PhaseHarmonicsT<T> phaseHarmonics<T>(const std::vector<PolynomialPiece>&, const T&,   \
                                                  const T&);                                       \
    template StallHarmonicsT<T> stallHarmonics<T>(const std::vector<PolynomialPiece>&, const T&,   \
                                                  const T&, const T&);
FLUTTER_INSTANTIATE_STALL_FOURIER(double)
FLUTTER_INSTANTIATE_STALL_FOURIER(AdScalar)
FLUTTER_INSTANTIATE_STALL_FOURIER(AdScalarSmall)
#undef FLUTTER_INSTANTIATE_STALL_FOURIER

}  // namespace flutter::aero
