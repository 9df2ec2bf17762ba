#include "core/aeroelastic/SteadyStability.h"

#include "core/common/Units.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace flutter::aeroelastic {

Eigen::MatrixXd linearisedJacobian(const AeroelasticTimeSystem& sys, const Eigen::VectorXd& x0) {
    const int N = sys.size();
    Eigen::MatrixXd J(N, N);
    for (int j = 0; j < N; ++j) {
        const double h = 1e-7 * std::max(1.0, std::abs(x0[j]));
        Eigen::VectorXd xp = x0, xm = x0;
        xp[j] += h;
        xm[j] -= h;
        J.col(j) = (sys.derivative(xp) - sys.derivative(xm)) / (2 * h);
    }
    return J;
}

SteadyStabilityPoint steadyStability(const AeroelasticModel& m, double U, double th,
                                     const Eigen::VectorXd& guess) {
    SteadyStabilityPoint p;
    p.velocity = U;
    p.rootAngle = th;
    p.steady = solveSteady(m, U, th, guess);
    if (!p.steady.status.converged) return p;
    const AeroelasticTimeSystem sys(m, U, th);
    const int N = sys.size();
    Eigen::EigenSolver<Eigen::MatrixXd> es(linearisedJacobian(sys, sys.steadyState(p.steady.q)),
                                           true);
    double best = -1e300, freq = 0;
    int bi = -1;
    for (int i = 0; i < N; ++i) {
        const auto s = es.eigenvalues()[i];
        if (s.imag() < 0) continue;
        if (s.real() > best) {
            best = s.real();
            freq = std::abs(s.imag());
            bi = i;
        }
    }
    if (bi >= 0) p.mode = es.eigenvectors().col(bi).head(m.size());
    const double scale = U / m.semiChord();
    p.eigenvalues = es.eigenvalues() * scale;
    p.growthRate = best * scale;
    p.frequencyHz = units::radPerSToHz(freq * scale);
    p.stable = best < 0;
    return p;
}

SteadyOnset steadyInstabilityOnset(const AeroelasticModel& m, double th,
                                   const std::vector<double>& vs, bool stopAtOnset,
                                   const Eigen::VectorXd& guess0) {
    SteadyOnset o;
    Eigen::VectorXd guess = guess0;
    for (double U : vs) {
        o.points.push_back(steadyStability(m, U, th, guess));
        const auto& p = o.points.back();
        if (p.steady.status.converged) guess = p.steady.q;
        if (!o.found && o.points.size() >= 2) {
            const auto& a = o.points[o.points.size() - 2];
            if (a.steady.status.converged && p.steady.status.converged && a.stable && !p.stable) {
                const double t = -a.growthRate / (p.growthRate - a.growthRate);
                o.found = true;
                o.velocity = a.velocity + t * (p.velocity - a.velocity);
                o.frequencyHz = p.frequencyHz;
                o.mode = p.mode;
                if (stopAtOnset) break;
            }
        }
    }
    return o;
}

}  // namespace flutter::aeroelastic
