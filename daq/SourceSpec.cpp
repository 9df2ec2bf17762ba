#include "daq/SourceSpec.h"

#include "core/common/Error.h"

#include <set>

namespace flutter::daq {

std::string SourceSpec::text() const {
    switch (kind) {
    case SourceKind::Simulated: return "simulated";
    case SourceKind::File: return "file:" + path;
    default: return device == "demo" ? "demo" : "sigrok:" + device;
    }
}

SourceSpec parseSourceSpec(const std::string& text) {
    const std::string rule = "must be demo, sigrok:DRIVER[:CONN], simulated or file:CSV";
    SourceSpec s;
    if (text == "demo") {
        s.device = "demo";
    } else if (text == "simulated") {
        s.kind = SourceKind::Simulated;
    } else if (text.rfind("sigrok:", 0) == 0) {
        s.device = text.substr(7);
        if (s.device.empty() || s.device[0] == ':')
            throw InputError("source", text, "names no driver: " + rule);
    } else if (text.rfind("file:", 0) == 0) {
        s.kind = SourceKind::File;
        s.path = text.substr(5);
        if (s.path.empty()) throw InputError("source", text, "names no file: " + rule);
    } else {
        throw InputError("source", text, rule);
    }
    return s;
}

std::vector<ChannelMapping> parseChannelMap(const std::string& text) {
    const std::string rule = "must be NAME=CHANNEL[,NAME=CHANNEL...], e.g. bending=A0,torsion=A1";
    std::vector<ChannelMapping> out;
    std::set<std::string> names, channels;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        const std::string item =
            text.substr(start, comma == std::string::npos ? comma : comma - start);
        const std::size_t eq = item.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
            throw InputError("channel map", text, rule + " (not: '" + item + "')");
        ChannelMapping m{item.substr(0, eq), item.substr(eq + 1)};
        if (!names.insert(m.name).second)
            throw InputError("channel map", text, "names " + m.name + " twice");
        if (!channels.insert(m.deviceChannel).second)
            throw InputError("channel map", text, "maps channel " + m.deviceChannel + " twice");
        out.push_back(std::move(m));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return out;
}

std::string channelMapText(const std::vector<ChannelMapping>& map) {
    std::string out;
    for (const auto& m : map) out += (out.empty() ? "" : ",") + m.name + "=" + m.deviceChannel;
    return out;
}

std::vector<ChannelMapping> defaultChannelMap(const SigrokDeviceInfo& device) {
    const auto analog = device.analogChannels();
    if (analog.size() < 2)
        throw InputError("channel map", "(default)",
                         "device " + device.spec +
                             " has fewer than two analog channels: give "
                             "--map");
    return {{"bending", analog[0]}, {"torsion", analog[1]}};
}

}  // namespace flutter::daq
