#include "core/signal/SineFit.h"

#include "core/common/Error.h"
#include "core/common/Units.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace flutter::signal {

double wrapPhase(double a) {
    a = std::remainder(a, 2.0 * units::kPi);  // [-pi, pi]
    return a <= -units::kPi ? a + 2.0 * units::kPi : a;
}

namespace {

struct Problem {
    const std::vector<double>& y;
    double fs;
    bool drift;
    double tMid;
    double tc(std::size_t n) const { return n / fs - tMid; }
};

// Linear least squares for (C, [D], A, B) at fixed omega; returns SSE.
double linearFit(const Problem& p, double omega, Eigen::VectorXd& lin) {
    const std::size_t N = p.y.size();
    const int m = p.drift ? 4 : 3;
    Eigen::MatrixXd X(N, m);
    Eigen::VectorXd Y(N);
    for (std::size_t n = 0; n < N; ++n) {
        const double t = p.tc(n);
        int j = 0;
        X(n, j++) = 1.0;
        if (p.drift) X(n, j++) = t;
        X(n, j++) = std::cos(omega * t);
        X(n, j++) = std::sin(omega * t);
        Y(n) = p.y[n];
    }
    lin = X.colPivHouseholderQr().solve(Y);
    return (Y - X * lin).squaredNorm();
}

double sse(const Problem& p, const Eigen::VectorXd& q) {  // q = (C, [D], A, B, omega)
    const int m = p.drift ? 4 : 3;
    const double w = q(m);
    double s = 0;
    for (std::size_t n = 0; n < p.y.size(); ++n) {
        const double t = p.tc(n);
        const double model = q(0) + (p.drift ? q(1) * t : 0.0) + q(m - 2) * std::cos(w * t) +
                             q(m - 1) * std::sin(w * t);
        s += (p.y[n] - model) * (p.y[n] - model);
    }
    return s;
}

Eigen::MatrixXd jacobian(const Problem& p, const Eigen::VectorXd& q, bool withOmega) {
    const int m = p.drift ? 4 : 3;
    const std::size_t N = p.y.size();
    Eigen::MatrixXd J(N, withOmega ? m + 1 : m);
    const double w = q(m), A = q(m - 2), B = q(m - 1);
    for (std::size_t n = 0; n < N; ++n) {
        const double t = p.tc(n), c = std::cos(w * t), s = std::sin(w * t);
        int j = 0;
        J(n, j++) = 1.0;
        if (p.drift) J(n, j++) = t;
        J(n, j++) = c;
        J(n, j++) = s;
        if (withOmega) J(n, j++) = t * (-A * s + B * c);
    }
    return J;
}

void finish(const Problem& p, const Eigen::VectorXd& q, bool withOmega, SineFit& f) {
    const int m = p.drift ? 4 : 3;
    const std::size_t N = p.y.size();
    const double S = sse(p, q);
    const double w = q(m), A = q(m - 2), B = q(m - 1);
    f.frequencyHz = units::radPerSToHz(w);
    f.offset = q(0);
    f.drift = p.drift ? q(1) : 0.0;
    f.amplitude = std::hypot(A, B);
    f.phaseRad = wrapPhase(std::atan2(A, B) - w * p.tMid);
    f.residualRms = std::sqrt(S / N);
    const Eigen::MatrixXd J = jacobian(p, q, withOmega);
    const int np = static_cast<int>(J.cols());
    const double s2 = N > static_cast<std::size_t>(np) ? S / (N - np) : 0.0;
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(J);
    if (qr.rank() < np) {  // e.g. no oscillation: omega is not identifiable, no standard errors
        const double nan = std::numeric_limits<double>::quiet_NaN();
        f.amplitudeSE = f.phaseSE = nan;
        f.frequencySE = withOmega ? nan : 0.0;
        return;
    }
    const Eigen::MatrixXd cov = s2 * (J.transpose() * J).inverse();
    const double R2 = A * A + B * B;
    if (R2 > 0) {
        Eigen::VectorXd gR = Eigen::VectorXd::Zero(np), gPhi = Eigen::VectorXd::Zero(np);
        gR(m - 2) = A / std::sqrt(R2);
        gR(m - 1) = B / std::sqrt(R2);
        gPhi(m - 2) = B / R2;
        gPhi(m - 1) = -A / R2;
        if (withOmega) gPhi(m) = -p.tMid;
        f.amplitudeSE = std::sqrt(std::max(0.0, gR.dot(cov * gR)));
        f.phaseSE = std::sqrt(std::max(0.0, gPhi.dot(cov * gPhi)));
    }
    f.frequencySE = withOmega ? units::radPerSToHz(std::sqrt(std::max(0.0, cov(m, m)))) : 0.0;
}

Problem makeProblem(const std::vector<double>& y, double fs, const SineFitOptions& o) {
    requirePositive("sample rate [Hz]", fs);
    const std::size_t minN = o.fitDrift ? 8 : 6;
    if (y.size() < minN)
        throw InputError("signal length", InputError::str(y.size()),
                         "needs at least " + std::to_string(minN) + " samples");
    for (double v : y) requireFinite("signal sample", v);
    return Problem{y, fs, o.fitDrift, 0.5 * (y.size() - 1) / fs};
}

}  // namespace

