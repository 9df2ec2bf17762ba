// The data boundary of the CSV importers (docs/database.md, "CSV files"): a UTF-8 byte-order
// mark and CRLF line ends are accepted by every importer; an unknown column is refused in every
// format; numbers are decimal and integers are integers; a refusal names the cell and the value
// as typed, in the unit typed; a file with no data row gets one answer; rows are read, validated
// and stored one at a time, so a bad row is refused before the rest of the file is read. Every
// refusal leaves the database as it was.
#include "Backends.h"
#include "Fixtures.h"
#include "TestDb.h"
#include "core/common/Error.h"
#include "db/Acquisition.h"
#include "db/Database.h"
#include "db/LabCsv.h"
#include "db/SpecimenJson.h"
#include "db/VibrationCsv.h"
#include "db/VibrationRepository.h"

#include <gtest/gtest.h>

#include <functional>
#include <sstream>
#include <streambuf>

using namespace flutter;
using namespace flutter::db;

namespace {

std::string source(const std::string& rel) {
    return dbtest::slurp(std::string(FLUTTERLAB_SOURCE_DIR) + "/" + rel);
}

std::string gaugesCsv(const std::string& location = "\"root, upper skin\"") {
    return "specimen,channel,model,serial,gauge_factor,bridge_type,excitation_V,amplifier_gain,"
           "spanwise_position_mm,location,calibration_due\n"
           "P-0290,bending,CEA-06,G1,2.09,half,5,100,12.5," +
           location +
           ",2027-01-31\n"
           "P-0290,torsion,CEA-06,G2,2.1,full,5,250,12.5,root 45°,\n";
}
std::string staticCsv() {
    return "specimen,test,date,operator,load_chord_fraction,output_unit,point,load_N,weights_g,"
           "pointer_leading_mm,pointer_trailing_mm,bending_output,torsion_output,deflection_mm,"
           "twist_deg\n"
           "P-0290,bend 1,2026-02-01,Ann,0.25,mV/V,0,,0,0,0,0,0,0,0\n"
           "P-0290,bend 1,2026-02-01,Ann,0.25,mV/V,1,,50,1.2,1.3,0.12,-0.01,1.25,0.2\n";
}
std::string runsCsv(const std::string& airTemperatureC = "21.5") {
    return "series,specimen,series_kind,sequence,started_at,ended_at,status,velocity_m_s,"
           "air_temperature_C,root_angle_deg,output_unit,tip_deflection_mean_mm\n"
           "V sweep,W-0290,constant_root_angle,0,2026-03-01T08:00:00Z,2026-03-01T08:01:00Z,"
           "complete,10," +
           airTemperatureC +
           ",5,mV/V,3.2\n"
           "V sweep,W-0290,constant_root_angle,1,2026-03-01T08:02:00Z,2026-03-01T08:03:00Z,"
           "complete,11,21.5,5,mV/V,3.3\n";
}
std::string specimensCsv(const std::string& plies = "6", const std::string& chord = "76") {
    return "code,layup,kind,free_length_mm,chord_mm,plies,notes\n"
           "X-1,[0_2/90]s,plate,305," +
           chord + "," + plies + ",\"first, \"\"plate\"\"\"\nX-2,[0/90]s,plate,300,76,4,\n";
}
std::string resourcesSpecimensCsv(const std::string& plies = "4") {
    return "id,layup,kind,free_length_m,chord_m,plies,fairing,fairing_start_fraction,notes\n"
           "R-1,[0/90]s,plate,0.305,0.076," +
           plies + ",none,,\n";
}
std::string vibrationCsv() {
    return "specimen,date,method,mode,frequency_hz,damping_ratio,notes\n"
           "W-0290,2026-02-02,sweep,1B,9.5,0.01,\n"
           "W-0290,2026-02-02,sweep,1T,41,,\n";
}
std::string frameCsv() {
    return "# NACA 0012 pitching, a few points\n"
           "# chord_m=0.61 mach=0.035 reduced_frequency=0.104 alpha_mean_deg=10.00 "
           "alpha_amplitude_deg=9.90\n"
           "quantity,alpha_deg,value\n"
           "cl,0.1443,0.15089\ncl,0.6718,0.20086\ncm,0.1443,-0.01\ncd,0.1443,0.02\n";
}
// Measured shape points of the vibration test `id` (stored by vibrationCsv()).
std::string modeShapesCsv(std::int64_t id) {
    const std::string t = std::to_string(id);
    return "specimen,test,mode,x_mm,y_mm,amplitude\n"
           "W-0290," +
           t + ",1B,100,20,0.25\nW-0290," + t + ",1B,200,20,0.6\n";
}

// Windows' form of a text: CRLF line ends and a UTF-8 byte-order mark in front.
std::string windows(const std::string& lf) {
    std::string out = "\xEF\xBB\xBF";
    for (char ch : lf) {
        if (ch == '\n') out += '\r';
        out += ch;
    }
    return out;
}

std::string refusal(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    } catch (const DbError& e) {
        return std::string("DbError: ") + e.what();
    }
    return "accepted";
}

