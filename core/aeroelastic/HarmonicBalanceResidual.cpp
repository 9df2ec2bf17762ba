#include "core/aeroelastic/HarmonicBalanceResidual.h"

#include "core/aeroelastic/MultiHarmonicResidual.h"

#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/numerics/NewtonSolver.h"

#include <cmath>
#include <limits>
#include <type_traits>

namespace flutter::aeroelastic {

HarmonicBalanceProblem::HarmonicBalanceProblem(const AeroelasticModel& m, AmplitudeParameter par,
                                               double amp, LcoLine line, double fixed, double uRef,
                                               const HbSettings& hb)
    : m_(&m), par_(par), amp_(0), line_(line), fixed_(fixed), uRef_(uRef), n_(m.size()), hb_(hb) {
    requirePositive("u_ref", uRef);
    hb.validate();
    if (!hb.isThesis()) aft_ = std::make_shared<AftEvaluator>(m, hb);
    if (par == AmplitudeParameter::TipTwist) {
        p_ = m.torsionIndex();
        if (p_ < 0)
            throw InputError("modes", std::to_string(m.size()),
                             "a tip-twist amplitude needs the torsion mode (modes >= 2)");
        shape_ = m.tipTwistShape()[p_];
    } else {
        p_ = 0;
        shape_ = m.tipDeflectionShape()[p_];
    }
    if (line == LcoLine::ConstantVelocity) requirePositive("velocity_mps", fixed);
    setAmplitude(amp);
}

void HarmonicBalanceProblem::setAmplitude(double a) {
    requireFinite("amplitude", a);
    if (a == 0) throw InputError("amplitude", "0", "the limit-cycle amplitude must be non-zero");
    amp_ = a;
}

Eigen::VectorXd HarmonicBalanceProblem::pack(const HarmonicState& s) const {
    const double c = m_->chord();
    Eigen::VectorXd x(unknowns());
    int j = 0;
    for (int i = 0; i < n_; ++i) x[j++] = s.q.mean[i] / c;
    for (int i = 0; i < n_; ++i)
        if (i != p_) x[j++] = s.q.sin[i] / c;
    for (int i = 0; i < n_; ++i)
        if (i != p_) x[j++] = s.q.cos[i] / c;
    for (int col = 0; col < 2 * (hb_.harmonics - 1); ++col)  // missing harmonics start at 0
        for (int i = 0; i < n_; ++i)
            x[j++] = col < s.higher.cols() && i < s.higher.rows() ? s.higher(i, col) / c : 0.0;
    x[j++] = s.k;
    x[j++] = line_ == LcoLine::ConstantRootAngle ? s.velocity * s.velocity / (uRef_ * uRef_)
                                                 : s.rootAngle;
    return x;
}

template <class T>
HarmonicStateT<T>
HarmonicBalanceProblem::unpack(const Eigen::Matrix<T, Eigen::Dynamic, 1>& x) const {
    using std::sqrt;
    const double c = m_->chord();
    HarmonicStateT<T> s;
    s.q = ModalHarmonicsT<T>::zero(n_);
    int j = 0;
    for (int i = 0; i < n_; ++i) s.q.mean[i] = c * x[j++];
    for (int i = 0; i < n_; ++i) s.q.sin[i] = i == p_ ? T(amp_ / shape_) : T(c * x[j++]);
    for (int i = 0; i < n_; ++i) s.q.cos[i] = i == p_ ? T(0.0) : T(c * x[j++]);
    s.higher.resize(n_, 2 * (hb_.harmonics - 1));
    for (int col = 0; col < s.higher.cols(); ++col)
        for (int i = 0; i < n_; ++i) s.higher(i, col) = c * x[j++];
    s.k = x[j++];
    const T last = x[j++];
    if (line_ == LcoLine::ConstantRootAngle) {
        s.rootAngle = fixed_;
        s.velocity = aero::valueOf(last) > 0 ? T(uRef_ * sqrt(last)) : T(0.0);
    } else {
        s.rootAngle = last;
        s.velocity = fixed_;
    }
    return s;
}

HarmonicState HarmonicBalanceProblem::unpack(const Eigen::VectorXd& x) const {
    return unpack<double>(x);
}

template <class T>
Eigen::Matrix<T, Eigen::Dynamic, 1>
HarmonicBalanceProblem::stateResidual(const HarmonicStateT<T>& s) const {
    if (aft_) {
        // The AFT residual is evaluated in double only (its Jacobian by differences).
        if constexpr (std::is_same_v<T, double>) return aft_->residual(s);
        return Eigen::Matrix<T, Eigen::Dynamic, 1>::Constant(
            unknowns(), T(std::numeric_limits<double>::quiet_NaN()));
    }
    const auto& S = m_->structure();
    const T U = s.velocity, w = s.k * U / m_->semiChord();
    const T w2 = w * w;
    const ModalHarmonicsT<T> Q = modalForces<T>(*m_, s.q, s.k, U, s.rootAngle);
    Eigen::Matrix<T, Eigen::Dynamic, 1> r(3 * n_);
    for (int i = 0; i < n_; ++i) {
        T ro = -Q.mean[i], rs = -Q.sin[i], rc = -Q.cos[i];
        for (int j = 0; j < n_; ++j) {
            ro += S.K(i, j) * s.q.mean[j];
            const T kd = S.K(i, j) - w2 * S.M(i, j);  // K − ω²M
            rs += kd * s.q.sin[j];
            rc += kd * s.q.cos[j];
        }
        r[i] = ro;
        r[n_ + i] = rs;
        r[2 * n_ + i] = rc;
    }
    const int t = m_->torsionIndex();
    if (m_->cubicTorsion() != 0 && t >= 0) {
        const double k3 = m_->cubicTorsion();
        const T o = s.q.mean[t], a = s.q.sin[t], b = s.q.cos[t];
        const T v2 = a * a + b * b;
        r[t] += k3 * (o * o + 1.5 * v2) * o;
        r[n_ + t] += k3 * (3 * o * o + 0.75 * v2) * a;
        r[2 * n_ + t] += k3 * (3 * o * o + 0.75 * v2) * b;
    }
    const T scale = 0.5 * m_->rho() * U * U * m_->chord() * m_->length();
    for (int i = 0; i < 3 * n_; ++i) r[i] /= scale;
    return r;
}

Eigen::VectorXd HarmonicBalanceProblem::stateResidual(const HarmonicState& s) const {
    return stateResidual<double>(s);
}

template <class T>
Eigen::Matrix<T, Eigen::Dynamic, 1>
HarmonicBalanceProblem::residual(const Eigen::Matrix<T, Eigen::Dynamic, 1>& x) const {
    const HarmonicStateT<T> s = unpack<T>(x);
    using aero::valueOf;
    if (!(valueOf(s.k) > 0) || !(valueOf(s.velocity) > 0) ||
        !(std::abs(valueOf(s.rootAngle)) < units::kPi / 2))
        return Eigen::Matrix<T, Eigen::Dynamic, 1>::Constant(
            unknowns(), T(std::numeric_limits<double>::quiet_NaN()));
    return stateResidual<T>(s);
}

Eigen::VectorXd HarmonicBalanceProblem::residual(const Eigen::VectorXd& x) const {
    return residual<double>(x);
}

namespace {
template <class AdScalar>
Eigen::MatrixXd autoDiffJacobian(const HarmonicBalanceProblem& pb, const Eigen::VectorXd& x) {
    const int N = int(x.size());
    const int slots = int(AdScalar::DerType::RowsAtCompileTime);
    Eigen::Matrix<AdScalar, Eigen::Dynamic, 1> xa(N);
    for (int j = 0; j < N; ++j) xa[j] = AdScalar(x[j], slots, j);  // seed: ∂x_j/∂x = e_j
    const Eigen::Matrix<AdScalar, Eigen::Dynamic, 1> r = pb.residual<AdScalar>(xa);
    Eigen::MatrixXd J(r.size(), N);
    for (int i = 0; i < r.size(); ++i) {
        if (!std::isfinite(r[i].value()))
            J.row(i).setConstant(std::numeric_limits<double>::quiet_NaN());
        else
            J.row(i) = r[i].derivatives().head(N).transpose();
    }
    return J;
}
}  // namespace

Eigen::MatrixXd HarmonicBalanceProblem::jacobian(const Eigen::VectorXd& x,
                                                 numerics::JacobianMethod method) const {
    if (aft_) {
        // AFT: forward differences for Newton (measured faster than central ones at the same
        // iteration count, docs/validation-aeroelastic.md), central ones when asked.
        return method == numerics::JacobianMethod::CentralDifference ? centralDifferenceJacobian(x)
                                                                     : forwardDifferenceJacobian(x);
    }
    switch (method) {
    case numerics::JacobianMethod::AutoDiff:
        if (x.size() <= aero::kSmallAdDerivatives)
            return autoDiffJacobian<aero::AdScalarSmall>(*this, x);
        if (x.size() <= aero::kMaxAdDerivatives) return autoDiffJacobian<aero::AdScalar>(*this, x);
        break;  // more unknowns than AD slots (not reachable with ≤ 5 modes): differences
    case numerics::JacobianMethod::CentralDifference: break;
    }
    return centralDifferenceJacobian(x);
}

Eigen::MatrixXd HarmonicBalanceProblem::centralDifferenceJacobian(const Eigen::VectorXd& x) const {
    // Central differences (truncation O(h²), round-off O(ε/h)): h = 1e-6 (1 + |x_j|) in the
    // scaled unknowns balances them near 1e-10 relative. The stall term's kinks (break phases
    // entering or leaving the cycle) make the Jacobian only piecewise smooth; the Newton
    // iteration's backtracking copes with that.
    Eigen::VectorXd h(x.size());
    for (int j = 0; j < x.size(); ++j) h[j] = 1e-6 * (1 + std::abs(x[j]));
    return numerics::centralDifferenceJacobian(
        [this](const Eigen::VectorXd& z) { return residual(z); }, x, h);
}

Eigen::MatrixXd HarmonicBalanceProblem::forwardDifferenceJacobian(const Eigen::VectorXd& x) const {
    // Forward differences: truncation O(h), round-off O(ε/h); h = 1e-7 (1 + |x_j|) in the scaled
    // unknowns gives about 1e-7 relative, ample for Newton's quadratic phase down to the 1e-10
    // residual tolerance (the step, not the Jacobian, sets the final accuracy).
    const Eigen::VectorXd r0 = residual(x);
    Eigen::MatrixXd J(r0.size(), x.size());
    Eigen::VectorXd z = x;
    for (int j = 0; j < x.size(); ++j) {
        const double h = 1e-7 * (1 + std::abs(x[j]));
        z[j] = x[j] + h;
        J.col(j) = (residual(z) - r0) / h;
        z[j] = x[j];
    }
    return J;
}

#define FLUTTER_INSTANTIATE_HB(T)                                                                  \
    template HarmonicStateT<T> HarmonicBalanceProblem::unpack<T>(                                  \
        const Eigen::Matrix<T, Eigen::Dynamic, 1>&) const;                                         \
    template Eigen::Matrix<T, Eigen::Dynamic, 1> HarmonicBalanceProblem::stateResidual<T>(         \
        const HarmonicStateT<T>&) const;                                                           \
    template Eigen::Matrix<T, Eigen::Dynamic, 1> HarmonicBalanceProblem::residual<T>(              \
        const Eigen::Matrix<T, Eigen::Dynamic, 1>&) const;
FLUTTER_INSTANTIATE_HB(double)
FLUTTER_INSTANTIATE_HB(aero::AdScalar)
FLUTTER_INSTANTIATE_HB(aero::AdScalarSmall)
#undef FLUTTER_INSTANTIATE_HB

}  // namespace flutter::aeroelastic
