// `db export` as a folder (docs/database.md, "Export"): a unique, reversible file name for every
// code the record rules allow, an atomic folder, and export → import → export giving the same
// bytes for codes and notes chosen to break naive file naming and quoting.
#include "db/ExportFolder.h"
#include "Backends.h"
#include "Fixtures.h"
#include "TestDb.h"
#include "core/aero/AirfoilFrame.h"
#include "core/common/Error.h"
#include "db/AirfoilRepository.h"
#include "db/Database.h"
#include "db/LabCsv.h"
#include "db/SpecimenJson.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <dirent.h>
#include <set>
#include <sys/resource.h>
#include <sys/stat.h>

using namespace flutter;
using namespace flutter::db;

namespace {

std::vector<std::string> listing(const std::string& dir) {
    std::vector<std::string> names;
    if (DIR* d = ::opendir(dir.c_str())) {
        while (const dirent* e = ::readdir(d))
            if (std::string(e->d_name) != "." && std::string(e->d_name) != "..")
                names.push_back(e->d_name);
        ::closedir(d);
    }
    std::sort(names.begin(), names.end());
    return names;
}

struct TempFolder {
    std::string path;
    explicit TempFolder(const std::string& tag) : path(dbtest::tempPath(tag) + ".d") { clean(); }
    ~TempFolder() { clean(); }
    void clean() const {
        if (std::system(("rm -rf '" + path + "'").c_str()) != 0) ADD_FAILURE() << path;
    }
};

std::string repeat(const std::string& s, int n) {
    std::string out;
    for (int i = 0; i < n; ++i) out += s;
    return out;
}

// Codes the record rules accept (1-64 printable characters, no '/' or '\', no edge spaces)
// that the old naming ("specimen_A_B.json" for all of the first four) folded together.
std::vector<std::string> hostileCodes() {
    std::vector<std::string> v = {"A_B",
                                  "A B",
                                  "A:B",
                                  "A.B",
                                  "a%41",
                                  "%",
                                  "-",
                                  ".",
                                  "..",
                                  "翼 1",
                                  "CON",
                                  "x\"y'z<>|*?",
                                  "Ωé-µm",
                                  "a~b",
                                  "Q%5FQ",
                                  "Q_Q",
                                  "tab\u00a0nbsp",
                                  repeat("翼", 64),
                                  repeat("翼", 63) + "x"};
    std::sort(v.begin(), v.end());  // the export lists specimens by code (byte order)
    return v;
}

}  // namespace

namespace {
class ExportFolder : public dbtest::BothBackends {};
INSTANTIATE_BOTH_BACKENDS(ExportFolder);
}  // namespace

TEST(ExportNames, EveryCodeGetsItsOwnPortableNameAndDecodesBack) {
    // Hand-encoded from the ASCII and UTF-8 tables: '_' 0x5F, ' ' 0x20, ':' 0x3A, '.' 0x2E,
    // '%' 0x25, U+7FFC (翼) E7 BF BC.
    EXPECT_EQ(exportName("A_B"), "A%5FB");
    EXPECT_EQ(exportName("A B"), "A%20B");
    EXPECT_EQ(exportName("A:B"), "A%3AB");
    EXPECT_EQ(exportName("A/B"), "A%2FB");  // refused at entry today; stored earlier, kept apart
    EXPECT_EQ(exportName(".."), "%2E%2E");
    EXPECT_EQ(exportName("翼"), "%E7%BF%BC");
    EXPECT_EQ(exportName("P-0290"), "P-0290");  // the lab's codes keep their look
    std::set<std::string> names;
    for (const auto& code : hostileCodes()) {
        const std::string n = exportName(code);
        EXPECT_TRUE(names.insert(n).second) << code << " → " << n;
        EXPECT_LE(n.size(), kMaxExportNameBytes) << code;
        EXPECT_EQ(n.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                      "0123456789-%~"),
                  std::string::npos)
            << n;
        const auto back = decodeExportName(n);
        if (n.find('~') == std::string::npos) {
            ASSERT_TRUE(back) << n;
            EXPECT_EQ(*back, code);
        } else {
            EXPECT_FALSE(back) << n;  // a hashed long name does not pretend to decode
            EXPECT_GT(code.size() * 3, kMaxExportNameBytes);
        }
    }
    // Only what exportName writes decodes: one file name per code.
    for (const char* s : {"a_b", "%41", "%4", "%e7%bf%bc", "a%", "x.csv"})
        EXPECT_FALSE(decodeExportName(s)) << s;
    EXPECT_EQ(decodeExportName("8019"), std::optional<std::string>("8019"));
}

