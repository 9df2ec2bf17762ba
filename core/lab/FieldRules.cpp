#include "core/lab/FieldRules.h"

#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/lab/LabVocabulary.h"

#include <cmath>

namespace flutter::lab {

namespace {
constexpr double kRightAngle = units::kPi / 2;

// Decodes the UTF-8 sequence at s[i]; returns its length and sets cp, or 0 when the bytes are
// not valid UTF-8 (truncated, overlong, a surrogate or beyond U+10FFFF).
std::size_t decode(const std::string& s, std::size_t i, char32_t& cp) {
    const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char c0 = b(i);
    std::size_t n = c0 < 0x80           ? 1
                    : (c0 >> 5) == 0x6  ? 2
                    : (c0 >> 4) == 0xE  ? 3
                    : (c0 >> 3) == 0x1E ? 4
                                        : 0;
    if (n == 0 || i + n > s.size()) return 0;
    cp = n == 1 ? c0 : n == 2 ? (c0 & 0x1F) : n == 3 ? (c0 & 0x0F) : (c0 & 0x07);
    for (std::size_t k = 1; k < n; ++k) {
        if ((b(i + k) & 0xC0) != 0x80) return 0;
        cp = (cp << 6) | (b(i + k) & 0x3F);
    }
    static const char32_t least[] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < least[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
    return n;
}

bool isControl(char32_t cp) { return cp < 0x20 || (cp >= 0x7F && cp <= 0x9F); }

std::string hexByte(unsigned char c) {
    static const char digits[] = "0123456789ABCDEF";
    return std::string("\\x") + digits[c >> 4] + digits[c & 0xF];
}

// Checks UTF-8 and counts characters; calls bad(cp) for each, which says whether it is refused.
template <class Bad>
std::size_t scan(const std::string& field, const std::string& v, const char* controlRule, Bad bad) {
    std::size_t chars = 0;
    for (std::size_t i = 0; i < v.size(); ++chars) {
        char32_t cp = 0;
        const std::size_t n = decode(v, i, cp);
        if (n == 0)
            throw InputError(field, shownText(v),
                             "must be valid UTF-8 (byte " + std::to_string(i + 1) + " is not)");
        if (bad(cp))
            throw InputError(field, shownText(v),
                             std::string(controlRule) + " (character " + std::to_string(chars + 1) +
                                 ")");
        i += n;
    }
    return chars;
}

void requireLength(const std::string& field, const std::string& v, std::size_t chars,
                   std::size_t max) {
    if (chars > max)
        throw InputError(field, shownText(v),
                         "must be at most " + std::to_string(max) + " characters (has " +
                             std::to_string(chars) + ")");
}
}  // namespace

void requireAngle(const std::string& field, double rad) {
    requireFinite(field, rad);
    if (!(std::fabs(rad) < kRightAngle))
        throw InputError(field, InputError::str(units::radToDeg(rad)) + " deg",
                         "|angle| must be below 90 deg");
}
void requireFiniteOpt(const std::string& field, const std::optional<double>& v) {
    if (v) requireFinite(field, *v);
}
void requirePositiveOpt(const std::string& field, const std::optional<double>& v) {
    if (v) requirePositive(field, *v);
}
void requireNonEmpty(const std::string& field, const std::string& v) {
    if (v.empty()) throw InputError(field, "", "must not be empty");
}
void requireTimeOrEmpty(const std::string& field, const std::string& v) {
    if (!v.empty()) isoTimeToSeconds(v, field);
}

void requireName(const std::string& field, const std::string& v, bool required) {
    if (required) requireNonEmpty(field, v);
    const std::size_t chars = scan(field, v, "must not contain control characters", isControl);
    requireLength(field, v, chars, kMaxNameChars);
    if (!v.empty() && (v.front() == ' ' || v.back() == ' '))
        throw InputError(field, shownText(v), "must not begin or end with a space");
}

void requireCode(const std::string& field, const std::string& v) {
    requireName(field, v);
    scan(field, v, "must not contain the path separators '/' or '\\'",
         [](char32_t cp) { return cp == '/' || cp == '\\'; });
}

void requireNotes(const std::string& field, const std::string& v) {
    const std::size_t chars =
        scan(field, v, "must not contain NUL characters", [](char32_t cp) { return cp == 0; });
    requireLength(field, v, chars, kMaxNotesChars);
}

std::string shownText(const std::string& v) {
    std::string out;
    std::size_t chars = 0;
    for (std::size_t i = 0; i < v.size(); ++chars) {
        if (chars == 80) return out + "...";
        char32_t cp = 0;
        const std::size_t n = decode(v, i, cp);
        if (n == 0 || (n == 1 && isControl(cp))) {
            out += hexByte(static_cast<unsigned char>(v[i]));
            ++i;
        } else if (isControl(cp)) {  // a C1 control, two bytes
            out += hexByte(static_cast<unsigned char>(v[i])) +
                   hexByte(static_cast<unsigned char>(v[i + 1]));
            i += n;
        } else {
            out.append(v, i, n);
            i += n;
        }
    }
    return out;
}

}  // namespace flutter::lab
