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