namespace {
// A database holding the bundled records and, per hostile code, a specimen with a gauge, a
// static test, a calibration, a vibration test with a mode shape, a series and runs; plus the
// NASA frame 8019 under a hostile name when the shared data is present.
bool fillHostile(Connection& c) {
    dbtest::fillBundled(c);
    const auto base = *SpecimenRepository(c).find("W-0290");
    int n = 0;
    for (const auto& code : hostileCodes()) {
        auto s = base;
        s.code = code;
        s.notes = dbtest::kNasty + "\r\n\"" + code + "\",,";
        SpecimenRepository(c).insert(s);
        GaugeRepository(c).insert(dbtest::gauge(code, "G \"1\""));
        auto t = dbtest::staticTest(code);
        t.label = "bend, \"quoted\"";
        StaticTestRepository(c).insert(t);
        CalibrationRepository(c).insert(dbtest::calibration(code, 0.01));
        auto v = dbtest::vibration(code);
        v.modes[1].shapePoints = {{0.1, 0.02, 0.5}, {0.2, 0.03, 1.0}};
        VibrationRepository(c).insert(v);
        const auto sid = SeriesRepository(c).insert(
            dbtest::series(code, "series " + std::to_string(++n) + ", \"q\""));
        for (int i = 0; i < 3; ++i) RunRepository(c).insert(dbtest::run(sid, i));
    }
    const std::string dir = std::string(FLUTTERLAB_SHARED_DIR) + "/data/mcalister";
    const std::string text = dbtest::slurp(dir + "/frame_8019.csv");
    if (text.empty()) return false;
    AirfoilRepository(c).insertFrame(aero::parseAirfoilFrame(text, "8019 α/β_1"));
    return true;
}
}  // namespace

TEST_P(ExportFolder, HostileCodesAndNotesRoundTripByteForByteThroughTheImporters) {
    const dbtest::Target a{target("exp-a")}, b{target("exp-b")}, cdb{target("exp-c")};
    TempFolder first("exp1"), again("exp2"), csvAgain("exp3");
    Database da(a.path);
    const bool frames = fillHostile(da.connection());
    const auto files = exportFolder(da.connection(), first.path);
    // Nothing lost: one document per specimen (bundled 10 + hostile), every file listed.
    const auto names = listing(first.path);
    EXPECT_EQ(names.size(), files.size());
    EXPECT_EQ(std::count_if(names.begin(), names.end(),
                            [](const std::string& n) { return n.rfind("specimen_", 0) == 0; }),
              static_cast<long>(10 + hostileCodes().size()));
    if (frames) {
        EXPECT_NE(std::find(names.begin(), names.end(), "frame_8019%20%CE%B1%2F%CE%B2%5F1.csv"),
                  names.end());
    }

    // Through the JSON importer (materials first: the documents need identical ones), in the
    // order the export lists them, then the frame importer, which names the frame from its file.
    Database dbb(b.path);
    importCsvFile(dbb.connection(), CsvEntity::Materials, first.path + "/materials.csv");
    for (const auto& f : files) {
        if (f.find("/specimen_") != std::string::npos)
            importSpecimenJson(dbb.connection(), dbtest::slurp(f));
        else if (f.find("/frame_") != std::string::npos)
            importCsvFile(dbb.connection(), CsvEntity::Frame, f);
    }
    exportFolder(dbb.connection(), again.path);
    ASSERT_EQ(listing(again.path), names);
    for (const auto& n : names)
        EXPECT_EQ(dbtest::slurp(again.path + "/" + n), dbtest::slurp(first.path + "/" + n)) << n;

    // Through the CSV importers, entity by entity.
    Database dc(cdb.path);
    for (auto e : {CsvEntity::Materials, CsvEntity::Specimens, CsvEntity::Gauges,
                   CsvEntity::StaticPoints, CsvEntity::Runs})
        importCsvFile(dc.connection(), e, first.path + "/" + toString(e) + ".csv");
    exportFolder(dc.connection(), csvAgain.path);
    for (auto e : {CsvEntity::Materials, CsvEntity::Specimens, CsvEntity::Gauges,
                   CsvEntity::StaticPoints, CsvEntity::Runs}) {
        const std::string n = "/" + toString(e) + ".csv";
        EXPECT_EQ(dbtest::slurp(csvAgain.path + n), dbtest::slurp(first.path + n)) << n;
    }
    EXPECT_NE(dbtest::slurp(first.path + "/specimens.csv").find("\"A B\""), std::string::npos);
    if (!frames) GTEST_SKIP() << "no NASA frame at ../shared/data/mcalister: frames not checked";
}

