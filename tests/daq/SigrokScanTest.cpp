// Scanning through the real libsigrok: the demo driver's device and its channels, the driver
// list, the scan options, and the error paths (unknown driver, no device at an address).
#include "DemoDevice.h"
#include "core/common/Error.h"
#include "daq/SigrokDevices.h"
#include "daq/SigrokSource.h"

#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>

using namespace flutter;
using namespace flutter::daq;

namespace {

bool hasDriver(const std::string& name) {
    const auto d = sigrokDrivers();
    return std::any_of(d.begin(), d.end(), [&](const auto& x) { return x.name == name; });
}

// A loopback TCP port with nothing listening (bound, then closed).
int closedLoopbackPort() {
    const int s = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t len = sizeof a;
    ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len);
    ::close(s);
    return ntohs(a.sin_port);
}

}  // namespace

TEST(SigrokScan, DemoDeviceHasAnalogChannelsA0ToA4) {
    const auto devices = scanSigrok("demo");
    ASSERT_EQ(devices.size(), 1u);
    const SigrokDeviceInfo& d = devices[0];
    EXPECT_EQ(d.driver, "demo");
    EXPECT_EQ(d.analogChannels(), (std::vector<std::string>{"A0", "A1", "A2", "A3", "A4"}));
    // The eight logic channels are listed too, as logic.
    const auto logic = std::count_if(d.channels.begin(), d.channels.end(),
                                     [](const auto& c) { return !c.analog; });
    EXPECT_EQ(logic, 8);
    EXPECT_EQ(d.sampleRates, "1 Hz to 1 GHz in steps of 1 Hz");
    const Json j = d.toJson();
    EXPECT_EQ(j.dump().find("\"analog_channels\":[\"A0\",\"A1\",\"A2\",\"A3\",\"A4\"]") !=
                  std::string::npos,
              true)
        << j.dump();
}

TEST(SigrokScan, ScanOptionsReachTheDriver) {
    const auto devices = scanSigrok("demo:analog_channels=2:logic_channels=0");
    ASSERT_EQ(devices.size(), 1u);
    EXPECT_EQ(devices[0].analogChannels(), (std::vector<std::string>{"A0", "A1"}));
    EXPECT_EQ(devices[0].channels.size(), 2u);
}

TEST(SigrokScan, DriverListHasTheLabsInstruments) {
    for (const char* d : {"demo", "rigol-ds", "siglent-sds", "hantek-6xxx", "fx2lafw"})
        EXPECT_TRUE(hasDriver(d)) << d;
    EXPECT_EQ(sigrokVersion().rfind("libsigrok 0.", 0), 0u) << sigrokVersion();
}

TEST(SigrokScan, ScanAllFindsTheDemoDevice) {
    const auto all = scanAllSigrok();
    EXPECT_TRUE(std::any_of(all.begin(), all.end(), [](const auto& d) {
        return d.driver == "demo" && d.analogChannels().size() == 5;
    }));
}

TEST(SigrokScan, UnknownDriverIsAnInputErrorNamingIt) {
    try {
        scanSigrok("no-such-scope");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "sigrok driver");
        EXPECT_EQ(e.value(), "no-such-scope");
        EXPECT_NE(e.rule().find("no such driver"), std::string::npos) << e.what();
    }
    SigrokSourceOptions o;
    o.device = "nodriver";
    o.channels = {{"bending", "A0"}};
    EXPECT_THROW(SigrokSource{o}, InputError);
}

TEST(SigrokScan, BadScanOptionNamesTheOption) {
    try {
        scanSigrok("demo:colour=blue");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.value(), "colour");
    }
    EXPECT_THROW(scanSigrok("demo:analog_channels"), InputError);  // no '='
    EXPECT_THROW(scanSigrok("demo:analog_channels=two"), InputError);
}

TEST(SigrokScan, NoDeviceAtAnAddressIsASigrokErrorWithTheDriversWords) {
    // A Rigol scope on the LAN, at a loopback port where nothing listens.
    const std::string spec =
        "rigol-ds:conn=tcp-raw/127.0.0.1/" + std::to_string(closedLoopbackPort());
    EXPECT_TRUE(scanSigrok(spec).empty());
    try {
        SigrokSourceOptions o;
        o.device = spec;
        o.channels = {{"bending", "CH1"}};
        SigrokSource src(o);
        FAIL() << "no error";
    } catch (const SigrokError& e) {
        EXPECT_NE(e.action().find(spec), std::string::npos) << e.what();
        EXPECT_NE(e.driverWords().find("found none"), std::string::npos) << e.what();
        // The driver's own account of the failed connection.
        EXPECT_NE(e.driverWords().find("onnect"), std::string::npos) << e.what();
    }
}
