#include "core/laminate/Layup.h"

#include <gtest/gtest.h>

using namespace flutter::laminate;
using V = std::vector<double>;

TEST(Layup, LabNotations) {
    EXPECT_EQ(parseLayup("[0_2/90]s").angles, (V{0, 0, 90, 90, 0, 0}));
    EXPECT_EQ(parseLayup("[+15_2/0]s").angles, (V{15, 15, 0, 0, 15, 15}));
    EXPECT_EQ(parseLayup("[-15_2/0]s").angles, (V{-15, -15, 0, 0, -15, -15}));
    EXPECT_EQ(parseLayup("[±45]s").angles, (V{45, -45, -45, 45}));
    EXPECT_EQ(parseLayup("[+-45]s").angles, (V{45, -45, -45, 45}));
    EXPECT_EQ(parseLayup("[0/90]2s").angles, (V{0, 90, 0, 90, 90, 0, 90, 0}));
    EXPECT_EQ(parseLayup("[45/-45/0]T").angles, (V{45, -45, 0}));
    EXPECT_EQ(parseLayup("[45/-45/0]").angles, (V{45, -45, 0}));
    EXPECT_EQ(parseLayup("  [ 0 _ 2 / 90 ] s ").angles, (V{0, 0, 90, 90, 0, 0}));
    EXPECT_EQ(parseLayup("[0₂/90]s").angles, (V{0, 0, 90, 90, 0, 0}));
    EXPECT_EQ(parseLayup("[90/0_2]S").angles, (V{90, 0, 0, 0, 0, 90}));
    EXPECT_EQ(parseLayup("[-90/22.5]T").angles, (V{-90, 22.5}));
    EXPECT_TRUE(parseLayup("[0_2/90]s").isSymmetric());
    EXPECT_FALSE(parseLayup("[0/90]T").isSymmetric());
}

static int errorColumn(const std::string& s) {
    try {
        parseLayup(s);
    } catch (const LayupParseError& e) {
        EXPECT_NE(std::string(e.what()).find("layup"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(s.empty() ? "(empty)" : s), std::string::npos)
            << e.what();
        return e.column();
    }
    ADD_FAILURE() << "no error for '" << s << "'";
    return -1;
}

TEST(Layup, ErrorsNameTheColumn) {
    EXPECT_EQ(errorColumn(""), 1);
    EXPECT_EQ(errorColumn("0/90"), 1);      // no '['
    EXPECT_EQ(errorColumn("[0/90"), 6);     // missing ']'
    EXPECT_EQ(errorColumn("[0/x]s"), 4);    // unknown token
    EXPECT_EQ(errorColumn("[0//90]s"), 4);  // empty group
    EXPECT_EQ(errorColumn("[]"), 2);        // empty stack
    EXPECT_EQ(errorColumn("[0/95]s"), 4);   // angle outside ±90
    EXPECT_EQ(errorColumn("[0/-91]s"), 5);
    EXPECT_EQ(errorColumn("[0_0/90]s"), 4);  // zero count
    EXPECT_EQ(errorColumn("[0/90]sx"), 8);   // trailing junk
    EXPECT_EQ(errorColumn("[±45/x]s"), 6);   // columns count '±' as one character
    EXPECT_EQ(errorColumn("[0/90]q"), 7);
    EXPECT_EQ(errorColumn("[0.1.2]"), 2);  // malformed number
    EXPECT_THROW(parseLayup("[0/90"), flutter::InputError);
}
