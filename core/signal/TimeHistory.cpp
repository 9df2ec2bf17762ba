#include "core/signal/TimeHistory.h"

#include "core/common/Error.h"

#include <cmath>
#include <set>

namespace flutter::signal {

int TimeHistory::channelIndex(const std::string& name) const {
    for (std::size_t i = 0; i < channels.size(); ++i)
        if (channels[i].name == name) return static_cast<int>(i);
    return -1;
}

void TimeHistory::validate() const {
    requirePositive("sample rate [Hz]", sampleRateHz);
    requireFinite("start time [s]", startTimeS);
    if (channels.empty())
        throw InputError("time history channels", "none", "need at least one channel");
    std::set<std::string> names;
    for (const auto& c : channels) {
        if (c.name.empty()) throw InputError("channel name", "", "must not be empty");
        if (!names.insert(c.name).second)
            throw InputError("channel name", c.name, "must be unique");
        if (c.samples.size() != channels.front().samples.size())
            throw InputError("channel " + c.name + " length", InputError::str(c.samples.size()),
                             "must equal the other channels' (" +
                                 InputError::str(channels.front().samples.size()) + ")");
        for (std::size_t i = 0; i < c.samples.size(); ++i)
            if (!std::isfinite(c.samples[i]))
                throw InputError("channel " + c.name + " sample " + std::to_string(i),
                                 InputError::str(c.samples[i]), "must be finite");
    }
}

}  // namespace flutter::signal
