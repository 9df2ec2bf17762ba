#include "core/aeroelastic/UgFlutter.h"

#include "core/aeroelastic/StripAerodynamics.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace flutter::aeroelastic {

using cd = std::complex<double>;

void UgOptions::validate() const {
    requirePositive("k_min", kMin);
    requirePositive("k_max", kMax);
    if (!(kMax > kMin)) throw InputError("k_max", InputError::str(kMax), "must exceed k_min");
    if (kPoints < 3 || kPoints > 100000)
        throw InputError("k_points", std::to_string(kPoints), "must be 3..100000");
    requireFinite("structural_damping", structuralDamping);
}

UgEigen ugEigen(const AeroelasticModel& m, double k) {
    const auto& S = m.structure();
    const double b = m.semiChord();
    const Eigen::MatrixXcd B =
        S.M.cast<cd>() + (m.rho() * b * b / (2 * k * k)) * linearOperator(m, k);
    const Eigen::MatrixXcd KB = S.K.cast<cd>().partialPivLu().solve(B);
    Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(KB);
    UgEigen e{es.eigenvalues(), es.eigenvectors()};
    for (int j = 0; j < e.vectors.cols(); ++j) e.vectors.col(j).normalize();
    return e;
}

namespace {

UgPoint pointFrom(cd Z, double k, double b) {
    UgPoint p;
    p.k = k;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (Z.real() > 0) {
        const double w = 1 / std::sqrt(Z.real());
        p.velocity = w * b / k;
        p.frequencyHz = units::radPerSToHz(w);
        p.damping = Z.imag() / Z.real();
    } else {
        p.velocity = p.frequencyHz = nan;
        p.damping = nan;
    }
    return p;
}

// Best permutation: perm[branch] = eigen index, maximising the summed overlaps.
std::vector<int> match(const Eigen::MatrixXcd& prev, const Eigen::MatrixXcd& next) {
    const int n = int(prev.cols());
    Eigen::MatrixXd S(n, n);
    for (int a = 0; a < n; ++a)
        for (int j = 0; j < n; ++j) S(a, j) = std::abs(prev.col(a).dot(next.col(j)));
    std::vector<int> p(n), best;
    std::iota(p.begin(), p.end(), 0);
    double bestScore = -1;
    do {
        double s = 0;
        for (int a = 0; a < n; ++a) s += S(a, p[a]);
        if (s > bestScore) {
            bestScore = s;
            best = p;
        }
    } while (std::next_permutation(p.begin(), p.end()));
    return best;
}

// Eigenpair of the branch continued from vector v at k (the closest eigenvector).
std::pair<cd, Eigen::VectorXcd> follow(const AeroelasticModel& m, double k,
                                       const Eigen::VectorXcd& v) {
    const UgEigen e = ugEigen(m, k);
    int best = 0;
    double bs = -1;
    for (int j = 0; j < e.Z.size(); ++j) {
        const double s = std::abs(v.dot(e.vectors.col(j)));
        if (s > bs) {
            bs = s;
            best = j;
        }
    }
    return {e.Z[best], e.vectors.col(best)};
}

std::string dominantMode(const AeroelasticModel& m, const Eigen::VectorXcd& v) {
    int best = 0;
    double bv = -1;
    for (int i = 0; i < v.size(); ++i) {
        const double e = std::norm(v[i]) * m.structure().M(i, i);
        if (e > bv) {
            bv = e;
            best = i;
        }
    }
    return structure::RitzModeSet::name(m.structure().modes.kind(best));
}

}  // namespace

std::optional<double> divergenceVelocity(const AeroelasticModel& m) {
    const Eigen::MatrixXd A0 = linearOperator(m, 0.0).real();
    const Eigen::MatrixXd KA = m.structure().K.partialPivLu().solve(A0);
    Eigen::EigenSolver<Eigen::MatrixXd> es(KA, false);
    double muMax = 0;
    for (int i = 0; i < es.eigenvalues().size(); ++i) {
        const cd mu = es.eigenvalues()[i];
        if (std::abs(mu.imag()) <= 1e-9 * std::abs(mu) && mu.real() > muMax) muMax = mu.real();
    }
    if (muMax <= 0) return std::nullopt;
    return std::sqrt(2 / (m.rho() * muMax));
}

