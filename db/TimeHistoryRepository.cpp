#include "db/TimeHistoryRepository.h"

#include "core/common/Error.h"
#include "db/RepoSupport.h"

#include <cstring>

namespace flutter::db {

namespace {
bool hostIsLittleEndian() {
    const std::uint16_t one = 1;
    unsigned char b;
    std::memcpy(&b, &one, 1);
    return b == 1;
}
}  // namespace

std::string TimeHistoryRepository::encode(const std::vector<double>& samples) {
    std::string out(samples.size() * 8, '\0');
    if (hostIsLittleEndian()) {
        if (!samples.empty()) std::memcpy(&out[0], samples.data(), out.size());
        return out;
    }
    for (size_t i = 0; i < samples.size(); ++i) {
        std::uint64_t u;
        std::memcpy(&u, &samples[i], 8);
        for (int k = 0; k < 8; ++k) out[i * 8 + k] = static_cast<char>((u >> (8 * k)) & 0xFF);
    }
    return out;
}

std::vector<double> TimeHistoryRepository::decode(const void* data, size_t bytes) {
    if (bytes % 8)
        throw DbError("time history BLOB of " + std::to_string(bytes) +
                      " bytes is not float64 samples");
    if (bytes == 0) return {};
    if (hostIsLittleEndian() && reinterpret_cast<std::uintptr_t>(data) % alignof(double) == 0) {
        const auto* d = static_cast<const double*>(data);
        return std::vector<double>(d, d + bytes / 8);  // one copy, no zero-fill
    }
    std::vector<double> v(bytes / 8);
    if (hostIsLittleEndian()) {
        std::memcpy(v.data(), data, bytes);
        return v;
    }
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < v.size(); ++i) {
        std::uint64_t u = 0;
        for (int k = 0; k < 8; ++k) u |= std::uint64_t(p[i * 8 + k]) << (8 * k);
        std::memcpy(&v[i], &u, 8);
    }
    return v;
}

std::int64_t TimeHistoryRepository::store(const lab::TimeHistory& h) {
    h.validate();
    const std::string blob = encode(h.samples);
    Transaction tx(c_);
    Statement st(
        c_,
        "INSERT INTO time_histories(run_id, channel, unit, sample_rate_hz, sample_count, samples,"
        " sw_version, written_at) VALUES (?,?,?,?,?,?,?,?)");
    st.bindAll(h.runId, h.channel, h.unit, h.sampleRate,
               static_cast<std::int64_t>(h.samples.size()));
    st.bindBlob(6, blob.data(), blob.size());
    st.bind(7, softwareVersion()).bind(8, writeTime());
    try {
        st.run();
    } catch (const DbError& e) {
        rethrowConstraint(e, "time history of run id " + std::to_string(h.runId) + " channel",
                          h.channel);
    }
    const std::int64_t id = c_.lastInsertId();
    tx.commit();
    return id;
}

std::optional<lab::TimeHistory> TimeHistoryRepository::load(std::int64_t runId,
                                                            const std::string& channel) {
    Statement st(c_, "SELECT id, unit, sample_rate_hz, samples FROM time_histories WHERE run_id = "
                     "? AND channel = ?");
    st.bindAll(runId, channel);
    if (!st.step()) return std::nullopt;
    lab::TimeHistory h;
    h.id = st.getInt(0);
    h.runId = runId;
    h.channel = channel;
    h.unit = st.getText(1);
    h.sampleRate = st.getDouble(2);
    const void* p = st.blobData(3);
    h.samples = decode(p, st.blobSize(3));
    return h;
}

std::vector<std::string> TimeHistoryRepository::channels(std::int64_t runId) {
    Statement st(c_, "SELECT channel FROM time_histories WHERE run_id = ? ORDER BY channel");
    st.bind(1, runId);
    std::vector<std::string> v;
    while (st.step()) v.push_back(st.getText(0));
    return v;
}

}  // namespace flutter::db
