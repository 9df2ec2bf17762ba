#include "core/aeroelastic/SteadyDeflection.h"

#include "core/aeroelastic/StripAerodynamics.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <Eigen/LU>
#include <cmath>

namespace flutter::aeroelastic {

void requireFlightCondition(double U, double thetaR) {
    requirePositive("velocity_mps", U);
    requireFinite("root_angle", thetaR);
    if (std::abs(thetaR) >= units::kPi / 2)
        throw InputError("root_angle_deg", InputError::str(units::radToDeg(thetaR)),
                         "|root angle| must be < 90 deg");
}

namespace {
double scale(const AeroelasticModel& m, double U) {
    return 0.5 * m.rho() * U * U * m.chord() * m.length();
}

Eigen::VectorXd structuralMean(const AeroelasticModel& m, const Eigen::VectorXd& q, bool cubic) {
    Eigen::VectorXd f = m.structure().K * q;
    const int t = m.torsionIndex();
    if (cubic && m.cubicTorsion() != 0 && t >= 0) f[t] += m.cubicTorsion() * q[t] * q[t] * q[t];
    return f;
}
}  // namespace

Eigen::VectorXd steadyResidual(const AeroelasticModel& m, const Eigen::VectorXd& q, double U,
                               double thetaR, bool cubic) {
    ModalHarmonics h = ModalHarmonics::zero(m.size());
    h.mean = q;
    const ModalHarmonics Q = modalForces(m, h, 0.0, U, thetaR);
    return (structuralMean(m, q, cubic) - Q.mean) / scale(m, U);
}

Eigen::MatrixXd steadyJacobian(const AeroelasticModel& m, const Eigen::VectorXd& q, double U,
                               double thetaR, bool cubic) {
    const int n = m.size();
    Eigen::MatrixXd J = m.structure().K;
    const int t = m.torsionIndex();
    if (cubic && m.cubicTorsion() != 0 && t >= 0) J(t, t) += 3 * m.cubicTorsion() * q[t] * q[t];
    const auto& cs = m.curves();
    const auto& on = m.onera();
    const double f = m.angleFactor(), c = m.chord(), cosR = std::cos(thetaR),
                 sinR = std::sin(thetaR);
    const double ar = cs.drag.aspectRatio;
    const bool drag = m.config().drag && sinR != 0;
    const double aM = on.moment.lambda == 0 ? on.moment.alpha : 1.0;
    Eigen::MatrixXd dQ = Eigen::MatrixXd::Zero(n, n);
    for (const StripStation& st : m.stations()) {
        const double a = f * (thetaR + st.pitch.dot(q));
        const double F = st.liftFactor;
        const double clp = F * cs.lift.derivative(a);
        const double cmp = aM * cs.moment.a0() - cs.moment.stallDeviationDerivative(a);
        double cdp = 0;
        if (drag) {
            const double h = 1e-7 * std::max(1.0, std::abs(a));  // profile drag: polynomial in |α|
            cdp = (cs.drag.profile(a + h) - cs.drag.profile(a - h)) / (2 * h);
            if (ar > 0) cdp += 2 * cs.lift.value(a) * cs.lift.derivative(a) / (units::kPi * ar);
        }
        const double zlift = cosR * clp + (drag ? sinR * cdp : 0.0);
        dQ +=
            st.weight * f * (c * zlift * st.heave + c * c * cmp * st.pitch) * st.pitch.transpose();
    }
    J -= 0.5 * m.rho() * U * U * dQ;
    return J / scale(m, U);
}

SteadyPoint solveSteady(const AeroelasticModel& m, double U, double thetaR,
                        const Eigen::VectorXd& guess, const SteadyOptions& opt) {
    requireFlightCondition(U, thetaR);
    const int n = m.size();
    Eigen::VectorXd q = guess.size() == n ? guess : Eigen::VectorXd::Zero(n);
    const bool cubic = opt.cubicStiffening;
    numerics::NewtonOptions no = opt.newton;
    // Unknowns in metres; limit a step to a tenth of the chord (a twist of ~0.1 rad per step).
    if (!std::isfinite(no.maxStep)) no.maxStep = 0.1 * m.chord();
    SteadyPoint p;
    p.velocity = U;
    p.rootAngle = thetaR;
    p.status = numerics::newtonSolve(
        [&](const Eigen::VectorXd& x) { return steadyResidual(m, x, U, thetaR, cubic); },
        [&](const Eigen::VectorXd& x) { return steadyJacobian(m, x, U, thetaR, cubic); }, q, no);
    p.q = q;
    p.tipDeflection = m.tipDeflection(q);
    p.tipTwist = m.tipTwist(q);
    std::vector<StationLoads> d;
    ModalHarmonics h = ModalHarmonics::zero(n);
    h.mean = q;
    modalForces(m, h, 0.0, U, thetaR, {}, &d);
    double stalled = 0;
    for (size_t i = 0; i < d.size(); ++i) {
        if (!d[i].stalled) continue;
        stalled += m.stations()[i].weight / m.length();
        if (p.stallStartXi < 0 || d[i].xi < p.stallStartXi) p.stallStartXi = d[i].xi;
    }
    p.stalledFraction = stalled;
    return p;
}

namespace {
template <class Solve>
std::vector<SteadyPoint> continueLine(const std::vector<double>& params,
                                      const ProgressCallback& progress, Solve solve) {
    std::vector<SteadyPoint> out;
    Eigen::VectorXd guess;
    for (size_t i = 0; i < params.size(); ++i) {
        if (out.size() >= 2 && out[out.size() - 1].status.converged &&
            out[out.size() - 2].status.converged) {
            const auto& a = out[out.size() - 2];
            const auto& b = out.back();
            const double pa = params[i - 2], pb = params[i - 1];
            guess = b.q + (b.q - a.q) * ((params[i] - pb) / (pb - pa));
        }
        SteadyPoint p = solve(params[i], guess);
        if (!p.status.converged && out.size() && out.back().status.converged)
            p = solve(params[i], out.back().q);
        if (p.status.converged) guess = p.q;
        out.push_back(p);
        if (progress && !progress(double(i + 1) / params.size(), "steady deflection"))
            throw Cancelled();
    }
    return out;
}
}  // namespace

std::vector<SteadyPoint> steadyOverRootAngle(const AeroelasticModel& m, double U,
                                             const std::vector<double>& angles,
                                             const SteadyOptions& opt,
                                             const ProgressCallback& progress) {
    return continueLine(angles, progress, [&](double a, const Eigen::VectorXd& g) {
        return solveSteady(m, U, a, g, opt);
    });
}

std::vector<SteadyPoint> steadyOverVelocity(const AeroelasticModel& m, double thetaR,
                                            const std::vector<double>& vs, const SteadyOptions& opt,
                                            const ProgressCallback& progress) {
    return continueLine(vs, progress, [&](double U, const Eigen::VectorXd& g) {
        return solveSteady(m, U, thetaR, g, opt);
    });
}

Eigen::VectorXd linearStaticSolution(const AeroelasticModel& m, double U, double thetaR) {
    const double qd = 0.5 * m.rho() * U * U;
    const Eigen::MatrixXd A0 = linearOperator(m, 0.0).real();
    return (m.structure().K - qd * A0).partialPivLu().solve(qd * rootAngleForce(m, thetaR));
}

}  // namespace flutter::aeroelastic
