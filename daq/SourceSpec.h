#pragma once
// The words of `flutterlab acquire` (and of the Live panel's remembered settings) for where
// the signals come from, parsed once here so that the CLI and the GUI agree:
//   --source demo | sigrok:DRIVER[:key=value...] | simulated | file:CSV
//   --map bending=A0,torsion=A1
// "demo" is short for sigrok:demo. A sigrok device string is what scanSigrok takes.
#include "daq/SigrokSource.h"

#include <string>
#include <vector>

namespace flutter::daq {

enum class SourceKind { Sigrok, Simulated, File };

struct SourceSpec {
    SourceKind kind = SourceKind::Sigrok;
    std::string device;        // Sigrok: "demo", "rigol-ds:conn=tcp-raw/ADDRESS/5555"
    std::string path;          // File: the time-history CSV
    std::string text() const;  // back to the --source words
};

// Throws InputError (field "source") for anything else, e.g. "sigrok:" with no driver.
SourceSpec parseSourceSpec(const std::string& text);

// "bending=A0,torsion=A1" -> {{bending, A0}, {torsion, A1}}; InputError (field "channel map")
// for an empty map, an entry without '=', an empty side or a name or channel given twice.
std::vector<ChannelMapping> parseChannelMap(const std::string& text);
std::string channelMapText(const std::vector<ChannelMapping>& map);

// The usual bridge mapping of a sigrok device when --map is not given: bending and torsion
// on its first two analog channels (demo: A0, A1).
std::vector<ChannelMapping> defaultChannelMap(const SigrokDeviceInfo& device);

}  // namespace flutter::daq
