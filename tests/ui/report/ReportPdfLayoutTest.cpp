// The report's page layout read back from the PDF (pdftotext): a heading never ends a page
// alone, a table's columns are as wide as their words (no word broken across lines), numbers
// are right-aligned.
#include "ui/report/ReportPdf.h"
#include "ui/support/TestSupport.h"

#include <QRegularExpression>
#include <QTemporaryDir>
#include <gtest/gtest.h>

using namespace flutter::ui;

namespace {

QString write(const ReportDocument& doc, QTemporaryDir& dir, const QString& name) {
    const QString path = dir.filePath(name);
    QString error;
    EXPECT_TRUE(writeReportPdf(doc, path, &error)) << error.toStdString();
    return path;
}

// Sections of one-line paragraphs in varying numbers, each with a heading and a captioned
// table: with 48 headings at offsets that move by one line, some fall at the foot of a page
// unless something keeps them with what follows (checked: without it pages 2, 4, 5, 6 and 8
// end with a caption).
ReportDocument manyHeadings() {
    ReportDocument doc;
    doc.title = "Layout";
    for (int s = 1; s <= 24; ++s) {
        auto& sec = doc.addSection(QString("Heading %1").arg(s));
        for (int p = 0; p < (s * 7) % 11; ++p) sec.paragraph(QString("Note %1.%2").arg(s).arg(p));
        ReportTable t;
        t.caption = QString("Caption %1").arg(s);
        t.headers = QStringList{"Run", "Velocity [m/s]"};
        for (int r = 0; r < 1 + s % 4; ++r) t.rows.push_back({QString::number(r), "12.5"});
        sec.table(t);
    }
    return doc;
}

}  // namespace

TEST(ReportPdfLayout, NoPageEndsWithAHeading) {
    QTemporaryDir dir;
    const QString path = write(manyHeadings(), dir, "headings.pdf");
    const int pages = test::pdfPageCount(path);
    ASSERT_GE(pages, 3);
    const QRegularExpression heading("^(Heading|Caption) \\d+$");
    for (int p = 1; p <= pages; ++p) {
        const auto r = test::runTool(
            "pdftotext", {"-raw", "-f", QString::number(p), "-l", QString::number(p), path, "-"});
        QStringList lines;
        for (const auto& l : r.out.split('\n'))
            if (!l.trimmed().isEmpty() && !l.contains(" — page ")) lines << l.trimmed();
        ASSERT_FALSE(lines.isEmpty()) << p;
        EXPECT_FALSE(heading.match(lines.last()).hasMatch())
            << "page " << p << " ends with " << lines.last().toStdString();
    }
    // Nothing lost on the way: every heading and caption is printed once.
    QString all = test::runTool("pdftotext", {"-raw", path, "-"}).out;
    all.replace('\f', '\n');  // a page break starts the next page's first line
    for (int s = 1; s <= 24; ++s) {
        EXPECT_EQ(all.count(QRegularExpression(QString("^Heading %1$").arg(s),
                                               QRegularExpression::MultilineOption)),
                  1)
            << s;
        EXPECT_EQ(all.count(QRegularExpression(QString("^Caption %1$").arg(s),
                                               QRegularExpression::MultilineOption)),
                  1)
            << s;
    }
}

// The calibration table of the demo report: nine columns, long values in two of them.
TEST(ReportPdfLayout, ColumnsFitTheirWordsAndNumbersAlignRight) {
    ReportDocument doc;
    doc.title = "Columns";
    ReportTable t;
    t.caption = "Calibration versions used";
    t.headers = QStringList{"Version", "Channel", "Slope",  "Intercept",    "R²",
                            "Points",  "Date",    "Status", "Runs using it"};
    t.rows.push_back({"1", "bending", "0.0601147 m per output unit", "-0.000745698", "0.99968",
                      "82", "2026-01-01", "current", "7"});
    t.rows.push_back({"2", "torsion", "0.299248 rad per output unit", "0.00261683", "0.99230", "82",
                      "2026-01-01", "superseded", "17"});
    doc.addSection("Calibration versions").table(t);
    QTemporaryDir dir;
    const QString path = write(doc, dir, "columns.pdf");
    const QString raw = test::runTool("pdftotext", {"-raw", path, "-"}).out;
    for (const char* word :
         {"Version", "Channel", "Intercept", "Points", "Status", "bending", "torsion", "0.0601147",
          "-0.000745698", "0.99968", "2026-01-01", "superseded"})
        EXPECT_TRUE(raw.contains(
            QRegularExpression(QString("(^|\\s)%1(\\s|$)").arg(QRegularExpression::escape(word)))))
            << word << " is broken or missing in:\n"
            << raw.toStdString();
    // Right alignment: in the layout text the two intercepts end in the same column.
    const QString layout = test::pdfText(path);
    int end1 = -1, end2 = -1;
    for (const auto& line : layout.split('\n')) {
        const int a = line.indexOf("-0.000745698"), b = line.indexOf("0.00261683");
        if (a >= 0) end1 = a + 12;
        if (b >= 0 && !line.contains("-0.000745698")) end2 = b + 10;
    }
    ASSERT_GT(end1, 0);
    ASSERT_GT(end2, 0);
    EXPECT_NEAR(end1, end2, 1) << layout.toStdString();
}

// A title block: short keys beside long values. The keys stay on one line (the column that fits
// in its share gets its full width), the long values wrap.
TEST(ReportPdfLayout, TitleBlockKeysStayOnOneLine) {
    ReportDocument doc;
    doc.title = "Keys";
    const QString hash = "60ebebb49997e68be4d13b85c94809944b8b1a74382baecbed5b94892298c10c";
    doc.titleBlock = {{"Specimen", "W-0290"},
                      {"Database SHA-256", hash},
                      {"Fairing material", "Styrofoam HD-300 (assumed)"},
                      {"Model options", QString("structure: 5 Ritz modes, ").repeated(12)}};
    QTemporaryDir dir;
    const QString raw = test::runTool("pdftotext", {"-raw", write(doc, dir, "keys.pdf"), "-"}).out;
    EXPECT_TRUE(raw.contains("Database SHA-256 " + hash)) << raw.toStdString();
    EXPECT_TRUE(raw.contains("Fairing material Styrofoam HD-300 (assumed)")) << raw.toStdString();
    EXPECT_TRUE(raw.contains("Model options structure:")) << raw.toStdString();
}
