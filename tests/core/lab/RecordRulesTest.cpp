// The records' rules that every entry path shares (docs/database.md, "Validation"): the layup
// parses, the ply count is the layup's, codes and names are printable text of bounded length,
// notes are valid UTF-8 without NUL.
#include "core/common/Error.h"
#include "core/lab/FieldRules.h"
#include "core/lab/LabRecords.h"
#include "core/laminate/Material.h"
#include "core/structure/Specimen.h"

#include <gtest/gtest.h>
#include <limits>

using namespace flutter;
using flutter::InputError;

namespace {
template <class F> std::string refusal(F f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(accepted)";
}
structure::Specimen plate() {
    structure::Specimen s = structure::bundledSpecimen("P-0290");
    s.code = "P-TEST";
    return s;
}
// n copies of a string.
std::string times(const std::string& s, int n) {
    std::string out;
    for (int i = 0; i < n; ++i) out += s;
    return out;
}
}  // namespace

TEST(RecordRules, SpecimenLayupMustParseWithTheColumnOfTheFault) {
    // Each was stored silently before (the GUI editor saved the first two; `import specimens`
    // took the others), failing only later in `analyze modes`. The column is 1-based and counts
    // characters: '[0_2/90' ends at column 7, so the missing ']' is at column 8.
    const std::pair<const char*, const char*> cases[] = {
        {"[0_2/9O]s", "layup = [0_2/9O]s: column 7: unexpected character 'O'"},
        {"[0_2/90", "layup = [0_2/90: column 8: missing ']'"},
        {"[0/q]s", "layup = [0/q]s: column 4: unexpected character 'q'"},
        {"[]s", "layup = []s: column 2:"},
        {"[999]s", "layup = [999]s: column 2: ply angle 999 lies outside [-90, 90] degrees"},
        {"[0_0]s", "layup = [0_0]s: column 4: count must be a positive integer"},
        {"[90.5/0]s", "layup = [90.5/0]s: column 2: ply angle 90.5 lies outside"},
    };
    for (const auto& [layup, message] : cases) {
        auto s = plate();
        s.layup = layup;
        s.plies = 0;
        const std::string got = refusal([&] { s.validate(); });
        EXPECT_NE(got.find(std::string("specimen P-TEST ") + message), std::string::npos)
            << layup << " -> " << got;
    }
}

TEST(RecordRules, SpecimenPlyCountMustBeTheLayups) {
    auto s = plate();
    s.layup = "[0_2/90]s";  // 0 0 90 mirrored: 6 plies
    s.plies = 6;
    EXPECT_NO_THROW(s.validate());
    s.plies = 0;  // not stated: nothing to compare
    EXPECT_NO_THROW(s.validate());
    s.plies = 5;
    EXPECT_EQ(refusal([&] { s.validate(); }),
              "specimen P-TEST plies = 5: must equal the 6 plies of layup [0_2/90]s (or be 0, not "
              "stated)");
    s.layup = "[±45/0]2s";  // (45 -45 0) x2, mirrored: 12
    s.plies = 12;
    EXPECT_NO_THROW(s.validate());
}

TEST(RecordRules, SpecimenDimensionsArePositiveAndFinite) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (double v : {0.0, -0.3, nan, inf}) {
        auto s = plate();
        s.freeLength = v;
        EXPECT_NE(refusal([&] { s.validate(); }).find("specimen P-TEST free length"),
                  std::string::npos)
            << v;
        s = plate();
        s.chord = v;
        EXPECT_NE(refusal([&] { s.validate(); }).find("specimen P-TEST chord"), std::string::npos)
            << v;
        s = plate();
        s.measuredThickness = v;
        EXPECT_NE(refusal([&] { s.validate(); }).find("measured thickness"), std::string::npos);
    }
}

