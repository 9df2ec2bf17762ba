#include "daq/SigrokSource.h"

#include "core/common/Error.h"
#include "daq/SampleRing.h"
#include "daq/detail/AnalogDecode.h"
#include "daq/detail/SigrokContext.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <set>
#include <thread>

namespace flutter::daq {

using detail::LogCapture;

namespace {

std::string joined(const std::vector<std::string>& v) {
    std::string out;
    for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
    return out.empty() ? "none" : out;
}

// The channel group that configures exactly this channel (else one that contains it; else
// none: the setting is the device's).
const sr_channel_group* groupOf(const sr_dev_inst* sdi, const sr_channel* ch) {
    const sr_channel_group* containing = nullptr;
    for (GSList* g = sr_dev_inst_channel_groups_get(sdi); g; g = g->next) {
        const auto* cg = static_cast<const sr_channel_group*>(g->data);
        if (!g_slist_find(cg->channels, ch)) continue;
        if (g_slist_length(cg->channels) == 1) return cg;
        if (!containing) containing = cg;
    }
    return containing;
}

// The strings a driver lists for a key ("as"), or empty.
std::vector<std::string> listedStrings(const sr_dev_driver* drv, const sr_dev_inst* sdi,
                                       const sr_channel_group* cg, uint32_t key) {
    std::vector<std::string> out;
    GVariant* v = nullptr;
    if (sr_config_list(drv, sdi, cg, key, &v) != SR_OK || !v) return out;
    if (g_variant_is_of_type(v, G_VARIANT_TYPE_STRING_ARRAY)) {
        gsize n = 0;
        const gchar** s = g_variant_get_strv(v, &n);
        for (gsize i = 0; i < n; ++i) out.push_back(s[i]);
        g_free(s);
    }
    g_variant_unref(v);
    return out;
}

}  // namespace

struct SigrokSource::Impl {
    SigrokSourceOptions opt;
    sr_dev_driver* driver = nullptr;
    sr_dev_inst* sdi = nullptr;
    bool opened = false, held = false;
    sr_session* session = nullptr;
    SigrokDeviceInfo info;
    std::vector<sr_channel*> mapped;  // index = recorded channel
    double rate = 0;
    std::uint64_t frameLimit = 0;
    std::unique_ptr<SampleRing> ring;
    std::vector<std::vector<double>> staging;  // samples of a channel not yet in a frame
    std::vector<double> decoded;
    std::thread worker;
    bool started = false;
    std::atomic<bool> sessionLive{false};  // a worker thread runs (or is about to run) it
    std::atomic<bool> cancelRequested{false}, stopScheduled{false}, limitReached{false};
    std::atomic<std::uint64_t> packets{0}, deviceFrames{0};
    std::atomic<std::size_t> maxPacket{0};

