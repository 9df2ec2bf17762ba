#include "core/aeroelastic/MultiHarmonicResidual.h"

#include "core/aero/HarmonicCollocation.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <algorithm>
#include <cmath>

namespace flutter::aeroelastic {

const char* hbMethodName(HbMethod m) { return m == HbMethod::Thesis ? "thesis" : "aft"; }

HbMethod hbMethodFromName(const std::string& s) {
    if (s == "thesis") return HbMethod::Thesis;
    if (s == "aft") return HbMethod::Aft;
    throw InputError("hb", s, "must be 'thesis' (one harmonic, closed forms) or 'aft'");
}

void HbSettings::validate() const {
    if (harmonics < 1 || harmonics > kMaxHarmonics)
        throw InputError("harmonics", std::to_string(harmonics),
                         "must be 1.." + std::to_string(kMaxHarmonics));
    if (method == HbMethod::Thesis && harmonics != 1)
        throw InputError("harmonics", std::to_string(harmonics),
                         "the thesis method balances one harmonic; use the AFT method (--hb aft) "
                         "for more");
    if (samples != 0 && samples < 4 * harmonics + 1)
        throw InputError("samples", std::to_string(samples),
                         "must be 0 (automatic) or >= 4H + 1 = " +
                             std::to_string(4 * harmonics + 1));
}

int HbSettings::sampleCount() const {
    if (samples > 0) return samples;
    int n = 8;
    while (n < 8 * harmonics) n *= 2;
    return n;
}

AftEvaluator::AftEvaluator(const AeroelasticModel& m, const HbSettings& hb)
    : m_(&m), hb_(hb), H_(hb.harmonics), N_(hb.sampleCount()), M_(2 * hb.harmonics + 1) {
    hb.validate();
    const aero::HarmonicBasis basis(H_, N_);
    E_ = basis.E;
    P_ = basis.P;
    D1_ = basis.D1;
}

Eigen::MatrixXd AftEvaluator::modalMatrix(const HarmonicState& s) const {
    const int n = m_->size();
    Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(n, M_);
    Q.col(0) = s.q.mean;
    Q.col(1) = s.q.sin;
    Q.col(2) = s.q.cos;
    for (int c = 0; c < std::min<int>(int(s.higher.cols()), M_ - 3); ++c)
        Q.col(3 + c) = s.higher.col(c);
    return Q;
}

Eigen::VectorXd AftEvaluator::lag(const aero::OneraLinear& z, double a0, double sigma,
                                  const Eigen::VectorXd& alpha, const Eigen::VectorXd& alphaDot,
                                  const Eigen::VectorXd& thetaDot, const Eigen::VectorXd& thetaDDot,
                                  double k) const {
    return aero::lagHarmonics(z, a0, sigma, alpha, alphaDot, thetaDot, thetaDDot, k);
}

Eigen::VectorXd AftEvaluator::stallState(const Eigen::VectorXd& a, const Eigen::VectorXd& r,
                                         const Eigen::VectorXd& g, const Eigen::MatrixXd& d2,
                                         const Eigen::MatrixXd& ed, double k) const {
    return aero::periodicStallHarmonics(E_, P_, a, r, g, d2, ed, k);
}

Eigen::MatrixXd AftEvaluator::modalForces(const HarmonicState& s) const {
    const AeroelasticModel& m = *m_;
    const int n = m.size();
    const double b = m.semiChord(), c = m.chord(), f = m.angleFactor();
    const double U = s.velocity, k = s.k, thetaR = s.rootAngle;
    const Eigen::MatrixXd Qm = modalMatrix(s);
    const Eigen::MatrixXd d1 = k * D1_, d2 = d1 * d1, ed = E_ * d1;
    const auto& cs = m.curves();
    const auto& on = m.onera();
    const double re = m.reynolds(U);
    const aero::StallLaw& lawL = on.law(re, aero::Coefficient::Lift);
    const aero::StallLaw& lawM = on.law(re, aero::Coefficient::Moment);
    const double a0L = cs.lift.a0(), a0M = cs.moment.a0(), sigL = on.sigmaLift(a0L);
    const double cosR = std::cos(thetaR), sinR = std::sin(thetaR);
    const bool drag = m.config().drag && sinR != 0;
    const bool frozen = hb_.stall == aero::StallCoefficients::Frozen;
    const aero::StallState attachedL = aero::stallStateFrom(lawL, 0.0),
                           attachedM = aero::stallStateFrom(lawM, 0.0);
    Eigen::MatrixXd Qf = Eigen::MatrixXd::Zero(n, M_);
    Eigen::VectorXd dL(N_), dM(N_), gL(N_), gM(N_), aL(N_), rL(N_), aM(N_), rM(N_), cd(N_);
    for (const StripStation& st : m.stations()) {
        Eigen::VectorXd theta = f * (Qm.transpose() * st.pitch);
        theta[0] += f * thetaR;
        const Eigen::VectorXd hb = (f / b) * (Qm.transpose() * st.heave);
        const Eigen::VectorXd thetaDot = d1 * theta, thetaDDot = d1 * thetaDot;
        const Eigen::VectorXd hDot = d1 * hb;
        const Eigen::VectorXd alpha = theta - hDot, alphaDot = thetaDot - d1 * hDot;
        const Eigen::VectorXd as = E_ * alpha, ads = E_ * alphaDot;
        for (int j = 0; j < N_; ++j) {
            dL[j] = cs.lift.stallDeviation(as[j]);
            dM[j] = cs.moment.stallDeviation(as[j]);
        }
        const double dclMean = dL.mean();
        for (int j = 0; j < N_; ++j) {
            // The moment's stall state uses the lift's ΔC_L too (model.md §6).
            const double dcl = frozen ? dclMean : dL[j];
            const aero::StallState sl = dcl == 0 ? attachedL : aero::stallStateFrom(lawL, dcl);
            const aero::StallState sm = dcl == 0 ? attachedM : aero::stallStateFrom(lawM, dcl);
            aL[j] = sl.a;
            rL[j] = sl.r;
            aM[j] = sm.a;
            rM[j] = sm.r;
            gL[j] = -sl.r * (dL[j] + sl.e * cs.lift.stallDeviationDerivative(as[j]) * ads[j]);
            gM[j] = -sm.r * (dM[j] + sm.e * cs.moment.stallDeviationDerivative(as[j]) * ads[j]);
            if (drag) cd[j] = cs.drag.total(as[j], cs.lift.value(as[j]));
        }
        const Eigen::VectorXd cl =
            st.liftFactor * (on.lift.s * alphaDot + on.lift.kv * thetaDDot +
                             lag(on.lift, a0L, sigL, alpha, alphaDot, thetaDot, thetaDDot, k) +
                             stallState(aL, rL, gL, d2, ed, k));
        const Eigen::VectorXd cm =
            on.moment.s * alphaDot + on.moment.kv * thetaDDot +
            lag(on.moment, a0M, on.moment.sigma, alpha, alphaDot, thetaDot, thetaDDot, k) +
            stallState(aM, rM, gM, d2, ed, k);
        Eigen::VectorXd fz = cosR * cl;
        if (drag) fz += sinR * (P_ * cd);
        Qf.noalias() += (st.weight * c) * st.heave * fz.transpose();
        Qf.noalias() += (st.weight * c * c) * st.pitch * cm.transpose();
    }
    return 0.5 * m.rho() * U * U * Qf;
}

Eigen::VectorXd AftEvaluator::residual(const HarmonicState& s) const {
    const AeroelasticModel& m = *m_;
    const auto& S = m.structure();
    const int n = m.size();
    const Eigen::MatrixXd Qm = modalMatrix(s);
    const double U = s.velocity, w = s.k * U / m.semiChord();
    Eigen::MatrixXd R(n, M_);
    R.col(0) = S.K * Qm.col(0);
    for (int h = 1; h <= H_; ++h) {
        const Eigen::MatrixXd kd = S.K - (h * w) * (h * w) * S.M;  // K − (hω)² M
        R.col(2 * h - 1) = kd * Qm.col(2 * h - 1);
        R.col(2 * h) = kd * Qm.col(2 * h);
    }
    const int t = m.torsionIndex();
    if (m.cubicTorsion() != 0 && t >= 0) {
        const Eigen::VectorXd qt = E_ * Qm.row(t).transpose();
        R.row(t) += (P_ * (m.cubicTorsion() * qt.array().cube()).matrix()).transpose();
    }
    R -= modalForces(s);
    R /= 0.5 * m.rho() * U * U * m.chord() * m.length();
    return Eigen::Map<const Eigen::VectorXd>(R.data(), R.size());
}

CyclePeak cyclePeak(const Eigen::VectorXd& shape, const HarmonicState& s, int points) {
    double lo = 1e300, hi = -1e300;
    const double o = shape.dot(s.q.mean), a = shape.dot(s.q.sin), b = shape.dot(s.q.cos);
    Eigen::VectorXd hs(s.higher.cols());
    for (int c = 0; c < s.higher.cols(); ++c) hs[c] = shape.dot(s.higher.col(c));
    for (int i = 0; i < points; ++i) {
        const double phi = 2 * units::kPi * i / points;
        double y = o + a * std::sin(phi) + b * std::cos(phi);
        for (int c = 0; c + 1 < hs.size(); c += 2) {
            const int h = 2 + c / 2;
            y += hs[c] * std::sin(h * phi) + hs[c + 1] * std::cos(h * phi);
        }
        lo = std::min(lo, y);
        hi = std::max(hi, y);
    }
    return {0.5 * (hi + lo), 0.5 * (hi - lo)};
}

}  // namespace flutter::aeroelastic
