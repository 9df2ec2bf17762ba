#include "core/io/Json.h"

#include "core/io/NumberText.h"

#include "core/common/Error.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace flutter {

Json::Json(double d) : type_(Type::Number), number_(d) {
    if (!std::isfinite(d)) throw InputError("JSON number", InputError::str(d), "must be finite");
}

namespace {
const char* typeName(Json::Type t) {
    switch (t) {
    case Json::Type::Null: return "null";
    case Json::Type::Bool: return "boolean";
    case Json::Type::Number: return "number";
    case Json::Type::String: return "string";
    case Json::Type::Array: return "array";
    case Json::Type::Object: return "object";
    }
    return "?";
}
[[noreturn]] void wrongType(const std::string& what, Json::Type have, const char* want) {
    throw InputError(what, typeName(have), std::string("must be a JSON ") + want);
}
}  // namespace

bool Json::asBool(const std::string& w) const {
    if (type_ != Type::Bool) wrongType(w, type_, "boolean");
    return bool_;
}
double Json::asNumber(const std::string& w) const {
    if (type_ != Type::Number) wrongType(w, type_, "number");
    return number_;
}
const std::string& Json::asString(const std::string& w) const {
    if (type_ != Type::String) wrongType(w, type_, "string");
    return string_;
}
const Json::Array& Json::asArray(const std::string& w) const {
    if (type_ != Type::Array) wrongType(w, type_, "array");
    return array_;
}
const Json::Object& Json::asObject(const std::string& w) const {
    if (type_ != Type::Object) wrongType(w, type_, "object");
    return object_;
}

Json& Json::operator[](const std::string& key) {
    if (type_ == Type::Null) type_ = Type::Object;
    if (type_ != Type::Object) wrongType("JSON member '" + key + "' parent", type_, "object");
    return object_[key];
}
const Json& Json::at(const std::string& key) const {
    const auto& o = asObject("JSON member '" + key + "' parent");
    auto it = o.find(key);
    if (it == o.end()) throw InputError("JSON member", key, "is missing");
    return it->second;
}
const Json& Json::at(const std::string& key, const std::string& path) const {
    const auto& o = asObject(path);
    auto it = o.find(key);
    if (it == o.end()) throw InputError(path + "." + key, "", "is missing");
    return it->second;
}

Json Json::numbers(const std::vector<double>& v) {
    Array a;
    a.reserve(v.size());
    for (double x : v) a.emplace_back(x);
    return Json(std::move(a));
}

std::vector<double> Json::asNumbers(const std::string& what) const {
    const auto& a = asArray(what);
    std::vector<double> out;
    out.reserve(a.size());
    for (size_t i = 0; i < a.size(); ++i)
        out.push_back(a[i].asNumber(what + "[" + std::to_string(i) + "]"));
    return out;
}

Json Json::parse(const std::string& text, const std::string& source) {
    try {
        return parse(text);
    } catch (const InputError& e) {
        throw InputError(source + ": " + e.field(), e.value(), e.rule());
    }
}

const Json& Json::get(const std::string& key) const {
    static const Json null;
    if (type_ != Type::Object) return null;
    auto it = object_.find(key);
    return it == object_.end() ? null : it->second;
}
bool Json::contains(const std::string& key) const {
    return type_ == Type::Object && object_.count(key) > 0;
}
void Json::push(Json v) {
    if (type_ == Type::Null) type_ = Type::Array;
    if (type_ != Type::Array) wrongType("JSON array", type_, "array");
    array_.push_back(std::move(v));
}

bool Json::operator==(const Json& o) const {
    if (type_ != o.type_) return false;
    switch (type_) {
    case Type::Null: return true;
    case Type::Bool: return bool_ == o.bool_;
    case Type::Number: return number_ == o.number_;
    case Type::String: return string_ == o.string_;
    case Type::Array: return array_ == o.array_;
    case Type::Object: return object_ == o.object_;
    }
    return false;
}

namespace {
void quote(std::string& out, const std::string& s) {
    out += '"';
    for (unsigned char c : s) {
        switch (c) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\r': out += "\\r"; break;
        case '\t': out += "\\t"; break;
        default:
            if (c < 0x20) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\u%04x", c);
                out += buf;
            } else {
                out += static_cast<char>(c);  // UTF-8 passes through unchanged
            }
        }
    }
    out += '"';
}
}  // namespace

void Json::dumpTo(std::string& out, int indent, int depth) const {
    auto newline = [&](int d) {
        if (indent < 0) return;
        out += '\n';
        out.append(static_cast<size_t>(indent * d), ' ');
    };
    switch (type_) {
    case Type::Null: out += "null"; break;
    case Type::Bool: out += bool_ ? "true" : "false"; break;
    case Type::Number: {
        // 17 significant digits, as printf("%.17g") in the C locale wrote them (an integer below
        // 1e15 prints as its digits), whatever the process locale: stored JSON keeps its bytes.
        out += numtext::significant(number_, 17);
        break;
    }
    case Type::String: quote(out, string_); break;
    case Type::Array:
        out += '[';
        for (size_t i = 0; i < array_.size(); ++i) {
            if (i) out += ',';
            newline(depth + 1);
            array_[i].dumpTo(out, indent, depth + 1);
        }
        if (!array_.empty()) newline(depth);
        out += ']';
        break;
    case Type::Object: {
        out += '{';
        bool first = true;
        for (const auto& [k, v] : object_) {
            if (!first) out += ',';
            first = false;
            newline(depth + 1);
            quote(out, k);
            out += indent < 0 ? ":" : ": ";
            v.dumpTo(out, indent, depth + 1);
        }
        if (!object_.empty()) newline(depth);
        out += '}';
        break;
    }
    }
}

