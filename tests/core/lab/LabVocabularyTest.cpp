// The words of the lab's records and their ISO time stamps.
#include "core/lab/LabVocabulary.h"

#include "LabTestSupport.h"

#include <cmath>
#include <cstdlib>
#include <ctime>
#include <gtest/gtest.h>

using namespace flutter::lab;
using flutter::InputError;
using flutter::labtest::expectRefused;

TEST(LabVocabulary, IsoTimesParseToEpochSeconds) {
    // 2000-03-01 is 11017 days after 1970-01-01 (30 years incl. 7 leap days + Jan + Feb 2000 leap).
    EXPECT_DOUBLE_EQ(isoTimeToSeconds("2000-03-01", "t"), 11017 * 86400.0);
    EXPECT_DOUBLE_EQ(isoTimeToSeconds("1970-01-01T00:00:01.25Z", "t"), 1.25);
    for (const char* bad :
         {"2026-13-01", "2026-1-01", "yesterday", "2026-01-01T25:00:00", "2026-01-01T10:00:00+02"})
        EXPECT_THROW(isoTimeToSeconds(bad, "t"), InputError) << bad;
    EXPECT_NO_THROW(isoTimeToSeconds(nowIso(), "now"));
}

// Days the calendar does not have are refused, naming the month's length; leap days by the
// Gregorian rule (2000 and 2024 are leap years, 1900 and 2026 are not), against timegm's
// normalisation: a day timegm moves into the next month is not a day of the month asked for.
TEST(LabVocabulary, IsoTimesOutsideTheCalendarAreRefused) {
    const std::pair<const char*, bool> cases[] = {
        {"2026-02-29", false}, {"2026-02-30", false}, {"2024-02-29", true},
        {"2000-02-29", true},  {"1900-02-29", false}, {"2026-04-31", false},
        {"2026-04-30", true},  {"2026-12-31", true},  {"2026-06-31", false}};
    for (const auto& [iso, valid] : cases) {
        std::tm tm{};
        tm.tm_year = std::atoi(iso) - 1900;
        tm.tm_mon = std::atoi(iso + 5) - 1;
        tm.tm_mday = std::atoi(iso + 8);
        const std::time_t t = timegm(&tm);
        EXPECT_EQ(tm.tm_mday == std::atoi(iso + 8), valid) << iso << " (timegm's calendar)";
        if (valid) {
            EXPECT_EQ(isoTimeToSeconds(iso, "t"), static_cast<double>(t)) << iso;
        } else {
            try {
                isoTimeToSeconds(std::string(iso) + "T10:00:00Z", "run 3 started at");
                ADD_FAILURE() << iso << " accepted";
            } catch (const InputError& e) {
                EXPECT_NE(std::string(e.what()).find("is not a day of the calendar"),
                          std::string::npos)
                    << e.what();
            }
        }
    }
}

// Against the C library's own calendar (timegm, an independent implementation): centuries
// that are and are not leap years, the leap day, the end of a year, before 1970.
TEST(LabVocabulary, IsoTimesAgreeWithTheCLibraryCalendar) {
    struct Case {
        const char* iso;
        int y, mo, d, h, mi, s;
    };
    const Case cases[] = {{"1969-12-31T23:59:59Z", 1969, 12, 31, 23, 59, 59},
                          {"1900-03-01", 1900, 3, 1, 0, 0, 0},
                          {"2000-02-29T12:00:00", 2000, 2, 29, 12, 0, 0},
                          {"2024-12-31 23:59:59Z", 2024, 12, 31, 23, 59, 59},
                          {"2100-03-01T00:00:00Z", 2100, 3, 1, 0, 0, 0},
                          {"2026-03-01T10:01:30Z", 2026, 3, 1, 10, 1, 30}};
    for (const auto& c : cases) {
        std::tm tm{};
        tm.tm_year = c.y - 1900;
        tm.tm_mon = c.mo - 1;
        tm.tm_mday = c.d;
        tm.tm_hour = c.h;
        tm.tm_min = c.mi;
        tm.tm_sec = c.s;
        EXPECT_EQ(isoTimeToSeconds(c.iso, "t"), static_cast<double>(timegm(&tm))) << c.iso;
    }
    // fractional seconds add their decimal value; "now" is the system clock's time
    EXPECT_NEAR(isoTimeToSeconds("2026-03-01T10:01:30.125Z", "t") -
                    isoTimeToSeconds("2026-03-01T10:01:30Z", "t"),
                0.125, 1e-6);
    EXPECT_NEAR(isoTimeToSeconds(nowIso(), "now"), static_cast<double>(std::time(nullptr)), 2.0);
    // the error names the field given and states the format
    try {
        isoTimeToSeconds("2026-03-01T10:01", "run 4 started at");
        ADD_FAILURE() << "accepted a time without seconds";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "run 4 started at");
        EXPECT_EQ(e.value(), "2026-03-01T10:01");
        EXPECT_NE(e.rule().find("ISO 8601"), std::string::npos);
    }
}

