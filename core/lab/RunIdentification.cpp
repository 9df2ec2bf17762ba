#include "core/lab/RunIdentification.h"

#include "core/common/Error.h"
#include "core/lab/FieldRules.h"

#include <cmath>
#include <limits>
#include <set>

namespace flutter::lab {

namespace {

void requireFinite(const std::string& field, double v) {
    if (!std::isfinite(v)) throw InputError(field, InputError::str(v), "must be a finite number");
}

void requireNonNegative(const std::string& field, double v) {
    requireFinite(field, v);
    if (v < 0) throw InputError(field, InputError::str(v), "must not be negative");
}

void validateMode(const RunIdentifiedMode& m, double maxDampingRatio) {
    const std::string f = "mode '" + shownText(m.label) + "' ";
    requireName("mode label", m.label);
    requireNonNegative(f + "band minimum [Hz]", m.bandMinHz);
    requireFinite(f + "band maximum [Hz]", m.bandMaxHz);
    if (!(m.bandMaxHz > m.bandMinHz))
        throw InputError(f + "band maximum [Hz]", InputError::str(m.bandMaxHz),
                         "must exceed the band minimum " + InputError::str(m.bandMinHz));
    requireNotes(f + "reason", m.reason);
    for (size_t i = 0; i < m.stableOrders.size(); ++i)
        if (m.stableOrders[i] <= 0 || (i && m.stableOrders[i] <= m.stableOrders[i - 1]))
            throw InputError(f + "stable orders", formatOrders(m.stableOrders),
                             "must be positive and ascending");
    if (!m.found) return;
    requireFinite(f + "frequency [Hz]", m.frequencyHz);
    if (!(m.frequencyHz > 0))
        throw InputError(f + "frequency [Hz]", InputError::str(m.frequencyHz),
                         "must be positive for a mode found");
    requireFinite(f + "damping ratio", m.dampingRatio);
    if (std::abs(m.dampingRatio) > maxDampingRatio)
        throw InputError(f + "damping ratio", InputError::str(m.dampingRatio),
                         "must not exceed the identification's limit " +
                             InputError::str(maxDampingRatio) + " in magnitude");
    requireNonNegative(f + "frequency standard error [Hz]", m.frequencySE);
    requireNonNegative(f + "damping standard error", m.dampingSE);
    requireNonNegative(f + "frequency half-width [Hz]", m.frequencyHalfWidth);
    requireNonNegative(f + "damping half-width", m.dampingHalfWidth);
    if (m.dof < 0)
        throw InputError(f + "degrees of freedom", std::to_string(m.dof), "must not be negative");
    if (m.modelOrder < 0)
        throw InputError(f + "model order", std::to_string(m.modelOrder), "must not be negative");
    for (double v : {m.minFrequencyHz, m.maxFrequencyHz, m.minDampingRatio, m.maxDampingRatio})
        requireFinite(f + "pole spread", v);
}

}  // namespace

void RunIdentification::validate() const {
    if (runId <= 0) throw InputError("run id", std::to_string(runId), "must name a stored run");
    if (status != SolverReason::Converged && status != SolverReason::Partial &&
        status != SolverReason::NoSolution)
        throw InputError("identification status", toString(status),
                         "must be converged, partial or no_solution");
    requireNotes("identification status reason", statusReason);
    if (channels.empty()) throw InputError("channels", "(none)", "must name at least one channel");
    for (const auto& ch : channels) requireName("channel", ch);
    requireFinite("sample rate [Hz]", sampleRateHz);
    if (!(sampleRateHz > 0))
        throw InputError("sample rate [Hz]", InputError::str(sampleRateHz), "must be positive");
    requireFinite("analysis rate [Hz]", analysisRateHz);
    if (!(analysisRateHz > 0 && analysisRateHz <= sampleRateHz))
        throw InputError("analysis rate [Hz]", InputError::str(analysisRateHz),
                         "must be positive and at most the sample rate " +
                             InputError::str(sampleRateHz));
    if (decimation < 1)
        throw InputError("decimation", std::to_string(decimation), "must be at least 1");
    if (blockRows < 0 || segments < 0)
        throw InputError(blockRows < 0 ? "block rows" : "segments",
                         std::to_string(blockRows < 0 ? blockRows : segments),
                         "must not be negative");
    if (!(coverage > 0 && coverage < 1))
        throw InputError("coverage", InputError::str(coverage), "must lie in (0, 1)");
    requireNonNegative("analysed start [s]", analysedStartS);
    requireNonNegative("analysed duration [s]", analysedDurationS);
    if (minOrder < 1 || maxOrder < minOrder || orderStep < 1)
        throw InputError("model orders",
                         std::to_string(minOrder) + ":" + std::to_string(orderStep) + ":" +
                             std::to_string(maxOrder),
                         "must be 1 ≤ minimum ≤ maximum with a positive step");
    if (!(maxDampingRatio > 0 && maxDampingRatio < 1))
        throw InputError("maximum damping ratio", InputError::str(maxDampingRatio),
                         "must lie in (0, 1)");
    std::set<std::string> labels;
    for (const auto& m : modes) {
        validateMode(m, maxDampingRatio);
        if (!labels.insert(m.label).second)
            throw InputError("mode label", m.label, "must be unique within an identification");
    }
}

RunIdentification toRunIdentification(std::int64_t runId, const signal::ModalIdentification& r,
                                      const signal::ModalIdentificationOptions& o) {
    RunIdentification out;
    out.runId = runId;
    out.method = r.method;
    out.status = r.status.code;
    out.statusReason = r.status.reason;
    out.channels = r.channels;
    out.sampleRateHz = r.sampleRateHz;
    out.analysisRateHz = r.analysisRateHz;
    out.decimation = r.decimation;
    out.blockRows = r.blockRows;
    out.segments = r.segments;
    out.coverage = r.coverage;
    out.analysedStartS = r.analysedStartS;
    out.analysedDurationS = r.analysedDurationS;
    out.minOrder = o.minOrder;
    out.maxOrder = o.maxOrder;
    out.orderStep = o.orderStep;
    out.maxDampingRatio = o.maxDampingRatio;
    for (size_t k = 0; k < r.modes.size(); ++k) {
        const auto& m = r.modes[k];
        RunIdentifiedMode s;
        s.label = m.label;
        if (k < o.modes.size()) {
            s.bandMinHz = o.modes[k].minHz;
            s.bandMaxHz = o.modes[k].maxHz;
        }
        s.found = m.found;
        s.reason = m.reason;
        s.frequencyHz = m.frequencyHz;
        s.dampingRatio = m.dampingRatio;
        s.frequencySE = m.frequencySE;
        s.dampingSE = m.dampingSE;
        s.frequencyHalfWidth = m.frequencyHalfWidth;
        s.dampingHalfWidth = m.dampingHalfWidth;
        s.dof = m.dof;
        s.modelOrder = m.modelOrder;
        s.stableOrders = m.stableOrders;
        s.minFrequencyHz = m.minFrequencyHz;
        s.maxFrequencyHz = m.maxFrequencyHz;
        s.minDampingRatio = m.minDampingRatio;
        s.maxDampingRatio = m.maxDampingRatio;
        out.modes.push_back(std::move(s));
    }
    return out;
}

signal::ModalIdentification toModalIdentification(const RunIdentification& r) {
    signal::ModalIdentification out;
    out.method = r.method;
    out.status.converged = r.status == SolverReason::Converged;
    out.status.stop(r.status, r.statusReason);
    out.channels = r.channels;
    out.sampleRateHz = r.sampleRateHz;
    out.analysisRateHz = r.analysisRateHz;
    out.decimation = r.decimation;
    out.blockRows = r.blockRows;
    out.segments = r.segments;
    out.coverage = r.coverage;
    out.analysedStartS = r.analysedStartS;
    out.analysedDurationS = r.analysedDurationS;
    const auto n = Eigen::Index(r.modes.size());
    out.covariance =
        Eigen::MatrixXd::Constant(2 * n, 2 * n, std::numeric_limits<double>::quiet_NaN());
    for (Eigen::Index k = 0; k < n; ++k) {
        const auto& s = r.modes[size_t(k)];
        signal::IdentifiedMode m;
        m.label = s.label;
        m.found = s.found;
        m.reason = s.reason;
        m.frequencyHz = s.frequencyHz;
        m.dampingRatio = s.dampingRatio;
        m.frequencySE = s.frequencySE;
        m.dampingSE = s.dampingSE;
        m.frequencyHalfWidth = s.frequencyHalfWidth;
        m.dampingHalfWidth = s.dampingHalfWidth;
        m.dof = s.dof;
        m.modelOrder = s.modelOrder;
        m.stableOrders = s.stableOrders;
        m.minFrequencyHz = s.minFrequencyHz;
        m.maxFrequencyHz = s.maxFrequencyHz;
        m.minDampingRatio = s.minDampingRatio;
        m.maxDampingRatio = s.maxDampingRatio;
        if (s.found) {
            out.covariance(2 * k, 2 * k) = s.frequencySE * s.frequencySE;
            out.covariance(2 * k + 1, 2 * k + 1) = s.dampingSE * s.dampingSE;
        }
        out.modes.push_back(std::move(m));
    }
    return out;
}

std::string formatOrders(const std::vector<int>& orders) {
    std::string s;
    for (int o : orders) s += (s.empty() ? "" : ",") + std::to_string(o);
    return s;
}

std::vector<int> parseOrders(const std::string& field, const std::string& text) {
    std::vector<int> out;
    if (text.empty()) return out;
    size_t i = 0;
    while (i <= text.size()) {
        const size_t j = std::min(text.find(',', i), text.size());
        const std::string part = text.substr(i, j - i);
        if (part.empty() || part.size() > 6 ||
            part.find_first_not_of("0123456789") != std::string::npos)
            throw InputError(field, shownText(text),
                             "must be model orders separated by commas (\"2,4,6\")");
        out.push_back(std::stoi(part));
        i = j + 1;
    }
    return out;
}

}  // namespace flutter::lab
