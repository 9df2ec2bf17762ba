// flutterlab simulate / calibrate / import signal|vibration|static|runs (docs/cli/acquisition.md).
#include "CliRunner.h"

#include "core/common/Units.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <utility>

using clitest::runCli;
using clitest::TempDb;

namespace {
const std::string kRes = std::string(FLUTTERLAB_SOURCE_DIR) + "/resources/";

void fill(const TempDb& d) {
    ASSERT_EQ(runCli({"import", "materials", "--db", d.path, kRes + "materials.csv"}).code, 0);
    ASSERT_EQ(runCli({"import", "specimens", "--db", d.path, kRes + "specimens.csv"}).code, 0);
}
}  // namespace

TEST(AcquisitionCli, SimulateCalibrateAndCorrelate) {
    TempDb d("cal");
    fill(d);
    auto r = runCli({"simulate", "static", "--db", d.path, "--specimen", "W-0290", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    auto s = clitest::jsonObject(r.out);
    EXPECT_TRUE(s["simulated"].toBool());
    const QString force = QString::number(s["force_test_id"].toDouble()),
                  moment = QString::number(s["moment_test_id"].toDouble());
    const double kRig = s["rig_cubic_torsion_n_per_m3"].toDouble();
    EXPECT_NEAR(s["force_points"].toArray()[1].toObject()["weights_kg"].toDouble(), 0.005, 1e-15);

    r = runCli({"calibrate", "--db", d.path, "--specimen", "W-0290", "--static-test",
                force.toStdString(), "--static-test", moment.toStdString(), "--modes", "5",
                "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    auto c = clitest::jsonObject(r.out);
    EXPECT_TRUE(c["bending"].toObject()["superseded_id"].isNull());
    EXPECT_GT(c["torsion"].toObject()["r_squared"].toDouble(), 0.99);
    // The rig's "true" K22^C is found within 3 SE by the fit on the same 5-mode model.
    const auto st = c["stiffness"].toObject();
    ASSERT_FALSE(st.isEmpty()) << c["stiffness_note"].toString().toStdString();
    EXPECT_TRUE(st["converged"].toBool());
    EXPECT_EQ(st["reason_code"].toString(), "converged");
    EXPECT_NEAR(st["cubic_torsion_n_per_m3"].toDouble(), kRig,
                3 * st["cubic_torsion_std_error"].toDouble());
    // Rulers with 0.3 mm noise: the linear bending stiffness is the model's within a few %.
    EXPECT_LT(std::abs(st["bending_n_per_m"].toObject()["percent_difference_linear"].toDouble()),
              5.0);
    const double firstBending = c["bending"].toObject()["calibration_id"].toDouble();

    r = runCli({"calibrate", "--db", d.path, "--specimen", "W-0290", "--static-test",
                force.toStdString(), "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(clitest::jsonObject(r.out)["bending"].toObject()["superseded_id"].toDouble(),
              firstBending);

    r = runCli({"calibrate", "--db", d.path, "--specimen", "W-0290"});
    EXPECT_EQ(r.code, 2);
    r = runCli({"calibrate", "--db", d.path, "--specimen", "W-0290", "--static-test", "999"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("999"), std::string::npos);
}

TEST(AcquisitionCli, ImportSignalReducesARunThroughTheCalibration) {
    TempDb d("sig");
    fill(d);
    auto s = clitest::jsonObject(
        runCli({"simulate", "static", "--db", d.path, "--specimen", "W-0290", "--json"}).out);
    ASSERT_EQ(runCli({"calibrate", "--db", d.path, "--specimen", "W-0290", "--static-test",
                      QString::number(s["force_test_id"].toDouble()).toStdString(), "--static-test",
                      QString::number(s["moment_test_id"].toDouble()).toStdString()})
                  .code,
              0);
    auto v = runCli({"simulate", "vibration", "--db", d.path, "--specimen", "W-0290", "--json"});
    ASSERT_EQ(v.code, 0) << v.err;
    EXPECT_GE(clitest::jsonObject(v.out)["modes"].toArray().size(), 2);
    // A short simulated series, then a hand-made record replacing run 1's.
    auto r =
        runCli({"simulate", "series", "--db", d.path, "--specimen", "W-0290", "--velocities", "20",
                "--duration", "0.4", "--sample-rate", "200", "--settle", "0.2", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    auto ser = clitest::jsonObject(r.out);
    EXPECT_TRUE(ser["reduced"].toBool());
    EXPECT_NE(ser["response_model"].toString().indexOf("aeroelastic time marching"), -1);
    const QString run = QString::number(ser["runs"].toArray()[0].toObject()["run_id"].toDouble());
    // Bending constant at its no-load output (the zeros), torsion 50 mV peak at 25 Hz about it.
    const auto cal = clitest::jsonObject(
        runCli({"calibrate", "--db", d.path, "--specimen", "W-0290", "--static-test",
                QString::number(s["force_test_id"].toDouble()).toStdString(), "--static-test",
                QString::number(s["moment_test_id"].toDouble()).toStdString(), "--json"})
            .out);
    const double tSlope = cal["torsion"].toObject()["output_per_unit"].toDouble();
    const std::string csv = "/tmp/flutterlab_cliacq_" + std::to_string(getpid()) + ".csv";
    {
        std::ofstream f(csv);
        f << "# sample_rate_hz: 500\n# units: time=s, bending=V, torsion=V\ntime,bending,torsion\n";
        for (int i = 0; i < 1000; ++i)
            f << i / 500.0 << ",0.012,"
              << -0.007 + 0.05 * std::sin(2 * flutter::units::kPi * 25 * i / 500.0) << "\n";
    }
    r = runCli({"import", "signal", "--db", d.path, "--run", run.toStdString(), "--threshold",
                "0.004", csv, "--json"});
    std::remove(csv.c_str());
    ASSERT_EQ(r.code, 0) << r.err;
    auto o = clitest::jsonObject(r.out);
    EXPECT_FALSE(o["steady"].toBool());
    EXPECT_NEAR(o["frequency_hz"].toDouble(), 25.0, 0.025);
    const double twistAmplitudeDeg = flutter::units::radToDeg(0.05 / std::abs(tSlope));
    EXPECT_NEAR(o["tip_twist_amplitude_deg"].toDouble(), twistAmplitudeDeg,
                0.01 * twistAmplitudeDeg);
    EXPECT_EQ(o["torsion_calibration_id"].toDouble(),
              cal["torsion"].toObject()["calibration_id"].toDouble());
}

TEST(AcquisitionCli, ImportVibrationAndAliases) {
    TempDb d("vib");
    fill(d);
    const std::string csv = "/tmp/flutterlab_cliacq_vib_" + std::to_string(getpid()) + ".csv";
    {
        std::ofstream f(csv);
        f << "specimen,date,method,mode,frequency_hz,damping_ratio,notes\nW-0290,2026-02-01,sweep,"
             "1B,10.4,,\n";
    }
    auto r = runCli({"import", "vibration", "--db", d.path, csv, "--json"});
    std::remove(csv.c_str());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(clitest::jsonObject(r.out)["records"].toInt(), 1);
    r = runCli({"import", "static", "--db", d.path, "/nonexistent.csv"});
    EXPECT_EQ(r.code, 1);
    r = runCli({"import", "run", "--db", d.path});
    EXPECT_EQ(r.code, 2);
}

// Both spellings of `import static` / `import static-points` and `import runs` / `import run`
// (docs/cli.md, "Aliases") store the same records: the same JSON apart from the database, and
// byte-identical exports of what each database holds.
TEST(AcquisitionCli, AliasesImportTheSameRecords) {
    const std::string base = "/tmp/flutterlab_cliacq_alias_" + std::to_string(getpid());
    const std::string points = base + "_static.csv", runs = base + "_runs.csv";
    std::ofstream(points)
        << "specimen,test,date,operator,load_chord_fraction,output_unit,point,load_N,weights_g,"
           "pointer_leading_mm,pointer_trailing_mm,bending_output,torsion_output,deflection_mm,"
           "twist_deg,simulated,load_kind\n"
           "W-0290,1,2026-02-01,ann,0.5,V,1,0,,,,0.010,0.001,0,0,0,force\n"
           "W-0290,1,2026-02-01,ann,0.5,V,2,0.05,,,,0.012,0.001,1.5,0.1,0,force\n"
           "W-0290,1,2026-02-01,ann,0.5,V,3,0.10,,,,0.014,0.001,3.0,0.2,0,force\n";
    std::ofstream(runs)
        << "series,specimen,series_kind,tunnel,series_date,operator,model_options_json,"
           "series_simulated,sequence,started_at,ended_at,status,abort_reason,velocity_m_s,"
           "manometer_reading,manometer_unit,air_temperature_C,air_pressure_kPa,"
           "air_density_kg_m3,root_angle_deg,output_unit,zero_bending_before,"
           "zero_torsion_before,zero_bending_after,zero_torsion_after,mean_bending,mean_torsion,"
           "osc_bending,osc_torsion,tip_deflection_mean_mm,tip_deflection_amplitude_mm,"
           "tip_twist_mean_deg,tip_twist_amplitude_deg,flutter_observed,divergence_observed,"
           "frequency_Hz,simulated,bending_calibration_id,torsion_calibration_id,notes\n"
           "alias check,W-0290,constant_root_angle,MIT 1x1,2026-02-02,ann,,0,1,"
           "2026-02-02T10:00:00,2026-02-02T10:05:00,complete,,12,,,,,,2,V,,,,,,,,,,,,,0,0,,0,,,\n"
           "alias check,W-0290,constant_root_angle,MIT 1x1,2026-02-02,ann,,0,2,"
           "2026-02-02T10:10:00,2026-02-02T10:15:00,complete,,14,,,,,,2,V,,,,,,,,,,,,,0,0,,0,,,\n";
    TempDb canonical("alias_c"), alias("alias_a");
    fill(canonical);
    fill(alias);
    const std::pair<const char*, const char*> spellings[] = {{"static", "static-points"},
                                                             {"runs", "run"}};
    for (const auto& [name, other] : spellings) {
        const std::string& csv = std::string(name) == "static" ? points : runs;
        const auto c = runCli({"import", name, "--db", canonical.path, csv, "--json"});
        const auto a = runCli({"import", other, "--db", alias.path, csv, "--json"});
        ASSERT_EQ(c.code, 0) << name << c.err;
        ASSERT_EQ(a.code, 0) << other << a.err;
        QJsonObject jc = clitest::jsonObject(c), ja = clitest::jsonObject(a);
        EXPECT_EQ(jc["records"].toInt(), std::string(name) == "static" ? 3 : 2) << name;
        EXPECT_EQ(jc["entity"].toString(),
                  std::string(name) == "static" ? "static-points" : "runs");
        jc.remove("db");
        ja.remove("db");
        EXPECT_EQ(jc, ja) << name << " / " << other;
    }
    std::remove(points.c_str());
    std::remove(runs.c_str());
    for (const char* tag : {"c", "a"}) {
        const TempDb& d = std::string(tag) == "c" ? canonical : alias;
        ASSERT_EQ(runCli({"db", "export", "--db", d.path, "--out", base + "_" + tag}).code, 0);
    }
    for (const char* file : {"/static-points.csv", "/runs.csv"}) {
        const std::string c = clitest::slurp(base + "_c" + file),
                          a = clitest::slurp(base + "_a" + file);
        EXPECT_FALSE(c.empty()) << file;
        EXPECT_EQ(c, a) << file;
    }
    if (std::system(("rm -rf '" + base + "_c' '" + base + "_a'").c_str()) != 0)
        ADD_FAILURE() << "cannot remove the exports under " << base;
}

TEST(AcquisitionCli, SimulatedVibrationShapesAndImportModeShapes) {
    TempDb d("shapes");
    fill(d);
    auto r = runCli({"simulate", "vibration", "--db", d.path, "--specimen", "W-0290", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    auto s = clitest::jsonObject(r.out);
    EXPECT_TRUE(s["simulated"].toBool());  // read back from the stored test
    const auto modes = s["modes"].toArray();
    ASSERT_FALSE(modes.isEmpty());
    EXPECT_EQ(modes[0].toObject()["shape_points"].toArray().size(), 15);
    const std::string id = QString::number(s["vibration_test_id"].toDouble()).toStdString();
    // A lab's measured shape for mode 1 replaces the simulated one.
    const std::string csv = "/tmp/flutterlab_cliacq_" + std::to_string(getpid()) + "_shapes.csv";
    std::ofstream(csv) << "test,mode,x_mm,y_mm,amplitude\n"
                       << id << ",1,100,0,0.4\n"
                       << id << ",1,200,0,1\n";
    r = runCli({"import", "mode-shapes", "--db", d.path, csv, "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    auto o = clitest::jsonObject(r.out);
    EXPECT_EQ(o["entity"].toString(), "mode-shapes");
    EXPECT_EQ(o["records"].toInt(), 2);
    EXPECT_FALSE(o["simulated"].toBool());
    // An unknown test is refused (exit 1) and names the line.
    std::ofstream(csv) << "test,mode,x_mm,y_mm,amplitude\n999,1,100,0,0.4\n";
    r = runCli({"import", "mode-shapes", "--db", d.path, csv});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("line 2 test"), std::string::npos) << r.err;
    std::remove(csv.c_str());
    // The export carries the imported points (2) for mode 1 and the simulated ones of the others.
    const std::string out = "/tmp/flutterlab_cliacq_" + std::to_string(getpid()) + "_export";
    r = runCli({"db", "export", "--db", d.path, "--out", out, "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    std::ifstream in(out + "/mode-shapes.csv");
    std::string line;
    int mode1 = 0, rows = 0;
    std::getline(in, line);
    EXPECT_EQ(line, "specimen,test,mode,x_mm,y_mm,amplitude");
    while (std::getline(in, line)) {
        ++rows;
        if (line.find("W-0290," + id + ",1,") == 0) ++mode1;
    }
    EXPECT_EQ(mode1, 2);
    EXPECT_EQ(rows, 2 + 15 * (modes.size() - 1));
    if (std::system(("rm -rf '" + out + "'").c_str()) != 0)
        ADD_FAILURE() << "cannot remove " << out;
}
