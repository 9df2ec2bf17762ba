#include "Backends.h"
#include "Fixtures.h"
#include "TestDb.h"
#include "core/common/Error.h"
#include "core/io/Csv.h"
#include "db/AirfoilRepository.h"
#include "db/Database.h"
#include "db/LabCsv.h"
#include "db/SpecimenJson.h"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

using namespace flutter;
using namespace flutter::db;
using dbtest::TempFile;

namespace {
std::string sampleGauges() {
    return "specimen,channel,model,serial,gauge_factor,bridge_type,excitation_V,amplifier_gain,"
           "spanwise_position_mm,"
           "location,calibration_due\n"
           "P-0290,bending,CEA-06,G1,2.09,half,5,100,12.5,\"root, upper \"\"skin\"\"\nsecond line "
           "<script>x</script> µ\","
           "2027-01-31\n"
           "P-0290,torsion,CEA-06,G2,2.1,full,5,250,12.5,root 45°,\n";
}
std::string sampleStaticPoints() {
    return "specimen,test,date,operator,load_chord_fraction,output_unit,point,load_N,weights_g,"
           "pointer_leading_mm,"
           "pointer_trailing_mm,bending_output,torsion_output,deflection_mm,twist_deg\n"
           "P-0290,bend 1,2026-02-01,Ann,0.25,mV/V,0,,0,0,0,0,0,0,0\n"
           "P-0290,bend 1,2026-02-01,Ann,0.25,mV/V,1,,50,1.2,1.3,0.12,-0.01,1.25,0.2\n"
           "P-0290,bend 1,2026-02-01,Ann,0.25,mV/V,2,0.981,,2.4,2.6,0.24,-0.02,2.5,0.4\n";
}
std::string runsCsv(int n, const std::string& series = "V sweep", int firstSeq = 0) {
    std::string s = "series,specimen,series_kind,tunnel,series_date,operator,sequence,started_at,"
                    "ended_at,status,"
                    "abort_reason,velocity_m_s,manometer_reading,manometer_unit,air_temperature_C,"
                    "air_pressure_kPa,"
                    "air_density_kg_m3,root_angle_deg,output_unit,mean_bending,osc_bending,tip_"
                    "deflection_mean_mm,"
                    "tip_twist_amplitude_deg,flutter_observed,frequency_Hz,simulated,notes\n";
    for (int i = firstSeq; i < firstSeq + n; ++i) {
        char t[40];
        std::snprintf(t, sizeof t, "2026-03-01T%02d:%02d:%02dZ", 8 + i / 3600, i / 60 % 60, i % 60);
        s += series + ",W-0290,constant_root_angle,MIT,2026-03-01,Ann," + std::to_string(i) + "," +
             t + "," + t + ",complete,," + std::to_string(10 + 0.1 * i) +
             ",1.25,inH2O,21.5,101.3,1.2,5,mV/V,0.5,0.01,3.2,0.5," + (i % 2 ? "1,6.5" : "0,") +
             ",0,\"note, " + std::to_string(i) + "\"\n";
    }
    return s;
}
std::int64_t rows(Connection& c, const char* table) {
    Statement st(c, (std::string("SELECT count(*) FROM ") + table).c_str());
    st.step();
    return st.getInt(0);
}
}  // namespace

namespace {
class CsvImport : public dbtest::BothBackends {};
INSTANTIATE_BOTH_BACKENDS(CsvImport);
}  // namespace

