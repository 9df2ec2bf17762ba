#include "core/aeroelastic/TimeMarching.h"

#include "core/aeroelastic/StripAerodynamics.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace flutter::aeroelastic {

AeroelasticTimeSystem::AeroelasticTimeSystem(const AeroelasticModel& m, double U, double thetaR,
                                             aero::StallCoefficients mode)
    : model_(&m), U_(U), thetaR_(thetaR), n_(m.size()), mode_(mode),
      frozen_(m.stations().size(), 0.0) {
    requirePositive("velocity_mps", U);
    if (!(std::abs(thetaR) < units::kPi / 2))
        throw InputError("root_angle", InputError::str(thetaR), "|root angle| must be < 90 deg");
    const double b = m.semiChord(), c = m.chord(), f = m.angleFactor(), qd = 0.5 * m.rho() * U * U;
    const auto& on = m.onera();
    massTau_ = (U / b) * (U / b) * m.structure().M;
    for (const StripStation& st : m.stations()) {
        const Eigen::VectorXd aL = f * (on.lift.kv * st.pitch - on.lift.s * st.heave / b);
        const Eigen::VectorXd aM = f * (on.moment.kv * st.pitch - on.moment.s * st.heave / b);
        massTau_ -= qd * st.weight *
                    (c * std::cos(thetaR) * st.liftFactor * st.heave * aL.transpose() +
                     c * c * st.pitch * aM.transpose());
    }
    massInverse_ = massTau_.inverse();
    int k = 0;
    for (int i = 0; i < aero::kOneraStates; ++i) {
        const bool algebraic = (i == aero::kClGamma && on.lift.lambda == 0) ||
                               (i == aero::kCmGamma && on.moment.lambda == 0);
        slot_[i] = algebraic ? -1 : k++;
    }
    perStation_ = k;
}

AeroelasticTimeSystem::StationMotion AeroelasticTimeSystem::motion(const Eigen::VectorXd& x, int s,
                                                                   double gustAlpha) const {
    const AeroelasticModel& m = *model_;
    const StripStation& st = m.stations()[s];
    const double f = m.angleFactor(), b = m.semiChord();
    const auto q = x.head(n_), qd1 = x.segment(n_, n_);
    StationMotion k;
    k.thetaDot = f * st.pitch.dot(qd1);
    k.alpha = f * (thetaR_ + st.pitch.dot(q)) - f * st.heave.dot(qd1) / b + gustAlpha;
    return k;
}

aero::OneraState AeroelasticTimeSystem::fullState(const Eigen::VectorXd& x, int s,
                                                  const StationMotion& k) const {
    const AeroelasticModel& m = *model_;
    const auto& on = m.onera();
    const int o = 2 * n_ + perStation_ * s;
    aero::OneraState xs;
    for (int i = 0; i < aero::kOneraStates; ++i) xs[i] = slot_[i] >= 0 ? x[o + slot_[i]] : 0.0;
    if (slot_[aero::kClGamma] < 0)
        xs[aero::kClGamma] = on.lift.alpha * (m.curves().lift.a0() * k.alpha +
                                              on.sigmaLift(m.curves().lift.a0()) * k.thetaDot);
    if (slot_[aero::kCmGamma] < 0)
        xs[aero::kCmGamma] =
            on.moment.alpha * (m.curves().moment.a0() * k.alpha + on.moment.sigma * k.thetaDot);
    return xs;
}

aero::OneraState AeroelasticTimeSystem::oneraState(const Eigen::VectorXd& x, int s) const {
    return fullState(x, s, motion(x, s));
}

void AeroelasticTimeSystem::pack(Eigen::VectorXd& x, int s, const aero::OneraState& full) const {
    const int o = 2 * n_ + perStation_ * s;
    for (int i = 0; i < aero::kOneraStates; ++i)
        if (slot_[i] >= 0) x[o + slot_[i]] = full[i];
}

