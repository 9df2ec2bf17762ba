#include "core/numerics/NewtonSolver.h"

#include "core/common/Error.h"
#include "core/numerics/NewtonStopRule.h"

#include <Eigen/LU>

namespace flutter::numerics {

void NewtonOptions::validate() const {
    if (maxIterations < 1)
        throw InputError("max_iterations", std::to_string(maxIterations), "must be >= 1");
    requirePositive("residual_tolerance", residualTolerance);
    requirePositive("step_tolerance", stepTolerance);
    if (!(relaxation > 0 && relaxation <= 1))
        throw InputError("relaxation", InputError::str(relaxation), "must be in (0, 1]");
    if (!(minRelaxation > 0 && minRelaxation <= relaxation))
        throw InputError("min_relaxation", InputError::str(minRelaxation),
                         "must be in (0, relaxation]");
    if (!(maxStep > 0)) throw InputError("max_step", InputError::str(maxStep), "must be > 0");
}

SolverStatus newtonSolve(const ResidualFunction& R, const JacobianFunction& J, Eigen::VectorXd& x,
                         const NewtonOptions& o) {
    o.validate();
    const auto stopRule = NewtonStopRule::residualAndStep(o.residualTolerance, o.stepTolerance);
    SolverStatus st;
    Eigen::VectorXd r = R(x);
    if (!r.allFinite()) {
        st.stop(SolverReason::Diverged, "non-finite residual");
        return st;
    }
    for (int it = 1; it <= o.maxIterations; ++it) {
        st.iterations = it;
        const Eigen::MatrixXd Jx = J(x);
        Eigen::FullPivLU<Eigen::MatrixXd> lu(Jx);
        if (!Jx.allFinite() || lu.rank() < Jx.cols()) {
            st.residualNorm = r.lpNorm<Eigen::Infinity>();
            st.stop(SolverReason::SingularJacobian, "singular Jacobian");
            return st;
        }
        Eigen::VectorXd dx = lu.solve(r);
        const double big = dx.lpNorm<Eigen::Infinity>();
        if (big > o.maxStep) dx *= o.maxStep / big;
        double lam = o.relaxation;
        const double r0 = r.norm();
        Eigen::VectorXd xn, rn;
        bool ok = false;
        while (lam >= o.minRelaxation) {
            xn = x - lam * dx;
            rn = R(xn);
            if (rn.allFinite() && rn.norm() < r0 * (1 - 1e-4 * lam)) {
                ok = true;
                break;
            }
            if (rn.allFinite() && r0 <= o.residualTolerance) {  // already at the floor: accept
                ok = true;
                break;
            }
            lam *= 0.5;
        }
        if (!ok) {
            st.residualNorm = r.lpNorm<Eigen::Infinity>();
            st.stepNorm = (lam * dx).lpNorm<Eigen::Infinity>();
            st.stop(SolverReason::NoDescent, "no descent");
            return st;
        }
        x = xn;
        r = rn;
        st.stepNorm = (lam * dx).lpNorm<Eigen::Infinity>();
        st.residualNorm = r.lpNorm<Eigen::Infinity>();
        if (stopRule.converged(st.residualNorm, st.stepNorm)) {
            st.converged = true;
            st.stop(SolverReason::Converged, "converged");
            return st;
        }
    }
    st.stop(SolverReason::MaxIterations, "iteration limit");
    return st;
}

Eigen::MatrixXd centralDifferenceJacobian(const ResidualFunction& R, const Eigen::VectorXd& x,
                                          const Eigen::VectorXd& h) {
    const Eigen::VectorXd r0 = R(x);
    Eigen::MatrixXd Jm(r0.size(), x.size());
    for (int j = 0; j < x.size(); ++j) {
        Eigen::VectorXd xp = x, xm = x;
        xp[j] += h[j];
        xm[j] -= h[j];
        Jm.col(j) = (R(xp) - R(xm)) / (2 * h[j]);
    }
    return Jm;
}

}  // namespace flutter::numerics
