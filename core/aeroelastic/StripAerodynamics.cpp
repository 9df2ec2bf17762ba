#include "core/aeroelastic/StripAerodynamics.h"

#include "core/aero/AutoDiff.h"
#include "core/aero/StallFourier.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <cmath>
#include <type_traits>

namespace flutter::aeroelastic {

namespace {
template <class T> T dotT(const Eigen::VectorXd& a, const Eigen::Matrix<T, Eigen::Dynamic, 1>& b) {
    T s = 0;
    for (int i = 0; i < a.size(); ++i) s += a[i] * b[i];
    return s;
}

template <class T> bool carriesDerivatives(const T& x) {
    if constexpr (std::is_same_v<T, double>) {
        (void)x;
        return false;
    } else {
        return x.derivatives().size() > 0 && !x.derivatives().isZero(0.0);
    }
}

template <class T>
ModalHarmonicsT<T> modalForcesImpl(const AeroelasticModel& m, const ModalHarmonicsT<T>& q,
                                   const T& k, const T& U, const T& thetaR, const StripOptions& opt,
                                   std::vector<StationLoads>* detail) {
    using aero::valueOf;
    using std::cos;
    using std::sin;
    const int n = m.size();
    const double b = m.semiChord(), c = m.chord(), f = m.angleFactor();
    aero::SectionHarmonicOptions so;
    so.stall = opt.stall;
    so.secondHarmonic = false;  // only the first harmonic enters the modal forces
    so.reynolds = m.reynolds(valueOf(U));
    const T cosR = cos(thetaR), sinR = sin(thetaR);
    const bool drag = m.config().drag && (valueOf(sinR) != 0 || carriesDerivatives(thetaR));
    const double stallAngle = m.curves().lift.stallAngle();
    ModalHarmonicsT<T> Q = ModalHarmonicsT<T>::zero(n);
    if (detail) detail->clear();
    for (const StripStation& st : m.stations()) {
        aero::SectionMotionT<T> sm;
        sm.theta0 = f * (thetaR + dotT(st.pitch, q.mean));
        sm.thetaS = f * dotT(st.pitch, q.sin);
        sm.thetaC = f * dotT(st.pitch, q.cos);
        sm.h0 = f * dotT(st.heave, q.mean) / b;
        sm.hS = f * dotT(st.heave, q.sin) / b;
        sm.hC = f * dotT(st.heave, q.cos) / b;
        const aero::SectionHarmonicResultT<T> r =
            aero::sectionHarmonics(sm, k, m.preparedCurves(), m.onera(), so);
        const T L0 = st.liftFactor * r.lift.mean, Ls = st.liftFactor * r.lift.s,
                Lc = st.liftFactor * r.lift.c;
        T D0 = 0, Ds = 0, Dc = 0;
        const T a0 = sm.alpha0(), as = sm.alphaS(k), ac = sm.alphaC(k);
        if (drag || detail) {
            // The static polar at the effective angle (model.md §11: drag has no lag).
            const aero::StallHarmonicsT<T> d = aero::stallHarmonics(m.dragPieces(), a0, as, ac);
            D0 = d.mean;
            Ds = d.s;
            Dc = d.c;
        }
        const T dragWeight = drag ? sinR : T(0.0);
        const T fz0 = L0 * cosR + D0 * dragWeight, fzs = Ls * cosR + Ds * dragWeight,
                fzc = Lc * cosR + Dc * dragWeight;
        // c ψ_i(1/4) φ_i = c·heave_i; c² C_M ψ_i'(1/4) φ_i / c = c²·pitch_i.
        const double wc = st.weight * c, wc2 = st.weight * c * c;
        for (int i = 0; i < n; ++i) {
            Q.mean[i] += wc * fz0 * st.heave[i] + wc2 * r.moment.mean * st.pitch[i];
            Q.sin[i] += wc * fzs * st.heave[i] + wc2 * r.moment.s * st.pitch[i];
            Q.cos[i] += wc * fzc * st.heave[i] + wc2 * r.moment.c * st.pitch[i];
        }
        if constexpr (std::is_same_v<T, double>) {
            if (detail) {
                StationLoads L;
                L.xi = st.xi;
                L.motion = sm;
                L.alpha0 = a0;
                L.alphaS = as;
                L.alphaC = ac;
                L.cl = r.lift;
                L.cl.mean = L0;
                L.cl.s = Ls;
                L.cl.c = Lc;
                L.cm = r.moment;
                L.cdMean = D0;
                L.cdS = Ds;
                L.cdC = Dc;
                L.dclMean = r.dCL.mean;
                L.stalled = std::abs(a0) + std::hypot(as, ac) > stallAngle;
                detail->push_back(L);
            }
        } else {
            (void)stallAngle;
        }
    }
    const T qd = 0.5 * m.rho() * U * U;
    for (int i = 0; i < n; ++i) {
        Q.mean[i] *= qd;
        Q.sin[i] *= qd;
        Q.cos[i] *= qd;
    }
    return Q;
}
}  // namespace

ModalHarmonics modalForces(const AeroelasticModel& m, const ModalHarmonics& q, double k, double U,
                           double thetaR, const StripOptions& opt,
                           std::vector<StationLoads>* detail) {
    return modalForcesImpl<double>(m, q, k, U, thetaR, opt, detail);
}

template <class T>
ModalHarmonicsT<T> modalForces(const AeroelasticModel& m, const ModalHarmonicsT<T>& q, const T& k,
                               const T& U, const T& thetaR, const StripOptions& opt) {
    return modalForcesImpl<T>(m, q, k, U, thetaR, opt, nullptr);
}

template ModalHarmonicsT<double> modalForces<double>(const AeroelasticModel&,
                                                     const ModalHarmonicsT<double>&, const double&,
                                                     const double&, const double&,
                                                     const StripOptions&);
template ModalHarmonicsT<aero::AdScalarSmall>
modalForces<aero::AdScalarSmall>(const AeroelasticModel&,
                                 const ModalHarmonicsT<aero::AdScalarSmall>&,
                                 const aero::AdScalarSmall&, const aero::AdScalarSmall&,
                                 const aero::AdScalarSmall&, const StripOptions&);
template ModalHarmonicsT<aero::AdScalar>
modalForces<aero::AdScalar>(const AeroelasticModel&, const ModalHarmonicsT<aero::AdScalar>&,
                            const aero::AdScalar&, const aero::AdScalar&, const aero::AdScalar&,
                            const StripOptions&);

Eigen::MatrixXcd linearOperator(const AeroelasticModel& m, double k) {
    if (!(k >= 0) || !std::isfinite(k))
        throw InputError("k", InputError::str(k), "reduced frequency must be finite and >= 0");
    const int n = m.size();
    Eigen::MatrixXcd A(n, n);
    StripOptions opt;
    opt.stall = false;
    const double U = std::sqrt(2.0 / m.rho());  // ½ρU² = 1
    for (int j = 0; j < n; ++j) {
        ModalHarmonics q = ModalHarmonics::zero(n);
        q.cos[j] = 1;  // phasor X_j = 1
        const ModalHarmonics Q = modalForces(m, q, k, U, 0.0, opt);
        for (int i = 0; i < n; ++i) A(i, j) = std::complex<double>(Q.cos[i], -Q.sin[i]);
    }
    return A;
}

Eigen::VectorXd rootAngleForce(const AeroelasticModel& m, double thetaR) {
    StripOptions opt;
    opt.stall = false;
    const double U = std::sqrt(2.0 / m.rho());
    return modalForces(m, ModalHarmonics::zero(m.size()), 0.0, U, thetaR, opt).mean;
}

}  // namespace flutter::aeroelastic