std::int64_t count(Connection& c, const char* table) {
    Statement st(c, (std::string("SELECT count(*) FROM ") + table).c_str());
    st.step();
    return st.getInt(0);
}

// Everything a database holds as the exports write it (the independent view of what is stored).
std::string everything(Connection& c) {
    std::string all;
    for (auto e : {CsvEntity::Materials, CsvEntity::Specimens, CsvEntity::Gauges,
                   CsvEntity::StaticPoints, CsvEntity::Runs, CsvEntity::ModeShapes})
        all += exportCsv(c, e);
    for (const char* t : {"vibration_tests", "airfoil_frames"})
        all += std::string(t) + " " + std::to_string(count(c, t)) + "\n";
    return all;
}

// A fresh database with what an entity's rows refer to: nothing for materials, the bundled
// materials for specimens, the bundled materials and specimens (and a vibration test of
// W-0290, id 1) for the others.
struct Db {
    Database db;
    Connection& c;
    // `path`: a new database of the backend under test (BothBackends::target).
    Db(CsvEntity e, const std::string& path) : db(path), c(db.connection()) {
        if (e == CsvEntity::Materials) return;
        if (e == CsvEntity::Specimens) {
            MaterialRepository mr(c);
            for (const auto& m : laminate::MaterialLibrary::bundled().plies) mr.insert(m);
            for (const auto& m : laminate::MaterialLibrary::bundled().isotropic) mr.insert(m);
            return;
        }
        dbtest::fillBundled(c);
        importVibrationCsv(c, vibrationCsv());
    }
};

struct Sample {
    CsvEntity entity;
    std::string text;
};
std::vector<Sample> samples() {
    return {{CsvEntity::Materials, source("resources/materials.csv")},
            {CsvEntity::Specimens, specimensCsv()},
            {CsvEntity::Specimens, resourcesSpecimensCsv()},
            {CsvEntity::Gauges, gaugesCsv()},
            {CsvEntity::StaticPoints, staticCsv()},
            {CsvEntity::Runs, runsCsv()},
            {CsvEntity::ModeShapes, modeShapesCsv(1)},
            {CsvEntity::Frame, frameCsv()}};
}

}  // namespace

// Spreadsheet programs on Windows write a byte-order mark and CRLF: the same records arrive as
// from the LF file (compared through the exports, byte for byte), in every CSV importer.
namespace {
class CsvImportBoundary : public dbtest::BothBackends {};
INSTANTIATE_BOTH_BACKENDS(CsvImportBoundary);
}  // namespace

