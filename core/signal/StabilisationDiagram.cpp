#include "core/signal/StabilisationDiagram.h"

#include "core/common/Units.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace flutter::signal {

double modalAssurance(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
    const double aa = a.squaredNorm(), bb = b.squaredNorm();
    if (!(aa > 0) || !(bb > 0)) return 0.0;
    return std::norm(a.dot(b)) / (aa * bb);
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<OrderPoles> realisationPoles(const Eigen::MatrixXd& h, int outputs,
                                         const std::vector<int>& orders, double rateHz) {
    std::vector<OrderPoles> out;
    const int l = outputs, rows = int(h.rows());
    if (l < 1 || rows < 2 * l || h.cols() < 1) return out;
    // Left singular vectors and values: from the SVD, or for a wide matrix (a decay's Hankel
    // matrix, thousands of columns) from the eigenvectors of H Hᵀ (l p × l p), s = √eigenvalue,
    // five times faster. Squaring the condition number leaves s accurate down to ~1e-7 s₀ on
    // that path (1e-12 on the SVD's): orders needing smaller singular values are skipped.
    Eigen::VectorXd s;
    Eigen::MatrixXd u;
    double floor = 1e-12;
    if (h.cols() > 4 * h.rows()) {
        Eigen::MatrixXd g = Eigen::MatrixXd::Zero(h.rows(), h.rows());
        g.selfadjointView<Eigen::Lower>().rankUpdate(h);
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(g.selfadjointView<Eigen::Lower>());
        if (eig.info() != Eigen::Success) return out;
        s = eig.eigenvalues().reverse().cwiseMax(0.0).cwiseSqrt();
        u = eig.eigenvectors().rowwise().reverse();
        floor = 1e-7;
    } else {
        Eigen::BDCSVD<Eigen::MatrixXd> svd(h, Eigen::ComputeThinU);
        s = svd.singularValues();
        u = svd.matrixU();
    }
    if (!(s.size() > 0 && s(0) > 0) || !std::isfinite(s(0))) return out;
    const int shiftRows = rows - l;
    for (int n : orders) {
        if (n < 1 || n > shiftRows || n > int(s.size()) || !(s(n - 1) > floor * s(0))) continue;
        const Eigen::MatrixXd obs = u.leftCols(n) * s.head(n).cwiseSqrt().asDiagonal();
        const Eigen::MatrixXd a =
            obs.topRows(shiftRows).colPivHouseholderQr().solve(obs.bottomRows(shiftRows));
        Eigen::EigenSolver<Eigen::MatrixXd> eig(a, true);
        if (eig.info() != Eigen::Success) continue;
        const Eigen::MatrixXcd shapes =
            obs.topRows(l).cast<std::complex<double>>() * eig.eigenvectors();
        OrderPoles op;
        op.order = n;
        for (int j = 0; j < n; ++j) {
            const std::complex<double> mu = eig.eigenvalues()(j);
            if (!(std::abs(mu) > 1e-12)) continue;
            op.lambda.push_back(std::log(mu) * rateHz);
            op.shapes.push_back(shapes.col(j));
        }
        out.push_back(std::move(op));
    }
    return out;
}

namespace {

struct Physical {
    double f, zeta;
    int pole;  // index into Diagram::poles
};

bool agrees(const DiagramPole& a, const Eigen::VectorXcd& sa, const DiagramPole& b,
            const Eigen::VectorXcd& sb, const StabilityCriteria& c) {
    return std::fabs(a.frequencyHz - b.frequencyHz) <= c.frequency * a.frequencyHz &&
           std::fabs(a.dampingRatio - b.dampingRatio) <=
               c.damping * std::max(std::fabs(a.dampingRatio), c.dampingFloor) &&
           1.0 - modalAssurance(sa, sb) <= c.shape;
}

PoleCluster makeCluster(const Diagram& d, const std::vector<int>& members,
                        const StabilityCriteria& crit) {
    PoleCluster c;
    c.poles = members;
    std::vector<double> f, z;
    for (int i : members) {
        f.push_back(d.poles[i].frequencyHz);
        z.push_back(d.poles[i].dampingRatio);
        c.orders.push_back(d.poles[i].order);
    }
    std::sort(c.orders.begin(), c.orders.end());
    c.orders.erase(std::unique(c.orders.begin(), c.orders.end()), c.orders.end());
    c.medianFrequencyHz = median(f);
    c.medianDampingRatio = median(z);
    c.minFrequencyHz = *std::min_element(f.begin(), f.end());
    c.maxFrequencyHz = *std::max_element(f.begin(), f.end());
    c.minDampingRatio = *std::min_element(z.begin(), z.end());
    c.maxDampingRatio = *std::max_element(z.begin(), z.end());
    // The representative: the pole nearest the medians, distances in units of the criteria.
    auto distance = [&](int i) {
        const double df =
            (d.poles[i].frequencyHz - c.medianFrequencyHz) / (crit.frequency * c.medianFrequencyHz);
        const double dz =
            (d.poles[i].dampingRatio - c.medianDampingRatio) /
            (crit.damping * std::max(std::fabs(c.medianDampingRatio), crit.dampingFloor));
        return df * df + dz * dz;
    };
    int best = members.front();
    for (int i : members)
        if (distance(i) < distance(best)) best = i;
    c.representative = best;
    c.order = d.poles[best].order;
    c.frequencyHz = d.poles[best].frequencyHz;
    c.dampingRatio = d.poles[best].dampingRatio;
    c.shape = d.shapes[best];
    return c;
}

}  // namespace

Diagram stabilisationDiagram(const std::vector<OrderPoles>& orders, const DiagramSettings& s) {
    Diagram d;
    std::vector<int> previous, current;  // pole indices of the previous and current order
    for (const OrderPoles& op : orders) {
        current.clear();
        for (std::size_t j = 0; j < op.lambda.size(); ++j) {
            const std::complex<double> lam = op.lambda[j];
            if (!(lam.imag() > 0) || !std::isfinite(std::abs(lam))) continue;
            DiagramPole p;
            p.order = op.order;
            p.frequencyHz = units::radPerSToHz(std::abs(lam));
            p.dampingRatio = -lam.real() / std::abs(lam);
            if (p.frequencyHz < s.minFrequencyHz || p.frequencyHz > s.maxFrequencyHz) continue;
            if (p.dampingRatio < s.minDampingRatio || p.dampingRatio > s.maxDampingRatio) continue;
            for (int q : previous)
                if (agrees(p, op.shapes[j], d.poles[q], d.shapes[q], s.criteria)) p.stable = true;
            current.push_back(int(d.poles.size()));
            d.poles.push_back(p);
            d.shapes.push_back(op.shapes[j]);
        }
        previous = current;
    }
    std::vector<int> stable;
    for (std::size_t i = 0; i < d.poles.size(); ++i)
        if (d.poles[i].stable) stable.push_back(int(i));
    std::sort(stable.begin(), stable.end(),
              [&](int a, int b) { return d.poles[a].frequencyHz < d.poles[b].frequencyHz; });
    std::vector<int> group;
    auto close = [&]() {
        if (group.empty()) return;
        PoleCluster c = makeCluster(d, group, s.criteria);
        if (int(c.orders.size()) >= s.minStableOrders) {
            for (int i : group) d.poles[i].cluster = int(d.clusters.size());
            d.clusters.push_back(std::move(c));
        }
        group.clear();
    };
    for (int i : stable) {
        if (!group.empty()) {
            const double fPrev = d.poles[group.back()].frequencyHz;
            if (d.poles[i].frequencyHz - fPrev > 2.0 * s.criteria.frequency * fPrev) close();
        }
        group.push_back(i);
    }
    close();
    return d;
}

}  // namespace flutter::signal
