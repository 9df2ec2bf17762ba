#pragma once
// A libsigrok device (oscilloscope, DAQ, the demo pattern generator) as a SampleSource.
//
// Construction finds the device (scanSigrok's DRIVER[:options] naming), enables exactly the
// mapped analog channels (everything else off), and applies the sample rate, each channel's
// vertical range and coupling and any further libsigrok settings; every refusal is an
// InputError naming the setting, the value and the driver's rule or words, before anything
// is recorded. start() runs libsigrok's session (its own GLib event loop) on a worker thread;
// its data callback decodes each SR_DF_ANALOG packet to doubles in the unit the driver reports
// (checked against the mapping's unit, volts by default), assembles frames across channels and
// pushes them into a bounded SampleRing; readChunk hands out what has arrived. A full ring
// drops frames and counts them (droppedFrames(), expected 0); chunks never span a drop.
//
// Timing: the data arrive as the driver delivers them (the demo driver: every 100 ms, at most
// 1020 samples per packet; a scope: one screen or memory record per frame). simulated() is
// true for the demo driver: a pattern generator's output is never data.
#include "core/signal/SampleSource.h"
#include "daq/SigrokDevices.h"

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace flutter::daq {

// One recorded channel: FlutterLab's name ("bending") from the device's channel ("A0").
struct ChannelMapping {
    std::string name;
    std::string deviceChannel;
};

// Settings of one device channel (where the driver has them; asking for one it lacks is an
// InputError). Further settings by libsigrok key id, e.g. the demo's "pattern" = "sine",
// "amplitude" = "2.5", "offset" = "0.3" (sigrok-cli --show --channel-group A1 lists them).
struct SigrokChannelSettings {
    double voltsPerDiv = 0;  // vertical range [V/div] (SR_CONF_VDIV); 0 = leave as it is
    std::string coupling;    // "DC", "AC", "GND", ... as the driver lists them; "" = leave
    std::map<std::string, std::string> settings;
};

struct SigrokSourceOptions {
    std::string device = "demo";           // DRIVER[:key=value...], as scanSigrok
    int deviceIndex = 0;                   // which of the devices found
    std::vector<ChannelMapping> channels;  // recorded in this order; at least one
    std::map<std::string, SigrokChannelSettings> channelSettings;  // by device channel
    std::map<std::string, std::string> deviceSettings;             // libsigrok key id -> value
    double sampleRateHz = 0;  // 0 = the device's own rate (read back)
    double durationS = 0;     // > 0: the stream ends after round(rate * duration) frames
    double bufferS = 2.0;     // ring capacity [s of data]; at least 65536 frames
    std::string unit = "V";   // the unit every mapped channel must report
};

// What the acquisition saw so far (thread-safe to read while it runs).
struct SigrokStats {
    std::uint64_t framesSeen = 0;     // frames the device produced (kept or dropped)
    std::uint64_t droppedFrames = 0;  // frames lost to a full ring buffer
    std::uint64_t packets = 0;        // SR_DF_ANALOG packets
    std::size_t maxPacketFrames = 0;  // the largest packet (frames of one channel)
    std::size_t maxRingFillFrames = 0;
    std::size_t ringCapacityFrames = 0;
    std::uint64_t deviceFrames = 0;  // SR_DF_FRAME_BEGIN seen (a scope's acquisitions)
};

class SigrokSource : public signal::SampleSource {
public:
    explicit SigrokSource(SigrokSourceOptions options);
    ~SigrokSource() override;
    SigrokSource(const SigrokSource&) = delete;
    SigrokSource& operator=(const SigrokSource&) = delete;

    std::string description() const override;
    std::vector<signal::ChannelInfo> channels() const override;
    double sampleRateHz() const override;
    bool simulated() const override;
    void start() override;
    bool readChunk(std::size_t maxFrames, signal::SampleChunk& out) override;
    void cancel() override;
    bool cancelled() const override;

    const SigrokDeviceInfo& device() const;  // channels enabled as recorded (mapped ones only)
    std::uint64_t droppedFrames() const;
    SigrokStats stats() const;
    std::uint64_t frameLimit() const;  // 0 = none

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace flutter::daq
