#pragma once
// What libsigrok can reach from this machine: its drivers, and the devices a driver finds with
// their channels (for `flutterlab acquire --scan` and the Live panel's source list).
//
// A device is named as sigrok-cli names it: "DRIVER[:key=value[:key=value]]", the keys being
// the driver's scan options, e.g. "demo", "demo:analog_channels=2",
// "rigol-ds:conn=tcp-raw/ADDRESS/5555" (a scope on the LAN), "siglent-sds:conn=usbtmc/...",
// "hantek-6xxx" (USB, found without options). docs/acquisition.md lists drivers to try.
#include "core/io/Json.h"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace flutter::daq {

// A failure inside libsigrok or a driver (no device found, connection refused, the device
// stopped with an error): what FlutterLab was doing and the driver's own words.
class SigrokError : public std::runtime_error {
public:
    SigrokError(std::string action, std::string driverWords)
        : std::runtime_error(action + ": " + driverWords), action_(std::move(action)),
          driverWords_(std::move(driverWords)) {}
    const std::string& action() const { return action_; }
    const std::string& driverWords() const { return driverWords_; }

private:
    std::string action_, driverWords_;
};

struct SigrokDriverInfo {
    std::string name;      // "demo", "rigol-ds", ...
    std::string longName;  // "Demo driver and pattern generator"
};

struct SigrokChannelInfo {
    std::string name;  // as the device names it: "A0", "CH1", ...
    bool analog = false;
    bool enabled = false;  // the device's default
};

struct SigrokDeviceInfo {
    std::string driver;  // "demo"
    std::string spec;    // what was scanned: "demo", "rigol-ds:conn=..."
    std::string vendor, model, version, serial, connection;
    std::vector<SigrokChannelInfo> channels;  // in the device's order (logic ones included)
    std::string sampleRates;                  // what the driver offers, in words ("" unknown)
    std::vector<std::string> analogChannels() const;
    Json toJson() const;  // the --scan --json object of one device
};

// libsigrok's version at run time, e.g. "libsigrok 0.5.2" (for --version).
std::string sigrokVersion();

// Every driver in this libsigrok build, by name.
std::vector<SigrokDriverInfo> sigrokDrivers();

// The devices that DRIVER[:options] finds (none: an empty list). Throws InputError for a
// driver libsigrok does not have or an option it does not know.
std::vector<SigrokDeviceInfo> scanSigrok(const std::string& device);

// The devices every driver finds without options (USB and the demo device; serial and network
// instruments need a conn= option and are not probed), as sigrok-cli --scan.
std::vector<SigrokDeviceInfo> scanAllSigrok();

}  // namespace flutter::daq
