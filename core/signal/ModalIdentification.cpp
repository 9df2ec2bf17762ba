#include "core/signal/ModalIdentification.h"

#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/numerics/StudentT.h"
#include "core/signal/FreeDecay.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace flutter::signal {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kMaxBlockRows = 100;
constexpr int kStartLag = 1;  // lag 0 holds the measurement noise

std::string fmt(double v, int precision = 4) {
    std::ostringstream os;
    os.precision(precision);
    os << v;
    return os.str();
}

}  // namespace

std::string toString(IdentificationMethod m) {
    return m == IdentificationMethod::FreeDecay ? "free_decay" : "ssi_cov";
}

double IdentifiedMode::decayRate() const { return -dampingRatio * units::hzToRadPerS(frequencyHz); }

double IdentifiedMode::dampedAngularFrequency() const {
    return units::hzToRadPerS(frequencyHz) *
           std::sqrt(std::max(0.0, 1.0 - dampingRatio * dampingRatio));
}

const IdentifiedMode* ModalIdentification::mode(const std::string& label) const {
    for (const auto& m : modes)
        if (m.label == label && m.found) return &m;
    return nullptr;
}

void ModalIdentificationOptions::validate() const {
    requireFinite("minimum frequency [Hz]", minFrequencyHz);
    requireFinite("maximum frequency [Hz]", maxFrequencyHz);
    if (minFrequencyHz < 0)
        throw InputError("minimum frequency [Hz]", InputError::str(minFrequencyHz),
                         "must not be negative");
    if (maxFrequencyHz > 0 && maxFrequencyHz <= minFrequencyHz)
        throw InputError("maximum frequency [Hz]", InputError::str(maxFrequencyHz),
                         "must exceed the minimum frequency (" + InputError::str(minFrequencyHz) +
                             ")");
    for (const ModeBand& b : modes) {
        if (b.label.empty()) throw InputError("mode band label", "", "must not be empty");
        if (!(b.minHz >= 0) || !(b.maxHz > b.minHz) || !std::isfinite(b.maxHz))
            throw InputError("mode band " + b.label + " [Hz]",
                             InputError::str(b.minHz) + " to " + InputError::str(b.maxHz),
                             "needs 0 ≤ min < max, finite");
    }
    if (minOrder < 1 || maxOrder < minOrder || orderStep < 1)
        throw InputError("model orders",
                         InputError::str(minOrder) + " to " + InputError::str(maxOrder) + " step " +
                             InputError::str(orderStep),
                         "need 1 ≤ min ≤ max and a step ≥ 1");
    if (blockRows < 0 || blockRows > kMaxBlockRows)
        throw InputError("block rows", InputError::str(blockRows),
                         "must be 0 (automatic) to " + InputError::str(kMaxBlockRows));
    if (!(stability.frequency > 0) || !(stability.damping > 0) || !(stability.shape >= 0))
        throw InputError("stability criteria",
                         InputError::str(stability.frequency) + ", " +
                             InputError::str(stability.damping) + ", " +
                             InputError::str(stability.shape),
                         "frequency and damping tolerances must be positive, shape ≥ 0");
    if (minStableOrders < 1)
        throw InputError("minimum stable orders", InputError::str(minStableOrders),
                         "must be at least 1");
    if (!(maxDampingRatio > 0) || maxDampingRatio >= 1)
        throw InputError("maximum damping ratio", InputError::str(maxDampingRatio),
                         "must lie in (0, 1)");
    if (!(coverage > 0) || !(coverage < 1))
        throw InputError("coverage", InputError::str(coverage), "must lie in (0, 1)");
    if (segments < 2)
        throw InputError("jackknife segments", InputError::str(segments), "must be at least 2");
    requireFinite("decay start [s]", decayStartS);
    requireFinite("decay duration [s]", decayDurationS);
}