TEST_P(CsvImportBoundary, ByteOrderMarkAndCrlfAreAcceptedByEveryImporter) {
    for (const auto& s : samples()) {
        Db unix(s.entity, target("lf")), win(s.entity, target("crlf"));
        const auto a = importCsv(unix.c, s.entity, s.text, "frame_1.csv");
        const auto b = importCsv(win.c, s.entity, windows(s.text), "frame_1.csv");
        EXPECT_EQ(a.records, b.records) << toString(s.entity);
        EXPECT_GT(b.records, 0) << toString(s.entity);
        EXPECT_EQ(everything(win.c), everything(unix.c)) << toString(s.entity);
    }
    // A quoted field keeps its own line break as written (CRLF inside quotes is data).
    Db win(CsvEntity::Gauges, target("crlfq"));
    importCsv(win.c, CsvEntity::Gauges, windows(gaugesCsv("\"root, upper\nskin\"")));
    EXPECT_EQ(GaugeRepository(win.c).forSpecimen("P-0290").at(0).location, "root, upper\r\nskin");
    // The vibration importer too.
    Db v1(CsvEntity::Gauges, target("vib1")), v2(CsvEntity::Gauges, target("vib2"));
    EXPECT_EQ(importVibrationCsv(v2.c, windows(vibrationCsv())).size(),
              importVibrationCsv(v1.c, vibrationCsv()).size());
    EXPECT_EQ(VibrationRepository(v2.c).find(2)->modes.at(1).label, "1T");
}

// docs/database.md: an unknown column is an error in every format (a unit typo such as
// free_length_m for free_length_mm would otherwise be dropped silently).
TEST_P(CsvImportBoundary, UnknownColumnsAreRefusedInEveryFormat) {
    for (const auto& s : samples()) {
        if (s.entity == CsvEntity::Frame) continue;  // a fixed three-column format, below
        Db d(s.entity, target("unknown"));
        const std::string before = everything(d.c);
        // The header is checked before any row is read.
        std::string text = s.text;
        text.insert(text.find('\n'), ",colour");
        EXPECT_EQ(refusal([&] { importCsv(d.c, s.entity, text); }),
                  toString(s.entity) +
                      " CSV header = colour: is not a known column (see docs/database.md)")
            << text;
        EXPECT_EQ(everything(d.c), before);
    }
    Db d(CsvEntity::Gauges, target("unknownv"));
    EXPECT_EQ(refusal([&] {
                  importVibrationCsv(d.c,
                                     "specimen,date,method,mode,frequency_Hz\n"
                                     "W-0290,2026-02-02,sweep,1B,9.5\n",
                                     "vib.csv");
              }),
              "vib.csv header = frequency_Hz: is not a known column "
              "(specimen,date,method,mode,frequency_hz,damping_ratio,notes)");
    EXPECT_EQ(refusal([&] {
                  importCsv(d.c, CsvEntity::Frame,
                            "# chord_m=0.61 mach=0.035 reduced_frequency=0.104 "
                            "alpha_mean_deg=10 alpha_amplitude_deg=9.9\n"
                            "quantity,alpha_deg,value,colour\ncl,1,0.2,blue\n",
                            "frame_2.csv");
              }),
              "frame 2 line 2 = quantity,alpha_deg,value,colour: must have three fields: "
              "quantity,alpha_deg,value");
    EXPECT_EQ(count(d.c, "vibration_tests"), 1);
    EXPECT_EQ(count(d.c, "airfoil_frames"), 0);
}