TEST_P(ExportFolder, AWriteFailingMidwayLeavesNoFolderAtAll) {
    const dbtest::Target a{target("exp-fail")};
    TempFolder parent("exp-parent");
    ASSERT_EQ(::mkdir(parent.path.c_str(), 0755), 0);
    Database d(a.path);
    dbtest::fillBundled(d.connection());
    const auto sid = SeriesRepository(d.connection()).insert(dbtest::series("W-0290", "long"));
    for (int i = 0; i < 600; ++i) RunRepository(d.connection()).insert(dbtest::run(sid, i));
    const std::string out = parent.path + "/export";
    // The kernel refuses file writes beyond 64 KiB (EFBIG; SIGXFSZ ignored): materials.csv and
    // specimens.csv fit, runs.csv (600 runs) does not. This binds root too.
    rlimit old{};
    ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
    const auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit small = old;
    small.rlim_cur = 64 * 1024;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    std::string error;
    try {
        exportFolder(d.connection(), out);
    } catch (const DbError& e) {
        error = e.what();
    }
    ::setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, oldHandler);
    EXPECT_NE(error.find("runs.csv': File too large"), std::string::npos) << error;
    EXPECT_TRUE(listing(parent.path).empty());  // neither the folder nor its temporary one
    // Without the limit the same export is complete: seven tables (k22c-fits among them) and
    // the ten specimen documents.
    EXPECT_EQ(exportFolder(d.connection(), out).size(), 7u + 10u);
}

TEST_P(ExportFolder, AFolderHoldingFilesIsRefusedAndLeftAsItWas) {
    const dbtest::Target a{target("exp-busy")};
    TempFolder dir("exp-busy");
    Database d(a.path);
    dbtest::fillBundled(d.connection());
    ASSERT_EQ(::mkdir(dir.path.c_str(), 0755), 0);
    // An empty folder is filled.
    EXPECT_EQ(exportFolder(d.connection(), dir.path + "/").size(), 7u + 10u);
    const std::string before = dbtest::slurp(dir.path + "/specimens.csv");
    try {
        exportFolder(d.connection(), dir.path);
        ADD_FAILURE() << "exported into a folder holding files";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("exists and is not empty"), std::string::npos)
            << e.what();
    }
    EXPECT_EQ(listing(dir.path).size(), 7u + 10u);
    EXPECT_EQ(dbtest::slurp(dir.path + "/specimens.csv"), before);
    // One specimen's document alone, into a new folder.
    const auto one = exportFolder(d.connection(), dir.path + "/one", std::string("P-0290"));
    ASSERT_EQ(one.size(), 1u);
    EXPECT_EQ(one[0], dir.path + "/one/specimen_P-0290.json");
    EXPECT_EQ(dbtest::slurp(one[0]), exportSpecimenJson(d.connection(), "P-0290"));
}