namespace {

// What both methods decide from the rate and the options before looking at the data.
struct Setup {
    double rate = 0, analysisRate = 0;
    int decimation = 1, blockRows = 0, channels = 0;
    std::vector<int> orders;
    DiagramSettings diagram;
    std::vector<ModeBand> bands;  // asked for (empty: the default pair)
};

Setup makeSetup(double fs, int channels, const ModalIdentificationOptions& o, bool allowGrowth) {
    Setup s;
    s.rate = fs;
    s.channels = channels;
    s.decimation = decimationFactor(fs, o.maxFrequencyHz);
    s.analysisRate = fs / s.decimation;
    const double maxHz = o.maxFrequencyHz > 0 ? o.maxFrequencyHz : 0.4 * fs;
    if (o.minFrequencyHz >= maxHz)
        throw InputError("minimum frequency [Hz]", InputError::str(o.minFrequencyHz),
                         "must lie below the analysed band's top (" + InputError::str(maxHz) +
                             " Hz)");
    const double fRef = o.minFrequencyHz > 0 ? o.minFrequencyHz : maxHz / 10.0;
    int p = o.blockRows;
    if (p == 0) {
        p = int(std::ceil(s.analysisRate / fRef));
        p = std::max(p, (o.maxOrder + channels - 1) / channels + 1);
        p = std::min(p, kMaxBlockRows);
    }
    s.blockRows = std::max(p, 2);
    for (int n = o.minOrder; n <= o.maxOrder; n += o.orderStep) s.orders.push_back(n);
    s.diagram.minFrequencyHz = o.minFrequencyHz;
    s.diagram.maxFrequencyHz = maxHz;
    s.diagram.maxDampingRatio = o.maxDampingRatio;
    s.diagram.minDampingRatio = allowGrowth ? -o.maxDampingRatio : 0.0;
    s.diagram.criteria = o.stability;
    s.diagram.minStableOrders = o.minStableOrders;
    s.bands = o.modes;
    return s;
}

std::vector<int> channelIndices(const TimeHistory& h, const std::vector<std::string>& names) {
    std::vector<int> idx;
    if (names.empty())
        for (std::size_t i = 0; i < h.channels.size(); ++i) idx.push_back(int(i));
    for (const std::string& n : names) {
        const int i = h.channelIndex(n);
        if (i < 0) throw InputError("identification channel", n, "is not in the record");
        idx.push_back(i);
    }
    return idx;
}

// Which cluster each asked-for mode takes; the rest are "other" modes.
struct Assignment {
    std::vector<ModeBand> bands;  // resolved labels (and bands, 0..inf for the default)
    std::vector<int> cluster;     // per band, −1 if none
    std::vector<std::string> reason;
    std::vector<int> others;
};

bool betterSupported(const PoleCluster& a, const PoleCluster& b) {
    if (a.orders.size() != b.orders.size()) return a.orders.size() > b.orders.size();
    return a.poles.size() > b.poles.size();
}

Assignment assignModes(const Diagram& d, const std::vector<ModeBand>& asked) {
    Assignment a;
    std::vector<bool> taken(d.clusters.size(), false);
    if (!asked.empty()) {
        a.bands = asked;
        for (const ModeBand& b : asked) {
            int best = -1;
            for (std::size_t c = 0; c < d.clusters.size(); ++c) {
                const PoleCluster& pc = d.clusters[c];
                if (taken[c] || pc.frequencyHz < b.minHz || pc.frequencyHz > b.maxHz) continue;
                if (best < 0 || betterSupported(pc, d.clusters[std::size_t(best)])) best = int(c);
            }
            if (best >= 0) taken[std::size_t(best)] = true;
            a.cluster.push_back(best);
            a.reason.push_back(best >= 0 ? ""
                                         : "no stable mode between " + fmt(b.minHz) + " and " +
                                               fmt(b.maxHz) + " Hz");
        }
    } else {
        a.bands = {{"1B", 0, 0}, {"1T", 0, 0}};
        std::vector<int> order(d.clusters.size());
        for (std::size_t c = 0; c < order.size(); ++c) order[c] = int(c);
        std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
            return betterSupported(d.clusters[std::size_t(x)], d.clusters[std::size_t(y)]);
        });
        if (order.size() >= 2) {
            int lo = order[0], hi = order[1];
            if (d.clusters[std::size_t(lo)].frequencyHz > d.clusters[std::size_t(hi)].frequencyHz)
                std::swap(lo, hi);
            a.cluster = {lo, hi};
            a.reason = {"", ""};
            taken[std::size_t(lo)] = taken[std::size_t(hi)] = true;
        } else {
            a.cluster = {-1, -1};
            const std::string why = order.empty()
                                        ? "no stable mode"
                                        : "only one stable mode; give frequency bands to name it";
            a.reason = {why, why};
        }
    }
    for (std::size_t c = 0; c < d.clusters.size(); ++c)
        if (!taken[c]) a.others.push_back(int(c));
    return a;
}

// A mode as the diagram shows it (uncertainty filled in later).
IdentifiedMode modeFromCluster(const PoleCluster& c, const std::string& label,
                               const std::vector<double>& channelScale) {
    IdentifiedMode m;
    m.label = label;
    m.found = true;
    m.frequencyHz = c.frequencyHz;
    m.dampingRatio = c.dampingRatio;
    m.stableOrders = c.orders;
    m.modelOrder = c.order;
    m.minFrequencyHz = c.minFrequencyHz;
    m.maxFrequencyHz = c.maxFrequencyHz;
    m.minDampingRatio = c.minDampingRatio;
    m.maxDampingRatio = c.maxDampingRatio;
    Eigen::VectorXcd phi = c.shape;
    for (Eigen::Index i = 0; i < phi.size(); ++i) phi(i) *= channelScale[std::size_t(i)];
    Eigen::Index big = 0;
    for (Eigen::Index i = 0; i < phi.size(); ++i)
        if (std::abs(phi(i)) > std::abs(phi(big))) big = i;
    if (std::abs(phi(big)) > 0) phi /= phi(big);
    m.shape.assign(phi.data(), phi.data() + phi.size());
    return m;
}

