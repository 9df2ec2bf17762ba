// The --source and --map words of `flutterlab acquire`.
#include "daq/SourceSpec.h"
#include "core/common/Error.h"
#include "daq/SigrokDevices.h"

#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::daq;

TEST(SourceSpec, TheFourKindsOfSource) {
    EXPECT_EQ(parseSourceSpec("demo").kind, SourceKind::Sigrok);
    EXPECT_EQ(parseSourceSpec("demo").device, "demo");
    const auto r = parseSourceSpec("sigrok:rigol-ds:conn=tcp-raw/192.0.2.7/5555");
    EXPECT_EQ(r.kind, SourceKind::Sigrok);
    EXPECT_EQ(r.device, "rigol-ds:conn=tcp-raw/192.0.2.7/5555");
    EXPECT_EQ(r.text(), "sigrok:rigol-ds:conn=tcp-raw/192.0.2.7/5555");
    EXPECT_EQ(parseSourceSpec("simulated").kind, SourceKind::Simulated);
    const auto f = parseSourceSpec("file:/tmp/run 7.csv");
    EXPECT_EQ(f.kind, SourceKind::File);
    EXPECT_EQ(f.path, "/tmp/run 7.csv");
    EXPECT_EQ(f.text(), "file:/tmp/run 7.csv");
    for (const char* bad : {"", "sigrok:", "sigrok::conn=x", "file:", "scope", "Demo"}) {
        try {
            parseSourceSpec(bad);
            ADD_FAILURE() << bad;
        } catch (const InputError& e) {
            EXPECT_EQ(e.field(), "source");
            EXPECT_EQ(e.value(), bad);
        }
    }
}

TEST(SourceSpec, ChannelMap) {
    const auto m = parseChannelMap("bending=A0,torsion=A1");
    ASSERT_EQ(m.size(), 2u);
    EXPECT_EQ(m[1].name, "torsion");
    EXPECT_EQ(m[1].deviceChannel, "A1");
    EXPECT_EQ(channelMapText(m), "bending=A0,torsion=A1");
    EXPECT_EQ(parseChannelMap("bending=CH2").size(), 1u);
    for (const char* bad :
         {"", "bending", "bending=", "=A0", "bending=A0,", "b=A0,b=A1", "b=A0,t=A0"}) {
        try {
            parseChannelMap(bad);
            ADD_FAILURE() << bad;
        } catch (const InputError& e) {
            EXPECT_EQ(e.field(), "channel map") << bad;
        }
    }
}

TEST(SourceSpec, DefaultMapIsTheFirstTwoAnalogChannels) {
    const auto d = scanSigrok("demo");
    ASSERT_EQ(d.size(), 1u);
    const auto m = defaultChannelMap(d[0]);
    EXPECT_EQ(channelMapText(m), "bending=A0,torsion=A1");
    EXPECT_THROW(defaultChannelMap(scanSigrok("demo:analog_channels=1")[0]), InputError);
}
