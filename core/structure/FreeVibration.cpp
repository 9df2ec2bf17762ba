#include "core/structure/FreeVibration.h"

#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/numerics/NewtonStopRule.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>

namespace flutter::structure {

VibrationModes freeVibration(const StructuralModel& m) {
    VibrationModes v;
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(m.K, m.M);
    if (es.info() != Eigen::Success) {
        v.status.stop(SolverReason::SingularJacobian, "mass matrix not positive definite");
        return v;
    }
    v.omega2 = es.eigenvalues();
    v.shapes = es.eigenvectors();
    for (int k = 0; k < v.shapes.cols(); ++k) {
        Eigen::Index imax;
        v.shapes.col(k).cwiseAbs().maxCoeff(&imax);
        if (v.shapes(imax, k) < 0) v.shapes.col(k) *= -1;
    }
    v.frequenciesHz =
        v.omega2.array().max(0.0).sqrt().unaryExpr([](double w) { return units::radPerSToHz(w); });
    const bool positive = v.omega2.minCoeff() > 0;
    v.status.converged = positive;
    v.status.iterations = 1;
    v.status.residualNorm =
        (m.K * v.shapes - m.M * v.shapes * v.omega2.asDiagonal()).norm() / m.K.norm();
    v.status.stop(positive ? SolverReason::Converged : SolverReason::WrongBranch,
                  positive ? "converged" : "stiffness matrix not positive definite");
    return v;
}

NonlinearMode amplitudeDependentMode(const StructuralModel& m, int fixed, double amplitude,
                                     const NonlinearModeOptions& o) {
    const int n = m.size(), t = m.torsionIndex;
    if (fixed < 0 || fixed >= n)
        throw InputError("fixed mode", std::to_string(fixed),
                         "must lie in 0.." + std::to_string(n - 1));
    requireFinite("amplitude", amplitude);
    if (amplitude == 0)
        throw InputError("amplitude", "0", "must be non-zero (it sets the mode's level)");
    if (o.maxIterations < 1)
        throw InputError("iteration limit", std::to_string(o.maxIterations), "must be at least 1");
    const double kc = t >= 0 ? 0.75 * m.cubicTorsion : 0.0;  // first harmonic of q³: (3/4) A³
    NonlinearMode r;
    r.q = o.qGuess.size() == n ? o.qGuess : Eigen::VectorXd::Unit(n, fixed) * amplitude;
    r.q(fixed) = amplitude;
    double w2 =
        o.omega2Guess > 0 ? o.omega2Guess : m.K(fixed, fixed) / m.M(fixed, fixed);  // (2-26)
    auto residual = [&](const Eigen::VectorXd& q, double om2) {
        Eigen::VectorXd R = (m.K - om2 * m.M) * q;
        if (kc != 0) R(t) += kc * q(t) * q(t) * q(t);
        return R;
    };
    const double scale = (m.K * r.q).norm();
    for (int it = 1; it <= o.maxIterations; ++it) {
        const Eigen::VectorXd R = residual(r.q, w2);
        Eigen::MatrixXd J = m.K - w2 * m.M;
        if (kc != 0) J(t, t) += 3 * kc * r.q(t) * r.q(t);
        J.col(fixed) = -m.M * r.q;  // the fixed amplitude's column is replaced by ∂R/∂ω²
        Eigen::FullPivLU<Eigen::MatrixXd> lu(J);
        if (!lu.isInvertible()) {
            r.status.iterations = it;
            r.status.residualNorm = R.norm() / scale;
            r.status.stop(SolverReason::SingularJacobian, "singular Jacobian");
            break;
        }
        const Eigen::VectorXd dx = lu.solve(-R);
        const double dw2 = dx(fixed);
        Eigen::VectorXd dq = dx;
        dq(fixed) = 0;
        r.q += dq;
        w2 += dw2;
        const double res = residual(r.q, w2).norm() / scale;
        const double step = std::sqrt(dq.squaredNorm() / r.q.squaredNorm() + dw2 * dw2 / (w2 * w2));
        if (numerics::NewtonStopRule::residualOrStepAtFloor(o.tolerance)
                .shouldStop(r.status, it, res, step))
            break;
    }
    if (!r.status.converged && r.status.reason.empty())
        r.status.stop(SolverReason::MaxIterations, "iteration limit");
    r.omega2 = w2;
    r.frequencyHz = w2 > 0 ? units::radPerSToHz(std::sqrt(w2)) : 0.0;
    if (w2 <= 0 && r.status.converged) {
        r.status.converged = false;
        r.status.stop(SolverReason::WrongBranch, "converged to a non-positive omega^2");
    }
    return r;
}

}  // namespace flutter::structure
