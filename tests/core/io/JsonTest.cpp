#include "core/io/Json.h"
#include "core/common/Error.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

using flutter::InputError;
using flutter::Json;

TEST(Json, RoundTripsNestedValuesExactly) {
    Json j;
    j["name"] = "quote \" comma , newline \n tab \t <script>alert(1)</script> µ 翼 \x01";
    j["pi"] = 3.141592653589793;
    j["tiny"] = 1e-300;
    j["third"] = 1.0 / 3.0;
    j["int"] = 42;
    j["neg"] = -7;
    j["flag"] = true;
    j["none"] = nullptr;
    j["list"] = Json::Array{1, "two", Json::Array{}, Json::Object{}};
    for (int indent : {-1, 2}) {
        const Json back = Json::parse(j.dump(indent));
        EXPECT_EQ(back, j) << j.dump(indent);
        EXPECT_EQ(back.at("third").asNumber(), 1.0 / 3.0);  // 17 digits: exact
        EXPECT_EQ(back.at("name").asString(), j.at("name").asString());
    }
    // Canonical: keys sorted, so the same value always dumps the same text.
    EXPECT_EQ(Json::parse(R"({"b":1,"a":2})").dump(), R"({"a":2,"b":1})");
}

TEST(Json, DecodesEscapesAndSurrogatePairs) {
    EXPECT_EQ(Json::parse(R"("\u00b5\ud83d\ude00\/")").asString(), "\xC2\xB5\xF0\x9F\x98\x80/");
}

TEST(Json, RefusesMalformedTextNamingTheOffset) {
    for (const char* bad : {"", "{", "[1,]", "{\"a\" 1}", "\"abc", "tru", "1 2", "{\"a\":1,}",
                            "\"\\ud800\"", "nan", "-", "[1e999]", "\"\x01\""}) {
        try {
            Json::parse(bad);
            ADD_FAILURE() << "accepted: " << bad;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("offset"), std::string::npos) << e.what();
        }
    }
    std::string deep(1000, '[');
    EXPECT_THROW(Json::parse(deep), InputError);
}

TEST(Json, RefusesNonFiniteNumbersAndWrongTypes) {
    EXPECT_THROW(Json(std::numeric_limits<double>::infinity()), InputError);
    EXPECT_THROW(Json(std::nan("")), InputError);
    EXPECT_THROW(Json("x").asNumber("field"), InputError);
    EXPECT_THROW(Json(1).at("k"), InputError);
    EXPECT_TRUE(Json(Json::Object{}).get("missing").isNull());
}

namespace {
// The message of the InputError that parsing `text` throws ("" when it parses).
std::string parseError(const std::string& text) {
    try {
        Json::parse(text);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

// RFC 8259's number grammar (section 6): no leading zeros, a digit on both sides of the point,
// no '+' sign, no hex. The old hand-written reader accepted `01`, `-.5` and `1.`.
TEST(Json, RefusesNumbersOutsideTheRfcGrammar) {
    for (const char* bad : {"01", "-.5", "1.", "+1", ".5", "0x5F0", "1e", "1e+", "-", "--1",
                            "[1.,2]", "{\"a\":01}", "Infinity", "NaN"}) {
        const std::string m = parseError(bad);
        EXPECT_NE(m.find("JSON text at offset"), std::string::npos) << bad << ": " << m;
    }
    EXPECT_EQ(parseError("-.5"), "JSON text at offset 2 (line 1, column 3) = -.: syntax error "
                                 "while parsing value - invalid number; expected digit after "
                                 "'-'; last read: '-.'");
    EXPECT_EQ(parseError("[1.]"), "JSON text at offset 4 (line 1, column 5) = 1.]: syntax error "
                                  "while parsing value - invalid number; expected digit after "
                                  "'.'; last read: '1.]'");
    EXPECT_EQ(parseError("01"), "JSON text at offset 2 (line 1, column 3) = 1: syntax error while "
                                "parsing value - unexpected number literal; expected end of "
                                "input");
}

// The writer's bytes are printf("%.17g") in the C locale (an independent implementation, the
// one stored calibration points were written with), and the reader returns the same doubles.
TEST(Json, ReadsAndWritesTheStoredSeventeenDigitText) {
    const std::vector<double> v = {0.1,   0.28,   1.0 / 3.0, -1.5e-7, 2.2250738585072014e-308,
                                   1e300, 305.5,  42,        -0.0,    123456789012345678.0,
                                   1e15,  9.8e-5, 0.1 + 0.2};
    std::string expected = "[";
    for (size_t i = 0; i < v.size(); ++i) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.17g", v[i]);
        expected += (i ? "," : "") + std::string(buf);
    }
    expected += "]";
    EXPECT_EQ(Json::numbers(v).dump(), expected);
    const std::vector<double> back = Json::parse(expected).asNumbers();
    ASSERT_EQ(back.size(), v.size());
    for (size_t i = 0; i < v.size(); ++i) EXPECT_EQ(back[i], v[i]) << expected;
    // "-0" (what %.17g writes for -0.0) reads as the equal value 0: the library lexes it as an
    // integer. The sign of a zero changes no result, and stored text is never rewritten.
    EXPECT_EQ(Json::parse("-0").asNumber(), 0.0);
    // Integers beyond 2^63 are read as the nearest double, as strtod would.
    EXPECT_EQ(Json::parse("[18446744073709551616]").asNumbers()[0], 18446744073709551616.0);
    EXPECT_EQ(Json::parse("[-9223372036854775808]").asNumbers()[0], -9223372036854775808.0);
}

TEST(Json, RefusesDuplicateMembersAndInvalidUtf8AndSkipsAByteOrderMark) {
    EXPECT_EQ(parseError(R"({"a":1,"b":{"c":2,"c":3}})"),
              "JSON object member = c: appears twice in one object");
    EXPECT_NE(parseError("\"\xC3\x28\"").find("ill-formed UTF-8"), std::string::npos);
    EXPECT_EQ(Json::parse("\xEF\xBB\xBF{\"a\":1}").at("a").asNumber(), 1.0);
    EXPECT_EQ(parseError("{\"a\":1}\n  x"),
              "JSON text at offset 11 (line 2, column 4) = 1}<U+000A>  x: syntax error while "
              "parsing value - invalid literal; last read: '1}<U+000A>  x'; expected end of input");
}
