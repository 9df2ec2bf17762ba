// The correlation report's requirements end to end through the CLI (docs/cli/report.md), on a copy
// of the test tree's demo database into which `flutterlab import specimen` adds a specimen named
// <b>"O'Brien" & co<b> (W-0290's exported records under that code) with a series without
// runs and a series of W-0290's runs whose model options let the harmonic balance take one
// Newton iteration only (it cannot converge).
#include "CliRunner.h"
#include "DemoRecords.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <gtest/gtest.h>

using namespace demotest;
using clitest::runCli;

namespace {

// Markup, quotes and an ampersand; no '/', which a specimen code may not hold (it names files).
const std::string kNasty = "<b>\"O'Brien\" & co<b>";
const std::string kHeadless = "env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM";

std::string pdfText(const std::string& pdf) {
    const std::string txt = pdf + ".txt";
    if (std::system(("pdftotext -raw " + clitest::shellQuote(pdf) + " " + clitest::shellQuote(txt))
                        .c_str()) != 0)
        return {};
    return clitest::slurp(txt);
}
int pdfPages(const std::string& pdf) {
    const std::string info = pdf + ".info";
    if (std::system(
            ("pdfinfo " + clitest::shellQuote(pdf) + " >" + clitest::shellQuote(info)).c_str()) !=
        0)
        return -1;
    const std::string s = clitest::slurp(info);
    const auto at = s.find("Pages:");
    return at == std::string::npos ? -1 : std::stoi(s.substr(at + 6));
}

class ReportRequirements : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir_ = new QTemporaryDir;
        db_ = dir_->filePath("lab.flab").toStdString();
        ASSERT_TRUE(QFile::copy(FLUTTERLAB_TEST_DEMO_DB, QString::fromStdString(db_)));
        QJsonObject doc = exportSpecimen(db_, "W-0290", dir_->path());
        ASSERT_FALSE(doc.isEmpty());
        QJsonObject spec = doc["specimen"].toObject();
        spec["code"] = QString::fromStdString(kNasty);
        doc["specimen"] = spec;
        const QJsonArray series = doc["series"].toArray();
        ASSERT_FALSE(series.isEmpty());
        QJsonObject empty = series[0].toObject(), noBoundary = series[0].toObject();
        empty["name"] = "nasty empty";
        empty["runs"] = QJsonArray();
        noBoundary["name"] = "nasty no boundary";
        noBoundary["model_options"] = QJsonObject{{"newton_max_iterations", 1}};
        doc["series"] = QJsonArray{empty, noBoundary};
        QFile f(dir_->filePath("nasty.json"));
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(QJsonDocument(doc).toJson());
        f.close();
        const auto r = runCli({"import", "specimen", "--db", db_, f.fileName().toStdString()});
        ASSERT_EQ(r.code, 0) << r.err;
    }
    static void TearDownTestSuite() { delete dir_; }
    static std::string path(const std::string& name) {
        return dir_->filePath(QString::fromStdString(name)).toStdString();
    }
    static std::string write(const std::string& scope, const std::string& name,
                             const std::string& format, const std::string& out) {
        const auto r = runCli({"report", "--db", db_, scope, name, "--format", format, "--out", out,
                               "--date", "2024-06-01"},
                              kHeadless);
        EXPECT_EQ(r.code, 0) << r.err;
        return out;
    }
    static QTemporaryDir* dir_;
    static std::string db_;
};
QTemporaryDir* ReportRequirements::dir_ = nullptr;
std::string ReportRequirements::db_;

}  // namespace

TEST_F(ReportRequirements, NastySpecimenNameAppearsLiterallyInHtmlAndPdf) {
    const std::string html =
        clitest::slurp(write("--specimen", kNasty, "html", path("nasty.html")));
    // Escaped once (& < > " '), so that a browser shows the name literally.
    EXPECT_NE(html.find("&lt;b&gt;&quot;O&#39;Brien&quot; &amp; co&lt;b&gt;"), std::string::npos);
    EXPECT_EQ(html.find(kNasty), std::string::npos);
    EXPECT_EQ(html.find("&amp;amp;"), std::string::npos);  // not escaped twice
    const std::string text = pdfText(write("--specimen", kNasty, "pdf", path("nasty.pdf")));
    EXPECT_NE(text.find("Correlation report: " + kNasty), std::string::npos) << text;
    EXPECT_NE(text.find("Specimen " + kNasty), std::string::npos);
    EXPECT_EQ(text.find("&amp;"), std::string::npos);
}

TEST_F(ReportRequirements, SeriesWithNoRunsSaysSo) {
    const std::string text = pdfText(write("--series", "nasty empty", "pdf", path("empty.pdf")));
    EXPECT_NE(
        text.find("Series nasty empty has no runs: there is no wind-tunnel data to correlate."),
        std::string::npos)
        << text;
    EXPECT_NE(text.find("This series has no runs."), std::string::npos);
    EXPECT_NE(text.find("Series 'nasty empty' has no runs: nothing to correlate"),
              std::string::npos);
    EXPECT_EQ(text.find("Flutter speed per root angle"), std::string::npos);
}