SineFit fitSineAtFrequency(const std::vector<double>& y, double fs, double fHz,
                           const SineFitOptions& o) {
    const Problem p = makeProblem(y, fs, o);
    requirePositive("frequency [Hz]", fHz);
    const int m = p.drift ? 4 : 3;
    Eigen::VectorXd lin, q(m + 1);
    linearFit(p, units::hzToRadPerS(fHz), lin);
    q << lin, units::hzToRadPerS(fHz);
    SineFit f;
    finish(p, q, false, f);
    f.status.converged = true;
    f.status.stop(SolverReason::Converged, "linear least squares at a fixed frequency");
    return f;
}

SineFit fitSine(const std::vector<double>& y, double fs, double f0, const SineFitOptions& o) {
    const Problem p = makeProblem(y, fs, o);
    requirePositive("initial frequency [Hz]", f0);
    if (f0 >= 0.5 * fs)
        throw InputError("initial frequency [Hz]", InputError::str(f0),
                         "must be below the Nyquist frequency");
    const int m = p.drift ? 4 : 3;
    Eigen::VectorXd lin, q(m + 1);
    linearFit(p, units::hzToRadPerS(f0), lin);
    q << lin, units::hzToRadPerS(f0);
    double S = sse(p, q);
    SineFit f;
    f.status.stop(SolverReason::MaxIterations, "iteration limit");
    double yMax = 0;
    for (double v : y) yMax = std::max(yMax, std::fabs(v));
    for (int it = 1; it <= o.maxIterations; ++it) {
        f.status.iterations = it;
        // With no oscillation the frequency is not identifiable (the omega column of J is
        // proportional to the amplitude); column scaling would hide that, so test it here.
        if (std::hypot(q(m - 2), q(m - 1)) <= 1e-12 * yMax) {
            f.status.stop(SolverReason::NoSolution,
                          "no oscillation in the record (amplitude at rounding level)");
            break;
        }
        const Eigen::MatrixXd J = jacobian(p, q, true);
        Eigen::VectorXd r(p.y.size());
        for (std::size_t n = 0; n < p.y.size(); ++n) {
            const double t = p.tc(n);
            r(n) = p.y[n] - (q(0) + (p.drift ? q(1) * t : 0.0) + q(m - 2) * std::cos(q(m) * t) +
                             q(m - 1) * std::sin(q(m) * t));
        }
        // Column-scaled QR solve of J dq = r.
        Eigen::VectorXd sc = J.colwise().norm().transpose();
        for (int j = 0; j < sc.size(); ++j)
            if (!(sc(j) > 0)) sc(j) = 1.0;
        Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(J * sc.cwiseInverse().asDiagonal());
        if (qr.rank() < J.cols()) {
            f.status.stop(SolverReason::NoSolution, "singular Jacobian (no oscillation to fit?)");
            break;
        }
        Eigen::VectorXd dq = sc.cwiseInverse().asDiagonal() * qr.solve(r);
        double step = 1.0, Snew = S;
        Eigen::VectorXd qn = q;
        for (int h = 0; h < 30; ++h) {
            qn = q + step * dq;
            Snew = sse(p, qn);
            if (Snew <= S) break;
            step *= 0.5;
        }
        if (Snew > S) {  // no descent along the Gauss-Newton direction: at the minimum to rounding
            f.status.converged = true;
            f.status.stop(SolverReason::Converged, "converged (no further decrease)");
            break;
        }
        const double dw = std::fabs(qn(m) - q(m));
        f.status.stepNorm = (step * dq).norm();
        q = qn;
        S = Snew;
        if (dw <= o.frequencyTolerance * std::fabs(q(m))) {
            f.status.converged = true;
            f.status.stop(SolverReason::Converged, "converged");
            break;
        }
    }
    f.status.residualNorm = std::sqrt(S);
    if (!(q(m) > 0 && q(m) < units::kPi * fs)) {
        f.status.converged = false;
        f.status.stop(SolverReason::Diverged, "frequency left (0, Nyquist)");
    }
    finish(p, q, true, f);
    return f;
}

}  // namespace flutter::signal
