// The field-level rules the records' validate() functions share.
#include "core/lab/FieldRules.h"

#include "LabTestSupport.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace flutter::lab;
using flutter::InputError;
using flutter::units::degToRad;

// An angle is finite and strictly inside ±90 deg (tan, the small-angle kinematics and a
// pointer's reading all break down at a right angle); the refusal quotes it in degrees.
TEST(FieldRules, AnglesLieStrictlyInsideARightAngle) {
    for (double deg : {0.0, 45.0, -89.999, 89.999})
        EXPECT_NO_THROW(requireAngle("twist", degToRad(deg)));
    for (double deg : {90.0, -90.0, 135.0}) {
        try {
            requireAngle("run 3 root angle", degToRad(deg));
            ADD_FAILURE() << deg << " deg accepted";
        } catch (const InputError& e) {
            EXPECT_EQ(e.field(), "run 3 root angle");
            EXPECT_EQ(e.value(), InputError::str(deg) + " deg");
            EXPECT_EQ(e.rule(), "|angle| must be below 90 deg");
        }
    }
    try {
        requireAngle("twist", std::nan(""));
        ADD_FAILURE() << "NaN accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "twist");
        EXPECT_EQ(e.rule(), "must be a finite number");
    }
}

// The optional forms check a value only when there is one.
TEST(FieldRules, OptionalValuesAreCheckedOnlyWhenPresent) {
    EXPECT_NO_THROW(requireFiniteOpt("deflection", std::nullopt));
    EXPECT_NO_THROW(requirePositiveOpt("air density", std::nullopt));
    EXPECT_NO_THROW(requireFiniteOpt("deflection", -0.02));
    EXPECT_NO_THROW(requirePositiveOpt("air density", 1.2));
    EXPECT_THROW(requireFiniteOpt("deflection", INFINITY), InputError);
    try {
        requirePositiveOpt("air density", -1.2);
        ADD_FAILURE() << "negative density accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "air density");
        EXPECT_EQ(e.value(), "-1.2");
        EXPECT_EQ(e.rule(), "must be positive");
    }
}

TEST(FieldRules, NamesAndTimes) {
    EXPECT_NO_THROW(requireNonEmpty("label", "b1"));
    try {
        requireNonEmpty("series name", "");
        ADD_FAILURE() << "empty name accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "series name");
        EXPECT_EQ(e.value(), "");
        EXPECT_EQ(std::string(e.what()), "series name = (empty): must not be empty");
    }
    EXPECT_NO_THROW(requireTimeOrEmpty("date", ""));
    EXPECT_NO_THROW(requireTimeOrEmpty("date", "2026-03-01T10:00:00Z"));
    flutter::labtest::expectRefused([] { requireTimeOrEmpty("calibration due", "soon"); },
                                    "calibration due", "ISO 8601");
}