    ~Impl();
    void openDevice();
    void mapChannels();
    void setOption(const sr_channel_group* cg, uint32_t key, GVariant* value,
                   const std::string& what, const std::string& text, const std::string& where);
    void applyChannelSettings();
    void applyDeviceSettings();
    void applyRate();
    double deviceRate() const;
    std::string readBack() const;
    void applyLimit();
    void run();
    void endOfStream(const LogCapture& capture);
    void onPacket(const sr_datafeed_packet& p);
    void onAnalog(const sr_datafeed_analog& a);
    void pushFrames();
    void scheduleStop();
    void stopAndJoin();
};

void SigrokSource::Impl::openDevice() {
    const detail::DriverSpec spec = detail::parseDriverSpec(opt.device);
    LogCapture capture;
    std::vector<sr_dev_inst*> found = detail::scanDevices(spec, driver);
    detail::holdDriver(driver);
    held = true;
    if (found.empty())
        throw SigrokError("finding a device with " + opt.device,
                          "the " + spec.driver + " driver found none" +
                              (capture.lines().empty() ? "" : " (" + capture.words(SR_OK) + ")"));
    if (opt.deviceIndex < 0 || opt.deviceIndex >= static_cast<int>(found.size()))
        throw InputError("device index", InputError::str(opt.deviceIndex),
                         "the scan found " + InputError::str(found.size()) + " device(s)");
    sdi = found[opt.deviceIndex];
    info = detail::describeDevice(sdi, opt.device);
    const int rc = sr_dev_open(sdi);
    if (rc != SR_OK) throw SigrokError("opening " + opt.device, capture.words(rc));
    opened = true;
    if (sr_session_new(detail::context(), &session) != SR_OK || !session)
        throw SigrokError("creating a libsigrok session", capture.words(SR_ERR));
    sr_session_dev_add(session, sdi);
    sr_session_datafeed_callback_add(
        session,
        [](const sr_dev_inst*, const sr_datafeed_packet* p, void* self) {
            if (p) static_cast<Impl*>(self)->onPacket(*p);
        },
        this);
}

void SigrokSource::Impl::mapChannels() {
    if (opt.channels.empty())
        throw InputError("channel map", "(empty)", "map at least one channel, e.g. bending=A0");
    std::set<std::string> names, used;
    for (const auto& m : opt.channels) {
        if (m.name.empty()) throw InputError("channel name", m.deviceChannel, "must not be empty");
        if (!names.insert(m.name).second)
            throw InputError("channel name", m.name, "is mapped twice");
        if (!used.insert(m.deviceChannel).second)
            throw InputError("channel", m.deviceChannel, "is mapped twice");
        sr_channel* found = nullptr;
        for (GSList* l = sr_dev_inst_channels_get(sdi); l; l = l->next) {
            auto* ch = static_cast<sr_channel*>(l->data);
            if (m.deviceChannel == ch->name) found = ch;
        }
        const std::string analog = joined(info.analogChannels());
        if (!found)
            throw InputError("channel", m.deviceChannel,
                             "device " + opt.device + " has no such channel (analog: " + analog +
                                 ")");
        if (found->type != SR_CHANNEL_ANALOG)
            throw InputError("channel", m.deviceChannel,
                             "is a logic channel; FlutterLab records analog ones: " + analog);
        mapped.push_back(found);
    }
    for (GSList* l = sr_dev_inst_channels_get(sdi); l; l = l->next) {
        auto* ch = static_cast<sr_channel*>(l->data);
        const bool on = std::find(mapped.begin(), mapped.end(), ch) != mapped.end();
        LogCapture capture;
        const int rc = sr_dev_channel_enable(ch, on);
        if (rc != SR_OK)
            throw InputError("channel", ch->name,
                             std::string("the driver refused to ") + (on ? "enable" : "disable") +
                                 " it: " + capture.words(rc));
    }
    info = detail::describeDevice(sdi, opt.device);  // with the channels as now enabled
}

// Sets one libsigrok option; value is floating (libsigrok sinks it). A driver that lacks the
// option, refuses the value, or lists the values it takes and this is not one, is refused.
void SigrokSource::Impl::setOption(const sr_channel_group* cg, uint32_t key, GVariant* value,
                                   const std::string& what, const std::string& text,
                                   const std::string& where) {
    g_variant_ref_sink(value);
    struct Unref {
        GVariant* v;
        ~Unref() { g_variant_unref(v); }
    } guard{value};
    const int caps = sr_dev_config_capabilities_list(sdi, cg, key);
    if (!(caps & SR_CONF_SET))
        throw InputError(what, text,
                         "the " + info.driver + " driver has no such setting on " + where);
    if (g_variant_is_of_type(value, G_VARIANT_TYPE_STRING) && (caps & SR_CONF_LIST)) {
        const auto offered = listedStrings(driver, sdi, cg, key);
        if (!offered.empty() && std::find(offered.begin(), offered.end(), text) == offered.end())
            throw InputError(what, text,
                             "the " + info.driver + " driver offers " + joined(offered) + " on " +
                                 where);
    }
    LogCapture capture;
    const int rc = sr_config_set(sdi, cg, key, value);
    if (rc != SR_OK)
        throw InputError(what, text,
                         "the " + info.driver + " driver refused it on " + where + ": " +
                             capture.words(rc));
}

void SigrokSource::Impl::applyChannelSettings() {
    for (const auto& [name, s] : opt.channelSettings) {
        const auto it = std::find_if(mapped.begin(), mapped.end(),
                                     [&](const sr_channel* c) { return name == c->name; });
        if (it == mapped.end())
            throw InputError("channel settings", name, "apply to a mapped channel only");
        const sr_channel_group* cg = groupOf(sdi, *it);
        const std::string where = "channel " + name;
        if (s.voltsPerDiv != 0) {
            requirePositive("channel " + name + " vertical range [V/div]", s.voltsPerDiv);
            // Scopes take V/div as a rational from a list; the nearest listed value within
            // 1e-9 relative is the one asked for.
            GVariant* list = nullptr;
            uint64_t p = 0, q = 0;
            bool matched = false;
            std::string offered;
            if (sr_config_list(driver, sdi, cg, SR_CONF_VDIV, &list) == SR_OK && list) {
                GVariantIter iter;
                g_variant_iter_init(&iter, list);
                uint64_t lp = 0, lq = 0;
                while (g_variant_iter_next(&iter, "(tt)", &lp, &lq)) {
                    char* words = sr_voltage_string(lp, lq);
                    offered += (offered.empty() ? "" : ", ") + std::string(words ? words : "");
                    g_free(words);
                    if (!matched &&
                        std::abs(double(lp) / lq - s.voltsPerDiv) <= 1e-9 * s.voltsPerDiv) {
                        p = lp;
                        q = lq;
                        matched = true;
                    }
                }
                g_variant_unref(list);
            }
            const std::string what = "channel " + name + " vertical range [V/div]";
            if (!matched)
                throw InputError(what, InputError::str(s.voltsPerDiv),
                                 offered.empty()
                                     ? "the " + info.driver + " driver has no such setting on " +
                                           where
                                     : "the " + info.driver + " driver offers " + offered);
            setOption(cg, SR_CONF_VDIV, g_variant_new("(tt)", p, q), what,
                      InputError::str(s.voltsPerDiv), where);
        }
        if (!s.coupling.empty())
            setOption(cg, SR_CONF_COUPLING, g_variant_new_string(s.coupling.c_str()),
                      "channel " + name + " coupling", s.coupling, where);
        for (const auto& [k, v] : s.settings) {
            const std::string what = "channel " + name + " setting";
            const sr_key_info& key = detail::configKey(what, k);
            setOption(cg, key.key, detail::variantFor(what, key, v), what + " " + k, v, where);
        }
    }
}

void SigrokSource::Impl::applyDeviceSettings() {
    for (const auto& [k, v] : opt.deviceSettings) {
        const sr_key_info& key = detail::configKey("device setting", k);
        if (key.key == SR_CONF_SAMPLERATE || key.key == SR_CONF_LIMIT_SAMPLES ||
            key.key == SR_CONF_LIMIT_MSEC)
            throw InputError("device setting", k,
                             "is set through the sample rate and duration options");
        setOption(nullptr, key.key, detail::variantFor("device setting", key, v),
                  "device setting " + k, v, "the device");
    }
}

double SigrokSource::Impl::deviceRate() const {
    GVariant* v = nullptr;
    LogCapture capture;
    const int rc = sr_config_get(driver, sdi, nullptr, SR_CONF_SAMPLERATE, &v);
    if (rc != SR_OK || !v)
        throw SigrokError("reading the sample rate of " + opt.device,
                          capture.words(rc) + " (FlutterLab records uniformly sampled channels "
                                              "only: a multimeter has no sample rate)");
    const double hz = static_cast<double>(g_variant_get_uint64(v));
    g_variant_unref(v);
    return hz;
}

std::string SigrokSource::Impl::readBack() const {
    try {
        return "it reads back " + detail::rateWords(uint64_t(deviceRate()));
    } catch (const SigrokError&) {
        return "it reports none";
    }
}

void SigrokSource::Impl::applyRate() {
    const std::string what = "sample rate [Hz]";
    if (opt.sampleRateHz != 0) {
        const double r = opt.sampleRateHz;
        const std::string text = InputError::str(r);
        // libsigrok's rates are whole Hz: a fraction or a negative rate cannot be asked for.
        if (!(std::isfinite(r) && r > 0 && r == std::floor(r)))
            throw InputError(what, text, "must be a positive whole number of Hz");
        const auto hz = static_cast<uint64_t>(r);
        if (!(sr_dev_config_capabilities_list(sdi, nullptr, SR_CONF_SAMPLERATE) & SR_CONF_SET))
            throw InputError(what, text,
                             "the " + info.driver + " driver does not set a sample rate (" +
                                 readBack() +
                                 "; a scope derives it from its timebase): leave the rate unset "
                                 "(0) and set timebase instead");
        const detail::RateList rates = detail::listRates(driver, sdi);
        if (!rates.offers(hz))
            throw InputError(what, text, "the " + info.driver + " driver offers " + rates.words());
        setOption(nullptr, SR_CONF_SAMPLERATE, g_variant_new_uint64(hz), what, text, "the device");
    }
    rate = deviceRate();
    if (opt.sampleRateHz != 0 && rate != opt.sampleRateHz)
        throw InputError(what, InputError::str(opt.sampleRateHz),
                         "the " + info.driver + " driver set " + detail::rateWords(uint64_t(rate)) +
                             " instead");
    if (!(rate > 0))
        throw SigrokError("reading the sample rate of " + opt.device, "the device reports 0 Hz");
}

void SigrokSource::Impl::applyLimit() {
    if (opt.durationS < 0 || !std::isfinite(opt.durationS))
        throw InputError("duration [s]", InputError::str(opt.durationS),
                         "must be positive (or 0: until stopped)");
    if (opt.durationS > 0) {
        const double frames = std::round(rate * opt.durationS);
        if (frames < 1)
            throw InputError("duration [s]", InputError::str(opt.durationS),
                             "is shorter than one sample at " + detail::rateWords(uint64_t(rate)));
        frameLimit = static_cast<std::uint64_t>(frames);
        // The device stops by itself where it can count (the stream is trimmed to the limit
        // in any case).
        if (sr_dev_config_capabilities_list(sdi, nullptr, SR_CONF_LIMIT_SAMPLES) & SR_CONF_SET) {
            LogCapture capture;
            sr_config_set(sdi, nullptr, SR_CONF_LIMIT_SAMPLES, g_variant_new_uint64(frameLimit));
        }
    }
    requirePositive("ring buffer [s]", opt.bufferS);
    const double cap = std::max(65536.0, std::ceil(rate * opt.bufferS));
    ring = std::make_unique<SampleRing>(mapped.size(), static_cast<std::size_t>(cap));
    staging.assign(mapped.size(), {});
}

SigrokSource::SigrokSource(SigrokSourceOptions options) : impl_(std::make_unique<Impl>()) {
    impl_->opt = std::move(options);
    requireFinite("sample rate [Hz]", impl_->opt.sampleRateHz);
    impl_->openDevice();
    impl_->mapChannels();
    impl_->applyDeviceSettings();
    impl_->applyChannelSettings();
    impl_->applyRate();
    impl_->applyLimit();
}

SigrokSource::~SigrokSource() = default;

SigrokSource::Impl::~Impl() {
    stopAndJoin();
    if (session) sr_session_destroy(session);
    if (opened) sr_dev_close(sdi);
    if (held) detail::releaseDriver(driver);
}

void SigrokSource::Impl::stopAndJoin() {
    cancelRequested = true;
    if (ring) ring->cancel();
    if (worker.joinable()) {
        sr_session_stop(session);
        worker.join();
    }
    sessionLive = false;
}

void SigrokSource::Impl::run() {
    GMainContext* mc = g_main_context_new();
    g_main_context_push_thread_default(mc);
    LogCapture capture;
    const int rc = sr_session_start(session);
    if (rc != SR_OK) {
        ring->fail(std::make_exception_ptr(
            SigrokError("starting the acquisition on " + opt.device, capture.words(rc))));
    } else {
        if (cancelRequested) sr_session_stop(session);
        sr_session_run(session);
        endOfStream(capture);
    }
    g_main_context_pop_thread_default(mc);
    g_main_context_unref(mc);
}

// The session has stopped: asked to (cancel, the duration reached), or on the device's own
// account. A device that ends the stream short of the duration, or at all when none was set
// (unless its own frame limit was), has failed, and says why in its log lines.
void SigrokSource::Impl::endOfStream(const LogCapture& capture) {
    const std::uint64_t seen = ring->framesSeen();
    const bool ownLimit = opt.deviceSettings.count("limit_frames") > 0;
    if (cancelRequested || limitReached || (ownLimit && frameLimit == 0)) {
        ring->finish();
        return;
    }
    std::string words = "the device ended the stream after " + std::to_string(seen) +
                        (frameLimit ? " of " + std::to_string(frameLimit) : std::string()) +
                        " frames";
    if (!capture.lines().empty()) words += " (" + capture.words(SR_OK) + ")";
    ring->fail(std::make_exception_ptr(SigrokError("recording " + opt.device, words)));
}

void SigrokSource::Impl::scheduleStop() {
    if (stopScheduled.exchange(true)) return;
    // Not from inside the driver's own callback: once it has returned, on this loop.
    GSource* s = g_idle_source_new();
    g_source_set_callback(
        s,
        [](gpointer p) -> gboolean {
            sr_session_stop(static_cast<sr_session*>(p));
            return G_SOURCE_REMOVE;
        },
        session, nullptr);
    g_source_attach(s, g_main_context_get_thread_default());
    g_source_unref(s);
}

void SigrokSource::Impl::onPacket(const sr_datafeed_packet& p) {
    try {
        switch (p.type) {
        case SR_DF_ANALOG:
            if (!limitReached) onAnalog(*static_cast<const sr_datafeed_analog*>(p.payload));
            break;
        case SR_DF_FRAME_BEGIN: ++deviceFrames; break;
        case SR_DF_META: {
            const auto* meta = static_cast<const sr_datafeed_meta*>(p.payload);
            for (GSList* l = meta ? meta->config : nullptr; l; l = l->next) {
                const auto* c = static_cast<const sr_config*>(l->data);
                if (c->key == SR_CONF_SAMPLERATE && double(g_variant_get_uint64(c->data)) != rate)
                    throw SigrokError("recording " + opt.device,
                                      "the device changed its sample rate to " +
                                          detail::rateWords(g_variant_get_uint64(c->data)));
            }
            break;
        }
        default: break;
        }
    } catch (...) {
        ring->fail(std::current_exception());
        limitReached = true;
        scheduleStop();
    }
}

void SigrokSource::Impl::onAnalog(const sr_datafeed_analog& a) {
    if (!a.meaning) return;
    const sr_channel* first = nullptr;
    for (GSList* l = a.meaning->channels; l && !first; l = l->next)
        if (std::find(mapped.begin(), mapped.end(), l->data) != mapped.end())
            first = static_cast<const sr_channel*>(l->data);
    if (!first) return;  // no recorded channel in this packet
    const std::string unit = detail::unitOf(a);
    if (!opt.unit.empty() && unit != opt.unit)
        throw SigrokError("recording channel " + std::string(first->name),
                          "it reports values in '" + unit + "' where the mapping expects '" +
                              opt.unit + "'");
    detail::decodeAnalog(a, decoded);
    const std::size_t nch = g_slist_length(a.meaning->channels);
    const std::size_t n = a.num_samples;
    ++packets;
    if (n > maxPacket) maxPacket = n;
    std::size_t k = 0;
    for (GSList* l = a.meaning->channels; l; l = l->next, ++k) {
        const auto it = std::find(mapped.begin(), mapped.end(), static_cast<sr_channel*>(l->data));
        if (it == mapped.end()) continue;
        auto& s = staging[it - mapped.begin()];
        for (std::size_t i = 0; i < n; ++i) s.push_back(decoded[i * nch + k]);
    }
    pushFrames();
}

void SigrokSource::Impl::pushFrames() {
    std::size_t n = staging[0].size();
    for (const auto& s : staging) n = std::min(n, s.size());
    if (frameLimit) n = std::min<std::uint64_t>(n, frameLimit - ring->framesSeen());
    if (n > 0) {
        std::vector<const double*> ptr;
        for (const auto& s : staging) ptr.push_back(s.data());
        ring->push(ptr, n);
        for (auto& s : staging) s.erase(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(n));
    }
    for (std::size_t c = 0; c < staging.size(); ++c)
        if (staging[c].size() > ring->capacityFrames())
            throw SigrokError("recording " + opt.device,
                              std::string("channel ") + mapped[c]->name +
                                  " delivers samples but another mapped channel delivers none");
    if (frameLimit && ring->framesSeen() >= frameLimit) {
        limitReached = true;
        ring->finish();
        scheduleStop();
    }
}

std::string SigrokSource::description() const {
    std::string ch;
    for (std::size_t c = 0; c < impl_->mapped.size(); ++c)
        ch += (c ? ", " : "") + impl_->opt.channels[c].name + "=" + impl_->mapped[c]->name;
    const SigrokDeviceInfo& d = impl_->info;
    std::string who = d.vendor;
    if (!d.model.empty()) who += (who.empty() ? "" : " ") + d.model;
    return "sigrok " + impl_->opt.device + (who.empty() ? "" : " (" + who + ")") + " " + ch +
           " at " + detail::rateWords(uint64_t(impl_->rate));
}

std::vector<signal::ChannelInfo> SigrokSource::channels() const {
    std::vector<signal::ChannelInfo> out;
    for (const auto& m : impl_->opt.channels) out.push_back({m.name, impl_->opt.unit});
    return out;
}

double SigrokSource::sampleRateHz() const { return impl_->rate; }
bool SigrokSource::simulated() const { return impl_->info.driver == "demo"; }
const SigrokDeviceInfo& SigrokSource::device() const { return impl_->info; }
std::uint64_t SigrokSource::frameLimit() const { return impl_->frameLimit; }
std::uint64_t SigrokSource::droppedFrames() const { return impl_->ring->droppedFrames(); }

void SigrokSource::start() {
    Impl& m = *impl_;
    m.stopAndJoin();
    m.ring->reset();
    for (auto& s : m.staging) s.clear();
    m.cancelRequested = false;
    m.stopScheduled = false;
    m.limitReached = false;
    m.packets = 0;
    m.deviceFrames = 0;
    m.maxPacket = 0;
    m.started = true;
    m.sessionLive = true;
    m.worker = std::thread([&m] { m.run(); });
}

bool SigrokSource::readChunk(std::size_t maxFrames, signal::SampleChunk& out) {
    if (!impl_->started)
        throw InputError("sample source", description(), "must be started before reading");
    return impl_->ring->pop(maxFrames, out);
}

void SigrokSource::cancel() {
    impl_->cancelRequested = true;
    impl_->ring->cancel();
    if (impl_->sessionLive) sr_session_stop(impl_->session);
}

bool SigrokSource::cancelled() const { return impl_->ring->cancelled(); }

SigrokStats SigrokSource::stats() const {
    SigrokStats s;
    s.framesSeen = impl_->ring->framesSeen();
    s.droppedFrames = impl_->ring->droppedFrames();
    s.packets = impl_->packets;
    s.maxPacketFrames = impl_->maxPacket;
    s.maxRingFillFrames = impl_->ring->maxFillFrames();
    s.ringCapacityFrames = impl_->ring->capacityFrames();
    s.deviceFrames = impl_->deviceFrames;
    return s;
}

}  // namespace flutter::daq