TEST_P(CsvImport, EveryEntityRoundTripsThroughExportExactly) {
    const dbtest::Target a{target("csva")}, b{target("csvb")};
    Database da(a.path), dbb(b.path);
    auto& c = da.connection();
    // Bundled resources formats are accepted for materials and specimens.
    importCsv(c, CsvEntity::Materials,
              dbtest::slurp(std::string(FLUTTERLAB_SOURCE_DIR) + "/resources/materials.csv"));
    EXPECT_EQ(
        importCsv(c, CsvEntity::Specimens,
                  dbtest::slurp(std::string(FLUTTERLAB_SOURCE_DIR) + "/resources/specimens.csv"))
            .records,
        10);
    EXPECT_EQ(importCsv(c, CsvEntity::Gauges, sampleGauges()).records, 2);
    EXPECT_EQ(importCsv(c, CsvEntity::StaticPoints, sampleStaticPoints()).records, 3);
    EXPECT_EQ(importCsv(c, CsvEntity::Runs, runsCsv(30)).records, 30);

    // Lab units at the edges: mm, g, deg, °C, kPa become SI inside.
    auto g = GaugeRepository(c).forSpecimen("P-0290");
    ASSERT_EQ(g.size(), 2u);
    EXPECT_DOUBLE_EQ(g[0].spanwisePosition, 0.0125);
    EXPECT_EQ(g[0].location, "root, upper \"skin\"\nsecond line <script>x</script> µ");
    auto t = StaticTestRepository(c).forSpecimen("P-0290").at(0);
    EXPECT_DOUBLE_EQ(*t.points[1].weights, 0.05);
    EXPECT_DOUBLE_EQ(*t.points[2].twist, units::degToRad(0.4));
    auto r = RunRepository(c).forSeries(SeriesRepository(c).find("V sweep")->id).at(3);
    EXPECT_DOUBLE_EQ(*r.airTemperature, 294.65);
    EXPECT_DOUBLE_EQ(*r.airPressure, 101300);
    EXPECT_DOUBLE_EQ(r.rootAngle, units::degToRad(5.0));
    EXPECT_DOUBLE_EQ(*r.tipDeflectionMean, 0.0032);
    EXPECT_EQ(r.notes, "note, 3");

    // Export → import elsewhere → export again: the same text.
    for (auto e : {CsvEntity::Materials, CsvEntity::Specimens, CsvEntity::Gauges,
                   CsvEntity::StaticPoints, CsvEntity::Runs}) {
        const std::string first = exportCsv(c, e);
        importCsv(dbb.connection(), e, first);
        EXPECT_EQ(exportCsv(dbb.connection(), e), first) << toString(e);
    }
}

TEST_P(CsvImport, NastyStringsSurviveCsvAndJsonExactly) {
    const dbtest::Target a{target("nasty")}, b{target("nasty2")};
    Database da(a.path), dbb(b.path);
    auto& c = da.connection();
    dbtest::fillBundled(c);
    structure::Specimen s = structure::bundledSpecimen("W-0290");
    s.code = "W-\"X\", <b>";
    s.notes = dbtest::kNasty;
    s.measuredMass = 0.0421;
    s.cubicTorsionStiffness = 12.5;
    s.cubicTorsionProvenance = dbtest::kNasty;
    SpecimenRepository(c).insert(s);
    const std::string csv = exportCsv(c, CsvEntity::Specimens);
    importCsv(dbb.connection(), CsvEntity::Materials, exportCsv(c, CsvEntity::Materials));
    importCsv(dbb.connection(), CsvEntity::Specimens, csv);
    auto back = SpecimenRepository(dbb.connection()).find(s.code);
    ASSERT_TRUE(back);
    EXPECT_EQ(back->notes, dbtest::kNasty);
    EXPECT_EQ(back->cubicTorsionProvenance, dbtest::kNasty);
    EXPECT_NEAR(*back->measuredMass, 0.0421, 1e-16);
    EXPECT_EQ(exportCsv(dbb.connection(), CsvEntity::Specimens), csv);
}

