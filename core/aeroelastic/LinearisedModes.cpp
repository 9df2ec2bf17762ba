#include "core/aeroelastic/LinearisedModes.h"

#include "core/aeroelastic/FirstInstability.h"
#include "core/aeroelastic/SteadyLinearisation.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace flutter::aeroelastic {

void LinearisedModesOptions::validate() const {
    requirePositive("start velocity", startVelocity);
    requirePositive("velocity step", maxStep);
}

namespace {

LinearisedMode describe(const AeroelasticModel& m, const SteadyLinearisation& lin,
                        const SteadyLinearisation::Root& r) {
    LinearisedMode d;
    d.eigenvalue = r.s;
    d.converged = r.converged;
    const double w = std::abs(r.s);
    d.frequencyHz = w / (2 * units::kPi);
    d.dampingRatio = w > 0 ? -r.s.real() / w : 0;
    d.torsionShare = torsionShare(m, lin.mode(r.s));
    return d;
}

}  // namespace

LinearisedModesResult linearisedModes(const AeroelasticModel& m, double rootAngle,
                                      const std::vector<double>& velocities,
                                      const LinearisedModesOptions& o) {
    o.validate();
    LinearisedModesResult out;
    for (size_t i = 0; i < velocities.size(); ++i) {
        requirePositive("velocity " + std::to_string(i + 1), velocities[i]);
        if (i > 0 && !(velocities[i] > velocities[i - 1]))
            throw InputError("velocity " + std::to_string(i + 1),
                             InputError::str(velocities[i]) + " m/s", "velocities must increase");
    }
    if (velocities.empty()) {
        out.status.stop(SolverReason::Converged, "no velocities asked for");
        out.status.converged = true;
        return out;
    }
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(m.structure().K, m.structure().M);
    std::vector<std::complex<double>> roots;
    for (int i = 0; i < m.size(); ++i) roots.emplace_back(0, std::sqrt(es.eigenvalues()[i]));
    double U = std::min(o.startVelocity, velocities.front());
    Eigen::VectorXd guess;
    size_t next = 0;
    int steps = 0;
    while (next < velocities.size()) {
        const SteadyPoint st = solveSteady(m, U, rootAngle, guess);
        if (!st.status.converged) {
            out.status.stop(SolverReason::NoSolution, "the steady branch ends at " +
                                                          InputError::str(U) +
                                                          " m/s: " + st.status.reason);
            return out;
        }
        guess = st.q;
        const SteadyLinearisation lin(m, U, rootAngle, st.q);
        LinearisedModesPoint p;
        p.velocity = U;
        p.steady = st;
        for (auto& s : roots) {
            const auto r = lin.root(s);
            if (!r.converged) {
                out.status.stop(SolverReason::Partial,
                                "a structural root near " + InputError::str(std::abs(s)) +
                                    " rad/s was lost at " + InputError::str(U) + " m/s");
                return out;
            }
            s = r.s;
            p.modes.push_back(describe(m, lin, r));
        }
        ++steps;
        if (U == velocities[next]) {
            out.points.push_back(std::move(p));
            ++next;
        }
        if (next < velocities.size()) U = std::min(U + o.maxStep, velocities[next]);
    }
    out.status.converged = true;
    out.status.iterations = steps;
    out.status.stop(SolverReason::Converged,
                    "roots followed over " + std::to_string(steps) + " steady points");
    return out;
}

}  // namespace flutter::aeroelastic
