#include "daq/Recorder.h"

#include "core/common/Error.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace flutter::daq {

Recording record(signal::SampleSource& src, const RecordOptions& o) {
    if (o.chunkFrames == 0) throw InputError("chunk frames", "0", "must be positive");
    Recording r;
    signal::TimeHistory& h = r.history;
    h.sampleRateHz = src.sampleRateHz();
    requirePositive("source sample rate [Hz]", h.sampleRateHz);
    h.simulated = src.simulated();
    h.notes.push_back("acquired from " + src.description());
    for (const auto& c : src.channels()) h.channels.push_back({c.name, c.unit, {}});
    if (h.channels.empty()) throw InputError("source channels", "none", "need at least one");
    const auto t0 = std::chrono::steady_clock::now();
    src.start();
    if (o.onStarted) o.onStarted();
    signal::SampleChunk chunk;
    std::uint64_t expected = 0;
    while (o.maxFrames == 0 || r.frames < o.maxFrames) {
        const std::size_t want =
            o.maxFrames ? std::min<std::uint64_t>(o.chunkFrames, o.maxFrames - r.frames)
                        : o.chunkFrames;
        if (!src.readChunk(want, chunk)) {
            r.interrupted = src.cancelled();
            break;
        }
        if (chunk.channels.size() != h.channels.size())
            throw InputError("source chunk channels", InputError::str(chunk.channels.size()),
                             "must equal the source's " + InputError::str(h.channels.size()));
        if (chunk.firstFrame > expected) {
            ++r.gaps;
            r.missingFrames += chunk.firstFrame - expected;
            h.notes.push_back("gap: " + InputError::str(chunk.firstFrame - expected) +
                              " frames missing after recorded frame " + InputError::str(r.frames));
        }
        expected = chunk.firstFrame + chunk.frames();
        if (o.onChunk) o.onChunk(chunk);
        if (o.keepHistory)
            for (std::size_t c = 0; c < h.channels.size(); ++c)
                h.channels[c].samples.insert(h.channels[c].samples.end(), chunk.channels[c].begin(),
                                             chunk.channels[c].end());
        r.frames += chunk.frames();
    }
    if (r.interrupted) h.notes.push_back("interrupted: stopped before the end of the recording");
    r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

LiveRecorder::LiveRecorder(std::unique_ptr<signal::SampleSource> source, RecordOptions options,
                           double windowSeconds)
    : source_(std::move(source)), options_(std::move(options)) {
    if (!source_) throw InputError("live source", "(none)", "a source is required");
    requirePositive("scope window [s]", windowSeconds);
    windowFrames_ = std::max<std::size_t>(
        1, static_cast<std::size_t>(std::ceil(windowSeconds * source_->sampleRateHz())));
    channels_ = source_->channels();
    window_.assign(channels_.size(), std::vector<double>(windowFrames_, 0.0));
}

LiveRecorder::~LiveRecorder() {
    stop();
    if (thread_.joinable()) thread_.join();
}

void LiveRecorder::append(const signal::SampleChunk& chunk) {
    std::lock_guard<std::mutex> lock(m_);
    if (chunk.firstFrame > nextFrame_) missing_ += chunk.firstFrame - nextFrame_;
    for (std::size_t i = 0; i < chunk.frames(); ++i) {
        const std::size_t slot = (frames_ + i) % windowFrames_;
        for (std::size_t c = 0; c < window_.size(); ++c) window_[c][slot] = chunk.channels[c][i];
    }
    frames_ += chunk.frames();
    nextFrame_ = chunk.firstFrame + chunk.frames();
}

void LiveRecorder::start() {
    if (thread_.joinable()) throw InputError("live recorder", "running", "starts once");
    running_ = true;
    thread_ = std::thread([this] {
        RecordOptions o = options_;
        auto sink = o.onChunk;
        auto started = o.onStarted;
        o.onStarted = [this, started] {
            if (stopRequested_) source_->cancel();
            if (started) started();
        };
        o.onChunk = [this, sink](const signal::SampleChunk& c) {
            append(c);
            if (sink) sink(c);
        };
        try {
            Recording r = record(*source_, o);
            std::lock_guard<std::mutex> lock(m_);
            result_ = std::move(r);
        } catch (...) {
            std::lock_guard<std::mutex> lock(m_);
            error_ = std::current_exception();
        }
        running_ = false;
        finished_ = true;
    });
}

void LiveRecorder::stop() {
    stopRequested_ = true;
    if (running_) source_->cancel();
}

ScopeWindow LiveRecorder::window() const {
    std::lock_guard<std::mutex> lock(m_);
    ScopeWindow w;
    w.sampleRateHz = source_->sampleRateHz();
    w.frames = frames_;
    w.missingFrames = missing_;
    w.running = running_;
    const std::size_t n = std::min<std::uint64_t>(frames_, windowFrames_);
    w.firstFrame = frames_ - n;
    w.samples.assign(window_.size(), std::vector<double>(n));
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t slot = (w.firstFrame + i) % windowFrames_;
        for (std::size_t c = 0; c < window_.size(); ++c) w.samples[c][i] = window_[c][slot];
    }
    return w;
}

signal::TimeHistory LiveRecorder::recent(double seconds) const {
    requirePositive("readout window [s]", seconds);
    ScopeWindow w = window();
    signal::TimeHistory h;
    h.sampleRateHz = w.sampleRateHz;
    h.simulated = source_->simulated();
    h.startTimeS = double(w.firstFrame) / w.sampleRateHz;
    const std::size_t have = w.samples.empty() ? 0 : w.samples[0].size();
    const std::size_t n = std::min<std::size_t>(have, std::llround(seconds * w.sampleRateHz));
    for (std::size_t c = 0; c < channels_.size(); ++c)
        h.channels.push_back({channels_[c].name, channels_[c].unit,
                              std::vector<double>(w.samples[c].end() - n, w.samples[c].end())});
    h.startTimeS += double(have - n) / w.sampleRateHz;
    return h;
}

Recording LiveRecorder::result() {
    if (thread_.joinable()) thread_.join();
    std::lock_guard<std::mutex> lock(m_);
    if (error_) std::rethrow_exception(error_);
    return std::move(result_);
}

}  // namespace flutter::daq