TEST_P(CsvImport, SpecimenJsonRoundTripsWithAllTests) {
    const dbtest::Target a{target("json")}, b{target("json2")};
    Database da(a.path), dbb(b.path);
    auto& c = da.connection();
    dbtest::fillBundled(c);
    const std::string code = "W-0290";
    GaugeRepository(c).insert(dbtest::gauge(code, "G1"));
    const auto tid = StaticTestRepository(c).insert(dbtest::staticTest(code));
    auto k = dbtest::calibration(code, 0.01);
    k.gaugeId = 1;
    k.staticTestId = tid;
    const auto v1 = CalibrationRepository(c).insert(k);
    const auto v2 = CalibrationRepository(c).supersede(v1, dbtest::calibration(code, 0.0105));
    VibrationRepository(c).insert(dbtest::vibration(code));
    const auto sid = SeriesRepository(c).insert(dbtest::series(code, "alpha"));
    for (int i = 0; i < 3; ++i) {
        auto r = dbtest::run(sid, i);
        r.bendingCalibrationId = i ? v2 : v1;
        RunRepository(c).insert(r);
    }
    const std::string doc = exportSpecimenJson(c, code);
    // The destination already holds the (identical) materials.
    importCsv(dbb.connection(), CsvEntity::Materials, exportCsv(c, CsvEntity::Materials));
    EXPECT_EQ(importSpecimenJson(dbb.connection(), doc), code);
    EXPECT_EQ(exportSpecimenJson(dbb.connection(), code), doc);
    EXPECT_NE(doc.find("<script>alert('x')</script>"), std::string::npos);  // text kept verbatim
    // A document broken at its very end (the last run) is refused whole, into a fresh file.
    {
        const dbtest::Target fresh{target("json3")};
        Database df(fresh.path);
        std::string broken = doc;
        const auto at = broken.rfind("\"velocity_mps\": ");
        ASSERT_NE(at, std::string::npos);
        broken.insert(at + 16, "-");
        try {
            importSpecimenJson(df.connection(), broken);
            ADD_FAILURE() << "negative velocity accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("velocity"), std::string::npos) << e.what();
        }
        for (const char* t : {"materials", "specimens", "strain_gauges", "calibrations", "runs"})
            EXPECT_EQ(rows(df.connection(), t), 0) << t;
    }
    // A second import is refused whole: the specimen exists, nothing else is added.
    const auto gaugesBefore = rows(dbb.connection(), "strain_gauges");
    EXPECT_THROW(importSpecimenJson(dbb.connection(), doc), InputError);
    EXPECT_EQ(rows(dbb.connection(), "strain_gauges"), gaugesBefore);
}

TEST_P(CsvImport, ValidationErrorsNameRecordFieldValueRuleAndWriteNothing) {
    const dbtest::Target a{target("val")};
    Database d(a.path);
    auto& c = d.connection();
    dbtest::fillBundled(c);
    struct Case {
        CsvEntity e;
        std::string text, needle;
    };
    std::string gauges = sampleGauges();
    const std::vector<Case> cases = {
        {CsvEntity::Gauges, std::string(gauges).replace(gauges.find("2.1,full"), 3, "11."),
         "gauge factor = 11"},
        {CsvEntity::Gauges, std::string(gauges).replace(gauges.find("half"), 4, "semi"),
         "bridge_type = semi"},
        {CsvEntity::Gauges, std::string(gauges).replace(gauges.find("12.5,root 45"), 4, "abcd"),
         "line 4 spanwise_position_mm = abcd"},
        {CsvEntity::Gauges,
         "specimen,channel,serial,gauge_factor,bridge_type,excitation_V,amplifier_gain,span_m\n",
         "span_m: is not a known column"},
        {CsvEntity::Runs, runsCsv(3).replace(runsCsv(3).find(",5,mV/V"), 7, ",95,mV/V"),
         "runs CSV line 2 root_angle_deg = 95: |angle| must be below 90 deg"},
        {CsvEntity::Runs, runsCsv(3) + runsCsv(1, "V sweep", 0).substr(runsCsv(1).find('\n') + 1),
         "unique"},
        {CsvEntity::Runs, runsCsv(3).replace(runsCsv(3).find("T08:00:02Z"), 10, "T07:00:02Z"),
         "monotone"},
        {CsvEntity::StaticPoints,
         std::string(sampleStaticPoints())
             .replace(sampleStaticPoints().find(",0.4\n"), 5, ",inf\n"),
         "twist_deg = inf"},
        {CsvEntity::Specimens, "code,layup,kind,free_length_mm,chord_mm\nP-9,[0]s,plate,-3,76\n",
         "specimens CSV line 2 free_length_mm = -3: must be positive"},
    };
    for (const auto& k : cases) {
        const auto before = exportCsv(c, k.e == CsvEntity::Frame ? CsvEntity::Materials : k.e);
        try {
            importCsv(c, k.e, k.text);
            ADD_FAILURE() << "accepted " << k.needle;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(k.needle), std::string::npos) << e.what();
        }
        EXPECT_EQ(exportCsv(c, k.e), before) << k.needle;
    }
    EXPECT_EQ(rows(c, "test_series"), 0);
}

