#include "core/numerics/LevenbergMarquardt.h"

#include "core/common/Error.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>

namespace flutter {
namespace {

Eigen::VectorXd project(const LmProblem& p, Eigen::VectorXd x) {
    return x.cwiseMax(p.lower).cwiseMin(p.upper);
}

Eigen::MatrixXd jacobian(const LmProblem& p, const Eigen::VectorXd& x, const Eigen::VectorXd& r,
                         double rel) {
    Eigen::MatrixXd J(r.size(), x.size());
    for (Eigen::Index i = 0; i < x.size(); ++i) {
        double h = rel * std::max(1.0, std::abs(x[i]));
        if (x[i] + h > p.upper[i]) h = -h;
        Eigen::VectorXd xp = x;
        xp[i] += h;
        J.col(i) = (p.residuals(xp) - r) / h;
    }
    return J;
}

struct Run {
    Eigen::VectorXd x;
    double cost;
    SolverStatus status;
};

Run solveFrom(const LmProblem& p, Eigen::VectorXd x, const LmOptions& o) {
    Run run;
    x = project(p, x);
    Eigen::VectorXd r = p.residuals(x);
    double cost = 0.5 * r.squaredNorm();
    double mu = 1e-3;
    SolverStatus st;
    st.stop(SolverReason::MaxIterations, "iteration limit");
    for (int it = 0; it < o.maxIterations; ++it) {
        st.iterations = it + 1;
        const Eigen::MatrixXd J = jacobian(p, x, r, o.fdStep);
        const Eigen::MatrixXd A = J.transpose() * J;
        const Eigen::VectorXd g = J.transpose() * r;
        Eigen::VectorXd d = A.diagonal().cwiseMax(1e-12 * std::max(1.0, A.diagonal().maxCoeff()));
        bool accepted = false;
        for (int tries = 0; tries < 12 && !accepted; ++tries) {
            Eigen::MatrixXd Am = A;
            Am.diagonal() += mu * d;
            const Eigen::VectorXd step = Am.ldlt().solve(-g);
            const Eigen::VectorXd xn = project(p, x + step);
            const Eigen::VectorXd rn = p.residuals(xn);
            const double cn = 0.5 * rn.squaredNorm();
            if (std::isfinite(cn) && cn < cost) {
                const double rel = (cost - cn) / std::max(cost, 1e-300);
                st.stepNorm = (xn - x).norm() / (1 + x.norm());
                x = xn;
                r = rn;
                cost = cn;
                mu = std::max(mu / 3, 1e-12);
                accepted = true;
                if (rel < o.costTolerance || st.stepNorm < o.stepTolerance) {
                    st.converged = true;
                    st.stop(SolverReason::Converged, "converged");
                }
            } else {
                mu *= 4;
            }
        }
        if (!accepted) {
            // No decrease along any damped step: a (bounded) local minimum to the FD accuracy.
            st.converged = true;
            st.stop(SolverReason::Converged, "converged (no further decrease)");
        }
        if (st.converged) break;
    }
    st.residualNorm = r.norm();
    run.x = x;
    run.cost = cost;
    run.status = st;
    return run;
}
}  // namespace

LmResult levenbergMarquardt(const LmProblem& p, const Eigen::VectorXd& x0, const LmOptions& o) {
    const Eigen::Index n = x0.size();
    if (p.lower.size() != n || p.upper.size() != n)
        throw InputError(
            "bounds", std::to_string(p.lower.size()) + "/" + std::to_string(p.upper.size()),
            "need as many lower and upper bounds as parameters (" + std::to_string(n) + ")");
    for (Eigen::Index i = 0; i < n; ++i)
        if (!(p.lower[i] <= p.upper[i]))
            throw InputError("bounds[" + std::to_string(i) + "]", "", "lower must be <= upper");
    if (o.starts < 1) throw InputError("starts", std::to_string(o.starts), "must be >= 1");
    LmResult res;
    const Eigen::VectorXd r0 = p.residuals(project(p, x0));
    res.residualCount = int(r0.size());
    if (r0.size() < n)
        throw InputError("residuals", std::to_string(r0.size()), "fewer residuals than parameters");
    res.initialRms = r0.norm() / std::sqrt(double(r0.size()));
    std::mt19937 rng(o.seed);
    Run best;
    best.cost = std::numeric_limits<double>::infinity();
    for (int s = 0; s < o.starts; ++s) {
        if (o.progress && !o.progress(double(s) / o.starts, "start " + std::to_string(s + 1)))
            throw Cancelled();
        Eigen::VectorXd xs = x0;
        if (s > 0)
            for (Eigen::Index i = 0; i < n; ++i)
                if (std::isfinite(p.lower[i]) && std::isfinite(p.upper[i]))
                    xs[i] = std::uniform_real_distribution<double>(p.lower[i], p.upper[i])(rng);
        Run run = solveFrom(p, xs, o);
        if (run.cost < best.cost) {
            best = run;
            res.bestStart = s;
        }
    }
    res.x = best.x;
    res.status = best.status;
    const Eigen::VectorXd r = p.residuals(res.x);
    res.rms = r.norm() / std::sqrt(double(r.size()));
    // Standard errors over the free parameters.
    const Eigen::MatrixXd J = jacobian(p, res.x, r, o.fdStep);
    std::vector<Eigen::Index> freeIdx;
    res.atBound.assign(std::size_t(n), false);
    for (Eigen::Index i = 0; i < n; ++i) {
        const double tol = 1e-9 * std::max(1.0, std::abs(res.x[i]));
        res.atBound[std::size_t(i)] = res.x[i] - p.lower[i] < tol || p.upper[i] - res.x[i] < tol;
        if (!res.atBound[std::size_t(i)]) freeIdx.push_back(i);
    }
    res.standardErrors = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
    const Eigen::Index nf = Eigen::Index(freeIdx.size());
    if (nf > 0 && r.size() > nf) {
        Eigen::MatrixXd Jf(r.size(), nf);
        for (Eigen::Index j = 0; j < nf; ++j) Jf.col(j) = J.col(freeIdx[std::size_t(j)]);
        const double s2 = r.squaredNorm() / double(r.size() - nf);
        const Eigen::MatrixXd cov =
            s2 * (Jf.transpose() * Jf).completeOrthogonalDecomposition().pseudoInverse();
        for (Eigen::Index j = 0; j < nf; ++j)
            res.standardErrors[freeIdx[std::size_t(j)]] = std::sqrt(std::max(0.0, cov(j, j)));
    }
    if (o.progress) o.progress(1.0, "done");
    return res;
}

}  // namespace flutter
