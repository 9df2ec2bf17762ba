#include "core/laminate/Layup.h"

#include "core/io/NumberText.h"

#include <cmath>
#include <cstdlib>

namespace flutter::laminate {

bool Layup::isSymmetric() const {
    const size_t n = angles.size();
    for (size_t k = 0; k < n / 2; ++k)
        if (angles[k] != angles[n - 1 - k]) return false;
    return true;
}

namespace {

// Decodes the text into code points so that columns count characters, not bytes.
std::vector<char32_t> decodeUtf8(const std::string& s) {
    std::vector<char32_t> out;
    for (size_t i = 0; i < s.size();) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        int len = 1;
        char32_t cp = c;
        if (c >= 0xF0)
            len = 4, cp = c & 0x07;
        else if (c >= 0xE0)
            len = 3, cp = c & 0x0F;
        else if (c >= 0xC0)
            len = 2, cp = c & 0x1F;
        if (i + len > s.size()) len = 1, cp = 0xFFFD;
        for (int k = 1; k < len; ++k)
            cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
        out.push_back(cp);
        i += len;
    }
    return out;
}

constexpr char32_t kPlusMinus = 0x00B1, kMinusPlus = 0x2213, kMinusSign = 0x2212;
constexpr char32_t kSubscript0 = 0x2080;

class Parser {
public:
    explicit Parser(const std::string& text) : text_(text), c_(decodeUtf8(text)) {}

    Layup parse() {
        skipSpaces();
        if (atEnd()) fail("empty layup: expected '['");
        expect('[', "expected '['");
        std::vector<double> body;
        for (;;) {
            group(body);
            skipSpaces();
            if (atEnd()) fail("missing ']'");
            if (peek() == '/') {
                ++pos_;
                continue;
            }
            if (peek() == ']') {
                ++pos_;
                break;
            }
            fail(std::string("unexpected character '") + shown() + "': expected '/' or ']'");
        }
        skipSpaces();
        int repeat = 1;
        if (!atEnd() && isDigit(peek())) repeat = count();
        skipSpaces();
        bool mirror = false;
        if (!atEnd()) {
            const char32_t s = peek();
            if (s == 's' || s == 'S')
                mirror = true;
            else if (s != 't' && s != 'T')
                fail(std::string("unexpected character '") + shown() +
                     "': expected 's', 'T' or the end");
            ++pos_;
        }
        skipSpaces();
        if (!atEnd()) fail(std::string("unexpected character '") + shown() + "' after the layup");
        Layup l;
        l.notation = text_;
        for (int r = 0; r < repeat; ++r) l.angles.insert(l.angles.end(), body.begin(), body.end());
        if (mirror) l.angles.insert(l.angles.end(), l.angles.rbegin(), l.angles.rend());
        return l;
    }

private:
    // sign number [_count]
    void group(std::vector<double>& out) {
        skipSpaces();
        if (atEnd()) fail("missing ply angle");
        int sign = 1;
        bool pair = false, pairMinusFirst = false;
        const char32_t s = peek();
        if (s == kPlusMinus) {
            pair = true;
            ++pos_;
        } else if (s == kMinusPlus) {
            pair = pairMinusFirst = true;
            ++pos_;
        } else if (s == '+' || s == '-' || s == kMinusSign) {
            ++pos_;
            if (!atEnd() && s == '+' && (peek() == '-' || peek() == kMinusSign)) {
                pair = true;
                ++pos_;
            } else if (!atEnd() && s != '+' && peek() == '+') {
                pair = pairMinusFirst = true;
                ++pos_;
            } else if (s != '+')
                sign = -1;
        }
        skipSpaces();
        const int angleColumn = column();
        if (atEnd() || !(isDigit(peek()) || peek() == '.'))
            fail(atEnd()
                     ? "missing ply angle"
                     : std::string("unexpected character '") + shown() + "': expected a ply angle");
        std::string num;
        while (!atEnd() && (isDigit(peek()) || peek() == '.')) num += static_cast<char>(c_[pos_++]);
        const auto parsed = numtext::parseDouble(num);  // '.' decimal point in any locale
        if (!parsed) failAt(angleColumn, "malformed number '" + num + "'");
        const double a = *parsed;
        if (a > 90.0) failAt(angleColumn, "ply angle " + num + " lies outside [-90, 90] degrees");
        skipSpaces();
        int n = 1;
        if (!atEnd() && peek() == '_') {
            ++pos_;
            skipSpaces();
            if (atEnd() || !isDigit(peek())) fail("expected a ply count after '_'");
            n = count();
        } else if (!atEnd() && peek() >= kSubscript0 && peek() <= kSubscript0 + 9) {
            n = 0;
            while (!atEnd() && peek() >= kSubscript0 && peek() <= kSubscript0 + 9)
                n = 10 * n + static_cast<int>(c_[pos_++] - kSubscript0);
            if (n == 0) fail("ply count must be positive");
        }
        for (int k = 0; k < n; ++k) {
            if (pair) {
                out.push_back(pairMinusFirst ? -a : a);
                out.push_back(pairMinusFirst ? a : -a);
            } else {
                out.push_back(sign * a);
            }
        }
    }

    int count() {
        const int col = column();
        long n = 0;
        while (!atEnd() && isDigit(peek())) {
            n = 10 * n + static_cast<long>(c_[pos_++] - '0');
            if (n > 1000) failAt(col, "count too large (at most 1000)");
        }
        if (n <= 0) failAt(col, "count must be a positive integer");
        return static_cast<int>(n);
    }

    void expect(char32_t ch, const std::string& rule) {
        if (atEnd() || peek() != ch)
            fail(atEnd() ? rule : std::string("unexpected character '") + shown() + "': " + rule);
        ++pos_;
    }
    void skipSpaces() {
        while (!atEnd() && (peek() == ' ' || peek() == '\t')) ++pos_;
    }
    static bool isDigit(char32_t ch) { return ch >= '0' && ch <= '9'; }
    bool atEnd() const { return pos_ >= c_.size(); }
    char32_t peek() const { return c_[pos_]; }
    int column() const { return static_cast<int>(pos_) + 1; }
    std::string shown() const {  // the current character re-encoded as UTF-8
        const char32_t ch = c_[pos_];
        std::string s;
        if (ch < 0x80)
            s += static_cast<char>(ch);
        else if (ch < 0x800)
            s += static_cast<char>(0xC0 | (ch >> 6)), s += static_cast<char>(0x80 | (ch & 0x3F));
        else if (ch < 0x10000)
            s += static_cast<char>(0xE0 | (ch >> 12)),
                s += static_cast<char>(0x80 | ((ch >> 6) & 0x3F)),
                s += static_cast<char>(0x80 | (ch & 0x3F));
        else
            s = "?";
        return s;
    }
    [[noreturn]] void fail(const std::string& rule) const { failAt(column(), rule); }
    [[noreturn]] void failAt(int col, const std::string& rule) const {
        throw LayupParseError(text_, col, rule);
    }

    std::string text_;
    std::vector<char32_t> c_;
    size_t pos_ = 0;
};

}  // namespace

Layup parseLayup(const std::string& text) { return Parser(text).parse(); }

}  // namespace flutter::laminate
