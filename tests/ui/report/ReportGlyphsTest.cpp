// A character the report's font (DejaVu Sans) lacks, e.g. an emoji in a series name, is written
// in the PDF as its code point "[U+1F600]", never dropped or drawn as an empty box; the HTML
// keeps it as typed (the reader's browser has its own fonts).
#include "db/Database.h"
#include "db/SeriesRepository.h"
#include "ui/report/ReportComposer.h"
#include "ui/report/VisibleText.h"
#include "ui/support/ReportTestDatabase.h"
#include "ui/support/TestSupport.h"

#include <QFile>
#include <QTemporaryDir>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::ui;

namespace {
const QString kGrin = QString::fromUtf8("\xF0\x9F\x98\x80");  // U+1F600 grinning face
const QString kWing = QString::fromUtf8("\xE7\xBF\xBC");      // U+7FFC, a CJK ideograph
}  // namespace

TEST(VisibleText, MissingGlyphsBecomeTheirCodePointsOthersStay) {
    EXPECT_EQ(visibleText("P-0290 " + kGrin + " wing"), "P-0290 [U+1F600] wing");
    EXPECT_EQ(visibleText(kWing), "[U+7FFC]");
    // What the reports use every day is in the font: degrees, Greek, dashes, ±, ², ·, −, …
    const QString lab = QString::fromUtf8("θ_R 2.00° ± 0.1 μm, R² · N·m − 3 – 4 … ü é");
    EXPECT_EQ(visibleText(lab), lab);
    EXPECT_EQ(visibleText("tab\there\nnext"), "tab\there\nnext");
}

TEST(VisibleText, PdfReportShowsTheCodePointOfAnEmojiInASeriesName) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString dbPath = dir.filePath("lab.flab");
    test::buildReportTestDatabase(dbPath);
    const QString name = "P-0290 " + kGrin + " gusts";
    {
        db::Database d(dbPath.toStdString());
        lab::TestSeries s;
        s.name = name.toStdString();
        s.specimenCode = "P-0290";
        s.kind = lab::SeriesKind::ConstantRootAngle;
        db::SeriesRepository(d.connection()).insert(s);
    }
    db::Database d(dbPath.toStdString());
    const ReportContext context{"2024-06-01", "lab.flab", {}};
    QStringList files, htmlFiles;
    QString error;
    ASSERT_TRUE(writeReport(d, {ReportScope::Series, name}, ReportFormat::Pdf,
                            dir.filePath("r.pdf"), context, {}, &files, &error))
        << error.toStdString();
    const QString text = test::pdfText(files.value(0));
    EXPECT_TRUE(text.contains("P-0290 [U+1F600] gusts")) << text.toStdString();
    EXPECT_FALSE(text.contains("P-0290  gusts"));  // never dropped
    ASSERT_TRUE(writeReport(d, {ReportScope::Series, name}, ReportFormat::Html,
                            dir.filePath("r.html"), context, {}, &htmlFiles, &error))
        << error.toStdString();
    QFile html(htmlFiles.value(0));
    ASSERT_TRUE(html.open(QIODevice::ReadOnly));
    EXPECT_TRUE(QString::fromUtf8(html.readAll()).contains(name));
}
