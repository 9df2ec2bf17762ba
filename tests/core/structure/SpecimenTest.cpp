// The lab's description of a specimen: its rules and the resources/specimens.csv format.
#include "core/structure/Specimen.h"

#include "core/common/Error.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::structure;

namespace {
const char* kHeader =
    "id,layup,kind,free_length_m,chord_m,plies,fairing,fairing_start_fraction,notes\n";

// Expects an InputError whose field, value and rule contain the given words.
template <class F>
void expectRefused(F f, const std::string& field, const std::string& value,
                   const std::string& rule) {
    try {
        f();
        ADD_FAILURE() << "accepted; expected " << field << " / " << rule;
    } catch (const InputError& e) {
        EXPECT_NE(e.field().find(field), std::string::npos) << e.what();
        EXPECT_NE(e.value().find(value), std::string::npos) << e.what();
        EXPECT_NE(e.rule().find(rule), std::string::npos) << e.what();
    }
}
}  // namespace

TEST(Specimen, ValidationNamesFieldAndValue) {
    Specimen s = bundledSpecimen("P-0290");
    s.chord = -0.076;
    try {
        s.validate();
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("chord"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("-0.076"), std::string::npos);
    }
}

TEST(Specimen, EveryRuleNamesTheSpecimenFieldValueAndRule) {
    const Specimen good = bundledSpecimen("W-0290");
    EXPECT_NO_THROW(good.validate());
    Specimen s = good;
    s.code = "";
    expectRefused([&] { s.validate(); }, "specimen code", "", "empty");
    s = good;
    s.freeLength = 0;
    expectRefused([&] { s.validate(); }, "specimen W-0290 free length", "0", "positive");
    s = good;
    s.plies = -6;
    expectRefused([&] { s.validate(); }, "plies", "-6", "negative");
    s = good;
    s.measuredMass = -0.01;
    expectRefused([&] { s.validate(); }, "measured mass", "-0.01", "positive");
    s = good;
    s.cubicTorsionStiffness = std::nan("");
    expectRefused([&] { s.validate(); }, "K22^C", "nan", "finite");
    s = good;
    s.fairing = "NACA2412";  // cambered: not a symmetric 00tt section
    expectRefused([&] { s.validate(); }, "fairing", "NACA2412", "NACA 00tt");
    s = good;
    s.fairingStart = 1.0;
    expectRefused([&] { s.validate(); }, "fairing start", "1", "[0, 1)");
    s = good;
    s.thicknessRatio = 0.5;
    expectRefused([&] { s.validate(); }, "thickness ratio", "0.5", "(0, 0.5)");
    // a plate's fairing fields are not checked: it has none
    s = bundledSpecimen("P-0290");
    s.thicknessRatio = 0;
    EXPECT_NO_THROW(s.validate());
    EXPECT_EQ(specimenKindFromString(toString(SpecimenKind::Wing)), SpecimenKind::Wing);
    EXPECT_EQ(specimenKindFromString(toString(SpecimenKind::Plate)), SpecimenKind::Plate);
    expectRefused([] { specimenKindFromString("Wing"); }, "kind", "Wing", "'plate' or 'wing'");
}

// The CSV format: NACA00tt gives t/c = tt/100, an empty fairing is none, an empty start keeps
// the default 1/6, and every bad row names its line.
TEST(Specimen, CsvRowsParseAndBadRowsNameTheirLine) {
    const auto s = specimensFromCsv(std::string(kHeader) +
                                    "W-A,[0]T,wing,0.3,0.08,1,NACA0015,,\n"
                                    "P-B,[0/90]s,plate,0.25,0.05,4,,,\"thin, short\"\n");
    ASSERT_EQ(s.size(), 2u);
    EXPECT_EQ(s[0].kind, SpecimenKind::Wing);
    EXPECT_NEAR(s[0].thicknessRatio, 0.15, 1e-15);
    EXPECT_DOUBLE_EQ(s[0].fairingStart, 1.0 / 6.0);
    EXPECT_TRUE(s[0].hasFairing());
    EXPECT_FALSE(s[1].hasFairing());
    EXPECT_EQ(s[1].fairing, "none");
    EXPECT_EQ(s[1].plies, 4);
    EXPECT_EQ(s[1].notes, "thin, short");
    expectRefused([] { specimensFromCsv("id,layup,kind\nP,[0]T,plate\n"); }, "specimens CSV header",
                  "free_length_m", "missing");
    expectRefused(
        [] { specimensFromCsv(std::string(kHeader) + "P-C,[0]T,plate,0.3,0.08,1,none,\n"); },
        "line 2 fields", "8", "header's 9");
    expectRefused(
        [] { specimensFromCsv(std::string(kHeader) + "P-D,[0]T,plate,long,0.08,1,none,,\n"); },
        "line 2 free_length_m", "long", "");
    expectRefused(
        [] { specimensFromCsv(std::string(kHeader) + "P-E,[0]T,plate,-0.3,0.08,1,none,,\n"); },
        "specimen P-E free length", "-0.3", "positive");
    expectRefused([] { bundledSpecimen("X-0000"); }, "specimen", "X-0000", "not a bundled");
}
