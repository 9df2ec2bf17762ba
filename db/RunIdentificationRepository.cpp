#include "db/RunIdentificationRepository.h"

#include "core/common/Error.h"
#include "db/RepoSupport.h"

namespace flutter::db {

namespace {

const char* statusWord(SolverReason r) {
    switch (r) {
    case SolverReason::Converged: return "converged";
    case SolverReason::Partial: return "partial";
    default: return "no_solution";
    }
}

SolverReason statusFromWord(const std::string& w) {
    if (w == "converged") return SolverReason::Converged;
    if (w == "partial") return SolverReason::Partial;
    if (w == "no_solution") return SolverReason::NoSolution;
    throw DbError("stored identification status '" + w + "' is not one this program knows");
}

signal::IdentificationMethod methodFromWord(const std::string& w) {
    if (w == "ssi_cov") return signal::IdentificationMethod::CovarianceSsi;
    if (w == "free_decay") return signal::IdentificationMethod::FreeDecay;
    throw DbError("stored identification method '" + w + "' is not one this program knows");
}

// Channel names are names (no control characters): a line feed separates them.
std::string joinChannels(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& ch : v) s += (s.empty() ? "" : "\n") + ch;
    return s;
}

std::vector<std::string> splitChannels(const std::string& s) {
    std::vector<std::string> out;
    size_t i = 0;
    while (i <= s.size()) {
        const size_t j = std::min(s.find('\n', i), s.size());
        out.push_back(s.substr(i, j - i));
        i = j + 1;
    }
    return out;
}

constexpr const char* kColumns =
    "SELECT i.id, i.run_id, i.method, i.status, i.status_reason, i.channels, i.sample_rate_hz,"
    " i.analysis_rate_hz, i.decimation, i.block_rows, i.segments, i.coverage,"
    " i.analysed_start_s, i.analysed_duration_s, i.min_order, i.max_order, i.order_step,"
    " i.max_damping_ratio FROM run_identifications i ";

lab::RunIdentification readHeader(Statement& st) {
    lab::RunIdentification r;
    r.id = st.getInt(0);
    r.runId = st.getInt(1);
    r.method = methodFromWord(st.getText(2));
    r.status = statusFromWord(st.getText(3));
    r.statusReason = st.getText(4);
    r.channels = splitChannels(st.getText(5));
    r.sampleRateHz = st.getDouble(6);
    r.analysisRateHz = st.getDouble(7);
    r.decimation = int(st.getInt(8));
    r.blockRows = int(st.getInt(9));
    r.segments = int(st.getInt(10));
    r.coverage = st.getDouble(11);
    r.analysedStartS = st.getDouble(12);
    r.analysedDurationS = st.getDouble(13);
    r.minOrder = int(st.getInt(14));
    r.maxOrder = int(st.getInt(15));
    r.orderStep = int(st.getInt(16));
    r.maxDampingRatio = st.getDouble(17);
    return r;
}

void insertMode(Connection& c, std::int64_t identificationId, int position,
                const lab::RunIdentifiedMode& m) {
    Statement st(c, "INSERT INTO run_modes(identification_id, position, label, band_min_hz,"
                    " band_max_hz, found, reason, frequency_hz, damping_ratio, frequency_se,"
                    " damping_se, frequency_half_width, damping_half_width, dof, model_order,"
                    " stable_orders, min_frequency_hz, max_frequency_hz, min_damping_ratio,"
                    " max_damping_ratio) VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
    if (m.found) {
        st.bindAll(identificationId, position, m.label, m.bandMinHz, m.bandMaxHz, m.found, m.reason,
                   m.frequencyHz, m.dampingRatio, m.frequencySE, m.dampingSE, m.frequencyHalfWidth,
                   m.dampingHalfWidth, m.dof, m.modelOrder, lab::formatOrders(m.stableOrders),
                   m.minFrequencyHz, m.maxFrequencyHz, m.minDampingRatio, m.maxDampingRatio);
    } else {
        st.bindAll(identificationId, position, m.label, m.bandMinHz, m.bandMaxHz, m.found,
                   m.reason);
        for (int i = 8; i <= 15; ++i) st.bind(i, nullptr);
        st.bind(16, lab::formatOrders(m.stableOrders));
        for (int i = 17; i <= 20; ++i) st.bind(i, nullptr);
    }
    st.run();
}

}  // namespace

std::int64_t RunIdentificationRepository::store(const lab::RunIdentification& r) {
    r.validate();
    Transaction t(c_);
    {
        Statement st(c_, "SELECT count(*) FROM runs WHERE id = ?");
        st.bind(1, r.runId);
        st.step();
        if (st.getInt(0) == 0)
            throw InputError("run id", std::to_string(r.runId), "is not in the database");
    }
    {
        Statement st(c_, "SELECT count(*) FROM time_histories WHERE run_id = ?");
        st.bind(1, r.runId);
        st.step();
        if (st.getInt(0) == 0)
            throw InputError("run id", std::to_string(r.runId),
                             "has no stored time history to have identified modes from");
    }
    remove(r.runId);
    Statement st(c_, "INSERT INTO run_identifications(run_id, method, status, status_reason,"
                     " channels, sample_rate_hz, analysis_rate_hz, decimation, block_rows,"
                     " segments, coverage, analysed_start_s, analysed_duration_s, min_order,"
                     " max_order, order_step, max_damping_ratio, sw_version, written_at)"
                     " VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
    st.bindAll(r.runId, signal::toString(r.method), statusWord(r.status), r.statusReason,
               joinChannels(r.channels), r.sampleRateHz, r.analysisRateHz, r.decimation,
               r.blockRows, r.segments, r.coverage, r.analysedStartS, r.analysedDurationS,
               r.minOrder, r.maxOrder, r.orderStep, r.maxDampingRatio, softwareVersion(),
               writeTime());
    st.run();
    const std::int64_t id = c_.lastInsertId();
    for (size_t k = 0; k < r.modes.size(); ++k) insertMode(c_, id, int(k), r.modes[k]);
    t.commit();
    return id;
}

std::vector<lab::RunIdentifiedMode> RunIdentificationRepository::modes(std::int64_t id) {
    Statement st(c_, "SELECT label, band_min_hz, band_max_hz, found, reason, frequency_hz,"
                     " damping_ratio, frequency_se, damping_se, frequency_half_width,"
                     " damping_half_width, dof, model_order, stable_orders, min_frequency_hz,"
                     " max_frequency_hz, min_damping_ratio, max_damping_ratio"
                     " FROM run_modes WHERE identification_id = ? ORDER BY position");
    st.bind(1, id);
    std::vector<lab::RunIdentifiedMode> out;
    while (st.step()) {
        lab::RunIdentifiedMode m;
        m.label = st.getText(0);
        m.bandMinHz = st.getDouble(1);
        m.bandMaxHz = st.getDouble(2);
        m.found = st.getInt(3) != 0;
        m.reason = st.getText(4);
        m.stableOrders = lab::parseOrders("stored stable orders", st.getText(13));
        if (m.found) {
            m.frequencyHz = st.getDouble(5);
            m.dampingRatio = st.getDouble(6);
            m.frequencySE = st.getDouble(7);
            m.dampingSE = st.getDouble(8);
            m.frequencyHalfWidth = st.getDouble(9);
            m.dampingHalfWidth = st.getDouble(10);
            m.dof = int(st.getInt(11));
            m.modelOrder = int(st.getInt(12));
            m.minFrequencyHz = st.getDouble(14);
            m.maxFrequencyHz = st.getDouble(15);
            m.minDampingRatio = st.getDouble(16);
            m.maxDampingRatio = st.getDouble(17);
        }
        out.push_back(std::move(m));
    }
    return out;
}

std::vector<lab::RunIdentification> RunIdentificationRepository::query(const char* where,
                                                                       std::int64_t key) {
    Statement st(c_, (std::string(kColumns) + where).c_str());
    st.bind(1, key);
    std::vector<lab::RunIdentification> out;
    while (st.step()) out.push_back(readHeader(st));
    for (auto& r : out) r.modes = modes(r.id);
    return out;
}

std::optional<lab::RunIdentification> RunIdentificationRepository::forRun(std::int64_t runId) {
    auto v = query("WHERE i.run_id = ?", runId);
    if (v.empty()) return std::nullopt;
    return std::move(v.front());
}

std::vector<lab::RunIdentification> RunIdentificationRepository::forSeries(std::int64_t seriesId) {
    return query("JOIN runs r ON r.id = i.run_id WHERE r.series_id = ? ORDER BY r.sequence",
                 seriesId);
}

bool RunIdentificationRepository::remove(std::int64_t runId) {
    Statement st(c_, "DELETE FROM run_identifications WHERE run_id = ?");
    st.bind(1, runId);
    st.run();
    return c_.changes() > 0;
}

}  // namespace flutter::db
