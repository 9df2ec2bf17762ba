#pragma once
// Internal to flutter_daq (includes libsigrok and GLib): the process-wide libsigrok context,
// driver lookup, the capture of libsigrok's own log lines (the driver's words in our errors)
// and the conversion of FlutterLab's "key=value" settings into libsigrok's typed values.
#include <libsigrok/libsigrok.h>

#include <map>
#include <string>
#include <vector>

namespace flutter::daq::detail {

// One libsigrok context for the whole process (sr_init once; never torn down, since drivers
// keep static state that a second context would share).
sr_context* context();

// The driver of that name, initialised in the context; nullptr when libsigrok has none.
sr_dev_driver* findDriver(const std::string& name);
std::vector<sr_dev_driver*> allDrivers();

// While alive, collects on this thread the error and warning lines libsigrok logs (they say
// what the driver saw: "Failed to connect ...", "Cannot set 'samplerate' to 0.").
class LogCapture {
public:
    LogCapture();
    ~LogCapture();
    LogCapture(const LogCapture&) = delete;
    LogCapture& operator=(const LogCapture&) = delete;
    void add(int level, const std::string& line);
    // "sr_strerror(rc); line; line" (rc = SR_OK: the lines alone; none: sr_strerror alone).
    std::string words(int rc) const;
    const std::vector<std::string>& lines() const { return lines_; }

private:
    LogCapture* previous_;
    std::vector<std::string> lines_;
};

// A device or scan option, "key=value" with a sigrok key id ("conn", "samplerate",
// "amplitude", "vdiv", "coupling", ...), as the GVariant of the key's data type. Throws
// InputError naming `what`, the key and the value.
GVariant* variantFor(const std::string& what, const sr_key_info& key, const std::string& value);
const sr_key_info& configKey(const std::string& what, const std::string& id);

// The value of a GVariant in words ("200 kHz", "1 V", "DC", ...).
std::string describeVariant(uint32_t key, GVariant* v);

// Splits "driver:key=value:key=value" (sigrok-cli's convention).
struct DriverSpec {
    std::string driver;
    std::vector<std::pair<std::string, std::string>> options;
};
DriverSpec parseDriverSpec(const std::string& spec);

// Scan options of a DriverSpec as libsigrok's GSList of sr_config (free with freeConfigList).
GSList* scanOptions(const DriverSpec& spec);
void freeConfigList(GSList* list);

// Sample rates the driver offers, as listed by SR_CONF_SAMPLERATE: either discrete rates or
// a (min, max, step) range; empty when it lists none.
struct RateList {
    std::vector<uint64_t> discrete;
    bool range = false;
    uint64_t min = 0, max = 0, step = 0;
    bool offers(uint64_t hz) const;
    std::string words() const;  // "1 Hz to 1 GHz in steps of 1 Hz" / "1 kHz, 2 kHz, ..."
};
RateList listRates(const sr_dev_driver* driver, const sr_dev_inst* sdi);

// "20 kHz" etc. (libsigrok's own formatting).
std::string rateWords(uint64_t hz);

}  // namespace flutter::daq::detail

namespace flutter::daq {
struct SigrokDeviceInfo;
}

namespace flutter::daq::detail {

// The devices a driver spec finds (owned by the driver). Instances of earlier scans of that
// driver are cleared first unless a source holds one (holdDriver/releaseDriver).
std::vector<sr_dev_inst*> scanDevices(const DriverSpec& spec, sr_dev_driver*& driver);
void holdDriver(sr_dev_driver* driver);
void releaseDriver(sr_dev_driver* driver);
SigrokDeviceInfo describeDevice(sr_dev_inst* sdi, const std::string& spec);

}  // namespace flutter::daq::detail