Eigen::VectorXd AeroelasticTimeSystem::derivative(const Eigen::VectorXd& x,
                                                  const GustAngle& gust) const {
    const AeroelasticModel& m = *model_;
    const double b = m.semiChord(), c = m.chord(), f = m.angleFactor(),
                 qd = 0.5 * m.rho() * U_ * U_;
    const double cosR = std::cos(thetaR_), sinR = std::sin(thetaR_);
    const bool drag = m.config().drag && sinR != 0;
    const auto& cs = m.curves();
    const auto& on = m.onera();
    const Eigen::VectorXd q = x.head(n_);
    Eigen::VectorXd rhs = -m.structure().K * q;
    const int t = m.torsionIndex();
    if (m.cubicTorsion() != 0 && t >= 0) rhs[t] -= m.cubicTorsion() * q[t] * q[t] * q[t];
    const auto& S = m.stations();
    aero::OneraStationModel om{&m.curves(), &m.onera(), m.reynolds(U_), true, mode_, 0.0};
    std::vector<StationMotion> kin(S.size());
    std::vector<aero::OneraState> xs(S.size());
    for (size_t s = 0; s < S.size(); ++s) {
        const StripStation& st = S[s];
        kin[s] = motion(x, int(s), gust.alpha);
        xs[s] = fullState(x, int(s), kin[s]);
        const double thetaDot = kin[s].thetaDot;
        const double cl =
            st.liftFactor * (on.lift.s * thetaDot + xs[s][aero::kClGamma] + xs[s][aero::kCl2]);
        const double cm = on.moment.s * thetaDot + xs[s][aero::kCmGamma] + xs[s][aero::kCm2];
        // The static polar at the instantaneous angle (no lag, 2-D static lift).
        const double cd = drag ? cs.drag.total(kin[s].alpha, cs.lift.value(kin[s].alpha)) : 0.0;
        rhs += qd * st.weight * (c * (cosR * cl + sinR * cd) * st.heave + c * c * cm * st.pitch);
    }
    const Eigen::VectorXd qdd = massInverse_ * rhs;
    Eigen::VectorXd dx(x.size());
    dx.head(n_) = x.segment(n_, n_);
    dx.segment(n_, n_) = qdd;
    for (size_t s = 0; s < S.size(); ++s) {
        const StripStation& st = S[s];
        aero::StationKinematics k;
        k.alpha = kin[s].alpha;
        k.thetaDot = kin[s].thetaDot;
        k.thetaDDot = f * st.pitch.dot(qdd);
        k.alphaDot = k.thetaDot - f * st.heave.dot(qdd) / b + gust.rate;
        om.frozenDCL = frozen_[s];
        pack(dx, int(s), aero::oneraStateDerivative(xs[s], k, om));
    }
    return dx;
}

void AeroelasticTimeSystem::step(Eigen::VectorXd& x, double h) const {
    const Eigen::VectorXd k1 = derivative(x);
    const Eigen::VectorXd k2 = derivative(x + h / 2 * k1);
    const Eigen::VectorXd k3 = derivative(x + h / 2 * k2);
    const Eigen::VectorXd k4 = derivative(x + h * k3);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
}

void AeroelasticTimeSystem::step(Eigen::VectorXd& x, double h, const GustAngle (&g)[3]) const {
    const Eigen::VectorXd k1 = derivative(x, g[0]);
    const Eigen::VectorXd k2 = derivative(x + h / 2 * k1, g[1]);
    const Eigen::VectorXd k3 = derivative(x + h / 2 * k2, g[1]);
    const Eigen::VectorXd k4 = derivative(x + h * k3, g[2]);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
}

Eigen::VectorXd AeroelasticTimeSystem::stateOnCycle(const HarmonicState& hs) {
    const AeroelasticModel& m = *model_;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(size());
    const double k = hs.k;
    x.head(n_) = hs.q.mean + hs.q.cos;  // τ = 0
    x.segment(n_, n_) = k * hs.q.sin;
    for (int c = 0; c + 1 < hs.higher.cols(); c += 2) {  // harmonics 2..H of a multi-harmonic HB
        const int h = 2 + c / 2;
        x.head(n_) += hs.higher.col(c + 1);
        x.segment(n_, n_) += h * k * hs.higher.col(c);
    }
    std::vector<StationLoads> d;
    modalForces(m, hs.q, k, U_, thetaR_, {}, &d);
    aero::SectionHarmonicOptions so;
    so.secondHarmonic = false;
    so.reynolds = m.reynolds(U_);
    const auto& on = m.onera();
    for (size_t s = 0; s < d.size(); ++s) {
        const aero::SectionMotion& sm = d[s].motion;
        const auto r = aero::sectionHarmonics(sm, k, m.preparedCurves(), on, so);
        const double alphaDot0 = k * sm.alphaS(k), thetaDDot0 = -k * k * sm.thetaC;
        aero::OneraState xs;
        xs[aero::kClGamma] =
            r.liftLinear.mean + r.liftLinear.c - on.lift.s * alphaDot0 - on.lift.kv * thetaDDot0;
        xs[aero::kCmGamma] = r.momentLinear.mean + r.momentLinear.c - on.moment.s * alphaDot0 -
                             on.moment.kv * thetaDDot0;
        xs[aero::kCl2] = (r.lift.mean - r.liftLinear.mean) + (r.lift.c - r.liftLinear.c);
        xs[aero::kCl2Dot] = k * (r.lift.s - r.liftLinear.s);
        xs[aero::kCm2] = (r.moment.mean - r.momentLinear.mean) + (r.moment.c - r.momentLinear.c);
        xs[aero::kCm2Dot] = k * (r.moment.s - r.momentLinear.s);
        pack(x, int(s), xs);
        frozen_[s] = r.dCL.mean;
    }
    return x;
}