void fillModes(ModalIdentification& r, const Diagram& d, const Assignment& a,
               const std::vector<double>& scale) {
    r.diagram = d.poles;
    r.modes.clear();
    r.otherModes.clear();
    for (std::size_t b = 0; b < a.bands.size(); ++b) {
        if (a.cluster[b] >= 0) {
            r.modes.push_back(
                modeFromCluster(d.clusters[std::size_t(a.cluster[b])], a.bands[b].label, scale));
        } else {
            IdentifiedMode m;
            m.label = a.bands[b].label;
            m.reason = a.reason[b];
            r.modes.push_back(m);
        }
    }
    for (int c : a.others) {
        const PoleCluster& pc = d.clusters[std::size_t(c)];
        r.otherModes.push_back(
            modeFromCluster(pc, "mode at " + fmt(pc.frequencyHz) + " Hz", scale));
    }
}

double tQuantile(double coverage, int dof) {
    return stats::studentTQuantile(0.5 * (1.0 + coverage), double(dof));
}

void setHalfWidths(IdentifiedMode& m, double coverage) {
    if (m.dof < 1 || !(m.frequencySE > 0 || m.dampingSE > 0)) return;
    const double t = tQuantile(coverage, m.dof);
    m.frequencyHalfWidth = t * m.frequencySE;
    m.dampingHalfWidth = t * m.dampingSE;
}

// A mode is resolved when its frequency is known better than its half-power half-bandwidth,
// SE(f) < max(|ζ|, 0.001) f, and (for a stationary response, which a growing mode cannot
// give) when ζ > 0: otherwise the data cannot tell it from a fluctuation of the spectrum.
// Checked only where there is an uncertainty; unresolved asked-for modes are reported not
// found (their numbers kept, with the reason), unresolved other modes are dropped.
bool resolved(IdentifiedMode& m, bool stationary) {
    if (!m.found || m.dof == 0) return true;
    const double halfBand = std::max(std::fabs(m.dampingRatio), 1e-3) * m.frequencyHz;
    std::string why;
    if (stationary && !(m.dampingRatio > 0))
        why = "damping ratio " + fmt(m.dampingRatio) + " ≤ 0 in a stationary response";
    else if (!(m.frequencySE < halfBand))
        why = "frequency SE " + fmt(m.frequencySE) +
              " Hz not below the half-power half-bandwidth " + fmt(halfBand) + " Hz";
    if (why.empty()) return true;
    m.found = false;
    m.reason = "not resolved at " + fmt(m.frequencyHz) + " Hz: " + why;
    return false;
}

void checkResolved(ModalIdentification& r) {
    const bool stationary = r.method == IdentificationMethod::CovarianceSsi;
    for (auto& m : r.modes) resolved(m, stationary);
    std::vector<IdentifiedMode> kept;
    for (auto& m : r.otherModes)
        if (resolved(m, stationary)) kept.push_back(m);
    r.otherModes = kept;
    for (std::size_t k = 0; k < r.modes.size(); ++k)
        if (!r.modes[k].found && r.covariance.rows() == 2 * Eigen::Index(r.modes.size())) {
            r.covariance.row(2 * Eigen::Index(k)).setConstant(kNaN);
            r.covariance.row(2 * Eigen::Index(k) + 1).setConstant(kNaN);
            r.covariance.col(2 * Eigen::Index(k)).setConstant(kNaN);
            r.covariance.col(2 * Eigen::Index(k) + 1).setConstant(kNaN);
        }
}

// Status from the modes: Converged when each asked-for mode has its uncertainty.
void finishStatus(ModalIdentification& r) {
    checkResolved(r);
    int found = 0, withUncertainty = 0;
    std::string missing;
    for (const auto& m : r.modes) {
        if (m.found) ++found;
        if (m.found && m.dof > 0) ++withUncertainty;
        if (!m.found)
            missing += (missing.empty() ? "" : "; ") + m.label + ": " + m.reason;
        else if (m.dof == 0)
            missing += (missing.empty() ? "" : "; ") + m.label + ": " + m.reason;
    }
    const int asked = int(r.modes.size());
    r.status.iterations = 0;
    if (found == 0) {
        r.status.converged = false;
        r.status.stop(SolverReason::NoSolution, "no mode identified (" + missing + ")");
    } else if (withUncertainty < asked) {
        r.status.converged = false;
        r.status.stop(SolverReason::Partial, std::to_string(found) + " of " +
                                                 std::to_string(asked) + " modes identified, " +
                                                 std::to_string(withUncertainty) +
                                                 " with an uncertainty (" + missing + ")");
    } else {
        r.status.converged = true;
        r.status.stop(SolverReason::Converged, "converged");
    }
}