// Every word parses back to its value; an unknown word (the parsers are case-sensitive: the
// database stores these exact words) is refused naming the field and listing the choices.
TEST(LabVocabulary, EveryWordRoundTripsAndUnknownWordsListTheChoices) {
    for (auto v : {GaugeChannel::Bending, GaugeChannel::Torsion})
        EXPECT_EQ(gaugeChannelFromString(toString(v)), v);
    for (auto v : {BridgeType::Quarter, BridgeType::Half, BridgeType::Full})
        EXPECT_EQ(bridgeTypeFromString(toString(v)), v);
    for (auto v : {OutputUnit::MilliVoltPerVolt, OutputUnit::Volt})
        EXPECT_EQ(outputUnitFromString(toString(v)), v);
    for (auto v : {VibrationMethod::Sweep, VibrationMethod::Pluck})
        EXPECT_EQ(vibrationMethodFromString(toString(v)), v);
    for (auto v :
         {SeriesKind::ConstantVelocity, SeriesKind::ConstantRootAngle, SeriesKind::AirfoilFrames})
        EXPECT_EQ(seriesKindFromString(toString(v)), v);
    for (auto v : {RunStatus::Running, RunStatus::Complete, RunStatus::Aborted})
        EXPECT_EQ(runStatusFromString(toString(v)), v);
    for (auto v : {StaticLoadKind::Force, StaticLoadKind::Couple})
        EXPECT_EQ(staticLoadKindFromString(toString(v)), v);
    EXPECT_EQ(toString(OutputUnit::MilliVoltPerVolt), "mV/V");
    try {
        outputUnitFromString("mv/v", "static test 'b1' output unit");
        ADD_FAILURE() << "accepted mv/v";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "static test 'b1' output unit");
        EXPECT_EQ(e.value(), "mv/v");
        EXPECT_EQ(e.rule(), "must be one of mV/V, V");
    }
    expectRefused([] { gaugeChannelFromString("lift"); }, "channel", "bending, torsion");
    expectRefused([] { runStatusFromString(""); }, "status", "running, complete, aborted");
    expectRefused([] { staticLoadKindFromString("moment"); }, "load kind", "force, couple");
}

// Adding a duration to a time stamp: back through isoTimeToSeconds to the millisecond, across a
// day, a month and a leap day, and refusals of a negative offset or a malformed stamp.
TEST(LabVocabulary, IsoPlusSecondsRoundTripsThroughTheParser) {
    EXPECT_EQ(isoPlusSeconds("2026-01-01T10:00:00Z", 20.0), "2026-01-01T10:00:20Z");
    EXPECT_EQ(isoPlusSeconds("2026-01-01T10:00:00Z", 0.6), "2026-01-01T10:00:00.600Z");
    EXPECT_EQ(isoPlusSeconds("2024-02-28T23:59:59.5Z", 1.0), "2024-02-29T00:00:00.500Z");
    EXPECT_EQ(isoPlusSeconds("2026-12-31T23:59:59Z", 1.0), "2027-01-01T00:00:00Z");
    for (double d : {0.0, 0.001, 59.999, 3600.25, 86400.0 * 40 + 0.5}) {
        const std::string start = "2026-02-27T22:15:30.125Z";
        EXPECT_NEAR(isoTimeToSeconds(isoPlusSeconds(start, d), "t") - isoTimeToSeconds(start, "t"),
                    d, 5e-4)
            << d;
    }
    EXPECT_THROW(isoPlusSeconds("2026-01-01T10:00:00Z", -1.0), InputError);
    EXPECT_THROW(isoPlusSeconds("2026-02-30T10:00:00Z", 1.0), InputError);
}
