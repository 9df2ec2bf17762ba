#include "ui/report/ReportPdf.h"
#include "ui/support/SampleReport.h"
#include "ui/support/TestSupport.h"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <gtest/gtest.h>

using namespace flutter::ui;

namespace {

QString rawPdfText(const QString& path) {
    return test::runTool("pdftotext", {"-raw", path, "-"}).out;
}

QString readText(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

class ReportPdf : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_TRUE(dir_.isValid()); }
    QString write(const ReportDocument& doc, const QString& name) {
        const QString path = dir_.filePath(name);
        QString error;
        EXPECT_TRUE(writeReportPdf(doc, path, &error)) << error.toStdString();
        return path;
    }
    QTemporaryDir dir_;
};

}  // namespace

TEST_F(ReportPdf, TablesMatchGoldenText) {
    const QString text = rawPdfText(write(test::sampleReport(), "sample.pdf"));
    const QString golden =
        readText(FLUTTERLAB_SOURCE_DIR "/tests/ui/golden/sample_report_tables.txt");
    ASSERT_FALSE(golden.isEmpty());
    // The golden block (the two comparison tables with their captions) appears verbatim.
    EXPECT_TRUE(text.contains(golden)) << "pdftotext -raw gave:\n" << text.toStdString();
}

TEST_F(ReportPdf, UserStringsAppearLiterallyAndTheTitleBlockIsComplete) {
    const QString text = rawPdfText(write(test::sampleReport(), "sample.pdf"));
    EXPECT_TRUE(text.contains("Specimen " + test::kNastySpecimen)) << text.toStdString();
    EXPECT_TRUE(text.contains("Correlation report: " + test::kNastySpecimen));
    EXPECT_TRUE(text.contains("Material Styrofoam HD-300 (assumed)"));
    EXPECT_FALSE(text.contains("&amp;"));
    EXPECT_FALSE(text.contains("&lt;"));
}

TEST_F(ReportPdf, MissingPredictionIsNotConvergedNeverANumber) {
    const QString text = rawPdfText(write(test::sampleReport(), "sample.pdf"));
    const auto line =
        QRegularExpression("^2nd bending (.*)$", QRegularExpression::MultilineOption).match(text);
    ASSERT_TRUE(line.hasMatch());
    EXPECT_EQ(line.captured(1),
              "n/a — not converged 63.00 n/a — not converged n/a — not converged");
}

TEST_F(ReportPdf, PlotsAreVectorAndPagesRender) {
    const QString path = write(test::sampleReport(), "sample.pdf");
    const QString text = rawPdfText(path);
    // Plot text (title, axis and legend labels) is PDF text, i.e. the plot is not an image.
    EXPECT_TRUE(text.contains("Tip load [N]"));
    EXPECT_TRUE(text.contains("Cubic stiffening"));
    EXPECT_TRUE(text.contains("assumed material: Styrofoam HD-300"));
    EXPECT_EQ(text.count("Tip load [N]"), 1) << "a plot must be drawn on one page only";
    const int pages = test::pdfPageCount(path);
    EXPECT_EQ(pages, 2);
    EXPECT_TRUE(text.contains(QString("page %1 of %1").arg(pages)));
    const auto r = test::runTool("pdftoppm", {"-r", "40", "-png", path, dir_.filePath("page")});
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.err.isEmpty()) << r.err.toStdString();
    for (int p = 1; p <= pages; ++p) {
        QImage img(dir_.filePath(QString("page-%1.png").arg(p)));
        ASSERT_FALSE(img.isNull()) << p;
        EXPECT_GT(test::greyVariance(img), 10.0) << p;
    }
}

TEST_F(ReportPdf, EmptySeriesSaysSo) {
    const QString path = write(test::emptySeriesReport(), "empty.pdf");
    const QString text = rawPdfText(path);
    EXPECT_TRUE(text.contains("This series has no runs.")) << text.toStdString();
    EXPECT_GE(text.count("No runs in this series."), 2);  // empty table row and empty plot
    EXPECT_EQ(test::pdfPageCount(path), 1);
    EXPECT_EQ(test::runTool("pdftoppm", {"-r", "30", "-png", path, dir_.filePath("e")}).exitCode,
              0);
}

TEST_F(ReportPdf, SameDocumentSameBytesAndGivenDate) {
    const QByteArray a = renderReportPdf(test::sampleReport());
    const QByteArray b = renderReportPdf(test::sampleReport());
    EXPECT_EQ(a, b);
    EXPECT_TRUE(a.contains("/CreationDate (D:20000101000000"));
    ReportPdfOptions o;
    o.creationDate = "20261214093000";
    const QByteArray c = renderReportPdf(test::sampleReport(), o);
    EXPECT_TRUE(c.contains("/CreationDate (D:20261214093000"));
    EXPECT_EQ(c.size(), a.size());
}

TEST_F(ReportPdf, LongTableBreaksAcrossPagesRepeatingItsHeader) {
    ReportDocument doc;
    doc.title = "Long";
    ReportTable t;
    t.caption = "Runs";
    t.headers = QStringList{"Run", "Velocity [m/s]"};
    for (int i = 1; i <= 120; ++i)
        t.rows.push_back(
            QStringList{QString("Run %1").arg(i), QString::number(10 + 0.1 * i, 'f', 1)});
    doc.addSection("Series").table(t);
    const QString path = write(doc, "long.pdf");
    const int pages = test::pdfPageCount(path);
    EXPECT_GE(pages, 2);
    const QString text = rawPdfText(path);
    EXPECT_EQ(text.count("Run Velocity [m/s]"), pages) << text.toStdString();
    EXPECT_TRUE(text.contains("Run 120 22.0"));
    EXPECT_EQ(text.count(QRegularExpression("^Run \\d+ ", QRegularExpression::MultilineOption)),
              120);
}

TEST_F(ReportPdf, UnwritablePathFailsWithMessage) {
    QString error;
    EXPECT_FALSE(writeReportPdf(test::sampleReport(), "/nonexistent-dir/r.pdf", &error));
    EXPECT_TRUE(error.contains("/nonexistent-dir/r.pdf"));
}
