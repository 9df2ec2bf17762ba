#include "db/TimeHistoryRepository.h"

#include "core/common/Error.h"
#include "db/Backend.h"
#include "db/RepoSupport.h"

#include <cmath>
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

const char* historyOriginWord(HistoryOrigin o) {
    return o == HistoryOrigin::Recorded ? "recorded" : "imported";
}

std::string TimeHistoryRepository::encode(const std::vector<double>& samples) {
    return encode(samples.data(), samples.size());
}

std::string TimeHistoryRepository::encode(const double* samples, std::size_t n) {
    std::string out(n * 8, '\0');
    if (hostIsLittleEndian()) {
        if (n) std::memcpy(&out[0], samples, out.size());
        return out;
    }
    for (size_t i = 0; i < n; ++i) {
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

std::int64_t TimeHistoryRepository::insertHeader(const lab::TimeHistory& h, HistoryOrigin origin) {
    Statement st(c_, "INSERT INTO time_histories(run_id, channel, unit, sample_rate_hz, origin,"
                     " sw_version, written_at) VALUES (?,?,?,?,?,?,?)");
    st.bindAll(h.runId, h.channel, h.unit, h.sampleRate, historyOriginWord(origin),
               softwareVersion(), writeTime());
    try {
        st.run();
    } catch (const DbError& e) {
        rethrowConstraint(e, "time history of run id " + std::to_string(h.runId) + " channel",
                          h.channel);
    }
    return c_.lastInsertId();
}

void TimeHistoryRepository::insertChunk(std::int64_t historyId, std::int64_t firstSample,
                                        const double* samples, std::size_t n) {
    const std::string blob = encode(samples, n);
    Statement seq(c_, "SELECT coalesce(max(seq) + 1, 0) FROM time_history_chunks"
                      " WHERE time_history_id = ?");
    seq.bind(1, historyId);
    seq.step();
    const std::int64_t next = seq.getInt(0);
    // A server takes the samples by binary COPY (no parameter encoding of megabytes).
    const std::string version = softwareVersion(), at = writeTime();
    if (c_.impl().copyRows(
            "time_history_chunks",
            "time_history_id, seq, first_sample, sample_count, samples, "
            "sw_version, written_at",
            {{CopyValue::of(historyId), CopyValue::of(next), CopyValue::of(firstSample),
              CopyValue::of(static_cast<std::int64_t>(n)),
              CopyValue::bytes(blob.data(), blob.size()), CopyValue::of(version),
              CopyValue::of(at)}}))
        return;
    Statement st(c_, "INSERT INTO time_history_chunks(time_history_id, seq, first_sample,"
                     " sample_count, samples, sw_version, written_at) VALUES (?,?,?,?,?,?,?)");
    st.bindAll(historyId, next, firstSample, static_cast<std::int64_t>(n));
    st.bindBlob(5, blob.data(), blob.size());
    st.bind(6, version).bind(7, at);
    st.run();
}

std::int64_t TimeHistoryRepository::store(const lab::TimeHistory& h) {
    h.validate();
    Transaction tx(c_);
    const std::int64_t id = insertHeader(h, HistoryOrigin::Imported);
    if (!h.samples.empty()) insertChunk(id, 0, h.samples.data(), h.samples.size());
    tx.commit();
    return id;
}

std::int64_t TimeHistoryRepository::beginRecorded(std::int64_t runId, const std::string& channel,
                                                  const std::string& unit, double sampleRate) {
    lab::TimeHistory h;
    h.runId = runId;
    h.channel = channel;
    h.unit = unit;
    h.sampleRate = sampleRate;
    h.validate();
    Transaction tx(c_);
    const std::int64_t id = insertHeader(h, HistoryOrigin::Recorded);
    tx.commit();
    return id;
}

std::int64_t TimeHistoryRepository::append(std::int64_t historyId, const double* samples,
                                           std::size_t n) {
    const std::string what = "time history id " + std::to_string(historyId);
    if (n == 0) throw InputError(what + " chunk", "0 samples", "must hold at least one sample");
    for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(samples[i]))
            throw InputError(what + " chunk sample " + std::to_string(i),
                             InputError::str(samples[i]), "must be finite");
    Transaction tx(c_);
    Statement h(c_, "SELECT sample_count FROM time_histories WHERE id = ?");
    h.bind(1, historyId);
    if (!h.step()) throw InputError("time history id", std::to_string(historyId), "is not stored");
    const std::int64_t first = h.getInt(0);
    h.reset();
    insertChunk(historyId, first, samples, n);
    tx.commit();
    return first + static_cast<std::int64_t>(n);
}

std::optional<StoredHistoryInfo> TimeHistoryRepository::info(std::int64_t runId,
                                                             const std::string& channel) {
    Statement st(c_, "SELECT h.id, h.unit, h.sample_rate_hz, h.sample_count, h.origin,"
                     " (SELECT count(*) FROM time_history_chunks k WHERE k.time_history_id = h.id)"
                     " FROM time_histories h WHERE h.run_id = ? AND h.channel = ?");
    st.bindAll(runId, channel);
    if (!st.step()) return std::nullopt;
    StoredHistoryInfo i;
    i.id = st.getInt(0);
    i.runId = runId;
    i.channel = channel;
    i.unit = st.getText(1);
    i.sampleRate = st.getDouble(2);
    i.samples = st.getInt(3);
    i.origin = st.getText(4) == "recorded" ? HistoryOrigin::Recorded : HistoryOrigin::Imported;
    i.chunks = st.getInt(5);
    return i;
}

std::optional<lab::TimeHistory> TimeHistoryRepository::load(std::int64_t runId,
                                                            const std::string& channel) {
    const auto i = info(runId, channel);
    if (!i) return std::nullopt;
    lab::TimeHistory h;
    h.id = i->id;
    h.runId = runId;
    h.channel = channel;
    h.unit = i->unit;
    h.sampleRate = i->sampleRate;
    const std::string what = "time history '" + channel + "' of run id " + std::to_string(runId);
    if (i->samples < 0) throw DbError(what + ": negative sample count");
    h.samples.reserve(static_cast<std::size_t>(i->samples));
    Statement st(c_, "SELECT seq, first_sample, sample_count, samples FROM time_history_chunks"
                     " WHERE time_history_id = ? ORDER BY seq");
    st.bind(1, i->id);
    std::int64_t seq = 0;
    while (st.step()) {
        const std::int64_t n = st.getInt(2);
        if (st.getInt(0) != seq || st.getInt(1) != static_cast<std::int64_t>(h.samples.size()))
            throw DbError(what + ": chunk " + std::to_string(st.getInt(0)) + " starts at sample " +
                          std::to_string(st.getInt(1)) + ", after " +
                          std::to_string(h.samples.size()) + " samples in " + std::to_string(seq) +
                          " chunk(s)");
        const auto part = decode(st.blobData(3), st.blobSize(3));
        if (static_cast<std::int64_t>(part.size()) != n)
            throw DbError(what + ": chunk " + std::to_string(seq) + " holds " +
                          std::to_string(part.size()) + " samples, its count says " +
                          std::to_string(n));
        h.samples.insert(h.samples.end(), part.begin(), part.end());
        ++seq;
    }
    if (static_cast<std::int64_t>(h.samples.size()) != i->samples)
        throw DbError(what + ": its chunks hold " + std::to_string(h.samples.size()) +
                      " samples, its header says " + std::to_string(i->samples));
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
