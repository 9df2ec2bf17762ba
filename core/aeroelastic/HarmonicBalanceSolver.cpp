#include "core/aeroelastic/HarmonicBalanceSolver.h"

#include "core/aeroelastic/MultiHarmonicResidual.h"
#include "core/aeroelastic/SteadyDeflection.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <cmath>
#include <sstream>

namespace flutter::aeroelastic {

double Harmonic3::amplitude() const { return std::hypot(sin, cos); }

void fillTipOutputs(const AeroelasticModel& m, LcoPoint& p) {
    const Eigen::VectorXd d = m.tipDeflectionShape(), t = m.tipTwistShape();
    const auto& q = p.state.q;
    p.tipDeflection = {d.dot(q.mean), d.dot(q.sin), d.dot(q.cos)};
    p.tipTwist = {t.dot(q.mean), t.dot(q.sin), t.dot(q.cos)};
    p.frequencyHz = units::radPerSToHz(p.state.k * p.state.velocity / m.semiChord());
    p.tipDeflectionHarmonics = {{p.tipDeflection.sin, p.tipDeflection.cos}};
    p.tipTwistHarmonics = {{p.tipTwist.sin, p.tipTwist.cos}};
    const auto& hi = p.state.higher;
    for (int c = 0; c + 1 < hi.cols(); c += 2) {
        p.tipDeflectionHarmonics.push_back({d.dot(hi.col(c)), d.dot(hi.col(c + 1))});
        p.tipTwistHarmonics.push_back({t.dot(hi.col(c)), t.dot(hi.col(c + 1))});
    }
    if (hi.cols() == 0) {
        p.tipTwistPeakMean = p.tipTwist.mean;
        p.tipTwistPeakAmplitude = p.tipTwist.amplitude();
    } else {
        const CyclePeak pk = cyclePeak(t, p.state);
        p.tipTwistPeakMean = pk.mean;
        p.tipTwistPeakAmplitude = pk.amplitude;
    }
}

namespace {
// Newton on the AFT residual with one forward-difference Jacobian at the start and Broyden's
// rank-one updates J += ((Δr − J Δx) Δxᵀ) / (ΔxᵀΔx) after it (superlinear; each iteration
// costs one residual instead of n (2H + 1) + 1). The residual of the point the solver asks the
// Jacobian at is the last one it evaluated (the accepted trial): it is reused, not recomputed.
SolverStatus broydenSolve(const HarmonicBalanceProblem& pb, Eigen::VectorXd& x,
                          const numerics::NewtonOptions& o) {
    Eigen::VectorXd lastZ, lastR, prevX, prevR;
    Eigen::MatrixXd J;
    auto residual = [&](const Eigen::VectorXd& z) {
        lastZ = z;
        lastR = pb.residual(z);
        return lastR;
    };
    auto jacobian = [&](const Eigen::VectorXd& z) {
        const Eigen::VectorXd rz = z == lastZ ? lastR : pb.residual(z);
        if (J.size() == 0) {
            J = pb.forwardDifferenceJacobian(z);
        } else {
            const Eigen::VectorXd s = z - prevX;
            const double ss = s.squaredNorm();
            if (ss > 0) J += ((rz - prevR) - J * s) * s.transpose() / ss;
        }
        prevX = z;
        prevR = rz;
        return J;
    };
    return numerics::newtonSolve(residual, jacobian, x, o);
}
}  // namespace

LcoPoint solveLco(const HarmonicBalanceProblem& pb, const HarmonicState& guess,
                  const numerics::NewtonOptions& opt) {
    Eigen::VectorXd x = pb.pack(guess);
    numerics::NewtonOptions o = opt;
    if (!std::isfinite(o.maxStep)) o.maxStep = 0.05;  // q/c, k and U²/U_ref² per step
    LcoPoint p;
    const bool broyden =
        !pb.settings().isThesis() && o.jacobian == numerics::JacobianMethod::AutoDiff;
    if (broyden) {
        p.status = broydenSolve(pb, x, o);
        if (!p.status.converged) x = pb.pack(guess);  // retry with a fresh Jacobian each step
    }
    if (!broyden || !p.status.converged)
        p.status = numerics::newtonSolve(
            [&](const Eigen::VectorXd& z) { return pb.residual(z); },
            [&](const Eigen::VectorXd& z) { return pb.jacobian(z, o.jacobian); }, x, o);
    p.state = pb.unpack(x);
    fillTipOutputs(pb.model(), p);
    if (p.status.converged && p.state.k < 1e-4) {
        p.status.converged = false;
        p.status.stop(SolverReason::WrongBranch, "converged to a zero-frequency (static) solution");
    }
    return p;
}

HarmonicState guessFromUg(const AeroelasticModel& m, const FlutterPoint& f, AmplitudeParameter par,
                          double amp, double rootAngle) {
    const UgEigen e = ugEigen(m, f.k);
    int best = 0;
    double bg = 1e300;
    for (int j = 0; j < e.Z.size(); ++j) {
        if (e.Z[j].real() <= 0) continue;
        const double w = 1 / std::sqrt(e.Z[j].real());
        const double score = std::abs(e.Z[j].imag() / e.Z[j].real()) +
                             std::abs(units::radPerSToHz(w) - f.frequencyHz) / f.frequencyHz;
        if (score < bg) {
            bg = score;
            best = j;
        }
    }
    return guessFromShape(m, e.vectors.col(best), f.k, f.velocity, par, amp, rootAngle);
}

HarmonicState guessFromShape(const AeroelasticModel& m, const Eigen::VectorXcd& shape, double k,
                             double U, AmplitudeParameter par, double amp, double rootAngle) {
    const int n = m.size();
    const int p = par == AmplitudeParameter::TipTwist ? m.torsionIndex() : 0;
    const double sh =
        par == AmplitudeParameter::TipTwist ? m.tipTwistShape()[p] : m.tipDeflectionShape()[p];
    Eigen::VectorXcd v = shape;
    // Phasor of mode p must be X_p = −i q_ps (q_pc = 0).
    v *= std::complex<double>(0, -amp / sh) / v[p];
    HarmonicState s;
    s.q = ModalHarmonics::zero(n);
    s.q.cos = v.real();
    s.q.sin = -v.imag();
    s.k = k;
    s.velocity = U;
    s.rootAngle = rootAngle;
    if (rootAngle != 0) {
        const SteadyPoint sp = solveSteady(m, U, rootAngle);
        if (sp.status.converged) s.q.mean = sp.q;
    }
    return s;
}

void flagFarBranch(LcoPoint& p, const UgResult& ug) {
    if (ug.flutter.empty()) return;
    const FlutterPoint* near = &ug.flutter.front();
    for (const auto& f : ug.flutter)
        if (std::abs(f.velocity - p.state.velocity) < std::abs(near->velocity - p.state.velocity))
            near = &f;
    if (p.state.k < 0.5 * near->k && p.state.velocity > 1.3 * near->velocity) {
        p.farBranch = true;
        std::ostringstream os;
        os << "on the far high-speed low-frequency branch (k = " << p.state.k
           << " vs U-g flutter k = " << near->k << ", U = " << p.state.velocity << " vs "
           << near->velocity << " m/s; thesis 4.5.2)";
        p.note = os.str();
    }
}

}  // namespace flutter::aeroelastic
