#include "core/io/Json.h"

#include "core/io/NumberText.h"

#include "core/common/Error.h"
#include "core/io/Csv.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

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

// Builds a Json from nlohmann's SAX events (the grammar, escapes, UTF-8 and surrogate checks are
// the library's, RFC 8259 strictly: `01`, `-.5`, `1.`, `+1`, `0x1F` and trailing commas are
// syntax errors). Numbers are read from their text by numtext, the one home for number text, so
// the %.17g text the writer has always written (stored calibration points) reads back to the
// same double. An object naming a member twice is refused: one of the two values would be lost.
class Builder : public nlohmann::json_sax<nlohmann::json> {
public:
    Json root;

    bool null() override { return put(Json()); }
    bool boolean(bool v) override { return put(Json(v)); }
    bool number_integer(number_integer_t v) override { return put(Json(double(v))); }
    bool number_unsigned(number_unsigned_t v) override { return put(Json(double(v))); }
    bool number_float(number_float_t, const string_t& token) override {
        // The library hands over its token with the decimal point of the process locale (it
        // reads it with strtod); its grammar has already been checked, so the one character
        // that is neither a digit nor part of an exponent is the decimal point.
        std::string text = token;
        for (char& ch : text)
            if (!(ch >= '0' && ch <= '9') && ch != 'e' && ch != 'E' && ch != '+' && ch != '-')
                ch = '.';
        std::string why;
        const auto d = numtext::parseDouble(text, &why);
        if (!d) throw InputError("JSON number", text, why);
        return put(Json(*d));
    }
    bool string(string_t& v) override { return put(Json(std::move(v))); }
    bool binary(binary_t&) override { return false; }  // not produced by the JSON reader
    bool start_object(std::size_t) override { return open(Json(Json::Object{})); }
    bool key(string_t& k) override {
        if (open_.back().value.contains(k))
            throw InputError("JSON object member", k, "appears twice in one object");
        open_.back().key = std::move(k);
        return true;
    }
    bool end_object() override { return close(); }
    bool start_array(std::size_t) override { return open(Json(Json::Array{})); }
    bool end_array() override { return close(); }
    bool parse_error(std::size_t offset, const std::string& token,
                     const nlohmann::detail::exception& e) override {
        error_ = {offset, token, reason(e.what())};
        return false;
    }

    // The library's error as InputError: where (offset, line, column), the text read, why.
    [[noreturn]] void fail(const std::string& text) const {
        const size_t at = std::min(error_.offset, text.size());
        size_t line = 1, col = 1;
        for (size_t j = 0; j < at; ++j) {
            if (text[j] == '\n') {
                ++line;
                col = 1;
            } else {
                ++col;
            }
        }
        throw InputError("JSON text at offset " + std::to_string(at) + " (line " +
                             std::to_string(line) + ", column " + std::to_string(col) + ")",
                         error_.token.substr(0, 20), error_.why);
    }

private:
    // Deep enough for every document FlutterLab writes; deeper text is refused rather than
    // risking the stack when the value is destroyed.
    static constexpr size_t kMaxDepth = 200;
    struct Open {
        Json value;
        std::string key;  // the member being read, for an object
    };
    struct Error {
        size_t offset = 0;
        std::string token, why;
    };
    std::vector<Open> open_;
    Error error_;

    // "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error while
    // parsing value - invalid literal" → "syntax error while parsing value - invalid literal".
    static std::string reason(const std::string& what) {
        std::string r = what.substr(what.find(']') == std::string::npos ? 0 : what.find(']') + 1);
        if (const size_t p = r.find("parse error"); p != std::string::npos) {
            const size_t colon = r.find(": ", p);
            if (colon != std::string::npos) r = r.substr(colon + 2);
        }
        return csv::trim(r);
    }
    bool put(Json v) {
        if (open_.empty()) {
            root = std::move(v);
        } else if (open_.back().value.isArray()) {
            open_.back().value.push(std::move(v));
        } else {
            open_.back().value[open_.back().key] = std::move(v);
        }
        return true;
    }
    bool open(Json container) {
        if (open_.size() >= kMaxDepth)
            throw InputError("JSON text", "nesting deeper than " + std::to_string(kMaxDepth),
                             "is not accepted (nesting too deep)");
        open_.push_back({std::move(container), {}});
        return true;
    }
    bool close() {
        Json done = std::move(open_.back().value);
        open_.pop_back();
        return put(std::move(done));
    }
};

}  // namespace

Json Json::parse(const std::string& text) {
    Builder b;
    if (!nlohmann::json::sax_parse(text, &b)) b.fail(text);
    return std::move(b.root);
}

}  // namespace flutter