// Numbers are decimal text (numtext::parseDouble); counts are integers (numtext::parseInteger),
// refused rather than truncated or overflowed, in both specimens formats.
TEST_P(CsvImportBoundary, HexAndNonIntegerCountsAreRefusedNamingTheCell) {
    Db d(CsvEntity::Specimens, target("numbers"));
    const std::string decimal = "must be a number (decimal, '.' as the decimal point: no hex, no "
                                "decimal comma, no thousands separator)";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {specimensCsv("6", "0x5F0"), "specimens CSV line 2 chord_mm = 0x5F0: " + decimal},
        {specimensCsv("6", "7,6"), "specimens CSV line 2 fields = 8: must equal the header's 7"},
        {specimensCsv("6", "\"7,6\""), "specimens CSV line 2 chord_mm = 7,6: " + decimal},
        {specimensCsv("6.7"),
         "specimens CSV line 2 plies = 6.7: must be an integer (no fraction or exponent)"},
        {specimensCsv("1e10"),
         "specimens CSV line 2 plies = 1e10: must be an integer (no fraction or exponent)"},
        {specimensCsv("0x6"), "specimens CSV line 2 plies = 0x6: must be a decimal integer"},
        {specimensCsv("10000000000"),
         "specimens CSV line 2 plies = 10000000000: must be an integer in [-2147483648, "
         "2147483647]"},
        {specimensCsv("99999999999999999999"),
         "specimens CSV line 2 plies = 99999999999999999999: must be an integer within ±9.2e18"},
        {resourcesSpecimensCsv("6.7"),
         "specimens CSV line 2 plies = 6.7: must be an integer (no fraction or exponent)"},
        {resourcesSpecimensCsv("1e10"),
         "specimens CSV line 2 plies = 1e10: must be an integer (no fraction or exponent)"},
    };
    for (const auto& [text, message] : cases)
        EXPECT_EQ(refusal([&] { importCsv(d.c, CsvEntity::Specimens, text); }), message);
    EXPECT_EQ(count(d.c, "specimens"), 0);
    // A calibration id is an integer too.
    Db r(CsvEntity::Runs, target("ids"));
    std::string runs = runsCsv();
    runs.replace(runs.find(",tip_deflection_mean_mm\n"), 24,
                 ",tip_deflection_mean_mm,bending_calibration_id\n");
    runs.replace(runs.find(",3.2\n"), 5, ",3.2,1.5\n");
    runs.replace(runs.find(",3.3\n"), 5, ",3.3,\n");
    EXPECT_EQ(refusal([&] { importCsv(r.c, CsvEntity::Runs, runs); }),
              "runs CSV line 2 bending_calibration_id = 1.5: must be an integer (no fraction or "
              "exponent)");
    EXPECT_EQ(count(r.c, "runs"), 0);
}

// A value converted from a lab unit is named by its column and its text as typed, in that unit.
TEST_P(CsvImportBoundary, RefusalsNameTheValueAsTypedInTheUnitTyped) {
    Db r(CsvEntity::Runs, target("typed"));
    EXPECT_EQ(refusal([&] { importCsv(r.c, CsvEntity::Runs, runsCsv("-300")); }),
              "runs CSV line 2 air_temperature_C = -300: must be above absolute zero (-273.15 °C)");
    EXPECT_EQ(refusal([&] { importCsv(r.c, CsvEntity::Runs, runsCsv("-273.15")); }),
              "runs CSV line 2 air_temperature_C = -273.15: must be above absolute zero "
              "(-273.15 °C)");
    // -5 °C is a cold day, not an error.
    EXPECT_EQ(importCsv(r.c, CsvEntity::Runs, runsCsv("-5")).records, 2);
    EXPECT_EQ(count(r.c, "runs"), 2);

    Db s(CsvEntity::Specimens, target("typed_mm"));
    EXPECT_EQ(refusal([&] { importCsv(s.c, CsvEntity::Specimens, specimensCsv("6", "-76")); }),
              "specimens CSV line 2 chord_mm = -76: must be positive");
    EXPECT_EQ(count(s.c, "specimens"), 0);

    Db g(CsvEntity::Gauges, target("typed_g"));
    std::string st = staticCsv();
    st.replace(st.find(",50,1.2"), 7, ",-50,1.2");
    EXPECT_EQ(refusal([&] { importCsv(g.c, CsvEntity::StaticPoints, st); }),
              "static-points CSV line 3 weights_g = -50: must be finite and >= 0");
    EXPECT_EQ(count(g.c, "static_tests"), 0);
}

