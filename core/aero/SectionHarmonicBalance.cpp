#include "core/aero/SectionHarmonicBalance.h"

#include "core/common/Error.h"
#include "core/common/Units.h"

#include <cmath>

namespace flutter::aero {

using units::kPi;

using cd = std::complex<double>;

namespace {
// Minimal complex arithmetic on any scalar T (std::complex<T> is unspecified for non-floating T).
template <class T> struct Cx { T re = 0, im = 0; };
template <class T> Cx<T> operator+(const Cx<T>& a, const Cx<T>& b) {
    return {T(a.re + b.re), T(a.im + b.im)};
}
template <class T> Cx<T> operator*(const Cx<T>& a, const Cx<T>& b) {
    return {T(a.re * b.re - a.im * b.im), T(a.re * b.im + a.im * b.re)};
}
template <class T> Cx<T> operator*(const T& a, const Cx<T>& b) {
    return {T(a * b.re), T(a * b.im)};
}
template <class T> Cx<T> operator/(const Cx<T>& a, const Cx<T>& b) {
    const T n = b.re * b.re + b.im * b.im;
    return {T((a.re * b.re + a.im * b.im) / n), T((a.im * b.re - a.re * b.im) / n)};
}

template <class T> Cx<T> liftDeficiency(const OneraLinear& z, const T& k) {
    if (z.lambda == 0) return {T(z.alpha), T(0)};
    return Cx<T>{T(z.lambda), T(z.alpha * k)} / Cx<T>{T(z.lambda), k};
}

template <class T> Cx<T> transfer(const StallStateT<T>& st, const T& w) {
    return T(-st.r) * (Cx<T>{T(1.0), T(st.e * w)} / Cx<T>{T(st.r - w * w), T(st.a * w)});
}

// Phasor X = x_c − i x_s  →  (s, c).
template <class T> void fromPhasor(const Cx<T>& X, T& s, T& c) {
    s = -X.im;
    c = X.re;
}

template <class T>
HarmonicsT<T> linearPart(const OneraLinear& z, double a0, double sigma, const SectionMotionT<T>& m,
                         const T& k) {
    const Cx<T> A{m.alphaC(k), T(-m.alphaS(k))};
    const Cx<T> Th{m.thetaC, T(-m.thetaS)};
    const Cx<T> C = liftDeficiency(z, k);
    const Cx<T> gamma =
        C * (Cx<T>{T(a0 * A.re), T(a0 * A.im)} + T(sigma * k) * Cx<T>{T(-Th.im), Th.re});
    const Cx<T> total = gamma + T(z.s * k) * Cx<T>{T(-A.im), A.re} +
                        Cx<T>{T(-z.kv * k * k * Th.re), T(-z.kv * k * k * Th.im)};
    HarmonicsT<T> h;
    h.mean = (z.lambda == 0 ? z.alpha : 1.0) * a0 * m.alpha0();
    fromPhasor(total, h.s, h.c);
    return h;
}

template <class T>
HarmonicsT<T> stallPart(const StallHarmonicsT<T>& d, const StallStateT<T>& st, const T& k,
                        bool second) {
    HarmonicsT<T> h;
    h.mean = -d.mean;  // H(0) = −1
    fromPhasor(transfer(st, k) * Cx<T>{d.c, T(-d.s)}, h.s, h.c);
    if (second) fromPhasor(transfer(st, T(2.0 * k)) * Cx<T>{d.c2, T(-d.s2)}, h.s2, h.c2);
    return h;
}

template <class T> HarmonicsT<T> add(const HarmonicsT<T>& a, const HarmonicsT<T>& b) {
    return {T(a.mean + b.mean), T(a.s + b.s), T(a.c + b.c), T(a.s2 + b.s2), T(a.c2 + b.c2)};
}
}  // namespace

cd oneraLiftDeficiency(const OneraLinear& z, double k) {
    const Cx<double> c = liftDeficiency(z, k);
    return {c.re, c.im};
}

cd stallTransfer(const StallState& st, double w) {
    const Cx<double> c = transfer(st, w);
    return {c.re, c.im};
}

PreparedCurves::PreparedCurves(const StaticCurveSet& s)
    : set(&s), lift(stallPieces(s.lift)), moment(stallPieces(s.moment)) {}

template <class T>
SectionHarmonicResultT<T> sectionHarmonics(const SectionMotionT<T>& m, const T& k,
                                           const PreparedCurves& pc, const OneraCoefficients& onera,
                                           const SectionHarmonicOptions& opt) {
    const double kv = valueOf(k);
    if (!(kv >= 0) || !std::isfinite(kv))
        throw InputError("k", InputError::str(kv), "reduced frequency must be finite and >= 0");
    const StaticCurveSet& cs = *pc.set;
    SectionHarmonicResultT<T> r;
    const double a0L = cs.lift.a0(), a0M = cs.moment.a0();
    r.liftLinear = linearPart(onera.lift, a0L, onera.sigmaLift(a0L), m, k);
    r.momentLinear = linearPart(onera.moment, a0M, onera.moment.sigma, m, k);
    r.lift = r.liftLinear;
    r.moment = r.momentLinear;
    if (opt.stall) {
        const T a0 = m.alpha0(), as = m.alphaS(k), ac = m.alphaC(k);
        r.dCL = stallHarmonics(pc.lift, a0, as, ac);
        r.dCM = stallHarmonics(pc.moment, a0, as, ac);
        if (!opt.secondHarmonic) r.dCL.s2 = r.dCL.c2 = r.dCM.s2 = r.dCM.c2 = T(0);
        requireFinite("delta_cl", valueOf(r.dCL.mean));
        r.liftStall = stallStateFrom(onera.law(opt.reynolds, Coefficient::Lift), r.dCL.mean);
        r.momentStall = stallStateFrom(onera.law(opt.reynolds, Coefficient::Moment), r.dCL.mean);
        r.lift = add(r.liftLinear, stallPart(r.dCL, r.liftStall, k, opt.secondHarmonic));
        r.moment = add(r.momentLinear, stallPart(r.dCM, r.momentStall, k, opt.secondHarmonic));
    }
    return r;
}

SectionHarmonicResult sectionHarmonics(const SectionMotion& m, double k, const PreparedCurves& pc,
                                       const OneraCoefficients& onera,
                                       const SectionHarmonicOptions& opt) {
    return sectionHarmonics<double>(m, k, pc, onera, opt);
}

SectionHarmonicResult sectionHarmonics(const SectionMotion& m, double k, const StaticCurveSet& cs,
                                       const OneraCoefficients& onera,
                                       const SectionHarmonicOptions& opt) {
    return sectionHarmonics(m, k, PreparedCurves(cs), onera, opt);
}

template SectionHarmonicResultT<AdScalarSmall>
sectionHarmonics<AdScalarSmall>(const SectionMotionT<AdScalarSmall>&, const AdScalarSmall&,
                                const PreparedCurves&, const OneraCoefficients&,
                                const SectionHarmonicOptions&);
template SectionHarmonicResultT<AdScalar>
sectionHarmonics<AdScalar>(const SectionMotionT<AdScalar>&, const AdScalar&, const PreparedCurves&,
                           const OneraCoefficients&, const SectionHarmonicOptions&);

LoopSamples reconstructLoop(const SectionMotion& m, double k, const SectionHarmonicResult& r,
                            int n) {
    if (n < 4) throw InputError("points", std::to_string(n), "a loop needs at least 4 points");
    LoopSamples L;
    const double as = m.alphaS(k), ac = m.alphaC(k);
    for (int i = 0; i < n; ++i) {
        const double ph = 2 * kPi * i / n;
        L.alpha.push_back(m.alpha0() + as * std::sin(ph) + ac * std::cos(ph));
        L.cl.push_back(r.lift.atPhase(ph));
        L.cm.push_back(r.moment.atPhase(ph));
    }
    return L;
}

}  // namespace flutter::aero