TEST_P(CsvImport, FrameCsvRoundTripsThroughTheDatabase) {
    const std::string dir = std::string(FLUTTERLAB_SHARED_DIR) + "/data/mcalister";
    const std::string text = dbtest::slurp(dir + "/frame_8019.csv");
    if (text.empty()) GTEST_SKIP() << "no NASA frames at " << dir;
    const dbtest::Target a{target("frame")};
    Database d(a.path);
    importCsv(d.connection(), CsvEntity::Frame, text, dir + "/frame_8019.csv");
    const auto original = aero::parseAirfoilFrame(text, "8019");
    const auto stored = AirfoilRepository(d.connection()).frame("8019");
    ASSERT_TRUE(stored);
    ASSERT_EQ(stored->cl.size(), original.cl.size());
    for (size_t i = 0; i < original.cl.size(); ++i)
        EXPECT_EQ(stored->cl[i].value, original.cl[i].value);
    EXPECT_EQ(stored->source, original.source);
    EXPECT_EQ(exportFrameCsv(d.connection(), "8019"), aero::formatAirfoilFrame(original));
    EXPECT_THROW(importCsv(d.connection(), CsvEntity::Frame, text, "frame_8019.csv"),
                 InputError);  // exists
}

// Randomly damaged CSV for every importer: either a clean import or InputError/DbError, never
// a crash, another exception type or a partial write.
TEST_P(CsvImport, FuzzedInputNeverCrashesOrWritesPartially) {
    const dbtest::Target a{target("fuzz")};
    Database d(a.path);
    auto& c = d.connection();
    dbtest::fillBundled(c);
    const std::string frame = "# frame\n# chord_m=0.61 mach=0.3 reduced_frequency=0.1 "
                              "alpha_mean_deg=10 alpha_amplitude_deg=10\n"
                              "quantity,alpha_deg,value\ncl,1,0.1\ncl,2,0.2\ncm,1,-0.01\n";
    const std::vector<std::pair<CsvEntity, std::string>> seeds = {
        {CsvEntity::Materials,
         dbtest::slurp(std::string(FLUTTERLAB_SOURCE_DIR) + "/resources/materials.csv")},
        {CsvEntity::Specimens, exportCsv(c, CsvEntity::Specimens)},
        {CsvEntity::Gauges, sampleGauges()},
        {CsvEntity::StaticPoints, sampleStaticPoints()},
        {CsvEntity::Runs, runsCsv(4)},
        {CsvEntity::Frame, frame}};
    const char* tables[] = {"materials",    "specimens",      "strain_gauges",
                            "static_tests", "static_points",  "test_series",
                            "runs",         "airfoil_frames", "airfoil_loop_points"};
    auto snapshot = [&] {
        std::vector<std::int64_t> v;
        for (const char* t : tables) v.push_back(rows(c, t));
        return v;
    };
    std::mt19937 rng(20261214);
    const std::string alphabet = ",\"\n\r#-+.e0123456789 xµ\xff\x00";
    int accepted = 0, refused = 0;
    for (const auto& [entity, seed] : seeds) {
        for (int iter = 0; iter < 60; ++iter) {
            std::string s = seed;
            const int edits = 1 + static_cast<int>(rng() % 4);
            for (int k = 0; k < edits && !s.empty(); ++k) {
                const size_t pos = rng() % s.size();
                switch (rng() % 4) {
                case 0: s[pos] = alphabet[rng() % alphabet.size()]; break;
                case 1: s.erase(pos, 1 + rng() % 8); break;
                case 2: s.insert(pos, 1, alphabet[rng() % alphabet.size()]); break;
                case 3: s = s.substr(0, pos); break;
                }
            }
            const auto before = snapshot();
            try {
                importCsv(c, entity, s, "fuzz_" + std::to_string(iter) + ".csv");
                ++accepted;
            } catch (const InputError&) {
                ++refused;
                EXPECT_EQ(snapshot(), before) << toString(entity) << " partial write for:\n" << s;
            } catch (const DbError&) {
                ++refused;
                EXPECT_EQ(snapshot(), before) << toString(entity) << " partial write for:\n" << s;
            }
        }
    }
    EXPECT_GT(refused, 0);
    EXPECT_GT(accepted,
              0);  // some damage is harmless (e.g. a changed digit): both paths are exercised
    EXPECT_EQ(accepted + refused, 360);
    EXPECT_EQ(checkDatabase(a.path).integrity, "ok");
}
