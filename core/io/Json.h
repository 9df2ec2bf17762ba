#pragma once
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace flutter {

// A small JSON value (RFC 8259) for metadata, model options, coefficient sets and the specimen
// export. Objects keep their keys sorted (std::map) so that dump() is canonical: the same
// value always gives the same text, which makes exports diffable and hashes stable.
//
// Reading is nlohmann::json's parser (Debian's nlohmann-json3-dev), strictly RFC 8259: `01`,
// `-.5`, `1.`, `+1`, hex, NaN, comments and trailing commas are refused, strings must be valid
// UTF-8, a leading UTF-8 byte-order mark is skipped; an object naming a member twice is refused.
// Numbers are read from their text by core/io/NumberText.h in any locale.
//
// Writing keeps the bytes FlutterLab has always written, so that stored JSON (immutable
// calibration points), prediction-cache keys, hashes and goldens do not change: numbers with 17
// significant digits as printf("%.17g") in the C locale (0.1 is `0.10000000000000001`, 2 is
// `2`; every double reads back exactly), strings with only `"`, `\\`, control characters
// escaped and other bytes passed through. (nlohmann's serializer writes the shortest form, `2.0`
// for 2, and escapes differently; docs/database.md, "Numbers in files".) Non-finite numbers
// cannot be represented in JSON and are refused (InputError).
class Json {
public:
    enum class Type { Null, Bool, Number, String, Array, Object };
    using Array = std::vector<Json>;
    using Object = std::map<std::string, Json>;

    Json() = default;
    Json(std::nullptr_t) {}
    Json(bool b) : type_(Type::Bool), bool_(b) {}
    Json(double d);
    Json(int i) : Json(static_cast<double>(i)) {}
    Json(long long i) : Json(static_cast<double>(i)) {}
    Json(long i) : Json(static_cast<double>(i)) {}
    Json(const char* s) : type_(Type::String), string_(s) {}
    Json(std::string s) : type_(Type::String), string_(std::move(s)) {}
    Json(Array a) : type_(Type::Array), array_(std::move(a)) {}
    Json(Object o) : type_(Type::Object), object_(std::move(o)) {}

    Type type() const { return type_; }
    bool isNull() const { return type_ == Type::Null; }
    bool isObject() const { return type_ == Type::Object; }
    bool isArray() const { return type_ == Type::Array; }
    bool isNumber() const { return type_ == Type::Number; }
    bool isString() const { return type_ == Type::String; }

    // Typed access; throws InputError naming `what` when the type is wrong.
    bool asBool(const std::string& what = "JSON value") const;
    double asNumber(const std::string& what = "JSON value") const;
    const std::string& asString(const std::string& what = "JSON value") const;
    const Array& asArray(const std::string& what = "JSON value") const;
    const Object& asObject(const std::string& what = "JSON value") const;

    // Object member access. operator[] creates members (turning null into an object);
    // at() throws InputError when missing; get() returns null when missing.
    Json& operator[](const std::string& key);
    const Json& at(const std::string& key) const;
    // As at(), naming the member by its path ("onera.lift") in the error.
    const Json& at(const std::string& key, const std::string& path) const;
    const Json& get(const std::string& key) const;
    bool contains(const std::string& key) const;
    void push(Json v);  // appends to an array (turning null into an array)

    // An array of numbers, and back (InputError naming `what` unless every item is a number).
    static Json numbers(const std::vector<double>& v);
    std::vector<double> asNumbers(const std::string& what = "JSON value") const;

    // Compact canonical text when indent < 0, otherwise pretty-printed with `indent` spaces.
    std::string dump(int indent = -1) const;
    // Parses the whole text; throws InputError naming the offset and the reason.
    static Json parse(const std::string& text);
    // As parse(), naming the source (a file name) in the error.
    static Json parse(const std::string& text, const std::string& source);

    bool operator==(const Json& o) const;
    bool operator!=(const Json& o) const { return !(*this == o); }

private:
    void dumpTo(std::string& out, int indent, int depth) const;
    Type type_ = Type::Null;
    bool bool_ = false;
    double number_ = 0;
    std::string string_;
    Array array_;
    Object object_;
};

}  // namespace flutter
