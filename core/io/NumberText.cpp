#include "core/io/NumberText.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace flutter::numtext {

namespace {

std::string toText(double v, std::chars_format fmt, int precision) {
    char buf[64];
    const auto r = precision < 0 ? std::to_chars(buf, buf + sizeof buf, v)
                                 : std::to_chars(buf, buf + sizeof buf, v, fmt, precision);
    return std::string(buf, r.ptr);
}

void say(std::string* why, const char* words) {
    if (why) *why = words;
}

// Decimal grammar: [-]digits[.digits][(e|E)[+|-]digits], at least one digit in the mantissa.
bool isDecimal(std::string_view s, bool allowFraction) {
    size_t i = 0;
    if (i < s.size() && s[i] == '-') ++i;
    size_t digits = 0;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i, ++digits;
    if (allowFraction && i < s.size() && s[i] == '.') {
        ++i;
        while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i, ++digits;
    }
    if (digits == 0) return false;
    if (allowFraction && i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
        size_t exp = 0;
        while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i, ++exp;
        if (exp == 0) return false;
    }
    return i == s.size();
}

}  // namespace

std::string shortest(double v) { return toText(v, std::chars_format::general, -1); }

std::string significant(double v, int digits) {
    return toText(v, std::chars_format::general, digits);
}

std::string fixed(double v, int decimals) { return toText(v, std::chars_format::fixed, decimals); }

std::string integer(std::int64_t v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

std::optional<double> parseDouble(std::string_view s, std::string* why) {
    if (s.empty()) return say(why, "must be a number (empty)"), std::nullopt;
    if (!isDecimal(s, true))
        return say(why, "must be a decimal number ('.' as the decimal point, no hex)"),
               std::nullopt;
    double v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec == std::errc::result_out_of_range || !std::isfinite(v))
        return say(why, "must be a finite number (out of the range of a double)"), std::nullopt;
    if (r.ec != std::errc() || r.ptr != s.data() + s.size())
        return say(why, "must be a decimal number"), std::nullopt;
    return v;
}

std::optional<std::int64_t> parseInteger(std::string_view s, std::string* why) {
    if (s.empty()) return say(why, "must be an integer (empty)"), std::nullopt;
    if (!isDecimal(s, false)) {
        return say(why, isDecimal(s, true) ? "must be an integer (no fraction or exponent)"
                                           : "must be a decimal integer"),
               std::nullopt;
    }
    std::int64_t v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec == std::errc::result_out_of_range)
        return say(why, "must be an integer within ±9.2e18"), std::nullopt;
    if (r.ec != std::errc() || r.ptr != s.data() + s.size())
        return say(why, "must be a decimal integer"), std::nullopt;
    return v;
}

}  // namespace flutter::numtext