// Every asked-for mode not found, for one reason that stops the analysis before it starts.
void stopEarly(ModalIdentification& r, const Setup& s, SolverReason code, const std::string& why) {
    r.modes.clear();
    const std::vector<ModeBand> bands =
        s.bands.empty() ? std::vector<ModeBand>{{"1B", 0, 0}, {"1T", 0, 0}} : s.bands;
    for (const ModeBand& b : bands) {
        IdentifiedMode m;
        m.label = b.label;
        m.reason = why;
        r.modes.push_back(m);
    }
    r.covariance = Eigen::MatrixXd::Constant(2 * Eigen::Index(bands.size()),
                                             2 * Eigen::Index(bands.size()), kNaN);
    r.status.converged = false;
    r.status.stop(code, why);
}

void describeSetup(ModalIdentification& r, const Setup& s, IdentificationMethod m,
                   const std::vector<std::string>& channels, double coverage) {
    r.method = m;
    r.channels = channels;
    r.sampleRateHz = s.rate;
    r.analysisRateHz = s.analysisRate;
    r.decimation = s.decimation;
    r.blockRows = s.blockRows;
    r.coverage = coverage;
}

}  // namespace

// ---------------------------------------------------------------- output-only (SSI-cov)

namespace {

// The block Toeplitz matrix of a set of correlations, channels scaled to unit variance.
Eigen::MatrixXd scaledToeplitz(const std::vector<Eigen::MatrixXd>& r,
                               const std::vector<double>& scale, const Setup& s) {
    const auto l = Eigen::Index(scale.size());
    Eigen::VectorXd inv(l);
    for (Eigen::Index c = 0; c < l; ++c)
        inv(c) = scale[std::size_t(c)] > 0 ? 1.0 / scale[std::size_t(c)] : 0.0;
    std::vector<Eigen::MatrixXd> rn(r.size());
    for (std::size_t i = 0; i < r.size(); ++i) rn[i] = inv.asDiagonal() * r[i] * inv.asDiagonal();
    return blockToeplitz(rn, kStartLag, s.blockRows);
}

// The correlation functions R_i(a, b), i = s0 … maxLag, of the channels scaled to unit
// variance, as l² sequences: each is a free decay of the same modes (FreeDecay.h).
std::vector<std::vector<double>> correlationSequences(const std::vector<Eigen::MatrixXd>& r,
                                                      const std::vector<double>& scale) {
    const std::size_t l = scale.size();
    std::vector<std::vector<double>> seq(l * l);
    for (std::size_t i = std::size_t(kStartLag); i < r.size(); ++i)
        for (std::size_t a = 0; a < l; ++a)
            for (std::size_t b = 0; b < l; ++b) {
                const double sab = scale[a] * scale[b];
                seq[a * l + b].push_back(sab > 0 ? r[i](Eigen::Index(a), Eigen::Index(b)) / sab
                                                 : 0.0);
            }
    return seq;
}

// The least-squares fit of the modes to the correlation functions, from `start`; false if it
// fails or a pole moves by more than 10% from its start.
bool fitCorrelations(const std::vector<Eigen::MatrixXd>& r, const std::vector<double>& scale,
                     double rate, const std::vector<std::complex<double>>& start,
                     std::vector<std::complex<double>>& out, std::string& why) {
    const DampedExponentialFit fit =
        fitDampedExponentials(correlationSequences(r, scale), rate, start);
    why = fit.status.reason;
    if (!fit.status.converged) return false;
    for (std::size_t k = 0; k < start.size(); ++k)
        if (!(std::fabs(std::abs(fit.lambda[k]) - std::abs(start[k])) < 0.1 * std::abs(start[k]))) {
            why = "a pole left its start by more than 10%";
            return false;
        }
    out = fit.lambda;
    return true;
}

// λ from a mode's natural frequency and damping ratio.
std::complex<double> poleOf(double fHz, double zeta) {
    const double wn = units::hzToRadPerS(fHz);
    return {-zeta * wn, wn * std::sqrt(std::max(0.0, 1.0 - zeta * zeta))};
}

double frequencyOf(std::complex<double> lam) { return units::radPerSToHz(std::abs(lam)); }
double dampingOf(std::complex<double> lam) { return -lam.real() / std::abs(lam); }

// Jackknife variance (J−1)/J Σ (θ_j − θ̄)(φ_j − φ̄) over the replicates where both exist.
double jackknifeCovariance(const std::vector<double>& a, const std::vector<double>& b, int& n) {
    double ma = 0, mb = 0;
    n = 0;
    for (std::size_t j = 0; j < a.size(); ++j)
        if (std::isfinite(a[j]) && std::isfinite(b[j])) ma += a[j], mb += b[j], ++n;
    if (n < 2) return kNaN;
    ma /= n, mb /= n;
    double s = 0;
    for (std::size_t j = 0; j < a.size(); ++j)
        if (std::isfinite(a[j]) && std::isfinite(b[j])) s += (a[j] - ma) * (b[j] - mb);
    return s * double(n - 1) / double(n);
}

// The modes a least-squares fit models, in fit order: the asked-for ones found, then (with
// `withOthers`) the other modes stable at no fewer than half the diagram's orders — a weakly
// supported numerical cluster next to a mode would otherwise share its correlation functions.
std::vector<IdentifiedMode*> foundModes(ModalIdentification& r, bool withOthers,
                                        std::size_t orders) {
    std::vector<IdentifiedMode*> all;
    for (auto& m : r.modes)
        if (m.found) all.push_back(&m);
    if (withOthers)
        for (auto& m : r.otherModes)
            if (2 * m.stableOrders.size() >= orders) all.push_back(&m);
    return all;
}

// Refines the modes on the whole record's correlations (all stable modes; if that fails, the
// asked-for ones alone) and returns the modes fitted, or none.
std::vector<IdentifiedMode*> refineOnCorrelations(ModalIdentification& r,
                                                  const std::vector<Eigen::MatrixXd>& rr,
                                                  const std::vector<double>& scale, const Setup& s,
                                                  std::vector<std::complex<double>>& lambda) {
    std::string why;
    for (int attempt = 0; attempt < 2; ++attempt) {
        std::vector<IdentifiedMode*> all = foundModes(r, attempt == 0, s.orders.size());
        if (attempt == 1 && all.size() == foundModes(r, true, s.orders.size()).size()) break;
        std::vector<std::complex<double>> start;
        for (auto* m : all) start.push_back(poleOf(m->frequencyHz, m->dampingRatio));
        if (fitCorrelations(rr, scale, s.analysisRate, start, lambda, why)) {
            for (std::size_t k = 0; k < all.size(); ++k) {
                all[k]->frequencyHz = frequencyOf(lambda[k]);
                all[k]->dampingRatio = dampingOf(lambda[k]);
            }
            for (auto& m : r.otherModes)
                if (std::find(all.begin(), all.end(), &m) == all.end())
                    m.reason = "not in the least-squares fit (stable at fewer than half the "
                               "orders): the stabilisation diagram's estimate, no uncertainty";
            return all;
        }
    }
    for (auto* m : foundModes(r, true, s.orders.size()))
        m->reason = "the least-squares fit of the correlation functions failed (" + why +
                    "): the stabilisation diagram's estimate, no uncertainty";
    return {};
}

void jackknife(ModalIdentification& r, const CorrelationSums& sums,
               const std::vector<double>& scale, const Setup& s,
               const std::vector<IdentifiedMode*>& all,
               const std::vector<std::complex<double>>& lambda) {
    const int segments = int(sums.segmentCount());
    r.segments = segments;
    std::vector<std::vector<double>> f(all.size(), std::vector<double>(segments, kNaN));
    std::vector<std::vector<double>> z = f;
    std::vector<std::complex<double>> lj;
    std::string why;
    for (int j = 0; j < segments; ++j) {
        if (!fitCorrelations(sums.correlations(j), scale, s.analysisRate, lambda, lj, why))
            continue;
        for (std::size_t k = 0; k < all.size(); ++k) {
            f[k][std::size_t(j)] = frequencyOf(lj[k]);
            z[k][std::size_t(j)] = dampingOf(lj[k]);
        }
    }
    for (std::size_t k = 0; k < all.size(); ++k) {
        IdentifiedMode& m = *all[k];
        int n = 0;
        const double vf = jackknifeCovariance(f[k], f[k], n);
        const double vz = jackknifeCovariance(z[k], z[k], n);
        m.replicates = n;
        if (n < 3) {
            m.reason = "fitted in " + std::to_string(n) + " of " + std::to_string(segments) +
                       " leave-one-segment-out replicates: no uncertainty";
            continue;
        }
        if (n < segments)
            m.reason = "fitted in " + std::to_string(n) + " of " + std::to_string(segments) +
                       " leave-one-segment-out replicates";
        m.frequencySE = std::sqrt(vf);
        m.dampingSE = std::sqrt(vz);
        m.dof = n - 1;
        setHalfWidths(m, r.coverage);
    }
    // Covariance of (f, ζ) over the asked-for modes (`all` starts with the found ones).
    const auto nm = Eigen::Index(r.modes.size());
    r.covariance = Eigen::MatrixXd::Constant(2 * nm, 2 * nm, kNaN);
    std::vector<int> slot(r.modes.size(), -1);
    for (std::size_t k = 0, j = 0; k < r.modes.size(); ++k)
        if (r.modes[k].found) slot[k] = int(j++);
    for (Eigen::Index a = 0; a < 2 * nm; ++a)
        for (Eigen::Index b = 0; b < 2 * nm; ++b) {
            const int sa = slot[std::size_t(a / 2)], sb = slot[std::size_t(b / 2)];
            if (sa < 0 || sb < 0) continue;
            int n = 0;
            const double c = jackknifeCovariance((a % 2 ? z : f)[std::size_t(sa)],
                                                 (b % 2 ? z : f)[std::size_t(sb)], n);
            if (n >= 3) r.covariance(a, b) = c;
        }
}

}  // namespace

