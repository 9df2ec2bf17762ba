// The text formats of core/io read and write numbers the same under a comma-decimal process
// locale (as Qt's QCoreApplication sets it from LC_ALL) as under "C": the expected text is
// what printf writes in the "C" locale, an independent implementation of the same rule.
#include "core/common/Error.h"
#include "core/io/CommaLocale.h"
#include "core/io/Csv.h"
#include "core/io/Json.h"
#include "core/io/NumberText.h"
#include "core/laminate/Layup.h"

#include <gtest/gtest.h>

#include <clocale>
#include <cstdio>
#include <string>

using namespace flutter;

using testlocale::CommaLocale;
using testlocale::printfC;

TEST(LocaleIndependence, JsonWritesAndReadsWithADecimalPoint) {
    CommaLocale loc;
    if (!loc.active) GTEST_SKIP() << "de_DE.UTF-8 not installed (scripts/install-deps makes it)";
    const Json j = Json::numbers({0.28, -1.5e-7, 305.5, 42});
    EXPECT_EQ(j.dump(), "[" + printfC(0.28) + "," + printfC(-1.5e-7) + ",305.5,42]");
    const Json back = Json::parse(j.dump());
    EXPECT_EQ(back.dump(), j.dump());
}

TEST(LocaleIndependence, CsvNumbersUseThePointAndRefuseTheComma) {
    CommaLocale loc;
    if (!loc.active) GTEST_SKIP() << "de_DE.UTF-8 not installed (scripts/install-deps makes it)";
    EXPECT_EQ(csv::toDouble("305.5", "chord_mm"), 305.5);
    EXPECT_EQ(csv::toDouble("+15", "root_angle_deg"), 15.0);
    try {
        csv::toDouble("305,5", "chord_mm");
        FAIL() << "a decimal comma was read";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("chord_mm"), std::string::npos) << m;
        EXPECT_NE(m.find("305,5"), std::string::npos) << m;
        EXPECT_NE(m.find("decimal comma"), std::string::npos) << m;
    }
    // A quoted "305,5" in a CSV row is one field, and still not a number.
    const auto t = csv::parse("chord_mm\n\"305,5\"\n");
    ASSERT_EQ(t.rows.size(), 1u);
    EXPECT_THROW(csv::toDouble(t.rows[0][0], "chord_mm"), InputError);
}

TEST(LocaleIndependence, CsvRefusesHexAndNonFinite) {
    EXPECT_THROW(csv::toDouble("0x5F0", "plies"), InputError);
    EXPECT_THROW(csv::toDouble("inf", "chord_mm"), InputError);
    EXPECT_THROW(csv::toDouble("1e999", "chord_mm"), InputError);
    EXPECT_EQ(csv::toDouble(" 2.5 ", "chord_mm"), 2.5);  // blanks around a cell are trimmed
}

TEST(LocaleIndependence, LayupAnglesWithAFractionParse) {
    CommaLocale loc;
    if (!loc.active) GTEST_SKIP() << "de_DE.UTF-8 not installed (scripts/install-deps makes it)";
    const auto l = laminate::parseLayup("[22.5/0]s");
    ASSERT_EQ(l.plies(), 4);
    EXPECT_EQ(l.angles[0], 22.5);
}

// Fixed decimals (messages, report cells, the GUI's snapshot) as printf("%.*f") writes them in
// the C locale, never "2,00" under de_DE.
TEST(LocaleIndependence, FixedDecimalsUseThePoint) {
    CommaLocale loc;
    if (!loc.active) GTEST_SKIP() << "de_DE.UTF-8 not installed (scripts/install-deps makes it)";
    char comma[32];
    std::snprintf(comma, sizeof comma, "%.2f", 2.0);
    EXPECT_STREQ(comma, "2,00");  // the locale is active: printf would write this
    EXPECT_EQ(numtext::fixed(2.0, 2), "2.00");
    EXPECT_EQ(numtext::fixed(-0.000745698, 3), "-0.001");
    EXPECT_EQ(numtext::fixed(31.4046, 1), "31.4");
    EXPECT_EQ(numtext::fixed(1e21, 0), "1000000000000000000000");
}
