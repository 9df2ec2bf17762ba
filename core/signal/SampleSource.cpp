#include "core/signal/SampleSource.h"

#include "core/common/Error.h"

#include <algorithm>

namespace flutter::signal {

TimeHistory recordFromSource(SampleSource& src, std::size_t maxFrames, std::size_t chunkFrames,
                             const ProgressCallback& progress) {
    if (chunkFrames == 0) throw InputError("chunk frames", "0", "must be positive");
    TimeHistory h;
    h.sampleRateHz = src.sampleRateHz();
    requirePositive("source sample rate [Hz]", h.sampleRateHz);
    h.simulated = src.simulated();
    h.notes.push_back("acquired from " + src.description());
    for (const auto& c : src.channels()) h.channels.push_back({c.name, c.unit, {}});
    if (h.channels.empty())
        throw InputError("source channels", "none", "need at least one channel");
    src.start();
    SampleChunk chunk;
    std::size_t total = 0;
    for (;;) {
        const std::size_t want = maxFrames ? std::min(chunkFrames, maxFrames - total) : chunkFrames;
        if (want == 0) break;
        if (!src.readChunk(want, chunk)) {
            if (src.cancelled()) throw Cancelled();
            break;
        }
        if (chunk.channels.size() != h.channels.size())
            throw InputError("source chunk channels", InputError::str(chunk.channels.size()),
                             "must equal the source's channel count " +
                                 InputError::str(h.channels.size()));
        const std::size_t n = chunk.frames();
        for (std::size_t c = 0; c < h.channels.size(); ++c) {
            if (chunk.channels[c].size() != n)
                throw InputError("source chunk", h.channels[c].name,
                                 "channels must have equal lengths");
            h.channels[c].samples.insert(h.channels[c].samples.end(), chunk.channels[c].begin(),
                                         chunk.channels[c].end());
        }
        total += n;
        if (progress && !progress(maxFrames ? double(total) / maxFrames : 0.0,
                                  "acquired " + std::to_string(total) + " samples")) {
            src.cancel();
            throw Cancelled();
        }
    }
    return h;
}

}  // namespace flutter::signal
