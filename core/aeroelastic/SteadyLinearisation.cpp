#include "core/aeroelastic/SteadyLinearisation.h"

#include "core/common/Units.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>

namespace flutter::aeroelastic {

using cd = std::complex<double>;

namespace {
// d C_D0/dα of the profile drag Σ c_j |α|^j (α ≠ 0; at α = 0 the |α| kink's right slope).
double profileSlope(const aero::DragModel& d, double alpha) {
    const double a = std::abs(alpha), sign = alpha < 0 ? -1.0 : 1.0;
    double v = 0, p = 1;
    for (size_t j = 1; j < d.coeffs.size(); ++j) {
        v += double(j) * d.coeffs[j] * p;
        p *= a;
    }
    return sign * v;
}

// 0 below the first break, i past the i-th (by |α|).
int pieceOf(const aero::StaticCurve& c, double alpha) {
    int i = 0;
    for (const auto& r : c.regions()) i += std::abs(alpha) >= r.start;
    return i;
}

// Γ_z(σ) = (λ + α σ)/(σ + λ), the lag's transfer (α_z itself when λ_z = 0).
cd lagTransfer(const aero::OneraLinear& z, cd sigma) {
    if (z.lambda == 0) return z.alpha;
    return (z.lambda + z.alpha * sigma) / (sigma + z.lambda);
}

// −r D (1 + e σ)/(σ² + a σ + r), the stall state's answer to δα.
cd stallTransfer(double a, double r, double e, double D, cd sigma) {
    if (D == 0) return 0.0;
    return -r * D * (1.0 + e * sigma) / (sigma * sigma + a * sigma + r);
}
}  // namespace

SteadyLinearisation::SteadyLinearisation(const AeroelasticModel& m, double U, double thetaR,
                                         const Eigen::VectorXd& q)
    : m_(&m), U_(U), thetaR_(thetaR) {
    const double b = m.semiChord(), f = m.angleFactor();
    stiffness_ = m.structure().K;
    const int t = m.torsionIndex();
    if (m.cubicTorsion() != 0 && t >= 0) stiffness_(t, t) += 3 * m.cubicTorsion() * q[t] * q[t];
    mass_ = (U / b) * (U / b) * m.structure().M;
    const auto& cs = m.curves();
    const auto& on = m.onera();
    const bool drag = m.config().drag && std::sin(thetaR) != 0;
    const double ar = cs.drag.aspectRatio, re = m.reynolds(U);
    for (const StripStation& ss : m.stations()) {
        Station s;
        s.weight = ss.weight;
        s.liftFactor = ss.liftFactor;
        s.heave = ss.heave;
        s.pitch = ss.pitch;
        const double alpha = f * (thetaR + ss.pitch.dot(q));
        s.dLift = cs.lift.stallDeviationDerivative(alpha);
        s.dMoment = cs.moment.stallDeviationDerivative(alpha);
        if (drag) {
            s.dragSlope = profileSlope(cs.drag, alpha);
            if (ar > 0)
                s.dragSlope +=
                    2 * cs.lift.value(alpha) * cs.lift.derivative(alpha) / (units::kPi * ar);
        }
        const double dCL = cs.lift.stallDeviation(alpha);
        const aero::StallState l = on.stallState(dCL, re, aero::Coefficient::Lift);
        const aero::StallState mo = on.stallState(dCL, re, aero::Coefficient::Moment);
        s.aL = l.a;
        s.rL = l.r;
        s.eL = l.e;
        s.aM = mo.a;
        s.rM = mo.r;
        s.eM = mo.e;
        st_.push_back(std::move(s));
        pieces_.push_back(16 * pieceOf(cs.lift, alpha) + pieceOf(cs.moment, alpha));
    }
}

Eigen::MatrixXcd SteadyLinearisation::matrix(cd s) const {
    const AeroelasticModel& m = *m_;
    const double b = m.semiChord(), c = m.chord(), f = m.angleFactor();
    const double qd = 0.5 * m.rho() * U_ * U_, cosR = std::cos(thetaR_), sinR = std::sin(thetaR_);
    const auto& on = m.onera();
    const double a0L = m.curves().lift.a0(), a0M = m.curves().moment.a0();
    const double sigmaL = on.sigmaLift(a0L), sigmaM = on.moment.sigma;
    const cd sg = s * b / U_;  // σ, per unit τ
    Eigen::MatrixXcd T = (sg * sg) * mass_.cast<cd>() + stiffness_.cast<cd>();
    const cd gL = lagTransfer(on.lift, sg), gM = lagTransfer(on.moment, sg);
    for (const Station& st : st_) {
        const cd AL = on.lift.s * sg + gL * a0L + stallTransfer(st.aL, st.rL, st.eL, st.dLift, sg);
        const cd AM =
            on.moment.s * sg + gM * a0M + stallTransfer(st.aM, st.rM, st.eM, st.dMoment, sg);
        const cd BL = on.lift.kv * sg * sg + gL * sigmaL * sg;
        const cd BM = on.moment.kv * sg * sg + gM * sigmaM * sg;
        // δ(force) = u δα + v (pitch·Q), δα = aα·Q.
        const Eigen::VectorXcd u =
            (c * (cosR * st.liftFactor * AL + sinR * st.dragSlope)) * st.heave.cast<cd>() +
            (c * c * AM) * st.pitch.cast<cd>();
        const Eigen::VectorXcd v = f * ((c * cosR * st.liftFactor * BL) * st.heave.cast<cd>() +
                                        (c * c * BM) * st.pitch.cast<cd>());
        const Eigen::VectorXcd aa = f * (st.pitch.cast<cd>() - (sg / b) * st.heave.cast<cd>());
        T.noalias() -=
            (qd * st.weight) * (u * aa.transpose() + v * st.pitch.cast<cd>().transpose());
    }
    return T;
}

cd SteadyLinearisation::determinant(cd s) const {
    const Eigen::MatrixXcd T = matrix(s);
    if (T.rows() == 1) return T(0, 0);
    if (T.rows() == 2) return T(0, 0) * T(1, 1) - T(0, 1) * T(1, 0);
    return T.partialPivLu().determinant();
}

double SteadyLinearisation::staticDeterminant() const { return determinant(0.0).real(); }

SteadyLinearisation::Root SteadyLinearisation::root(cd s0) const {
    Root r;
    r.s = s0;
    const double cap = std::max(std::abs(s0), 1.0) / 3;
    for (r.iterations = 1; r.iterations <= 40; ++r.iterations) {
        const double h = 1e-7 * std::max(std::abs(r.s), 1.0);
        const cd g = determinant(r.s);
        const cd dg = (determinant(r.s + h) - determinant(r.s - h)) / (2 * h);
        if (!std::isfinite(std::abs(g)) || !std::isfinite(std::abs(dg)) || dg == 0.0) return r;
        cd ds = -g / dg;
        if (std::abs(ds) > cap) ds *= cap / std::abs(ds);
        r.s += ds;
        if (std::abs(ds) <= 1e-12 * std::max(std::abs(r.s), 1.0)) {
            r.converged = true;
            return r;
        }
    }
    return r;
}

Eigen::VectorXcd SteadyLinearisation::mode(cd s) const {
    const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(matrix(s), Eigen::ComputeFullV);
    Eigen::VectorXcd v = svd.matrixV().col(svd.matrixV().cols() - 1);
    Eigen::Index big = 0;
    v.cwiseAbs().maxCoeff(&big);
    return v * (std::abs(v[big]) / v[big]);
}

}  // namespace flutter::aeroelastic
