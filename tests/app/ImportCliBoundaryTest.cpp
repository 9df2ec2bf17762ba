// The import commands at the data boundary (docs/database.md, "CSV files";
// docs/cli/acquisition.md): Windows files are read, refusals name the cell as typed and exit 1
// with nothing written, `import signal` refuses options it cannot honour (exit 2) and a run that
// is not stored (exit 1), naming it.
#include "CliRunner.h"

#include <fstream>
#include <gtest/gtest.h>
#include <string>

using clitest::runCli;
using clitest::TempDb;

namespace {

const std::string kRes = std::string(FLUTTERLAB_SOURCE_DIR) + "/resources/";

std::string file(const std::string& tag, const std::string& bytes) {
    const std::string path =
        "/tmp/flutterlab_cli_import_" + std::to_string(getpid()) + "_" + tag + ".csv";
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

// The CRLF, byte-order-marked form of a text, as Windows spreadsheet programs save it.
std::string windows(const std::string& lf) {
    std::string out = "\xEF\xBB\xBF";
    for (char ch : lf) {
        if (ch == '\n') out += '\r';
        out += ch;
    }
    return out;
}

const char* const kRuns = "series,specimen,series_kind,sequence,started_at,ended_at,status,"
                          "velocity_m_s,air_temperature_C,root_angle_deg,output_unit\n"
                          "V sweep,W-0290,constant_root_angle,0,2026-03-01T08:00:00Z,"
                          "2026-03-01T08:01:00Z,complete,10,21.5,5,mV/V\n";

const char* const kSignal = "# sample_rate_hz: 100\n"
                            "time,bending,torsion\n"
                            "0.00,0.5,-1\n0.01,0.25,-2\n0.02,0.125,-3\n";

void fill(const TempDb& d) {
    ASSERT_EQ(runCli({"import", "materials", "--db", d.path, kRes + "materials.csv"}).code, 0);
    ASSERT_EQ(runCli({"import", "specimens", "--db", d.path, kRes + "specimens.csv"}).code, 0);
}

}  // namespace

TEST(ImportCliBoundary, WindowsFilesImportAndRefusalsNameTheCellAsTyped) {
    TempDb d("bom");
    const std::string materials =
        file("materials", windows(clitest::slurp(kRes + "materials.csv")));
    auto r = runCli({"import", "materials", "--db", d.path, materials, "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(clitest::jsonObject(r.out)["records"].toInt(), 2);
    const std::string specimens =
        file("specimens", windows(clitest::slurp(kRes + "specimens.csv")));
    r = runCli({"import", "specimens", "--db", d.path, specimens, "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(clitest::jsonObject(r.out)["records"].toInt(), 10);

    std::string cold = kRuns;
    cold.replace(cold.find(",21.5,"), 6, ",-300,");
    const std::string runs = file("runs", windows(cold));
    r = runCli({"import", "runs", "--db", d.path, runs});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find(runs + " CSV line 2 air_temperature_C = -300: must be above absolute "
                                "zero (-273.15 °C)"),
              std::string::npos)
        << r.err;
    const std::string headerOnly =
        file("header", windows("code,layup,kind,free_length_mm,chord_mm\n"));
    r = runCli({"import", "specimens", "--db", d.path, headerOnly});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find(headerOnly + " = header only: holds no data rows: a file needs its header "
                                      "row and at least one data row (nothing was imported)"),
              std::string::npos)
        << r.err;
    // Nothing was written by the refusals: the runs import now succeeds from scratch.
    const std::string good = file("good", windows(kRuns));
    r = runCli({"import", "runs", "--db", d.path, good, "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(clitest::jsonObject(r.out)["records"].toInt(), 1);
    for (const auto& p : {materials, specimens, runs, headerOnly, good}) std::remove(p.c_str());
}

TEST(ImportCliBoundary, ImportSignalRefusesWhatItCannotHonour) {
    TempDb d("signal");
    fill(d);
    const std::string runs = file("sruns", kRuns);
    ASSERT_EQ(runCli({"import", "runs", "--db", d.path, runs}).code, 0);
    const std::string sig = file("signal", windows(kSignal));
    for (const char* rate : {"0", "-5", "-0"}) {
        const auto r =
            runCli({"import", "signal", "--db", d.path, "--run", "1", "--sample-rate", rate, sig});
        EXPECT_EQ(r.code, 2) << rate;
        EXPECT_NE(r.err.find("--sample-rate = '" + std::string(rate) +
                             "': must be a positive rate in Hz"),
                  std::string::npos)
            << r.err;
    }
    auto r = runCli({"import", "signal", "--db", d.path, "--run", "1", "--channels", "a,b", sig});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("channel names = a,b: contradict the header row of " +
                         sig.substr(sig.rfind('/') + 1) +
                         " line 2 (bending,torsion); channel names are for a bare file (no "
                         "header row)"),
              std::string::npos)
        << r.err;
    r = runCli({"import", "signal", "--db", d.path, "--run", "999", sig});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("run id = 999: run 999 does not exist in this database"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(r.err.find("FOREIGN KEY"), std::string::npos) << r.err;
    // The same file with names that agree, and its own rate: stored for run 1.
    r = runCli({"import", "signal", "--db", d.path, "--run", "1", "--channels", "bending,torsion",
                sig, "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto o = clitest::jsonObject(r.out);
    EXPECT_EQ(o["channels"].toInt(), 2);
    EXPECT_EQ(o["frames"].toDouble(), 3.0);
    EXPECT_EQ(o["sample_rate_hz"].toDouble(), 100.0);
    std::remove(runs.c_str());
    std::remove(sig.c_str());
}
