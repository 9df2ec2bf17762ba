// flutterlab acquire (docs/cli.md, "acquire"): the real executable against libsigrok's demo
// device. The expected values are the demo driver's documented patterns (libsigrok 0.5.2
// src/hardware/demo/protocol.c, restated in tests/daq/DemoDevice.h): A0 a square wave of 10
// samples per period (-10 V x 5, +10 V x 5), A1 a sine of 20 samples per period, amplitude
// 10 V, offset 0, float32 values; the demo generates in real time on a 100 ms timer, at most
// 1020 samples per packet.
#include "CliRunner.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <thread>

using clitest::jsonObject;
using clitest::runCli;
using clitest::TempDb;

namespace {

constexpr double kAmplitudeV = 10.0;  // the demo's default amplitude
constexpr int kSinePeriod = 20, kSquarePeriod = 10;
constexpr double kMaxPacketFrames = 1020;
// float32 samples of values up to 10 V: half an ulp is at most 2^-24 * 16 V ~ 1e-6 V, so the
// sine fit's amplitude of an exact float32 sine is within a few ulps (the daq tests' bound).
constexpr double kAmplitudeTolV = 1e-5;

bool haveDaq() {
    const auto v = jsonObject(runCli({"--version", "--json"}).out);
    return v["acquisition"].toBool();
}

#define REQUIRE_DAQ()                                                                              \
    if (!haveDaq()) GTEST_SKIP() << "built without libsigrok: no acquire"

// A database with W-0290 calibrated (a copy of the test tree's demo database, whose simulated
// campaign stores a calibration of W-0290).
void demoCopy(const TempDb& d) {
    std::filesystem::copy_file(FLUTTERLAB_TEST_DEMO_DB, d.path,
                               std::filesystem::copy_options::overwrite_existing);
}

// P-0290 has no calibration in the demo database: the record is reduced in output units
// only (W-0290's calibration would turn the demo's 10 V into a twist beyond 90 deg).
std::vector<std::string> demoArgs(const TempDb& d, const std::string& rate,
                                  const std::string& duration) {
    return {"acquire",       "--source",   "demo",       "--map",  "bending=A0,torsion=A1",
            "--sample-rate", rate,         "--duration", duration, "--db",
            d.path,          "--specimen", "P-0290",     "--json"};
}

QJsonObject channel(const QJsonObject& run, const QString& name) {
    for (const auto& c : run["channels"].toArray())
        if (c.toObject()["name"].toString() == name) return c.toObject();
    ADD_FAILURE() << "no channel " << name.toStdString();
    return {};
}

QJsonObject checkJson(const TempDb& d) {
    const auto r = runCli({"db", "check", "--db", d.path, "--json"});
    return jsonObject(r.out);
}

// The runs of `db export` (runs.csv) whose row holds `words` (e.g. the status and abort
// reason "aborted,interrupted").
int exportedRunsWith(const TempDb& d, const std::string& words) {
    const std::string dir = d.path + ".export";
    std::filesystem::remove_all(dir);
    const auto r = runCli({"db", "export", "--db", d.path, "--out", dir});
    EXPECT_EQ(r.code, 0) << r.err;
    std::ifstream f(dir + "/runs.csv");
    std::string line;
    int n = 0;
    while (std::getline(f, line)) n += line.find(words) != std::string::npos;
    std::filesystem::remove_all(dir);
    return n;
}

// Starts the executable with `args` in the background; returns its pid.
pid_t spawn(const std::vector<std::string>& args, const std::string& out) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        std::vector<char*> argv;
        std::string bin = FLUTTERLAB_BINARY;
        argv.push_back(bin.data());
        std::vector<std::string> copy = args;
        for (auto& a : copy) argv.push_back(a.data());
        argv.push_back(nullptr);
        FILE* o = std::freopen(out.c_str(), "w", stdout);
        (void)o;
        ::setenv("QT_QPA_PLATFORM", "offscreen", 1);
        ::execv(bin.c_str(), argv.data());
        ::_exit(127);
    }
    return pid;
}

