#include "daq/RealTimeSource.h"

#include "core/common/Error.h"

#include <algorithm>
#include <cmath>

namespace flutter::daq {

RealTimeSource::RealTimeSource(signal::TimeHistory record, std::string description,
                               RealTimeOptions options)
    : record_(std::move(record)), description_(std::move(description)),
      clock_(options.clock ? std::move(options.clock) : signal::steadyReplayClock()) {
    record_.validate();
    requirePositive("release block [s]", options.blockS);
    block_ = std::max<std::size_t>(
        1, static_cast<std::size_t>(std::llround(options.blockS * record_.sampleRateHz)));
}

std::string RealTimeSource::description() const {
    return description_ + " (real time, " + InputError::str(block_) + "-frame blocks)";
}

std::vector<signal::ChannelInfo> RealTimeSource::channels() const {
    std::vector<signal::ChannelInfo> c;
    for (const auto& ch : record_.channels) c.push_back({ch.name, ch.unit});
    return c;
}

void RealTimeSource::start() {
    token_.reset();
    next_ = 0;
    started_ = true;
    {
        std::lock_guard<std::mutex> lock(statsMutex_);
        stats_ = {};
        sumLate_ = sumLate2_ = 0;
    }
    start_ = clock_->now();
}

std::size_t RealTimeSource::releasedAt(double t) const {
    const double elapsedFrames = (t - start_) * record_.sampleRateHz;
    if (!(elapsedFrames > 0)) return 0;
    const std::size_t n = record_.frames();
    const double blocks = std::floor(elapsedFrames / static_cast<double>(block_));
    if (blocks * static_cast<double>(block_) >= static_cast<double>(n)) return n;
    return static_cast<std::size_t>(blocks) * block_;
}

bool RealTimeSource::readChunk(std::size_t maxFrames, signal::SampleChunk& out) {
    out.firstFrame = next_;
    out.channels.assign(record_.channels.size(), {});
    if (!started_)
        throw InputError("sample source", description(), "must be started before reading");
    if (maxFrames == 0) throw InputError("chunk frames", "0", "must be positive");
    const std::size_t total = record_.frames();
    if (token_.cancelled() || next_ >= total) return false;
    std::size_t avail = releasedAt(clock_->now());
    if (avail <= next_) {
        // Wait for the block that holds frame next_: it is released when its last frame is due.
        const std::size_t due = std::min(total, (next_ / block_ + 1) * block_);
        const double at = start_ + static_cast<double>(due) / record_.sampleRateHz;
        if (!clock_->waitUntil(at, token_)) return false;
        const double late = clock_->now() - at;
        std::lock_guard<std::mutex> lock(statsMutex_);
        stats_.minLatenessS = stats_.waits ? std::min(stats_.minLatenessS, late) : late;
        stats_.maxLatenessS = stats_.waits ? std::max(stats_.maxLatenessS, late) : late;
        ++stats_.waits;
        sumLate_ += late;
        sumLate2_ += late * late;
        avail = std::max(due, releasedAt(clock_->now()));
    }
    if (token_.cancelled()) return false;
    const std::size_t n = std::min(maxFrames, avail - next_);
    for (std::size_t c = 0; c < record_.channels.size(); ++c) {
        const auto& s = record_.channels[c].samples;
        out.channels[c].assign(s.begin() + next_, s.begin() + next_ + n);
    }
    next_ += n;
    std::lock_guard<std::mutex> lock(statsMutex_);
    ++stats_.chunks;
    return true;
}

PacingStats RealTimeSource::pacing() const {
    std::lock_guard<std::mutex> lock(statsMutex_);
    PacingStats s = stats_;
    if (s.waits > 0) {
        const double n = static_cast<double>(s.waits);
        s.meanLatenessS = sumLate_ / n;
        s.rmsLatenessS = std::sqrt(sumLate2_ / n);
        s.sdLatenessS = std::sqrt(std::max(0.0, sumLate2_ / n - s.meanLatenessS * s.meanLatenessS));
    }
    return s;
}

SimulatedRigSource::SimulatedRigSource(const calibration::ResponseModel& response,
                                       const calibration::SimulatedInstrument& instrument,
                                       const calibration::RunRigOptions& run,
                                       RealTimeOptions options)
    : SimulatedRigSource(calibration::simulateRun(response, instrument, run), std::move(options)) {}

SimulatedRigSource::SimulatedRigSource(calibration::SimulatedRun run, RealTimeOptions options)
    : RealTimeSource(run.history, "SIMULATED rig: " + run.responseModel, std::move(options)),
      run_(std::move(run)) {
    if (!run_.history.simulated)
        throw InputError("simulated rig record", "simulated = false", "the rig marks its records");
}

}  // namespace flutter::daq