std::string Json::dump(int indent) const {
    std::string out;
    dumpTo(out, indent, 0);
    return out;
}

namespace {
struct Parser {
    const std::string& s;
    size_t i = 0;
    int depth = 0;

    [[noreturn]] void fail(const std::string& why) const {
        size_t line = 1, col = 1;
        for (size_t j = 0; j < i && j < s.size(); ++j) {
            if (s[j] == '\n') {
                ++line;
                col = 1;
            } else {
                ++col;
            }
        }
        throw InputError("JSON text at offset " + std::to_string(i) + " (line " +
                             std::to_string(line) + ", column " + std::to_string(col) + ")",
                         s.substr(i, 20), why);
    }
    void ws() {
        while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\n' || s[i] == '\r')) ++i;
    }
    bool eat(const char* lit) {
        size_t n = std::char_traits<char>::length(lit);
        if (s.compare(i, n, lit) != 0) return false;
        i += n;
        return true;
    }
    void appendUtf8(std::string& out, unsigned cp) {
        if (cp < 0x80) {
            out += static_cast<char>(cp);
        } else if (cp < 0x800) {
            out += static_cast<char>(0xC0 | (cp >> 6));
            out += static_cast<char>(0x80 | (cp & 0x3F));
        } else if (cp < 0x10000) {
            out += static_cast<char>(0xE0 | (cp >> 12));
            out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (cp & 0x3F));
        } else {
            out += static_cast<char>(0xF0 | (cp >> 18));
            out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
            out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (cp & 0x3F));
        }
    }
    unsigned hex4() {
        if (i + 4 > s.size()) fail("truncated \\u escape");
        unsigned v = 0;
        for (int k = 0; k < 4; ++k) {
            char c = s[i++];
            v <<= 4;
            if (c >= '0' && c <= '9')
                v |= unsigned(c - '0');
            else if (c >= 'a' && c <= 'f')
                v |= unsigned(c - 'a' + 10);
            else if (c >= 'A' && c <= 'F')
                v |= unsigned(c - 'A' + 10);
            else
                fail("bad \\u escape");
        }
        return v;
    }
    std::string str() {
        ++i;  // opening quote
        std::string out;
        while (true) {
            if (i >= s.size()) fail("unterminated string");
            char c = s[i++];
            if (c == '"') return out;
            if (static_cast<unsigned char>(c) < 0x20) fail("control character in string");
            if (c != '\\') {
                out += c;
                continue;
            }
            if (i >= s.size()) fail("unterminated escape");
            char e = s[i++];
            switch (e) {
            case '"': out += '"'; break;
            case '\\': out += '\\'; break;
            case '/': out += '/'; break;
            case 'b': out += '\b'; break;
            case 'f': out += '\f'; break;
            case 'n': out += '\n'; break;
            case 'r': out += '\r'; break;
            case 't': out += '\t'; break;
            case 'u': {
                unsigned cp = hex4();
                if (cp >= 0xD800 && cp < 0xDC00) {
                    if (!eat("\\u")) fail("unpaired surrogate");
                    unsigned lo = hex4();
                    if (lo < 0xDC00 || lo >= 0xE000) fail("bad low surrogate");
                    cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
                }
                appendUtf8(out, cp);
                break;
            }
            default: fail("unknown escape");
            }
        }
    }
    Json value() {
        if (++depth > 200) fail("nesting too deep");
        ws();
        if (i >= s.size()) fail("unexpected end");
        Json v;
        char c = s[i];
        if (c == '{') {
            ++i;
            v = Json(Json::Object{});
            ws();
            if (i < s.size() && s[i] == '}') {
                ++i;
            } else {
                while (true) {
                    ws();
                    if (i >= s.size() || s[i] != '"') fail("expected a member name");
                    std::string k = str();
                    ws();
                    if (i >= s.size() || s[i] != ':') fail("expected ':'");
                    ++i;
                    v[k] = value();
                    ws();
                    if (i < s.size() && s[i] == ',') {
                        ++i;
                        continue;
                    }
                    if (i < s.size() && s[i] == '}') {
                        ++i;
                        break;
                    }
                    fail("expected ',' or '}'");
                }
            }
        } else if (c == '[') {
            ++i;
            v = Json(Json::Array{});
            ws();
            if (i < s.size() && s[i] == ']') {
                ++i;
            } else {
                while (true) {
                    v.push(value());
                    ws();
                    if (i < s.size() && s[i] == ',') {
                        ++i;
                        continue;
                    }
                    if (i < s.size() && s[i] == ']') {
                        ++i;
                        break;
                    }
                    fail("expected ',' or ']'");
                }
            }
        } else if (c == '"') {
            v = Json(str());
        } else if (eat("true")) {
            v = Json(true);
        } else if (eat("false")) {
            v = Json(false);
        } else if (eat("null")) {
            v = Json();
        } else if (c == '-' || (c >= '0' && c <= '9')) {
            size_t b = i;
            if (s[i] == '-') ++i;
            while (i < s.size() && std::string("0123456789.eE+-").find(s[i]) != std::string::npos)
                ++i;
            std::string num = s.substr(b, i - b);
            const auto d = numtext::parseDouble(num);  // '.' decimal point in any locale
            if (!d) {
                i = b;
                fail("bad number");
            }
            v = Json(*d);
        } else {
            fail("unexpected character");
        }
        --depth;
        return v;
    }
};
}  // namespace

Json Json::parse(const std::string& text) {
    Parser p{text};
    Json v = p.value();
    p.ws();
    if (p.i != text.size()) p.fail("trailing characters after the JSON value");
    return v;
}

}  // namespace flutter