// The one answer for a file with no data row, whatever the importer (docs/database.md, "CSV
// files"): refused, naming the source; nothing is written.
TEST_P(CsvImportBoundary, EmptyAndHeaderOnlyFilesGetOneAnswerFromEveryImporter) {
    const std::string rule = "holds no data rows: a file needs its header row and at least one "
                             "data row (nothing was imported)";
    for (const auto& s : samples()) {
        Db d(s.entity, target("nodata"));
        const std::string before = everything(d.c);
        // The header row (with a frame's comment and parameter lines before it).
        const size_t body = s.entity == CsvEntity::Frame ? s.text.find("quantity") : 0;
        const std::string header = s.text.substr(0, s.text.find('\n', body) + 1);
        const std::string src = s.entity == CsvEntity::Frame ? "frame_3.csv" : "in.csv";
        for (const std::string& empty :
             {std::string(), std::string("\n\n"), std::string("# only a comment\r\n"),
              std::string("\xEF\xBB\xBF")})
            EXPECT_EQ(refusal([&] { importCsv(d.c, s.entity, empty, src); }),
                      src + " = empty file: " + rule)
                << toString(s.entity);
        for (const std::string& headerOnly : {header, windows(header), header + "\n# end\n"})
            EXPECT_EQ(refusal([&] { importCsv(d.c, s.entity, headerOnly, src); }),
                      src + " = header only: " + rule)
                << toString(s.entity) << ": " << headerOnly;
        EXPECT_EQ(everything(d.c), before) << toString(s.entity);
    }
    Db d(CsvEntity::Gauges, target("nodatav"));
    EXPECT_EQ(refusal([&] { importVibrationCsv(d.c, "", "v.csv"); }),
              "v.csv = empty file: " + rule);
    EXPECT_EQ(refusal([&] {
                  importVibrationCsv(
                      d.c, windows(vibrationCsv().substr(0, vibrationCsv().find('\n') + 1)),
                      "v.csv");
              }),
              "v.csv = header only: " + rule);
    EXPECT_EQ(count(d.c, "vibration_tests"), 1);
}

namespace {

// A specimens CSV of `rows` data rows made on demand, never held whole, counting the bytes the
// importer has taken; row `bad` (1-based, 0 = none) has a negative chord.
class SpecimenStream : public std::streambuf {
public:
    SpecimenStream(long rows, long bad) : rows_(rows), bad_(bad) {
        line_ = "code,layup,kind,free_length_mm,chord_mm,plies,notes\n";
        setg(line_.data(), line_.data(), line_.data() + line_.size());
    }
    std::size_t taken() const { return taken_ + std::size_t(gptr() - eback()); }

protected:
    int_type underflow() override {
        taken_ += line_.size();
        if (next_ > rows_) return traits_type::eof();
        line_ = "S-" + std::to_string(next_) + ",[0_2/90]s,plate,305," +
                (next_ == bad_ ? "-76" : "76") + ",6,a note to make the row longer\n";
        ++next_;
        setg(line_.data(), line_.data(), line_.data() + line_.size());
        return traits_type::to_int_type(line_[0]);
    }

private:
    long rows_, bad_, next_ = 1;
    std::string line_;
    std::size_t taken_ = 0;
};

}  // namespace

