// flutterlab report / demo (docs/cli/report.md), headless.
#include "CliRunner.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <gtest/gtest.h>

using clitest::runCli;

namespace {
QByteArray readAll(const QString& p) {
    QFile f(p);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}
std::string pdfText(const QString& p) {
    const std::string txt = p.toStdString() + ".txt";
    const std::string cmd =
        "pdftotext -raw " + clitest::shellQuote(p.toStdString()) + " " + clitest::shellQuote(txt);
    if (std::system(cmd.c_str()) != 0) return {};
    return clitest::slurp(txt);
}

class ReportCli : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(dir_.isValid());
        // A copy of the test tree's demo database (built once by the ctest fixture): the W-0290
        // reports do not depend on whether the NASA frames were there.
        db_ = dir_.filePath("demo.flab").toStdString();
        ASSERT_TRUE(QFile::copy(FLUTTERLAB_TEST_DEMO_DB, QString::fromStdString(db_)));
    }
    QTemporaryDir dir_;
    std::string db_;
};
}  // namespace

TEST_F(ReportCli, SpecimenReportIsReproducibleHeadless) {
    const std::string env = "env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM";
    QDir(dir_.path()).mkpath("a");
    QDir(dir_.path()).mkpath("b");
    std::vector<QStringList> csv;
    for (const char* sub : {"a", "b"}) {
        const std::string out = dir_.filePath(QString(sub) + "/r.csv").toStdString();
        auto r = runCli({"report", "--db", db_, "--specimen", "W-0290", "--format", "csv", "--out",
                         out, "--date", "2024-06-01", "--json"},
                        env);
        ASSERT_EQ(r.code, 0) << r.err;
        const auto o = clitest::jsonObject(r.out);
        EXPECT_EQ(o["scope"].toString(), "specimen");
        EXPECT_EQ(o["format"].toString(), "csv");
        EXPECT_EQ(o["database_sha256"].toString().size(), 64);
        QStringList files;
        for (const auto& f : o["files"].toArray()) files << f.toString();
        ASSERT_FALSE(files.isEmpty());
        csv.push_back(files);
    }
    ASSERT_EQ(csv[0].size(), csv[1].size());
    for (int i = 0; i < csv[0].size(); ++i)
        EXPECT_EQ(readAll(csv[0][i]), readAll(csv[1][i])) << csv[0][i].toStdString();

    std::vector<std::string> texts;
    for (const char* name : {"1.pdf", "2.pdf"}) {
        const QString out = dir_.filePath(name);
        auto r = runCli({"report", "--db", db_, "--specimen", "W-0290", "--out", out.toStdString(),
                         "--date", "2024-06-01"},
                        env);
        ASSERT_EQ(r.code, 0) << r.err;
        EXPECT_EQ(r.out, out.toStdString() + "\n");
        texts.push_back(pdfText(out));
    }
    EXPECT_EQ(texts[0], texts[1]);
    EXPECT_NE(texts[0].find("Correlation report: W-0290"), std::string::npos) << texts[0];
    EXPECT_NE(texts[0].find("Date 2024-06-01"), std::string::npos);
    // The demo database holds W-0290's simulated campaign: its tables are in the report, and
    // the report says the data are simulated.
    EXPECT_NE(texts[0].find("Natural frequencies:"), std::string::npos) << texts[0];
    EXPECT_NE(texts[0].find("Flutter speed per root angle:"), std::string::npos);
    EXPECT_NE(texts[0].find("imulated"), std::string::npos);
}

TEST_F(ReportCli, UsageAndDataErrors) {
    const std::string out = dir_.filePath("x.pdf").toStdString();
    EXPECT_EQ(runCli({"report", "--specimen", "W-0290", "--out", out}).code, 2);
    EXPECT_EQ(runCli({"report", "--db", db_, "--out", out}).code, 2);
    EXPECT_EQ(
        runCli({"report", "--db", db_, "--specimen", "W-0290", "--series", "s", "--out", out}).code,
        2);
    EXPECT_EQ(
        runCli({"report", "--db", db_, "--specimen", "W-0290", "--format", "docx", "--out", out})
            .code,
        2);
    auto r = runCli({"report", "--db", db_, "--specimen", "NOPE", "--out", out});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("NOPE"), std::string::npos) << r.err;
    EXPECT_EQ(runCli({"report", "--db", dir_.filePath("none.flab").toStdString(), "--specimen",
                      "W-0290", "--out", out})
                  .code,
              1);
    EXPECT_FALSE(QFile::exists(QString::fromStdString(out)));
}

TEST(DemoCli, WritesTheDemoDatabaseAndItsReports) {
    QTemporaryDir dir;
    const QString frames = FLUTTERLAB_SHARED_DIR "/data/mcalister";
    const bool haveFrames = QDir(frames).exists();
    auto r = runCli({"demo", "--out", dir.path().toStdString(), "--frames-dir",
                     haveFrames ? frames.toStdString() : "/nonexistent", "--date", "2024-06-01",
                     "--json"},
                    "env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM");
    ASSERT_EQ(r.code, 0) << r.err;
    const auto o = clitest::jsonObject(r.out);
    QStringList files;
    for (const auto& f : o["files"].toArray()) files << f.toString();
    ASSERT_GE(files.size(), 3);
    EXPECT_TRUE(files[0].endsWith("/demo.flab"));
    for (const auto& f : files) EXPECT_TRUE(QFile::exists(f)) << f.toStdString();
    if (haveFrames) {
        EXPECT_TRUE(files.contains(dir.filePath("reports/series-McAlister_frames.pdf")));
        EXPECT_NE(pdfText(dir.filePath("reports/series-McAlister_frames.pdf")).find("8019"),
                  std::string::npos);
    }
}
