#include "daq/SigrokDevices.h"

#include "core/common/Error.h"
#include "daq/detail/SigrokContext.h"

#include <map>
#include <mutex>

namespace flutter::daq {
namespace detail {
namespace {
std::mutex gHoldMutex;
std::map<sr_dev_driver*, int> gHolds;
}  // namespace

void holdDriver(sr_dev_driver* d) {
    std::lock_guard<std::mutex> lock(gHoldMutex);
    ++gHolds[d];
}

void releaseDriver(sr_dev_driver* d) {
    std::lock_guard<std::mutex> lock(gHoldMutex);
    if (--gHolds[d] <= 0) gHolds.erase(d);
}

std::vector<sr_dev_inst*> scanDevices(const DriverSpec& spec, sr_dev_driver*& driver) {
    driver = findDriver(spec.driver);
    if (!driver) {
        std::string names;
        for (auto* d : allDrivers())
            if (std::string(d->name).find(spec.driver.substr(0, 3)) != std::string::npos)
                names += (names.empty() ? "" : ", ") + std::string(d->name);
        throw InputError("sigrok driver", spec.driver,
                         "libsigrok has no such driver (sigrok-cli -L lists them" +
                             (names.empty() ? std::string(")") : "; similar: " + names + ")"));
    }
    GSList* options = scanOptions(spec);
    std::vector<sr_dev_inst*> out;
    {
        std::lock_guard<std::mutex> lock(gHoldMutex);
        if (!gHolds.count(driver)) sr_dev_clear(driver);
        GSList* found = sr_driver_scan(driver, options);
        for (GSList* l = found; l; l = l->next) out.push_back(static_cast<sr_dev_inst*>(l->data));
        g_slist_free(found);
    }
    freeConfigList(options);
    return out;
}

SigrokDeviceInfo describeDevice(sr_dev_inst* sdi, const std::string& spec) {
    auto str = [](const char* s) { return std::string(s ? s : ""); };
    SigrokDeviceInfo d;
    const sr_dev_driver* drv = sr_dev_inst_driver_get(sdi);
    d.driver = drv ? drv->name : "";
    d.spec = spec;
    d.vendor = str(sr_dev_inst_vendor_get(sdi));
    d.model = str(sr_dev_inst_model_get(sdi));
    d.version = str(sr_dev_inst_version_get(sdi));
    d.serial = str(sr_dev_inst_sernum_get(sdi));
    d.connection = str(sr_dev_inst_connid_get(sdi));
    for (GSList* l = sr_dev_inst_channels_get(sdi); l; l = l->next) {
        const auto* ch = static_cast<const sr_channel*>(l->data);
        d.channels.push_back({ch->name, ch->type == SR_CHANNEL_ANALOG, ch->enabled != 0});
    }
    if (drv) {
        const RateList rates = listRates(drv, sdi);
        if (rates.range || !rates.discrete.empty()) d.sampleRates = rates.words();
    }
    return d;
}

}  // namespace detail

std::vector<std::string> SigrokDeviceInfo::analogChannels() const {
    std::vector<std::string> out;
    for (const auto& c : channels)
        if (c.analog) out.push_back(c.name);
    return out;
}

Json SigrokDeviceInfo::toJson() const {
    Json::Array analog, all;
    for (const auto& c : channels) {
        if (c.analog) analog.push_back(c.name);
        all.push_back(Json::Object{
            {"name", c.name}, {"type", c.analog ? "analog" : "logic"}, {"enabled", c.enabled}});
    }
    return Json::Object{{"driver", driver},         {"device", spec},
                        {"vendor", vendor},         {"model", model},
                        {"version", version},       {"serial", serial},
                        {"connection", connection}, {"analog_channels", analog},
                        {"channels", all},          {"sample_rates", sampleRates}};
}

std::string sigrokVersion() { return std::string("libsigrok ") + sr_package_version_string_get(); }

std::vector<SigrokDriverInfo> sigrokDrivers() {
    std::vector<SigrokDriverInfo> out;
    for (auto* d : detail::allDrivers()) out.push_back({d->name, d->longname ? d->longname : ""});
    return out;
}

std::vector<SigrokDeviceInfo> scanSigrok(const std::string& device) {
    const detail::DriverSpec spec = detail::parseDriverSpec(device);
    detail::LogCapture capture;  // the drivers' complaints are not errors of a scan
    sr_dev_driver* driver = nullptr;
    std::vector<SigrokDeviceInfo> out;
    for (sr_dev_inst* sdi : detail::scanDevices(spec, driver))
        out.push_back(detail::describeDevice(sdi, device));
    return out;
}

std::vector<SigrokDeviceInfo> scanAllSigrok() {
    std::vector<SigrokDeviceInfo> out;
    for (auto* d : detail::allDrivers()) {
        try {
            for (auto& dev : scanSigrok(d->name)) out.push_back(std::move(dev));
        } catch (const std::exception&) {
            // A driver that cannot start here (no USB access, ...) finds nothing.
        }
    }
    return out;
}

}  // namespace flutter::daq
