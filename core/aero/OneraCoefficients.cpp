#include "core/aero/OneraCoefficients.h"

#include "core/common/Error.h"
#include "core/common/Units.h"

#include <cmath>

namespace flutter::aero {

template <class T> StallStateT<T> stallStateFrom(const StallLaw& law, const T& dCL) {
    using std::sqrt;
    const T x = dCL * dCL;
    StallStateT<T> s;
    s.a = law.a0 + law.a2 * x;
    const T sr = law.r0 + law.r2 * x;
    s.r = sr * sr;
    s.e = law.e0 + law.e2 * x;
    const T disc = 4.0 * s.r - s.a * s.a;
    if (valueOf(disc) > 0 && valueOf(s.a) != 0) {
        s.d = s.a / sqrt(disc);
        s.w = s.a / (2.0 * s.d);  // = √(4r − a²)/2
    } else {
        // Over-damped or undamped: d, w are not defined by Appendix D's formulas; a and r
        // (which the equations use) remain valid. Report w = √r, d = a/(2√r) (critical form).
        if (valueOf(s.r) > 0) {
            s.w = sqrt(s.r);
            s.d = s.a / (2.0 * s.w);
        }
    }
    return s;
}

StallState stallStateFrom(const StallLaw& law, double dCL) {
    return stallStateFrom<double>(law, dCL);
}

template StallStateT<AdScalar> stallStateFrom<AdScalar>(const StallLaw&, const AdScalar&);
template StallStateT<AdScalarSmall> stallStateFrom<AdScalarSmall>(const StallLaw&,
                                                                  const AdScalarSmall&);

const StallLaw& OneraCoefficients::law(double re, Coefficient z) const {
    const bool low = re <= criticalReynolds;
    if (z == Coefficient::Lift) return low ? liftLowRe : liftHighRe;
    return low ? momentLowRe : momentHighRe;
}

StallState OneraCoefficients::stallState(double dCL, double re, Coefficient z) const {
    requireFinite("delta_cl", dCL);
    return stallStateFrom(law(re, z), dCL);
}

OneraCoefficients appendixD() {
    using units::kPi;
    OneraCoefficients c;
    c.name = "appendix-d";
    c.description = "Dunn (1989) Appendix D (Petot; low-Re corrections), model.md section 6";
    // s_L = 0.09 per degree of α' (Appendix D), per radian.
    c.lift = {0.09 / units::degToRad(1.0), kPi / 2.0, 0.15, 0.55, 5.9};
    c.moment = {-kPi / 4.0, -3.0 * kPi / 16.0, 0.0, 1.0, -kPi / 4.0};
    c.liftLowRe = {0.25, 0.4, 0.2, 0.23, 0.0, -2.7};
    c.liftHighRe = {0.25, 0.1, 0.2, 0.10, 0.0, -0.6};
    c.momentLowRe = c.liftLowRe;
    c.momentHighRe = c.liftHighRe;
    c.sigmaLiftFollowsA0 = true;
    return c;
}

ProvenanceCheck checkProvenance(const OneraCoefficients& c, double mach, double k, double margin) {
    requireFinite("mach", mach);
    requireFinite("reduced_frequency", k);
    if (!(margin >= 0) || !std::isfinite(margin))
        throw InputError("relative_margin", InputError::str(margin), "must be finite and >= 0");
    ProvenanceCheck r;
    const OneraProvenance& p = c.provenance;
    r.known = p.known;
    if (!p.known) return r;
    auto range = [](double lo, double hi) {
        return "[" + InputError::str(lo) + ", " + InputError::str(hi) + "]";
    };
    r.machOutside = mach < p.machMin * (1 - margin) || mach > p.machMax * (1 + margin);
    r.kOutside = k < p.kMin * (1 - margin) || k > p.kMax * (1 + margin);
    if (r.machOutside)
        r.message = "Mach number " + InputError::str(mach) + " lies outside the range " +
                    range(p.machMin, p.machMax) + " of the frames";
    if (r.kOutside)
        r.message +=
            std::string(r.message.empty() ? "reduced frequency " : "; reduced frequency ") +
            InputError::str(k) + " lies outside the range " + range(p.kMin, p.kMax) +
            " of the frames";
    if (r.outside()) {
        std::string frames;
        for (const auto& f : p.frames) frames += (frames.empty() ? "" : " ") + f;
        r.message = "coefficient set " + c.name + ": " + r.message + " it was identified from (" +
                    frames + ")";
    }
    return r;
}

}  // namespace flutter::aero