struct OutputOnlyIdentifier::State {
    ModalIdentificationOptions options;
    std::vector<std::string> channels;
    Setup setup;
    Decimator decimator;
    CorrelationSums sums;
    std::vector<double> out;
    std::size_t received = 0;
    State(std::vector<std::string> names, const ModalIdentificationOptions& o, const Setup& s,
          std::size_t segmentLength)
        : options(o), channels(std::move(names)), setup(s),
          decimator(s.decimation, channels.size()),
          sums(channels.size(), kStartLag + 2 * s.blockRows - 2, segmentLength) {}
};

OutputOnlyIdentifier::OutputOnlyIdentifier(double sampleRateHz, std::vector<std::string> channels,
                                           const ModalIdentificationOptions& options,
                                           double segmentDurationS) {
    options.validate();
    requirePositive("sample rate [Hz]", sampleRateHz);
    requirePositive("segment duration [s]", segmentDurationS);
    if (channels.empty()) throw InputError("identification channels", "none", "need at least one");
    const Setup s = makeSetup(sampleRateHz, int(channels.size()), options, false);
    const double samples = std::round(segmentDurationS * s.analysisRate);
    const std::size_t segmentLength = std::size_t(std::max(1.0, samples));
    s_ = std::make_unique<State>(std::move(channels), options, s, segmentLength);
}

