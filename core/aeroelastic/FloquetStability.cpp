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
    // With λ_M = 0 the moment lag is a pure integrator: y = C_Mγ − α_M (a0M α + σ_M θ') is
    // conserved per station (a multiplier exactly 1 each, neutral, not a motion). The
    // monodromy is taken on the other states at fixed y: each perturbation moves C_Mγ with
    // α and θ' so that y stays put, and the C_Mγ rows are dropped.
    const AeroelasticModel& m = sys.model();
    const auto& on = m.onera();
    const int n = m.size(), ns = int(m.stations().size());
    const bool integrator = on.moment.lambda == 0;
    std::vector<int> keep;
    for (int j = 0; j < N; ++j) {
        const bool cmGamma = j >= 2 * n && (j - 2 * n) % aero::kOneraStates == aero::kCmGamma;
        if (!(integrator && cmGamma)) keep.push_back(j);
    }
    const double b = m.semiChord(), f = m.angleFactor();
    auto holdInvariant = [&](Eigen::VectorXd& x, const Eigen::VectorXd& ref) {
        if (!integrator) return;
        const Eigen::VectorXd dq = x.head(n) - ref.head(n),
                              dv = x.segment(n, n) - ref.segment(n, n);
        for (int s = 0; s < ns; ++s) {
            const auto& st = m.stations()[s];
            const double dThetaDot = f * st.pitch.dot(dv);
            const double dAlpha = f * st.pitch.dot(dq) - f * st.heave.dot(dv) / b;
            x[2 * n + aero::kOneraStates * s + aero::kCmGamma] +=
                on.moment.alpha * (m.curves().moment.a0() * dAlpha + on.moment.sigma * dThetaDot);
        }
    };
    const double scale = std::max(1e-12, x0.cwiseAbs().maxCoeff());
    const int K = int(keep.size());
    Eigen::MatrixXd Phi(K, K);
    for (int jj = 0; jj < K; ++jj) {
        const int j = keep[jj];
        const double h = 1e-6 * std::max(std::abs(x0[j]), 1e-3 * scale);
        Eigen::VectorXd xp = x0, xm = x0;
        xp[j] += h;
        xm[j] -= h;
        holdInvariant(xp, x0);
        holdInvariant(xm, x0);
        const Eigen::VectorXd d = (flow(xp) - flow(xm)) / (2 * h);
        for (int ii = 0; ii < K; ++ii) Phi(ii, jj) = d[keep[ii]];
        if (progress && !progress(double(jj + 1) / K, "Floquet multipliers")) throw Cancelled();
    }
    const int Nr = K;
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
