#include "core/signal/FreeDecay.h"

#include <Eigen/Dense>

#include <cmath>
#include <limits>

namespace flutter::signal {

Eigen::MatrixXd decayHankel(const std::vector<std::vector<double>>& y, std::size_t start,
                            std::size_t end, int blockRows) {
    const auto l = Eigen::Index(y.size());
    const auto p = Eigen::Index(blockRows);
    const Eigen::Index n = Eigen::Index(end) - Eigen::Index(start);
    const Eigen::Index q = n - p + 1;
    if (l == 0 || p < 1 || q < 1) return Eigen::MatrixXd(0, 0);
    Eigen::MatrixXd h(l * p, q);
    for (Eigen::Index a = 0; a < p; ++a)
        for (Eigen::Index c = 0; c < l; ++c) {
            const double* row = y[std::size_t(c)].data() + start + std::size_t(a);
            for (Eigen::Index b = 0; b < q; ++b) h(a * l + c, b) = row[b];
        }
    return h;
}

namespace {

// The decay model of FreeDecay.h: x = (β₁, ω₁, …, β_M, ω_M, then per channel o, a₁, b₁, …).
struct DecayModel {
    const std::vector<std::vector<double>>& y;
    double dt;
    int modes;
    Eigen::Index samples() const { return Eigen::Index(y.front().size()); }
    Eigen::Index channels() const { return Eigen::Index(y.size()); }
    Eigen::Index perChannel() const { return 1 + 2 * modes; }
    Eigen::Index parameters() const { return 2 * modes + channels() * perChannel(); }

    // Residuals (weighted) and, if jac, their Jacobian.
    void evaluate(const Eigen::VectorXd& x, const Eigen::VectorXd& w, Eigen::VectorXd& r,
                  Eigen::MatrixXd* jac) const {
        const Eigen::Index n = samples(), l = channels(), m = modes;
        r.resize(n * l);
        if (jac) jac->setZero(n * l, parameters());
        Eigen::VectorXd gc(m), gs(m);
        for (Eigen::Index k = 0; k < n; ++k) {
            const double t = double(k) * dt;
            for (Eigen::Index j = 0; j < m; ++j) {
                const double e = std::exp(x(2 * j) * t);
                gc(j) = e * std::cos(x(2 * j + 1) * t);
                gs(j) = e * std::sin(x(2 * j + 1) * t);
            }
            for (Eigen::Index c = 0; c < l; ++c) {
                const Eigen::Index base = 2 * m + c * perChannel(), row = c * n + k;
                double model = x(base);
                for (Eigen::Index j = 0; j < m; ++j)
                    model += x(base + 1 + 2 * j) * gc(j) + x(base + 2 + 2 * j) * gs(j);
                r(row) = w(c) * (y[std::size_t(c)][std::size_t(k)] - model);
                if (!jac) continue;
                auto& J = *jac;
                J(row, base) = -w(c);
                for (Eigen::Index j = 0; j < m; ++j) {
                    const double a = x(base + 1 + 2 * j), b = x(base + 2 + 2 * j);
                    J(row, 2 * j) = -w(c) * t * (a * gc(j) + b * gs(j));
                    J(row, 2 * j + 1) = -w(c) * t * (-a * gs(j) + b * gc(j));
                    J(row, base + 1 + 2 * j) = -w(c) * gc(j);
                    J(row, base + 2 + 2 * j) = -w(c) * gs(j);
                }
            }
        }
    }

