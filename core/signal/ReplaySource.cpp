#include "core/signal/ReplaySource.h"

#include "core/common/Error.h"

#include <algorithm>
#include <chrono>

namespace flutter::signal {

void CancelToken::cancel() {
    {
        std::lock_guard<std::mutex> lock(m_);
        flag_.store(true);
    }
    cv_.notify_all();
}

void CancelToken::reset() { flag_.store(false); }

bool CancelToken::waitUntil(std::chrono::steady_clock::time_point deadline) {
    std::unique_lock<std::mutex> lock(m_);
    cv_.wait_until(lock, deadline, [&] { return flag_.load(); });
    return !flag_.load();
}

namespace {
class SteadyClock : public ReplayClock {
public:
    double now() override {
        return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
            .count();
    }
    bool waitUntil(double t, CancelToken& token) override {
        const auto deadline = std::chrono::steady_clock::time_point(
            std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                std::chrono::duration<double>(t)));
        return token.waitUntil(deadline);
    }
};
}  // namespace

std::shared_ptr<ReplayClock> steadyReplayClock() { return std::make_shared<SteadyClock>(); }

ReplaySource::ReplaySource(ReplayPacing pacing, std::shared_ptr<ReplayClock> clock)
    : pacing_(pacing), clock_(clock ? std::move(clock) : steadyReplayClock()) {}

std::string ReplaySource::pacingName() const {
    return pacing_ == ReplayPacing::RealTime ? "real time" : "as fast as possible";
}

void ReplaySource::start() {
    token_.reset();
    rewind();
    next_ = 0;
    startTime_ = clock_->now();
    started_ = true;
}

bool ReplaySource::readChunk(std::size_t maxFrames, SampleChunk& out) {
    out.firstFrame = next_;
    out.channels.assign(channels().size(), {});
    if (!started_)
        throw InputError("sample source", description(), "must be started before reading");
    if (maxFrames == 0) throw InputError("chunk frames", "0", "must be positive");
    if (token_.cancelled()) return false;
    const std::size_t n = fetch(maxFrames, out.channels);
    if (n == 0) return false;
    if (pacing_ == ReplayPacing::RealTime &&
        !clock_->waitUntil(startTime_ + static_cast<double>(next_ + n) / sampleRateHz(), token_)) {
        out.channels.assign(out.channels.size(), {});
        return false;
    }
    if (token_.cancelled()) {
        out.channels.assign(out.channels.size(), {});
        return false;
    }
    next_ += n;
    return true;
}

FileReplaySource::FileReplaySource(std::string path, ReplayPacing pacing,
                                   TimeHistoryCsvOptions options,
                                   std::shared_ptr<ReplayClock> clock)
    : ReplaySource(pacing, std::move(clock)), path_(std::move(path)), options_(std::move(options)) {
    reader_ =
        std::make_unique<TimeHistoryCsvReader>(path_, options_);  // header: channels and rate now
}

std::string FileReplaySource::description() const {
    return "file replay of " + path_ + " (" + pacingName() + ")";
}

std::vector<ChannelInfo> FileReplaySource::channels() const {
    std::vector<ChannelInfo> c;
    for (const auto& ch : reader_->header().channels) c.push_back({ch.name, ch.unit});
    return c;
}

double FileReplaySource::sampleRateHz() const { return reader_->header().sampleRateHz; }
bool FileReplaySource::simulated() const { return reader_->header().simulated; }

void FileReplaySource::rewind() {
    if (reader_->framesRead() > 0)
        reader_ = std::make_unique<TimeHistoryCsvReader>(path_, options_);
}

std::size_t FileReplaySource::fetch(std::size_t maxFrames, std::vector<std::vector<double>>& out) {
    return reader_->readChunk(maxFrames, out);
}

MemoryReplaySource::MemoryReplaySource(TimeHistory record, ReplayPacing pacing,
                                       std::shared_ptr<ReplayClock> clock)
    : ReplaySource(pacing, std::move(clock)), record_(std::move(record)) {
    record_.validate();
}

std::string MemoryReplaySource::description() const {
    return std::string(record_.simulated ? "simulated record" : "record") + " replay (" +
           pacingName() + ")";
}

std::vector<ChannelInfo> MemoryReplaySource::channels() const {
    std::vector<ChannelInfo> c;
    for (const auto& ch : record_.channels) c.push_back({ch.name, ch.unit});
    return c;
}

std::size_t MemoryReplaySource::fetch(std::size_t maxFrames,
                                      std::vector<std::vector<double>>& out) {
    const std::size_t n = std::min(maxFrames, record_.frames() - pos_);
    for (std::size_t c = 0; c < record_.channels.size(); ++c) {
        const auto& s = record_.channels[c].samples;
        out[c].insert(out[c].end(), s.begin() + pos_, s.begin() + pos_ + n);
    }
    pos_ += n;
    return n;
}

}  // namespace flutter::signal
