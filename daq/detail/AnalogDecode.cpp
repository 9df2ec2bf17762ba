#include "daq/detail/AnalogDecode.h"

#include "core/common/Error.h"
#include "daq/SigrokDevices.h"

#include <cstdint>
#include <cstring>
#include <string>

namespace flutter::daq::detail {
namespace {

bool hostIsBigEndian() {
    const std::uint16_t one = 1;
    unsigned char b[2];
    std::memcpy(b, &one, 2);
    return b[0] == 0;
}

// The raw value at p (unitsize bytes, in the packet's byte order) as a double.
double rawValue(const unsigned char* p, unsigned size, bool isFloat, bool isSigned, bool swap) {
    unsigned char b[8];
    for (unsigned i = 0; i < size; ++i) b[i] = swap ? p[size - 1 - i] : p[i];
    if (isFloat) {
        if (size == 4) {
            float f;
            std::memcpy(&f, b, 4);
            return f;
        }
        double d;
        std::memcpy(&d, b, 8);
        return d;
    }
    switch (size) {
    case 1: {
        std::int8_t s;
        std::memcpy(&s, b, 1);
        return isSigned ? double(s) : double(std::uint8_t(s));
    }
    case 2: {
        std::uint16_t u;
        std::memcpy(&u, b, 2);
        return isSigned ? double(std::int16_t(u)) : double(u);
    }
    case 4: {
        std::uint32_t u;
        std::memcpy(&u, b, 4);
        return isSigned ? double(std::int32_t(u)) : double(u);
    }
    default: {
        std::uint64_t u;
        std::memcpy(&u, b, 8);
        return isSigned ? double(std::int64_t(u)) : double(u);
    }
    }
}

}  // namespace

void decodeAnalog(const sr_datafeed_analog& a, std::vector<double>& out) {
    if (!a.encoding || !a.meaning || (!a.data && a.num_samples > 0))
        throw SigrokError("reading an analog packet", "the packet has no encoding or data");
    const sr_analog_encoding& e = *a.encoding;
    const unsigned size = e.unitsize;
    const bool sizeOk =
        e.is_float ? (size == 4 || size == 8) : (size == 1 || size == 2 || size == 4 || size == 8);
    if (!sizeOk)
        throw SigrokError("reading an analog packet",
                          "unsupported sample encoding: " + std::to_string(size) + "-byte " +
                              (e.is_float ? "float" : "integer"));
    if (e.scale.q == 0 || e.offset.q == 0)
        throw SigrokError("reading an analog packet", "the packet's scale or offset is x/0");
    const double scale = double(e.scale.p) / double(e.scale.q);
    const double offset = double(e.offset.p) / double(e.offset.q);
    const bool swap = size > 1 && (e.is_bigendian != 0) != hostIsBigEndian();
    const std::size_t channels = g_slist_length(a.meaning->channels);
    const std::size_t count = std::size_t(a.num_samples) * channels;
    out.resize(count);
    const auto* p = static_cast<const unsigned char*>(a.data);
    for (std::size_t i = 0; i < count; ++i)
        out[i] = rawValue(p + i * size, size, e.is_float, e.is_signed, swap) * scale + offset;
}

std::string unitOf(const sr_datafeed_analog& a) {
    if (!a.meaning) return "";
    switch (a.meaning->unit) {
    case SR_UNIT_VOLT: return "V";
    case SR_UNIT_AMPERE: return "A";
    case SR_UNIT_OHM: return "Ohm";
    case SR_UNIT_FARAD: return "F";
    case SR_UNIT_HERTZ: return "Hz";
    case SR_UNIT_CELSIUS: return "degC";
    case SR_UNIT_SECOND: return "s";
    case SR_UNIT_UNITLESS: return "";
    default: {
        char* s = nullptr;
        if (sr_analog_unit_to_string(&a, &s) != SR_OK || !s) return "?";
        std::string out = s;
        g_free(s);
        return out;
    }
    }
}

}  // namespace flutter::daq::detail