UgResult analyzeUg(const AeroelasticModel& m, const UgOptions& opt,
                   const ProgressCallback& progress) {
    opt.validate();
    const int n = m.size();
    const double b = m.semiChord(), gs = opt.structuralDamping;
    UgResult res;
    res.branches.resize(n);
    std::vector<Eigen::VectorXcd> vec(n);
    std::vector<cd> lastZ(n);
    const double lr = std::log(opt.kMax / opt.kMin);
    double kPrev = opt.kMax;
    for (int s = 0; s < opt.kPoints; ++s) {
        const double k = opt.kMax * std::exp(-lr * s / (opt.kPoints - 1));
        const UgEigen e = ugEigen(m, k);
        std::vector<int> perm(n);
        if (s == 0) {
            std::iota(perm.begin(), perm.end(), 0);
            // Order the branches by in-vacuo-like frequency (largest Re Z = lowest ω first).
            std::sort(perm.begin(), perm.end(),
                      [&](int a, int c) { return e.Z[a].real() > e.Z[c].real(); });
        } else {
            Eigen::MatrixXcd prev(n, n);
            for (int a = 0; a < n; ++a) prev.col(a) = vec[a];
            perm = match(prev, e.vectors);
        }
        for (int a = 0; a < n; ++a) {
            const cd Z = e.Z[perm[a]];
            Eigen::VectorXcd v = e.vectors.col(perm[a]);
            const UgPoint p = pointFrom(Z, k, b);
            UgBranch& br = res.branches[a];
            if (s == 0) {
                br.index = a;
                br.startMode = dominantMode(m, v);
            } else {
                const UgPoint& q = br.points.back();
                const double g0 = q.damping - gs, g1 = p.damping - gs;
                // Onset: g rises through g_s as U grows (k falls).
                if (std::isfinite(g0) && std::isfinite(g1) && g0 < 0 && g1 >= 0 &&
                    p.velocity > q.velocity) {
                    double ka = kPrev, kb = k;  // g(ka) < gs ≤ g(kb)
                    Eigen::VectorXcd va = vec[a];
                    cd Zm = Z;
                    for (int it = 0; it < 60 && std::abs(ka - kb) > 1e-13 * kb; ++it) {
                        const double km = 0.5 * (ka + kb);
                        auto [z, vm] = follow(m, km, va);
                        const UgPoint pm = pointFrom(z, km, b);
                        Zm = z;
                        if (std::isfinite(pm.damping) && pm.damping - gs < 0) {
                            ka = km;
                            va = vm;
                        } else {
                            kb = km;
                        }
                    }
                    const double kf = 0.5 * (ka + kb);
                    const UgPoint pf = pointFrom(Zm, kf, b);
                    res.flutter.push_back({pf.velocity, pf.frequencyHz, kf, a, br.startMode});
                }
            }
            br.points.push_back(p);
            vec[a] = v;
            lastZ[a] = Z;
        }
        kPrev = k;
        if (progress && !progress(double(s + 1) / opt.kPoints, "U-g sweep")) throw Cancelled();
    }
    std::sort(res.flutter.begin(), res.flutter.end(),
              [](const FlutterPoint& a, const FlutterPoint& c) { return a.velocity < c.velocity; });
    res.divergenceVelocity = divergenceVelocity(m);
    res.status.converged = true;
    res.status.iterations = opt.kPoints;
    res.status.stop(res.flutter.empty() ? SolverReason::NoSolution : SolverReason::Converged,
                    res.flutter.empty() ? "no flutter crossing in the k range" : "converged");
    return res;
}

}  // namespace flutter::aeroelastic