// Rows are validated as they are read: a bad row early in a long file is refused once the reader
// reaches it (one 64 KiB block later at most), not after the whole file has been read and
// parsed; a good long file is imported from the stream in one transaction.
TEST_P(CsvImportBoundary, RowsAreValidatedAndStoredAsTheyAreRead) {
    Db d(CsvEntity::Specimens, target("stream"));
    SpecimenStream bad(200000, 100);  // ~14 MB
    std::istream badIn(&bad);
    EXPECT_EQ(refusal([&] { importCsvStream(d.c, CsvEntity::Specimens, badIn, "big.csv"); }),
              "big.csv CSV line 101 chord_mm = -76: must be positive");
    EXPECT_LT(bad.taken(), 100 * 80 + 2 * 65536u);
    EXPECT_EQ(count(d.c, "specimens"), 0);

    SpecimenStream late(20000, 20000);  // the last row is bad: all rows stored, then undone
    std::istream lateIn(&late);
    EXPECT_EQ(refusal([&] { importCsvStream(d.c, CsvEntity::Specimens, lateIn, "big.csv"); }),
              "big.csv CSV line 20001 chord_mm = -76: must be positive");
    EXPECT_EQ(count(d.c, "specimens"), 0);

    SpecimenStream good(20000, 0);
    std::istream goodIn(&good);
    EXPECT_EQ(importCsvStream(d.c, CsvEntity::Specimens, goodIn, "big.csv").records, 20000);
    EXPECT_EQ(count(d.c, "specimens"), 20000);
    EXPECT_EQ(SpecimenRepository(d.c).find("S-20000")->chord, 0.076);
}

// Storing a time history for a run that is not in the database names the run, instead of
// SQLite's "FOREIGN KEY constraint failed".
TEST_P(CsvImportBoundary, AMissingRunIsNamed) {
    Db d(CsvEntity::Gauges, target("norun"));
    signal::TimeHistory h;
    h.sampleRateHz = 100;
    h.channels.push_back({"bending", "V", {0.1, 0.2, 0.3}});
    EXPECT_EQ(refusal([&] { storeRunHistory(d.c, 999, h); }),
              "run id = 999: run 999 does not exist in this database");
    EXPECT_EQ(refusal([&] { requireStoredRun(d.c, 999); }),
              "run id = 999: run 999 does not exist in this database");
    EXPECT_EQ(count(d.c, "time_histories"), 0);
}

// A specimen document's counts are integers too: a plies of 6.7 was truncated to 6, and
// 1e10 overflowed int, before; now each is refused and nothing is stored.
TEST_P(CsvImportBoundary, SpecimenJsonCountsAreIntegers) {
    Db from(CsvEntity::Gauges, target("json_from"));
    const std::string doc = exportSpecimenJson(from.c, "P-0290");
    const std::string plies = "\"plies\": 6";
    ASSERT_NE(doc.find(plies), std::string::npos) << doc;
    for (const auto& [typed, message] : std::vector<std::pair<std::string, std::string>>{
             {"6.7", "plies = 6.7: must be an integer within ±2147483647"},
             {"1e10", "plies = 1e+10: must be an integer within ±2147483647"},
             {"06", "JSON text at offset"}}) {
        Db to(CsvEntity::Specimens, target("json_to"));
        std::string bad = doc;
        bad.replace(bad.find(plies), plies.size(), "\"plies\": " + typed);
        EXPECT_EQ(refusal([&] { importSpecimenJson(to.c, bad); }).substr(0, message.size()),
                  message);
        EXPECT_EQ(count(to.c, "specimens"), 0);
    }
    Db to(CsvEntity::Specimens, target("json_ok"));
    EXPECT_EQ(importSpecimenJson(to.c, doc), "P-0290");
    EXPECT_EQ(SpecimenRepository(to.c).find("P-0290")->plies, 6);
}

// A required column missing is a fault of the header, said once and without a data line
// (not "specimens CSV line 2 specimens CSV header = kind").
TEST_P(CsvImportBoundary, AMissingColumnIsNamedAsTheHeadersFault) {
    Db d(CsvEntity::Specimens, target("missing"));
    const std::string before = everything(d.c);
    EXPECT_EQ(refusal([&] { importCsv(d.c, CsvEntity::Specimens, "code,layup\r\nX,[0/90]s\r\n"); }),
              "specimens CSV header = kind: column is missing");
    EXPECT_EQ(everything(d.c), before);
}
