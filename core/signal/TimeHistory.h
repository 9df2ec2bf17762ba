#pragma once
// A recorded time history: uniformly sampled channels (bending and torsion bridge outputs,
// typically), as read from the oscilloscope files or an acquisition source. SI time; the
// channel values stay in their recorded unit (named in `unit`) until converted through a
// calibration.
#include <cstddef>
#include <string>
#include <vector>

namespace flutter::signal {

struct Channel {
    std::string name;  // e.g. "bending", "torsion"
    std::string unit;  // e.g. "V", "mV/V", "strain" (free text from the file; "" if not stated)
    std::vector<double> samples;
};

struct TimeHistory {
    double sampleRateHz = 0;  // uniform sampling rate [Hz]
    double startTimeS = 0;    // time of sample 0 [s]
    std::vector<Channel> channels;
    std::vector<std::string> notes;  // header comment lines that are not key: value settings
    bool simulated = false;          // true when produced by the simulated rig (never data)

    std::size_t frames() const { return channels.empty() ? 0 : channels.front().samples.size(); }
    double durationS() const { return sampleRateHz > 0 ? frames() / sampleRateHz : 0.0; }
    double timeOf(std::size_t i) const {
        return startTimeS + static_cast<double>(i) / sampleRateHz;
    }
    // Index of the channel with this name, or -1.
    int channelIndex(const std::string& name) const;
    // Throws InputError unless the rate is positive, there is at least one channel, names are
    // unique and non-empty, and all channels have the same length of finite samples.
    void validate() const;
};

}  // namespace flutter::signal
