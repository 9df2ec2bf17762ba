#include "core/structure/StaticSolver.h"

#include "core/common/Error.h"
#include "core/numerics/NewtonStopRule.h"

#include <Eigen/Dense>
#include <cmath>

namespace flutter::structure {

Eigen::VectorXd tipLoadVector(const StructuralModel& m, const TipLoad& load) {
    requireFinite("tip force", load.force);
    requireFinite("tip moment", load.moment);
    Eigen::VectorXd Q(m.size());
    for (int i = 0; i < m.size(); ++i) {
        const double tip = m.modes.phi(i, 1.0);
        Q(i) = load.force * tip * m.modes.psi(i, 0.0) +
               load.moment / m.chord * tip * (m.modes.psi(i, 0.5) - m.modes.psi(i, -0.5));
    }
    return Q;
}

StaticResult solveStatic(const StructuralModel& m, const TipLoad& load, const StaticOptions& o,
                         const Eigen::VectorXd& guess) {
    if (o.maxIterations < 1)
        throw InputError("iteration limit", std::to_string(o.maxIterations), "must be at least 1");
    requirePositive("tolerance", o.tolerance);
    const int n = m.size(), t = m.torsionIndex;
    const double kc = m.cubicTorsion;
    const Eigen::VectorXd Q = tipLoadVector(m, load);
    StaticResult r;
    r.load = load;
    r.q = guess.size() == n ? guess : Eigen::VectorXd::Zero(n);
    const double qNorm = Q.norm();
    auto residual = [&](const Eigen::VectorXd& q) {
        Eigen::VectorXd R = m.K * q - Q;
        if (kc != 0 && t >= 0) R(t) += kc * q(t) * q(t) * q(t);
        return R;
    };
    if (qNorm == 0) {
        r.q.setZero();
        r.status.converged = true;
        r.status.stop(SolverReason::Converged, "zero load");
    } else {
        for (int it = 1; it <= o.maxIterations; ++it) {
            const Eigen::VectorXd R = residual(r.q);
            Eigen::MatrixXd J = m.K;
            if (kc != 0 && t >= 0) J(t, t) += 3 * kc * r.q(t) * r.q(t);
            Eigen::LDLT<Eigen::MatrixXd> ldlt(J);
            if (ldlt.info() != Eigen::Success || !(ldlt.isPositive())) {
                r.status.iterations = it;
                r.status.residualNorm = R.norm() / qNorm;
                r.status.stop(SolverReason::SingularJacobian, "singular or indefinite Jacobian");
                break;
            }
            const Eigen::VectorXd dq = ldlt.solve(-R);
            r.q += dq;
            const double res = residual(r.q).norm() / qNorm,
                         step = dq.norm() / std::max(r.q.norm(), 1e-300);
            if (numerics::NewtonStopRule::residualOrStepAtFloor(o.tolerance)
                    .shouldStop(r.status, it, res, step))
                break;
        }
        if (!r.status.converged && r.status.reason.empty())
            r.status.stop(SolverReason::MaxIterations, "iteration limit");
    }
    r.tipDeflection = tipDeflection(m, r.q);
    r.tipTwist = tipTwist(m, r.q, o.exactAngle);
    return r;
}

std::vector<StaticResult> loadSweep(const StructuralModel& m, const std::vector<TipLoad>& loads,
                                    const StaticOptions& o, const ProgressCallback& progress) {
    std::vector<StaticResult> out;
    Eigen::VectorXd guess;
    for (size_t k = 0; k < loads.size(); ++k) {
        if (progress && !progress(double(k) / loads.size(), "static load " + std::to_string(k + 1)))
            throw Cancelled();
        out.push_back(solveStatic(m, loads[k], o, guess));
        if (out.back().status.converged) guess = out.back().q;
    }
    if (progress) progress(1.0, "done");
    return out;
}

}  // namespace flutter::structure
