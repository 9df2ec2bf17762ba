#include "core/common/Error.h"

#include <cmath>
#include <cstdio>

namespace flutter {

namespace {

// Length of the well-formed UTF-8 sequence starting at s[i] (RFC 3629: no overlong forms, no
// surrogates, nothing above U+10FFFF), or 0 when the byte there does not start one.
std::size_t utf8SequenceLength(const std::string& s, std::size_t i) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char b = byte(i);
    std::size_t n = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (b >= 0xC2 && b <= 0xDF)
        n = 2;
    else if (b >= 0xE0 && b <= 0xEF) {
        n = 3;
        if (b == 0xE0) lo = 0xA0;
        if (b == 0xED) hi = 0x9F;
    } else if (b >= 0xF0 && b <= 0xF4) {
        n = 4;
        if (b == 0xF0) lo = 0x90;
        if (b == 0xF4) hi = 0x8F;
    } else
        return 0;
    if (i + n > s.size()) return 0;
    if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
    for (std::size_t k = 2; k < n; ++k)
        if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
    return n;
}

}  // namespace

std::string printableValue(const std::string& value) {
    std::string out;
    std::size_t i = 0;
    while (i < value.size() && i < kShownValueBytes) {
        const auto b = static_cast<unsigned char>(value[i]);
        if (b >= 0x20 && b < 0x7F) {
            out += value[i++];
            continue;
        }
        const std::size_t n = b >= 0x80 ? utf8SequenceLength(value, i) : 0;
        if (n > 0) {
            out.append(value, i, n);
            i += n;
            continue;
        }
        char hex[5];
        std::snprintf(hex, sizeof hex, "\\x%02X", b);
        out += hex;
        ++i;
    }
    if (i < value.size()) out += "\u2026 (" + std::to_string(value.size()) + " bytes in all)";
    return out;
}

std::string InputError::compose(const std::string& f, const std::string& v, const std::string& r) {
    return f + " = " + (v.empty() ? "(empty)" : printableValue(v)) + ": " + r;
}

void requireFinite(const std::string& field, double value) {
    if (!std::isfinite(value))
        throw InputError(field, InputError::str(value), "must be a finite number");
}

void requirePositive(const std::string& field, double value) {
    requireFinite(field, value);
    if (!(value > 0.0)) throw InputError(field, InputError::str(value), "must be positive");
}

}  // namespace flutter