OutputOnlyIdentifier::~OutputOnlyIdentifier() = default;
OutputOnlyIdentifier::OutputOnlyIdentifier(OutputOnlyIdentifier&&) noexcept = default;
OutputOnlyIdentifier& OutputOnlyIdentifier::operator=(OutputOnlyIdentifier&&) noexcept = default;

void OutputOnlyIdentifier::push(const double* frame) {
    ++s_->received;
    if (s_->decimator.push(frame, s_->out)) s_->sums.push(s_->out.data());
}

void OutputOnlyIdentifier::append(const TimeHistory& chunk) {
    chunk.validate();
    std::vector<int> idx = channelIndices(chunk, s_->channels);
    std::vector<double> frame(idx.size());
    for (std::size_t k = 0; k < chunk.frames(); ++k) {
        for (std::size_t c = 0; c < idx.size(); ++c)
            frame[c] = chunk.channels[std::size_t(idx[c])].samples[k];
        push(frame.data());
    }
}

double OutputOnlyIdentifier::receivedDurationS() const {
    return double(s_->received) / s_->setup.rate;
}

ModalIdentification OutputOnlyIdentifier::identify() const {
    const Setup& s = s_->setup;
    ModalIdentification r;
    describeSetup(r, s, IdentificationMethod::CovarianceSsi, s_->channels, s_->options.coverage);
    const CorrelationSums& sums = s_->sums;
    const std::size_t n = sums.samples(), lags = std::size_t(sums.maxLag()) + 1;
    r.analysedStartS = double(s_->decimator.halfLength()) / s.rate;
    r.analysedDurationS = double(n) / s.analysisRate;
    if (n < 4 * lags) {
        stopEarly(r, s, SolverReason::NoSolution,
                  "record too short: " + std::to_string(n) + " samples at " + fmt(s.analysisRate) +
                      " Hz after decimation, needs at least " + std::to_string(4 * lags) + " for " +
                      std::to_string(s.blockRows) + " block rows");
        return r;
    }
    const std::vector<Eigen::MatrixXd> rr = sums.correlations(-1);
    std::vector<double> scale(s_->channels.size());
    double biggest = 0;
    for (std::size_t c = 0; c < scale.size(); ++c) {
        scale[c] = std::sqrt(std::max(0.0, rr[0](Eigen::Index(c), Eigen::Index(c))));
        biggest = std::max(biggest, scale[c]);
    }
    for (double& v : scale)
        if (v <= 1e-12 * biggest) v = 0;
    if (!(biggest > 0)) {
        stopEarly(r, s, SolverReason::NoSolution, "constant signal: no channel varies");
        return r;
    }
    const Diagram d = stabilisationDiagram(
        realisationPoles(scaledToeplitz(rr, scale, s), int(scale.size()), s.orders, s.analysisRate),
        s.diagram);
    fillModes(r, d, assignModes(d, s.bands), scale);
    r.covariance = Eigen::MatrixXd::Constant(2 * Eigen::Index(r.modes.size()),
                                             2 * Eigen::Index(r.modes.size()), kNaN);
    std::vector<std::complex<double>> lambda;
    const std::vector<IdentifiedMode*> fitted = refineOnCorrelations(r, rr, scale, s, lambda);
    if (!fitted.empty() && sums.segmentCount() < 3) {
        for (auto* m : fitted) m->reason = "fewer than 3 segments: no uncertainty";
    } else if (!fitted.empty()) {
        jackknife(r, sums, scale, s, fitted, lambda);
    }
    finishStatus(r);
    return r;
}

