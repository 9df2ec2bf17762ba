#include "core/aeroelastic/FloquetStability.h"

#include "core/common/Error.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace flutter::aeroelastic {

FloquetResult floquetMultipliers(const AeroelasticTimeSystem& sys, const Eigen::VectorXd& x0,
                                 double period, int steps, const ProgressCallback& progress) {
    requirePositive("period", period);
    if (steps < 16) throw InputError("steps_per_period", std::to_string(steps), "must be >= 16");
    const int N = sys.size();
    const double dtau = period * sys.velocity() / sys.model().semiChord() / steps;
    auto flow = [&](Eigen::VectorXd x) {
        for (int i = 0; i < steps; ++i) sys.step(x, dtau);
        return x;
    };
    const double scale = std::max(1e-12, x0.cwiseAbs().maxCoeff());
    Eigen::MatrixXd Phi(N, N);
    for (int j = 0; j < N; ++j) {
        const double h = 1e-6 * std::max(std::abs(x0[j]), 1e-3 * scale);
        Eigen::VectorXd xp = x0, xm = x0;
        xp[j] += h;
        xm[j] -= h;
        Phi.col(j) = (flow(xp) - flow(xm)) / (2 * h);
        if (progress && !progress(double(j + 1) / N, "Floquet multipliers")) throw Cancelled();
    }
    const int Nr = N;
    FloquetResult r;
    if (!Phi.allFinite()) {
        r.status.stop(SolverReason::Diverged, "non-finite monodromy matrix");
        return r;
    }
    Eigen::EigenSolver<Eigen::MatrixXd> es(Phi, false);
    std::vector<std::complex<double>> mu(es.eigenvalues().data(), es.eigenvalues().data() + Nr);
    std::sort(mu.begin(), mu.end(), [](auto a, auto b) { return std::abs(a) > std::abs(b); });
    r.multipliers = Eigen::Map<Eigen::VectorXcd>(mu.data(), Nr);
    int triv = 0;
    for (int i = 1; i < Nr; ++i)
        if (std::abs(mu[i] - 1.0) < std::abs(mu[triv] - 1.0)) triv = i;
    r.trivial = std::abs(mu[triv] - 1.0);
    for (int i = 0; i < Nr; ++i)
        if (i != triv) r.largestNonTrivial = std::max(r.largestNonTrivial, std::abs(mu[i]));
    r.stable = r.largestNonTrivial < 1;
    r.status.converged = true;
    r.status.iterations = Nr;
    r.status.stop(SolverReason::Converged, "converged");
    return r;
}

}  // namespace flutter::aeroelastic
