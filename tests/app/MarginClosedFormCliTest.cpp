// `flutterlab analyze margin --json`'s flutter_margin on a series whose two modes are known in
// closed form: the records of a typical section (tests/core/correlation/TypicalSection.h,
// quasi-steady aerodynamics: the Zimmerman–Weissenburger F(q) is exactly a quadratic in q)
// imported as a W-0290 series (`import runs`, `import signal`), identified and fitted by the
// command. The database layer's test of the same analysis: SeriesMarginClosedForm in
// tests/db/SeriesMarginTest.cpp.
#include "CliRunner.h"

#include "core/correlation/TypicalSection.h"

#include <QJsonArray>
#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <iomanip>
#include <random>

using namespace flutter;
using clitest::runCli;
using clitest::TempDb;

namespace {

const std::string kRes = std::string(FLUTTERLAB_SOURCE_DIR) + "/resources/";

// In-vacuo 12 and 45 Hz (in the bands W-0290's model sets for 1B and 1T), semi-chord 5 cm,
// mass ratio 35: flutter at q_F ≈ 562 Pa.
test::TypicalSection section() {
    test::TypicalSection t;
    t.bendingHz = 12;
    t.torsionHz = 45;
    t.massRatio = 35;
    t.b = 0.05;
    return t;
}

// The record as a bridge would give it: each channel scaled to 0.02 V RMS (the identification's
// modes do not depend on a channel's scale; comparable channels keep both modes in view, as
// the rig's bridges do).
void writeRecord(const std::string& path, const signal::TimeHistory& h) {
    double scale[2];
    for (int c = 0; c < 2; ++c) {
        double ms = 0;
        for (double x : h.channels[c].samples) ms += x * x;
        scale[c] = (c ? 0.015 : 0.021) / std::sqrt(ms / double(h.channels[c].samples.size()));
    }
    std::ofstream f(path);
    f << "# sample_rate_hz: " << h.sampleRateHz << "\n# units: time=s, bending=V, torsion=V\n"
      << "time,bending,torsion\n"
      << std::setprecision(10);
    for (size_t i = 0; i < h.channels[0].samples.size(); ++i)
        f << i / h.sampleRateHz << "," << scale[0] * h.channels[0].samples[i] << ","
          << scale[1] * h.channels[1].samples[i] << "\n";
}

// One series of ten runs at 0.4–0.85 of q_F (120 s of a white gust's response at 250 Hz, 2%
// noise, each run its own seed from `seed`) imported into a fresh database; the margin's JSON.
QJsonObject sectionSeriesMargin(const test::TypicalSection& t, double qf, unsigned seed) {
    TempDb d("margin_closed_form_" + std::to_string(seed));
    EXPECT_EQ(runCli({"import", "materials", "--db", d.path, kRes + "materials.csv"}).code, 0);
    EXPECT_EQ(runCli({"import", "specimens", "--db", d.path, kRes + "specimens.csv"}).code, 0);
    const std::vector<double> fractions{0.4, 0.45, 0.5, 0.55, 0.6, 0.65, 0.7, 0.75, 0.8, 0.85};
    const std::string base = "/tmp/flutterlab_cli_" + std::to_string(getpid()) + "_section";
    {
        std::ofstream runs(base + "_runs.csv");
        runs << "series,specimen,series_kind,tunnel,series_date,operator,sequence,started_at,"
                "ended_at,status,velocity_m_s,root_angle_deg,output_unit,flutter_observed,"
                "divergence_observed,simulated,notes\n";
        for (size_t i = 0; i < fractions.size(); ++i)
            runs << "section,W-0290,constant_root_angle,typical section,2026-03-01,test," << i + 1
                 << ",2026-03-01T10:" << std::setw(2) << std::setfill('0') << 2 * i
                 << ":00,2026-03-01T10:" << std::setw(2) << 2 * i + 1 << ":00,complete,"
                 << std::setprecision(12) << std::sqrt(2 * fractions[i] * qf / 1.226)
                 << ",0,V,0,0,1,typical section's records (no wing)\n";
    }
    auto r = runCli({"import", "runs", "--db", d.path, base + "_runs.csv"});
    EXPECT_EQ(r.code, 0) << r.err;
    // A fresh database: the runs' ids are 1..10 in the file's order.
    for (size_t i = 0; i < fractions.size(); ++i) {
        std::mt19937 rng(seed * 1000 + unsigned(i));
        writeRecord(base + "_signal.csv",
                    t.turbulenceResponse(fractions[i] * qf, 120, 250, 0.02, rng));
        r = runCli({"import", "signal", "--db", d.path, "--run", std::to_string(i + 1),
                    base + "_signal.csv"});
        EXPECT_EQ(r.code, 0) << r.err;
    }
    std::remove((base + "_runs.csv").c_str());
    std::remove((base + "_signal.csv").c_str());
    r = runCli({"analyze", "margin", "--db", d.path, "--specimen", "W-0290", "--series", "section",
                "--json"});
    EXPECT_EQ(r.code, 0) << r.err;
    return clitest::jsonObject(r);
}

}  // namespace

// Four seeded series: in each, both modes are found at six runs or more (the bending-like
// mode, ζ 0.3–0.35 above 0.7 q_F, is lost in some runs), flutter_margin is F's onset (the
// series' predicted onset) within 5% of the section's flutter speed √(2 q_F/ρ), ρ = 1.226 kg/m³;
// and its 95% interval holds q_F in three of the four at least (a 95% interval misses now and
// then: all four hold it with probability 0.81, three or more with 0.99).
TEST(MarginClosedFormCli, FlutterMarginOfTheTypicalSectionMeetsTheClosedForm) {
    const auto t = section();
    const double qf = t.flutterDynamicPressure(100, 3000), uf = std::sqrt(2 * qf / 1.226);
    int held = 0;
    for (unsigned seed = 1; seed <= 4; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const QJsonObject o = sectionSeriesMargin(t, qf, seed);
        EXPECT_TRUE(o["skipped"].toArray().isEmpty());
        const QJsonArray runs = o["runs"].toArray();
        ASSERT_EQ(runs.size(), 10);
        int both = 0;
        for (const auto& v : runs) {
            const QJsonArray m = v.toObject()["modes"].toArray();
            both += m[0].toObject()["found"].toBool() && m[1].toObject()["found"].toBool();
        }
        EXPECT_GE(both, 6);
        ASSERT_TRUE(o["flutter_margin"].isObject());
        const QJsonObject f = o["flutter_margin"].toObject();
        EXPECT_EQ(f["quantity"].toString(), "flutter margin F");
        EXPECT_EQ(o["predicted_onset"].toObject(), f);
        EXPECT_NEAR(f["velocity_mps"].toDouble(), uf, 0.05 * uf);
        const double lower = 0.5 * 1.226 * std::pow(f["lower_velocity_mps"].toDouble(), 2);
        // An interval open above (too few runs or degrees of freedom) has upper null.
        const double upper = f["upper_velocity_mps"].isDouble()
                                 ? 0.5 * 1.226 * std::pow(f["upper_velocity_mps"].toDouble(), 2)
                                 : INFINITY;
        held += lower <= qf && qf <= upper;
    }
    EXPECT_GE(held, 3);
}