ModalIdentification identifyOutputOnly(const TimeHistory& h,
                                       const ModalIdentificationOptions& options) {
    options.validate();
    h.validate();
    const std::vector<int> idx = channelIndices(h, options.channels);
    std::vector<std::string> names;
    for (int i : idx) names.push_back(h.channels[std::size_t(i)].name);
    const Setup s = makeSetup(h.sampleRateHz, int(idx.size()), options, false);
    const std::size_t outputs = Decimator::outputCount(h.frames(), s.decimation);
    const std::size_t perSegment = std::max<std::size_t>(
        1, (outputs + std::size_t(options.segments) - 1) / std::size_t(options.segments));
    OutputOnlyIdentifier engine(h.sampleRateHz, names, options,
                                double(perSegment) / s.analysisRate);
    engine.append(h);
    return engine.identify();
}

// ---------------------------------------------------------------- free decay

namespace {

// The sample of the largest excursion: each channel's deviation from the mean of the record's
// last quarter (where the decay has died out or averages to its offset), scaled by its RMS.
std::size_t largestExcursion(const std::vector<std::vector<double>>& y) {
    const std::size_t n = y.front().size();
    std::vector<double> energy(n, 0.0);
    for (const auto& c : y) {
        double mean = 0;
        const std::size_t from = n - std::max<std::size_t>(1, n / 4);
        for (std::size_t k = from; k < n; ++k) mean += c[k];
        mean /= double(n - from);
        double ms = 0;
        for (double v : c) ms += (v - mean) * (v - mean);
        ms /= double(n);
        if (!(ms > 0)) continue;
        for (std::size_t k = 0; k < n; ++k) energy[k] += (c[k] - mean) * (c[k] - mean) / ms;
    }
    return std::size_t(std::max_element(energy.begin(), energy.end()) - energy.begin());
}

// (f, ζ) and their covariance from (β, ω) and theirs: f = |λ|/2π, ζ = −β/|λ|.
void refineMode(IdentifiedMode& m, std::complex<double> lam, const Eigen::Matrix2d& cov) {
    const double b = lam.real(), w = lam.imag(), a = std::abs(lam);
    m.frequencyHz = units::radPerSToHz(a);
    m.dampingRatio = -b / a;
    Eigen::Matrix2d jac;
    jac << b / (2 * units::kPi * a), w / (2 * units::kPi * a), -w * w / (a * a * a),
        b * w / (a * a * a);
    const Eigen::Matrix2d c = jac * cov * jac.transpose();
    m.frequencySE = std::sqrt(std::max(0.0, c(0, 0)));
    m.dampingSE = std::sqrt(std::max(0.0, c(1, 1)));
}

void fitDecay(ModalIdentification& r, const std::vector<std::vector<double>>& ys, double rate,
              std::size_t orders) {
    const std::vector<IdentifiedMode*> all = foundModes(r, true, orders);
    std::vector<std::complex<double>> start;
    for (auto* m : all) start.push_back(poleOf(m->frequencyHz, m->dampingRatio));
    const DampedExponentialFit fit = fitDampedExponentials(ys, rate, start);
    bool ok = fit.status.converged && fit.covariance.allFinite();
    for (std::size_t k = 0; ok && k < all.size(); ++k)
        ok = std::fabs(std::abs(fit.lambda[k]) - std::abs(start[k])) < 0.1 * std::abs(start[k]);
    if (!ok) {
        for (auto* m : all)
            m->reason = "the least-squares fit of the decay failed (" + fit.status.reason +
                        "): Hankel estimate, no uncertainty";
        return;
    }
    for (std::size_t k = 0; k < all.size(); ++k) {
        const auto i = Eigen::Index(2 * k);
        refineMode(*all[k], fit.lambda[k], fit.covariance.block(i, i, 2, 2));
        all[k]->dof = fit.dof;
        setHalfWidths(*all[k], r.coverage);
    }
    // Covariance of (f, ζ) over the asked-for modes, by the same Jacobians.
    const auto nm = Eigen::Index(r.modes.size());
    r.covariance = Eigen::MatrixXd::Constant(2 * nm, 2 * nm, kNaN);
    Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(2 * nm, 2 * Eigen::Index(all.size()));
    std::vector<Eigen::Index> row;
    for (Eigen::Index k = 0, j = 0; k < nm; ++k) {
        if (!r.modes[std::size_t(k)].found) continue;
        const std::complex<double> lam = fit.lambda[std::size_t(j)];
        const double b = lam.real(), w = lam.imag(), a = std::abs(lam);
        jac.block(2 * k, 2 * j, 2, 2) << b / (2 * units::kPi * a), w / (2 * units::kPi * a),
            -w * w / (a * a * a), b * w / (a * a * a);
        row.push_back(k);
        ++j;
    }
    const Eigen::MatrixXd c = jac * fit.covariance * jac.transpose();
    for (Eigen::Index a : row)
        for (Eigen::Index b : row)
            r.covariance.block(2 * a, 2 * b, 2, 2) = c.block(2 * a, 2 * b, 2, 2);
}

}  // namespace

