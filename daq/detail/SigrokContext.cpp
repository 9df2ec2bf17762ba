#include "daq/detail/SigrokContext.h"

#include "core/common/Error.h"

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

namespace flutter::daq::detail {
namespace {

thread_local LogCapture* tCapture = nullptr;

// libsigrok's log lines go to the capture of the thread that logs them (a failing call's
// words end up in its exception); FLUTTERLAB_SIGROK_LOG=N (libsigrok's levels, 5 = spew)
// also prints them to stderr, for diagnosing a device by hand.
int logToCapture(void*, int level, const char* format, va_list args) {
    char buf[1024];
    std::vsnprintf(buf, sizeof buf, format, args);
    if (tCapture && level <= SR_LOG_WARN) tCapture->add(level, buf);
    static const int echo = [] {
        const char* v = std::getenv("FLUTTERLAB_SIGROK_LOG");
        return v ? std::atoi(v) : 0;
    }();
    if (level <= echo) std::fprintf(stderr, "libsigrok: %s\n", buf);
    return SR_OK;
}

std::mutex gDriverMutex;
std::set<sr_dev_driver*> gInitialised;

std::string freeString(char* s) {
    std::string out = s ? s : "";
    g_free(s);
    return out;
}

}  // namespace

sr_context* context() {
    static sr_context* ctx = [] {
        sr_log_callback_set(&logToCapture, nullptr);
        const char* v = std::getenv("FLUTTERLAB_SIGROK_LOG");
        if (v && std::atoi(v) > SR_LOG_WARN) sr_log_loglevel_set(std::atoi(v));
        sr_context* c = nullptr;
        LogCapture capture;
        const int rc = sr_init(&c);
        if (rc != SR_OK)
            throw std::runtime_error("libsigrok could not start: " + capture.words(rc));
        return c;
    }();
    return ctx;
}

sr_dev_driver* findDriver(const std::string& name) {
    sr_context* ctx = context();
    sr_dev_driver** list = sr_driver_list(ctx);
    for (int i = 0; list && list[i]; ++i) {
        if (name != list[i]->name) continue;
        std::lock_guard<std::mutex> lock(gDriverMutex);
        if (!gInitialised.count(list[i])) {
            LogCapture capture;
            const int rc = sr_driver_init(ctx, list[i]);
            if (rc != SR_OK)
                throw std::runtime_error("libsigrok driver " + name +
                                         " could not start: " + capture.words(rc));
            gInitialised.insert(list[i]);
        }
        return list[i];
    }
    return nullptr;
}

std::vector<sr_dev_driver*> allDrivers() {
    std::vector<sr_dev_driver*> out;
    sr_dev_driver** list = sr_driver_list(context());
    for (int i = 0; list && list[i]; ++i) out.push_back(list[i]);
    return out;
}

LogCapture::LogCapture() : previous_(tCapture) { tCapture = this; }
LogCapture::~LogCapture() { tCapture = previous_; }

void LogCapture::add(int, const std::string& line) {
    if (lines_.size() < 16) lines_.push_back(line);
}

std::string LogCapture::words(int rc) const {
    std::string out = rc == SR_OK ? "" : sr_strerror(rc);
    for (const auto& l : lines_) out += (out.empty() ? "" : "; ") + l;
    return out.empty() ? "no reason given" : out;
}

const sr_key_info& configKey(const std::string& what, const std::string& id) {
    const sr_key_info* k = sr_key_info_name_get(SR_KEY_CONFIG, id.c_str());
    if (!k) throw InputError(what, id, "is not a libsigrok setting (sigrok-cli --show lists them)");
    return *k;
}

namespace {

uint64_t parseUnsigned(const std::string& what, const std::string& v, bool sizeString) {
    uint64_t out = 0;
    if (sizeString) {
        if (sr_parse_sizestring(v.c_str(), &out) == SR_OK) return out;
    } else {
        char* end = nullptr;
        errno = 0;
        const unsigned long long x = std::strtoull(v.c_str(), &end, 10);
        if (!v.empty() && v[0] != '-' && end && *end == 0 && errno == 0) return x;
    }
    throw InputError(what, v,
                     "must be a whole number" +
                         std::string(sizeString ? " (k, M, G suffixes allowed)" : ""));
}

double parseDouble(const std::string& what, const std::string& v) {
    std::istringstream is(v);
    is.imbue(std::locale::classic());
    double x = 0;
    if (!(is >> x) || !is.eof()) throw InputError(what, v, "must be a number");
    return x;
}

}  // namespace

GVariant* variantFor(const std::string& what, const sr_key_info& key, const std::string& v) {
    const std::string field = what + " " + key.id;
    uint64_t p = 0, q = 0;
    switch (key.datatype) {
    case SR_T_UINT64: return g_variant_new_uint64(parseUnsigned(field, v, true));
    case SR_T_INT32: {
        const double x = parseDouble(field, v);
        if (x != static_cast<double>(static_cast<int32_t>(x)))
            throw InputError(field, v, "must be a whole number");
        return g_variant_new_int32(static_cast<int32_t>(x));
    }
    case SR_T_STRING: return g_variant_new_string(v.c_str());
    case SR_T_BOOL:
        if (v != "on" && v != "off" && v != "true" && v != "false" && v != "1" && v != "0" &&
            v != "yes" && v != "no")
            throw InputError(field, v, "must be on/off, true/false, yes/no or 1/0");
        return g_variant_new_boolean(sr_parse_boolstring(v.c_str()));
    case SR_T_FLOAT: return g_variant_new_double(parseDouble(field, v));
    case SR_T_RATIONAL_PERIOD:
        if (sr_parse_period(v.c_str(), &p, &q) != SR_OK)
            throw InputError(field, v, "must be a time such as 10ms or 1us");
        return g_variant_new("(tt)", p, q);
    case SR_T_RATIONAL_VOLT:
        if (sr_parse_voltage(v.c_str(), &p, &q) != SR_OK)
            throw InputError(field, v, "must be a voltage such as 1V or 100mV");
        return g_variant_new("(tt)", p, q);
    default:
        throw InputError(field, v,
                         "is a setting FlutterLab cannot set (not a number, text, "
                         "switch, time or voltage)");
    }
}

std::string describeVariant(uint32_t key, GVariant* v) {
    if (!v) return "";
    if (key == SR_CONF_SAMPLERATE && g_variant_is_of_type(v, G_VARIANT_TYPE_UINT64))
        return rateWords(g_variant_get_uint64(v));
    if (g_variant_is_of_type(v, G_VARIANT_TYPE("(tt)"))) {
        uint64_t p = 0, q = 0;
        g_variant_get(v, "(tt)", &p, &q);
        return freeString(key == SR_CONF_VDIV ? sr_voltage_string(p, q) : sr_period_string(p, q));
    }
    if (g_variant_is_of_type(v, G_VARIANT_TYPE_STRING)) return g_variant_get_string(v, nullptr);
    return freeString(g_variant_print(v, FALSE));
}

DriverSpec parseDriverSpec(const std::string& spec) {
    DriverSpec out;
    std::size_t start = 0;
    bool first = true;
    while (start <= spec.size()) {
        const std::size_t colon = spec.find(':', start);
        const std::string part =
            spec.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
        if (first) {
            out.driver = part;
            first = false;
        } else {
            const std::size_t eq = part.find('=');
            if (eq == std::string::npos || eq == 0)
                throw InputError("device option", part,
                                 "must be key=value, as in rigol-ds:conn=tcp-raw/ADDRESS/5555");
            out.options.emplace_back(part.substr(0, eq), part.substr(eq + 1));
        }
        if (colon == std::string::npos) break;
        start = colon + 1;
    }
    if (out.driver.empty())
        throw InputError("sigrok device", spec, "must start with a driver name, e.g. demo");
    return out;
}

GSList* scanOptions(const DriverSpec& spec) {
    GSList* list = nullptr;
    try {
        for (const auto& [k, v] : spec.options) {
            const sr_key_info& key = configKey("device option", k);
            auto* c = static_cast<sr_config*>(g_malloc0(sizeof(sr_config)));
            c->key = key.key;
            list = g_slist_append(list, c);
            c->data = g_variant_ref_sink(variantFor("device option", key, v));
        }
    } catch (...) {
        freeConfigList(list);
        throw;
    }
    return list;
}

void freeConfigList(GSList* list) {
    for (GSList* l = list; l; l = l->next) {
        auto* c = static_cast<sr_config*>(l->data);
        if (c->data) g_variant_unref(c->data);
        g_free(c);
    }
    g_slist_free(list);
}

bool RateList::offers(uint64_t hz) const {
    if (range) return hz >= min && hz <= max && (step == 0 || (hz - min) % step == 0);
    if (discrete.empty()) return true;
    for (uint64_t r : discrete)
        if (r == hz) return true;
    return false;
}

std::string RateList::words() const {
    if (range) return rateWords(min) + " to " + rateWords(max) + " in steps of " + rateWords(step);
    std::string out;
    for (uint64_t r : discrete) out += (out.empty() ? "" : ", ") + rateWords(r);
    return out.empty() ? "no list of rates" : out;
}

RateList listRates(const sr_dev_driver* driver, const sr_dev_inst* sdi) {
    RateList out;
    GVariant* dict = nullptr;
    if (sr_config_list(driver, sdi, nullptr, SR_CONF_SAMPLERATE, &dict) != SR_OK || !dict)
        return out;
    gsize n = 0;
    if (GVariant* a = g_variant_lookup_value(dict, "samplerates", G_VARIANT_TYPE("at"))) {
        const auto* r = static_cast<const uint64_t*>(g_variant_get_fixed_array(a, &n, 8));
        out.discrete.assign(r, r + n);
        g_variant_unref(a);
    } else if (GVariant* s =
                   g_variant_lookup_value(dict, "samplerate-steps", G_VARIANT_TYPE("at"))) {
        const auto* r = static_cast<const uint64_t*>(g_variant_get_fixed_array(s, &n, 8));
        if (n == 3) {
            out.range = true;
            out.min = r[0];
            out.max = r[1];
            out.step = r[2];
        }
        g_variant_unref(s);
    }
    g_variant_unref(dict);
    return out;
}

std::string rateWords(uint64_t hz) { return freeString(sr_samplerate_string(hz)); }

}  // namespace flutter::daq::detail