    // Linear parameters at fixed poles (per channel least squares).
    void linearStart(Eigen::VectorXd& x) const {
        const Eigen::Index n = samples(), m = modes;
        Eigen::MatrixXd basis(n, perChannel());
        for (Eigen::Index k = 0; k < n; ++k) {
            const double t = double(k) * dt;
            basis(k, 0) = 1.0;
            for (Eigen::Index j = 0; j < m; ++j) {
                const double e = std::exp(x(2 * j) * t);
                basis(k, 1 + 2 * j) = e * std::cos(x(2 * j + 1) * t);
                basis(k, 2 + 2 * j) = e * std::sin(x(2 * j + 1) * t);
            }
        }
        const auto qr = basis.colPivHouseholderQr();
        for (Eigen::Index c = 0; c < channels(); ++c) {
            const Eigen::VectorXd yc =
                Eigen::Map<const Eigen::VectorXd>(y[std::size_t(c)].data(), n);
            x.segment(2 * m + c * perChannel(), perChannel()) = qr.solve(yc);
        }
    }
};

// Levenberg–Marquardt with the analytic Jacobian; returns the final cost ½‖r‖².
double minimise(const DecayModel& model, const Eigen::VectorXd& w, Eigen::VectorXd& x,
                SolverStatus& status) {
    Eigen::VectorXd r, rTrial;
    Eigen::MatrixXd jac;
    model.evaluate(x, w, r, &jac);
    double cost = 0.5 * r.squaredNorm(), mu = 1e-3;
    for (int it = 1; it <= 100; ++it) {
        const Eigen::MatrixXd jtj = jac.transpose() * jac;
        const Eigen::VectorXd g = jac.transpose() * r;
        bool accepted = false;
        for (int tries = 0; tries < 30 && !accepted; ++tries) {
            Eigen::MatrixXd a = jtj;
            a.diagonal() += mu * jtj.diagonal().cwiseMax(1e-300);
            const Eigen::VectorXd step = a.ldlt().solve(-g);
            const Eigen::VectorXd trial = x + step;
            model.evaluate(trial, w, rTrial, nullptr);
            const double trialCost = 0.5 * rTrial.squaredNorm();
            if (std::isfinite(trialCost) && trialCost <= cost) {
                const double decrease = (cost - trialCost) / std::max(cost, 1e-300);
                const double stepNorm = step.norm() / (1.0 + x.norm());
                x = trial;
                cost = trialCost;
                mu = std::max(mu / 10.0, 1e-12);
                accepted = true;
                status.iterations = it;
                status.stepNorm = stepNorm;
                if (decrease < 1e-13 || stepNorm < 1e-12) {
                    status.converged = true;
                    status.stop(SolverReason::Converged, "converged");
                    return cost;
                }
                model.evaluate(x, w, r, &jac);
            } else {
                mu *= 10.0;
            }
        }
        if (!accepted) {
            // No step reduces the cost: at the optimum to rounding.
            status.converged = true;
            status.stop(SolverReason::Converged, "converged (no further decrease)");
            return cost;
        }
    }
    status.stop(SolverReason::MaxIterations, "iteration limit (100)");
    return cost;
}

}  // namespace

DampedExponentialFit fitDampedExponentials(const std::vector<std::vector<double>>& y, double rateHz,
                                           const std::vector<std::complex<double>>& start) {
    DampedExponentialFit fit;
    const DecayModel model{y, 1.0 / rateHz, int(start.size())};
    const Eigen::Index l = model.channels(), n = y.empty() ? 0 : model.samples();
    const Eigen::Index params = y.empty() ? 0 : model.parameters();
    if (start.empty() || n * l <= params) {
        fit.status.stop(SolverReason::NoSolution, "fewer samples than parameters");
        return fit;
    }
    Eigen::VectorXd x = Eigen::VectorXd::Zero(params);
    for (std::size_t j = 0; j < start.size(); ++j) {
        x(Eigen::Index(2 * j)) = start[j].real();
        x(Eigen::Index(2 * j + 1)) = start[j].imag();
    }
    model.linearStart(x);
    Eigen::VectorXd w = Eigen::VectorXd::Ones(l), r;
    minimise(model, w, x, fit.status);
    // Reweight each channel by its residual variance, then fit again.
    model.evaluate(x, w, r, nullptr);
    for (Eigen::Index c = 0; c < l; ++c) {
        const double var = r.segment(c * n, n).squaredNorm() / double(n);
        w(c) = var > 0 ? 1.0 / std::sqrt(var) : 1.0;
    }
    fit.status = SolverStatus{};
    minimise(model, w, x, fit.status);
    Eigen::MatrixXd jac;
    model.evaluate(x, w, r, &jac);
    fit.dof = int(n * l - params);
    const double s2 = r.squaredNorm() / fit.dof;
    fit.residualRms = std::sqrt(s2);
    const Eigen::MatrixXd jtj = jac.transpose() * jac;
    Eigen::FullPivLU<Eigen::MatrixXd> lu(jtj);
    const Eigen::Index m2 = 2 * Eigen::Index(start.size());
    if (!lu.isInvertible()) {
        fit.covariance =
            Eigen::MatrixXd::Constant(m2, m2, std::numeric_limits<double>::quiet_NaN());
        fit.status.stop(SolverReason::SingularJacobian, "the fit's normal matrix is singular");
    } else {
        fit.covariance = (s2 * lu.inverse()).topLeftCorner(m2, m2);
    }
    for (Eigen::Index j = 0; j < Eigen::Index(start.size()); ++j)
        fit.lambda.emplace_back(x(2 * j), std::fabs(x(2 * j + 1)));
    return fit;
}

}  // namespace flutter::signal