TEST_F(ReportRequirements, NonConvergedPredictionIsReportedAsSuchNeverAsANumber) {
    const auto rep = writeCsvReport(db_, "--series", "nasty no boundary",
                                    QString::fromStdString(path("nc")), kHeadless);
    ASSERT_TRUE(rep.error.empty()) << rep.error;
    for (const char* slug : {"flutter-speed-per-root-angle", "flutter-frequency-per-root-angle"}) {
        const auto* t = rep.find(slug);
        ASSERT_TRUE(t && !t->rows.empty()) << slug;
        for (const auto& row : t->rows) {
            EXPECT_TRUE(isNumber(row[2])) << "the measurement stays: " << row[2];
            for (int i : {1, 3, 4}) {
                EXPECT_EQ(row[i].rfind("n/a — not converged", 0), 0u) << row[i];
                EXPECT_FALSE(isNumber(row[i]));
            }
        }
    }
    for (const auto& t : rep.tables)
        if (t.isComparison()) expectConsistentDifferences(t);
    const std::string text = pdfText(write("--series", "nasty no boundary", "pdf", path("nc.pdf")));
    EXPECT_NE(text.find("Did not converge: series 'nasty no boundary': flutter boundary"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("Root angle Predicted [m/s] Measured [m/s] Difference [m/s] Difference "
                        "[%]\n2.00° n/a — not"),
              std::string::npos);
}

TEST_F(ReportRequirements, PdftoppmRendersEveryPage) {
    const std::string pdf = write("--specimen", "W-0290", "pdf", path("w.pdf"));
    const int pages = pdfPages(pdf);
    ASSERT_GE(pages, 3);
    QDir().mkpath(QString::fromStdString(path("png")));
    const std::string err = path("pdftoppm.err");
    const int code =
        std::system(("pdftoppm -r 20 -png " + clitest::shellQuote(pdf) + " " +
                     clitest::shellQuote(path("png/page")) + " 2>" + clitest::shellQuote(err))
                        .c_str());
    EXPECT_EQ(code, 0);
    EXPECT_EQ(clitest::slurp(err), "");
    EXPECT_EQ(QDir(QString::fromStdString(path("png"))).entryList({"page*.png"}).size(), pages);
    // The demo campaign's records carry simulated = true (schema 3): notes and title block say so.
    const std::string text = pdfText(pdf);
    EXPECT_NE(
        text.find("Data SIMULATED (simulated rig, not measured): 25 static tests, 1 vibration "
                  "test, 2 series"),
        std::string::npos)
        << text;
    EXPECT_NE(text.find("Simulated data: series 'SIMULATED W-0290 root angle 2 deg' is simulated"),
              std::string::npos);
    EXPECT_NE(text.find("Simulated data: calibration version 1 (bending) is simulated"),
              std::string::npos);
    EXPECT_NE(text.find("Simulated data: static test"), std::string::npos);
    EXPECT_NE(text.find("Simulated data: vibration test"), std::string::npos);
}

TEST_F(ReportRequirements, SameDatabaseGivesIdenticalHtmlAndPdfBytesAcrossRuns) {
    // (Byte-identical CSV and identical PDF text across two runs:
    // ReportCli.SpecimenReportIsReproducibleHeadless.) Two processes: the PDF engine's font order
    // no longer follows the per-process hash seed.
    EXPECT_EQ(clitest::slurp(write("--specimen", "P-0290", "html", path("1.html"))),
              clitest::slurp(write("--specimen", "P-0290", "html", path("2.html"))));
    const std::string p1 = clitest::slurp(write("--specimen", "P-0290", "pdf", path("1.pdf")));
    ASSERT_GT(p1.size(), 1000u);
    EXPECT_TRUE(p1 == clitest::slurp(write("--specimen", "P-0290", "pdf", path("2.pdf"))));
}

TEST_F(ReportRequirements, RebuiltDemoDatabaseGivesTheGoldenTablesAndTheSameDatabaseSha) {
    // The demo database rebuilt from scratch (without the frames), twice: its written_at stamps
    // are fixed to the rig's date (db::kDemoWriteTime), so the two files, their SHA-256 and with
    // it the reports' title blocks are the same; the tables are the golden bytes.
    const std::string rebuilt = path("rebuilt/demo.flab"), again = path("rebuilt-again/demo.flab");
    for (const auto& db : {rebuilt, again}) {
        const auto r = runCli({"db", "demo", "--db", db, "--frames-dir", "/nonexistent/frames"});
        ASSERT_EQ(r.code, 0) << r.err;
    }
    const auto rep =
        writeCsvReport(rebuilt, "--specimen", "W-0290", QString::fromStdString(path("tb")));
    ASSERT_FALSE(rep.tables.empty()) << rep.error;
    EXPECT_EQ(rep.goldenText, clitest::slurp(FLUTTERLAB_SOURCE_DIR
                                             "/tests/ui/golden/demo_specimen_W-0290_tables.csv"));
    auto sha = [](const std::string& db) {
        const auto x = runCli({"report", "--db", db, "--specimen", "P-0290", "--format", "csv",
                               "--out", db + ".csv", "--json", "--date", "2024-06-01"});
        return QJsonDocument::fromJson(QByteArray::fromStdString(x.out))
            .object()["database_sha256"]
            .toString();
    };
    const QString a = sha(rebuilt), b = sha(again);
    EXPECT_EQ(a.size(), 64);
    EXPECT_EQ(a, b);
    EXPECT_EQ(clitest::slurp(rebuilt), clitest::slurp(again));
}