ModalIdentification identifyFreeDecay(const TimeHistory& h,
                                      const ModalIdentificationOptions& options) {
    options.validate();
    h.validate();
    const std::vector<int> idx = channelIndices(h, options.channels);
    std::vector<std::string> names;
    std::vector<std::vector<double>> raw;
    for (int i : idx) {
        names.push_back(h.channels[std::size_t(i)].name);
        raw.push_back(h.channels[std::size_t(i)].samples);
    }
    const Setup s = makeSetup(h.sampleRateHz, int(idx.size()), options, true);
    ModalIdentification r;
    describeSetup(r, s, IdentificationMethod::FreeDecay, names, options.coverage);
    const std::size_t n = h.frames();
    if (n < 8) {
        stopEarly(r, s, SolverReason::NoSolution,
                  "record too short: " + std::to_string(n) + " samples");
        return r;
    }
    std::size_t start = 0;
    if (options.decayStartS >= 0) {
        start = std::size_t(std::llround(options.decayStartS * h.sampleRateHz));
        if (start >= n)
            throw InputError("decay start [s]", InputError::str(options.decayStartS),
                             "must lie within the record (" + InputError::str(h.durationS()) +
                                 " s)");
    } else {
        start = largestExcursion(raw);
    }
    std::size_t end = n;
    if (options.decayDurationS > 0)
        end =
            std::min(n, start + std::size_t(std::llround(options.decayDurationS * h.sampleRateHz)));
    for (auto& c : raw) c = std::vector<double>(c.begin() + long(start), c.begin() + long(end));
    std::vector<std::vector<double>> ys = decimate(raw, s.decimation);
    const std::size_t m = ys.front().size();
    const int p = s.blockRows, l = int(ys.size());
    const Decimator probe(s.decimation, 1);
    r.analysedStartS = double(start + std::size_t(probe.halfLength())) / s.rate;
    r.analysedDurationS = double(m) / s.analysisRate;
    const std::size_t needed = std::size_t(p + 2 * l * p);
    if (m < needed) {
        stopEarly(r, s, SolverReason::NoSolution,
                  "decay too short: " + std::to_string(m) + " samples at " + fmt(s.analysisRate) +
                      " Hz after decimation, needs at least " + std::to_string(needed) + " for " +
                      std::to_string(p) + " block rows");
        return r;
    }
    std::vector<double> scale(ys.size());
    double biggest = 0;
    for (std::size_t c = 0; c < ys.size(); ++c) {
        double mean = 0, ms = 0;
        for (double v : ys[c]) mean += v;
        mean /= double(m);
        for (double v : ys[c]) ms += (v - mean) * (v - mean);
        scale[c] = std::sqrt(ms / double(m));
        if (scale[c] <= 1e-12 * std::fabs(mean)) scale[c] = 0;  // constant to rounding
        biggest = std::max(biggest, scale[c]);
    }
    if (!(biggest > 0)) {
        stopEarly(r, s, SolverReason::NoSolution, "constant signal: no channel varies");
        return r;
    }
    for (std::size_t c = 0; c < ys.size(); ++c) {
        if (scale[c] <= 1e-12 * biggest) scale[c] = 0;
        for (double& v : ys[c]) v = scale[c] > 0 ? v / scale[c] : 0.0;
    }
    const Eigen::MatrixXd hk = decayHankel(ys, 0, m, p);
    const Diagram d =
        stabilisationDiagram(realisationPoles(hk, l, s.orders, s.analysisRate), s.diagram);
    fillModes(r, d, assignModes(d, s.bands), scale);
    r.covariance = Eigen::MatrixXd::Constant(2 * Eigen::Index(r.modes.size()),
                                             2 * Eigen::Index(r.modes.size()), kNaN);
    bool any = false;
    for (const auto& md : r.modes) any = any || md.found;
    if (any) fitDecay(r, ys, s.analysisRate, s.orders.size());
    finishStatus(r);
    return r;
}

}  // namespace flutter::signal