TEST(RecordRules, SpecimenCodeIsPrintableTextWithoutPathSeparators) {
    // Accepted: what a lab writes, and what export must keep apart as distinct files.
    for (const std::string code : {"A B", "A:B", "A_B", "W+1520", "翼-1", "\"O'Brien\" & <co>"}) {
        auto s = plate();
        s.code = code;
        EXPECT_NO_THROW(s.validate()) << code;
    }
    // 64 characters of three bytes each: the limit counts characters, not bytes.
    auto s = plate();
    s.code = times("翼", 64);
    EXPECT_NO_THROW(s.validate());
    s.code = times("翼", 65);
    EXPECT_NE(refusal([&] { s.validate(); }).find("must be at most 64 characters (has 65)"),
              std::string::npos);
    const std::pair<std::string, std::string> refused[] = {
        {"A/B", "specimen code = A/B: must not contain the path separators '/' or '\\' "
                "(character 2)"},
        {"A\\B", "must not contain the path separators"},
        {"", "specimen code = (empty): must not be empty"},
        {"A\tB", "specimen code = A\\x09B: must not contain control characters (character 2)"},
        {std::string("A\0B", 3), "specimen code = A\\x00B: must not contain control characters"},
        {"A\xC2\x85", "specimen code = A\\xC2\\x85: must not contain control characters"},
        {"A\xFF", "specimen code = A\\xFF: must be valid UTF-8 (byte 2 is not)"},
        {"\xC0\xAF", "must be valid UTF-8 (byte 1 is not)"},      // overlong '/'
        {"\xED\xA0\x80", "must be valid UTF-8 (byte 1 is not)"},  // a surrogate
        {" P-1", "specimen code =  P-1: must not begin or end with a space"},
    };
    for (const auto& [code, message] : refused) {
        s = plate();
        s.code = code;
        const std::string got = refusal([&] { s.validate(); });
        EXPECT_NE(got.find(message), std::string::npos) << got;
    }
}

TEST(RecordRules, NotesAreUtf8WithoutNulUpTo10000Characters) {
    auto s = plate();
    s.notes = times("µ", 10000);  // 10,000 characters, 20,000 bytes
    EXPECT_NO_THROW(s.validate());
    s.notes = "line 1\nline 2\ttabbed\r\n";
    EXPECT_NO_THROW(s.validate());
    s.notes = times("a", 10001);
    EXPECT_NE(refusal([&] { s.validate(); })
                  .find("specimen P-TEST notes = " + times("a", 80) +
                        "...: must be at most 10000 characters (has 10001)"),
              std::string::npos);
    s.notes = std::string("a\0b", 3);
    EXPECT_EQ(refusal([&] { s.validate(); }),
              "specimen P-TEST notes = a\\x00b: must not contain NUL characters (character 2)");
    s.notes = "caf\xE9";  // Latin-1, not UTF-8
    EXPECT_EQ(refusal([&] { s.validate(); }),
              "specimen P-TEST notes = caf\\xE9: must be valid UTF-8 (byte 4 is not)");
}

TEST(RecordRules, EveryRecordChecksItsText) {
    laminate::PlyMaterial m = laminate::MaterialLibrary::bundled().plies.at(0);
    EXPECT_NO_THROW(m.validate());  // "AS4/3501-6 ...": a name may hold '/', a code may not
    m.name = "AS4\n";
    EXPECT_NE(refusal([&] { m.validate(); }).find("material name = AS4\\x0A: must not contain"),
              std::string::npos);

    lab::StrainGauge g;
    g.specimenCode = "P-0290";
    g.serial = times("s", 65);
    EXPECT_NE(refusal([&] { g.validate(); }).find("serial"), std::string::npos);

    lab::TestSeries ts;
    ts.name = "V sweep";
    ts.specimenCode = "P-0290";
    EXPECT_NO_THROW(ts.validate());
    ts.notes = "\xC3";  // truncated two-byte sequence
    EXPECT_EQ(refusal([&] { ts.validate(); }),
              "series 'V sweep' notes = \\xC3: must be valid UTF-8 (byte 1 is not)");

    lab::WindTunnelRun r;
    r.sequence = 3;
    r.startedAt = "2026-03-01T10:00:00Z";
    r.velocity = 12;
    EXPECT_NO_THROW(r.validate());
    r.notes = std::string(1, '\0');
    EXPECT_EQ(refusal([&] { r.validate(); }),
              "run 3 notes = \\x00: must not contain NUL characters (character 1)");

    lab::StaticTest st;
    st.specimenCode = "P-0290";
    st.label = "bend\x01";
    EXPECT_NE(refusal([&] { st.validate(); }).find("label = bend\\x01"), std::string::npos);

    lab::VibrationTest vt;
    vt.specimenCode = "P-0290";
    vt.modes = {{times("1B", 40), 4.5, std::nullopt, {}}};
    EXPECT_NE(refusal([&] { vt.validate(); }).find("mode label"), std::string::npos);

    lab::TimeHistory h;
    h.runId = 1;
    h.channel = "bending";
    h.unit = "mV/V";
    h.sampleRate = 1000;
    EXPECT_NO_THROW(h.validate());
    h.unit = "mV\x7F";
    EXPECT_NE(refusal([&] { h.validate(); }).find("unit = mV\\x7F: must not contain control"),
              std::string::npos);
}