int waitExit(pid_t pid, bool* signalled = nullptr) {
    int st = 0;
    ::waitpid(pid, &st, 0);
    if (signalled) *signalled = WIFSIGNALED(st);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

int chunksIn(const TempDb& d) {
    return checkJson(d)["tables"].toObject()["time_history_chunks"].toInt();
}

// Waits (up to 20 s) until the database holds at least `n` chunks more than `before` (the
// demo database's simulated runs have theirs).
bool waitForChunks(const TempDb& d, int before, int n) {
    for (int i = 0; i < 200; ++i) {
        if (chunksIn(d) >= before + n) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return false;
}

}  // namespace

TEST(AcquireCli, ScanListsTheDemoDevicesAnalogChannelsA0ToA4) {
    REQUIRE_DAQ();
    const auto r = runCli({"acquire", "--scan", "--source", "demo", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto devices = jsonObject(r)["devices"].toArray();
    ASSERT_EQ(devices.size(), 1);
    const auto analog = devices[0].toObject()["analog_channels"].toArray();
    ASSERT_EQ(analog.size(), 5);
    for (int i = 0; i < 5; ++i) EXPECT_EQ(analog[i].toString(), QString("A%1").arg(i));
    const auto text = runCli({"acquire", "--scan"});
    ASSERT_EQ(text.code, 0) << text.err;
    EXPECT_NE(text.out.find("analog channels A0, A1, A2, A3, A4"), std::string::npos) << text.out;
}

// 1 s at 2 kHz: the sine's frequency and amplitude are the pattern's, the run is stored with
// its chunks, the map puts A0 on bending and A1 on torsion.
TEST(AcquireCli, DemoSineIsRecordedStoredAndReducedInOutputUnits) {
    REQUIRE_DAQ();
    TempDb d("acq_demo");
    demoCopy(d);
    const double rate = 2000, duration = 1.0;
    const int before = chunksIn(d);
    auto args = demoArgs(d, "2000", "1");
    for (const char* a : {"--zero-before", "0.5", "--zero-after", "0.5"}) args.push_back(a);
    const auto r = runCli(args);
    ASSERT_EQ(r.code, 0) << r.err << r.out;
    const auto run = jsonObject(r);
    // Wind-off zeros: 0.5 s of each pattern, whole periods of both: mean 0 to float32.
    for (const char* z : {"zero_bending_before", "zero_torsion_before", "zero_bending_after",
                          "zero_torsion_after"}) {
        ASSERT_TRUE(run[z].isDouble()) << z;
        EXPECT_NEAR(run[z].toDouble(), 0, kAmplitudeTolV) << z;
    }
    EXPECT_EQ(run["status"].toString(), "complete");
    EXPECT_TRUE(run["simulated"].toBool());  // a pattern generator is never data
    EXPECT_FALSE(run["reduced"].toBool());
    EXPECT_EQ(run["not_reduced"].toString(), "no calibration of P-0290 in force");
    EXPECT_LE(std::abs(run["frames"].toDouble() - rate * duration), kMaxPacketFrames);
    EXPECT_EQ(run["dropped_frames"].toDouble(), 0);
    EXPECT_EQ(run["missing_frames"].toDouble(), 0);
    // torsion = A1, the sine: the reference of the reduction.
    const auto t = channel(run, "torsion");
    EXPECT_NEAR(t["peak_frequency_hz"].toDouble(), rate / kSinePeriod, 1e-6 * rate);
    EXPECT_NEAR(t["amplitude"].toDouble(), kAmplitudeV, kAmplitudeTolV);
    EXPECT_NEAR(t["mean"].toDouble(), 0, kAmplitudeTolV);
    // bending = A0, the square wave of half the sine's period: its own peak at rate / 10, and
    // at the sine's frequency only the Hann window's leakage of its 12.9 V fundamental
    // (4 V / sin(pi / 10) for 10 samples a period), below 1e-4 of it.
    const auto b = channel(run, "bending");
    EXPECT_NEAR(b["peak_frequency_hz"].toDouble(), rate / kSquarePeriod, 1e-6 * rate);
    EXPECT_LT(std::abs(b["amplitude"].toDouble()), 1e-4 * 4 * kAmplitudeV / 10 / 0.30901699437);
    EXPECT_NEAR(b["mean"].toDouble(), 0, kAmplitudeTolV);
    // Stored in chunks, one per channel every 0.5 s of data; the file checks clean.
    const auto check = checkJson(d);
    EXPECT_TRUE(check["ok"].toBool());
    EXPECT_GE(run["chunks"].toInt(), 2);
    EXPECT_EQ(check["tables"].toObject()["time_history_chunks"].toInt() - before,
              2 * run["chunks"].toInt());
    EXPECT_EQ(check["schema_version"].toInt(), check["latest_schema_version"].toInt());
    // The recorded history is the run's and immutable now that the run is complete.
    const std::string csv = d.path + ".csv";
    std::ofstream(csv) << "# sample_rate_hz = 100\ntime_s,bending,torsion\n0,0,0\n0.01,0,0\n";
    const auto imp = runCli(
        {"import", "signal", "--db", d.path, "--run", std::to_string(run["run_id"].toInt()), csv});
    std::remove(csv.c_str());
    EXPECT_EQ(imp.code, 1);
    EXPECT_NE(imp.err.find("a recorded time history is immutable"), std::string::npos) << imp.err;
}

// The simulated rig recorded live and reduced through W-0290's calibration in force gives the
// run the batch path (`simulate series`: synthesis, one BLOB, reduction) gives at the same
// speed and root angle: the same static twist, within the scatter of the wind-off zeros.
TEST(AcquireCli, SimulatedRigIsReducedThroughTheCalibrationLikeTheBatchRig) {
    REQUIRE_DAQ();
    TempDb d("acq_sim");
    demoCopy(d);
    const auto r = runCli({"acquire", "--source", "simulated", "--sample-rate", "500", "--duration",
                           "2", "--velocity", "12", "--root-angle-deg", "2", "--db", d.path,
                           "--specimen", "W-0290", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto live = jsonObject(r);
    EXPECT_TRUE(live["reduced"].toBool());
    EXPECT_TRUE(live["simulated"].toBool());
    EXPECT_EQ(live["frames"].toDouble(), 1000);
    EXPECT_GT(live["bending_calibration_id"].toDouble(), 0);
    EXPECT_TRUE(live["steady"].toBool());
    const auto s = runCli({"simulate", "series", "--db", d.path, "--specimen", "W-0290",
                           "--velocities", "12", "--root-angle-deg", "2", "--duration", "2",
                           "--sample-rate", "500", "--name", "batch rig 12", "--json"});
    ASSERT_EQ(s.code, 0) << s.err;
    const auto batch = jsonObject(s)["runs"].toArray()[0].toObject();
    EXPECT_EQ(live["bending_calibration_id"].toDouble(),
              batch["bending_calibration_id"].toDouble());
    // Zero scatter: 5e-5 V per reading (RunRigOptions::windOffNoiseV) over the torsion slope of
    // ~0.3 V/rad, i.e. ~0.01 deg per run; 0.05 deg is five of them.
    EXPECT_NEAR(live["tip_twist_mean_deg"].toDouble(), batch["tip_twist_mean_deg"].toDouble(),
                0.05);
    EXPECT_GT(std::abs(live["tip_twist_mean_deg"].toDouble()), 0.1);  // not a trivial zero
}

TEST(AcquireCli, ErrorsExit1WithTheDriversWords) {
    REQUIRE_DAQ();
    TempDb d("acq_err");
    demoCopy(d);
    auto args = [&](const std::string& source, const std::string& map, const std::string& rate) {
        return std::vector<std::string>{
            "acquire",    "--source", source, "--map", map,          "--sample-rate", rate,
            "--duration", "0.2",      "--db", d.path,  "--specimen", "W-0290"};
    };
    const auto before = checkJson(d)["tables"].toObject();
    struct Case {
        std::vector<std::string> args;
        std::string words;
    };
    const Case cases[] = {
        {args("sigrok:nosuch", "bending=A0,torsion=A1", "1000"), "libsigrok has no such driver"},
        // libsigrok's own words; the system's reason after them is in the user's language
        // ("Connection refused", "Verbindungsaufbau abgelehnt").
        {args("sigrok:rigol-ds:conn=tcp-raw/127.0.0.1/1", "bending=CH1,torsion=CH2", "1000"),
         "the rigol-ds driver found none (scpi_tcp: Failed to connect to 127.0.0.1:1"},
        {args("demo", "bending=A0,torsion=A9", "1000"),
         "channel = A9: device demo has no such channel (analog: A0, A1, A2, A3, A4)"},
        {args("demo", "bending=A0,torsion=A1", "2000000000"),
         "the demo driver offers 1 Hz to 1 GHz"},
        {args("demo", "bending=A0,torsionA1", "1000"), "channel map = bending=A0,torsionA1"},
        {args("demo", "bending=A0,torsion=A0", "1000"), "maps channel A0 twice"},
    };
    for (const auto& c : cases) {
        const auto r = runCli(c.args);
        EXPECT_EQ(r.code, 1) << c.words << ": " << r.err;
        EXPECT_NE(r.err.find(c.words), std::string::npos) << r.err;
    }
    // Nothing was written by any of them.
    EXPECT_EQ(checkJson(d)["tables"].toObject(), before);
}

// Ctrl+C: the recording stops at once, keeps what came, and the run is marked interrupted.
TEST(AcquireCli, SigintStopsCleanlyAndKeepsTheRecordAsInterrupted) {
    REQUIRE_DAQ();
    TempDb d("acq_int");
    demoCopy(d);
    const std::string out = d.path + ".out";
    const int before = chunksIn(d);
    const auto t0 = std::chrono::steady_clock::now();
    const pid_t pid = spawn(demoArgs(d, "1000", "30"), out);
    ASSERT_TRUE(waitForChunks(d, before, 2));  // flushed every 0.5 s of data
    ::kill(pid, SIGINT);
    const int code = waitExit(pid);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(code, 0);
    EXPECT_LT(wall, 20.0);  // stopped, not run to its 30 s
    const std::string printed = clitest::slurp(out);
    const auto run = jsonObject(printed);
    std::remove(out.c_str());
    EXPECT_EQ(run["status"].toString(), "aborted") << printed;
    EXPECT_EQ(run["abort_reason"].toString(), "interrupted");
    EXPECT_TRUE(run["interrupted"].toBool());
    EXPECT_GT(run["frames"].toDouble(), 0);
    EXPECT_LT(run["frames"].toDouble(), 30000);
    const auto check = checkJson(d);
    EXPECT_TRUE(check["ok"].toBool());
    // Every frame reported is stored: 2 channels, a chunk each per 0.5 s and the rest.
    EXPECT_GE(chunksIn(d) - before, 2);
    EXPECT_EQ(exportedRunsWith(d, "aborted,interrupted"), 1);
}

// SIGKILL while recording: the file is sound, the run (recovered on the next opening) is
// interrupted and holds every chunk written before the kill.
TEST(AcquireCli, SigkillWhileRecordingLeavesASoundFileAndAnInterruptedRun) {
    REQUIRE_DAQ();
    TempDb d("acq_kill");
    demoCopy(d);
    const std::string out = d.path + ".out";
    const int before = chunksIn(d);
    const pid_t pid = spawn(demoArgs(d, "1000", "30"), out);
    ASSERT_TRUE(waitForChunks(d, before, 4));
    ::kill(pid, SIGKILL);
    bool signalled = false;
    waitExit(pid, &signalled);
    std::remove(out.c_str());
    EXPECT_TRUE(signalled);
    const auto killed = checkJson(d);
    EXPECT_TRUE(killed["ok"].toBool()) << killed["integrity"].toString().toStdString();
    const int chunks = killed["tables"].toObject()["time_history_chunks"].toInt();
    EXPECT_GE(chunks - before, 4);
    EXPECT_EQ(exportedRunsWith(d, "aborted,interrupted"), 0);  // still running in the file
    // The next opening that may write (here another recording) recovers it as interrupted.
    const auto again = runCli(demoArgs(d, "1000", "0.2"));
    EXPECT_EQ(again.code, 0) << again.err;
    EXPECT_EQ(exportedRunsWith(d, "aborted,interrupted"), 1);
    const auto after = checkJson(d);
    EXPECT_TRUE(after["ok"].toBool());
    // The killed run's chunks are all still there, beside the new run's one chunk per channel.
    EXPECT_EQ(after["tables"].toObject()["time_history_chunks"].toInt(), chunks + 2);
}