Eigen::VectorXd AeroelasticTimeSystem::steadyState(const Eigen::VectorXd& q) const {
    const AeroelasticModel& m = *model_;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(size());
    x.head(n_) = q;
    aero::OneraStationModel om{&m.curves(), &m.onera(), m.reynolds(U_), true, mode_, 0.0};
    for (size_t s = 0; s < m.stations().size(); ++s) {
        const double a = m.angleFactor() * (thetaR_ + m.stations()[s].pitch.dot(q));
        pack(x, int(s), aero::oneraSteadyState(a, om));
    }
    return x;
}

double AeroelasticTimeSystem::tipDeflection(const Eigen::VectorXd& x) const {
    return model_->tipDeflection(x.head(n_));
}
double AeroelasticTimeSystem::tipTwist(const Eigen::VectorXd& x) const {
    return model_->tipTwist(x.head(n_));
}

void TimeMarchOptions::validate() const {
    if (!(stepsPerSecond >= 0) || !std::isfinite(stepsPerSecond))
        throw InputError("steps_per_second", InputError::str(stepsPerSecond),
                         "must be >= 0 (0 = automatic)");
    if (recordEvery < 1)
        throw InputError("record_every", std::to_string(recordEvery), "must be >= 1");
    requireFinite("start_time_s", startTimeS);
}

TimeMarchResult timeMarch(const AeroelasticTimeSystem& sys, const Eigen::VectorXd& x0,
                          double duration, const TimeMarchOptions& o,
                          const ProgressCallback& progress) {
    o.validate();
    requirePositive("duration", duration);
    if (x0.size() != sys.size())
        throw InputError("initial_state", std::to_string(x0.size()), "wrong state size");
    const AeroelasticModel& m = sys.model();
    double sps = o.stepsPerSecond;
    if (sps == 0) {
        Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(m.structure().K,
                                                                     m.structure().M);
        sps = 256 * std::sqrt(es.eigenvalues().maxCoeff()) / (2 * units::kPi);
    }
    // Counted in floating point first: duration * sps may exceed every integer type, which a
    // cast would wrap into one huge step reported as "diverged".
    const double wanted = std::ceil(duration * sps);
    if (!(wanted <= kMaxTimeMarchSteps))
        throw InputError("duration", InputError::str(duration) + " s",
                         "needs " + InputError::str(wanted) + " steps, more than the cap of " +
                             std::to_string(kMaxTimeMarchSteps));
    const long steps = std::max(1L, long(wanted));
    const double dt = duration / steps, dtau = dt * sys.velocity() / m.semiChord();
    TimeMarchResult r;
    Eigen::VectorXd x = x0;
    auto record = [&](double t) {
        r.time.push_back(t);
        r.tipDeflection.push_back(sys.tipDeflection(x));
        r.tipTwist.push_back(sys.tipTwist(x));
    };
    record(0);
    // The gust in τ: dα_g/dτ = dα_g/dt · b/U.
    const double perTau = m.semiChord() / sys.velocity();
    auto gustAt = [&](double t) {
        const GustSample g = o.gust(o.startTimeS + t);
        return GustAngle{g.alpha, g.rate * perTau};
    };
    for (long i = 1; i <= steps; ++i) {
        if (o.gust) {
            const GustAngle g[3] = {gustAt((i - 1) * dt), gustAt((i - 0.5) * dt), gustAt(i * dt)};
            sys.step(x, dtau, g);
        } else {
            sys.step(x, dtau);
        }
        if (!x.allFinite()) {
            r.status.stop(SolverReason::Diverged,
                          "non-finite state at t = " + InputError::str(i * dt) + " s (diverged)");
            r.finalState = x;
            return r;
        }
        if (i % o.recordEvery == 0 || i == steps) record(i * dt);
        if (progress && i % 1000 == 0 && !progress(double(i) / steps, "time marching"))
            throw Cancelled();
    }
    r.finalState = x;
    r.status.converged = true;
    r.status.iterations = int(steps);
    r.status.stop(SolverReason::Converged, "marched to the end");
    return r;
}

CycleMeasures measureTail(const std::vector<double>& t, const std::vector<double>& y,
                          double window) {
    CycleMeasures c;
    if (t.size() < 3) return c;
    const double t0 = t.back() - window;
    size_t i0 = 0;
    while (i0 < t.size() && t[i0] < t0) ++i0;
    double lo = 1e300, hi = -1e300, sum = 0;
    for (size_t i = i0; i < t.size(); ++i) {
        lo = std::min(lo, y[i]);
        hi = std::max(hi, y[i]);
        sum += y[i];
    }
    c.mean = 0.5 * (lo + hi);
    c.amplitude = 0.5 * (hi - lo);
    std::vector<double> up;
    for (size_t i = i0 + 1; i < t.size(); ++i)
        if (y[i - 1] < c.mean && y[i] >= c.mean)
            up.push_back(t[i - 1] + (c.mean - y[i - 1]) / (y[i] - y[i - 1]) * (t[i] - t[i - 1]));
    (void)sum;
    if (up.size() >= 2) {
        c.cycles = int(up.size()) - 1;
        c.frequencyHz = c.cycles / (up.back() - up.front());
    }
    return c;
}

}  // namespace flutter::aeroelastic
