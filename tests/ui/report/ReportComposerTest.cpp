// Reports composed from a database built through the repositories (ReportTestDatabase).
#include "ui/report/ReportComposer.h"
#include "db/Database.h"
#include "ui/plots/PlotBuilder.h"
#include "ui/report/Comparison.h"
#include "ui/report/ReportCsv.h"
#include "ui/report/ReportHtml.h"
#include "ui/support/ReportTestDatabase.h"
#include "ui/support/SampleReport.h"
#include "ui/support/TestSupport.h"

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTextDocument>
#include <algorithm>
#include <gtest/gtest.h>
#include <limits>
#include <memory>
#include <qwt_plot.h>

using namespace flutter;
using namespace flutter::ui;

namespace {

class ReportComposer : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir_ = new QTemporaryDir;
        test::buildReportTestDatabase(dbPath(), test::kNastySpecimen);
    }
    static void TearDownTestSuite() {
        delete dir_;
        dir_ = nullptr;
    }
    static QString dbPath() { return dir_->filePath("lab.flab"); }
    static QString path(const QString& name) { return dir_->filePath(name); }
    static ReportContext context() { return {"2024-06-01", "lab.flab", {}}; }

    ReportDocument compose(ReportScope scope, const QString& name) {
        db::Database database(dbPath().toStdString());
        return composeReport(database, {scope, name}, context());
    }
    QStringList write(ReportScope scope, const QString& name, ReportFormat f, const QString& out) {
        db::Database database(dbPath().toStdString());
        QStringList files;
        QString error;
        EXPECT_TRUE(writeReport(database, {scope, name}, f, out, context(), {}, &files, &error))
            << error.toStdString();
        return files;
    }
    static const ReportTable* table(const ReportDocument& doc, const QString& captionStart) {
        for (const auto* t : doc.tables())
            if (t->caption.startsWith(captionStart)) return t;
        return nullptr;
    }
    static QTemporaryDir* dir_;
};
QTemporaryDir* ReportComposer::dir_ = nullptr;

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

double num(const QString& s) {
    bool ok = false;
    const double v = s.toDouble(&ok);
    EXPECT_TRUE(ok) << "not a number: " << s.toStdString();
    return v;
}

// The percentage cell is 100 (p − m)/|m| of the printed cells, within their rounding.
void expectConsistentRow(const QStringList& row, double decimalsStep) {
    const double p = num(row[1]), m = num(row[2]);
    EXPECT_NEAR(num(row[3]), p - m, 1.01 * decimalsStep);
    EXPECT_NEAR(num(row[4]), 100 * (p - m) / std::abs(m), 0.051 + 100 * decimalsStep / std::abs(m));
}

}  // namespace

TEST_F(ReportComposer, SeriesTablesMatchGoldenText) {
    // A regression pin of the composed tables (measured and predicted), in addition to the
    // checks below against the database's values and the consistency of the differences.
    const auto doc = compose(ReportScope::Series, "P-0290 root 2 deg");
    QByteArray text;
    for (const auto* t : doc.tables()) text += "# " + t->caption.toUtf8() + "\r\n" + tableToCsv(*t);
    const QString golden = FLUTTERLAB_SOURCE_DIR "/tests/ui/golden/report_series_tables.csv";
    if (qEnvironmentVariableIsSet("FLUTTERLAB_UPDATE_GOLDEN")) {
        QFile f(golden);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(text);
    }
    EXPECT_EQ(QString::fromUtf8(text).toStdString(),
              QString::fromUtf8(readAll(golden)).toStdString());
}

TEST_F(ReportComposer, MeasuredCellsAreTheDatabasesAndDifferencesAreConsistent) {
    const auto doc = compose(ReportScope::Series, "P-0290 root 2 deg");
    const auto* bend = table(doc, "Bending stiffness");
    ASSERT_TRUE(bend && bend->rows.size() == 1);
    EXPECT_EQ(bend->rows[0][2],
              formatNumber(test::kBendingStiffness, 1));  // the offset does not bias the slope
    expectConsistentRow(bend->rows[0], 0.1);
    const auto* tors = table(doc, "Torsional stiffness");
    ASSERT_TRUE(tors && tors->rows.size() == 1);
    EXPECT_EQ(tors->rows[0][2], formatNumber(test::kTorsionStiffness, 3));
    const auto* freq = table(doc, "Natural frequencies");
    ASSERT_TRUE(freq && freq->rows.size() == 2);
    EXPECT_EQ(freq->rows[0][0], "1B");
    EXPECT_EQ(freq->rows[0][2], formatNumber(test::kMeasured1B, 2));
    EXPECT_EQ(freq->rows[0][5], "1st bending");
    EXPECT_EQ(freq->rows[1][5], "1st torsion");
    EXPECT_EQ(freq->rows[1][6], "n/a — no measured mode shape");
    expectConsistentRow(freq->rows[1], 0.01);
    const auto* fu = table(doc, "Flutter speed per root angle");
    ASSERT_TRUE(fu && fu->rows.size() == 1);
    EXPECT_EQ(fu->rows[0][0], "2.00° (torsion-like)");  // the first instability there
    EXPECT_EQ(fu->rows[0][2], "24.00");                 // the lowest run with flutter
    expectConsistentRow(fu->rows[0], 0.01);
    const auto* ff = table(doc, "Flutter frequency per root angle");
    ASSERT_TRUE(ff);
    EXPECT_EQ(ff->rows[0][2], formatNumber(test::kFlutterFrequency, 2));
    const auto* lco = table(doc, "LCO tip-twist amplitude");
    ASSERT_TRUE(lco && lco->rows.size() == 2);
    EXPECT_EQ(lco->rows[0][2], "1.00");
    EXPECT_EQ(lco->rows[1][2], "3.00");
    const auto* cal = table(doc, "Calibration versions used");
    ASSERT_TRUE(cal && cal->rows.size() == 1);
    EXPECT_EQ(cal->rows[0].back(), "4");
    EXPECT_TRUE(
        doc.notes.join("\n").contains("Simulated data: 4 of 4 runs of series 'P-0290 root 2 deg'"));
    // Title block: the database and its hash, the software, the date passed in.
    QStringList keys;
    for (const auto& [k, v] : doc.titleBlock) keys << k;
    for (const char* k : {"Specimen", "Layup", "Dimensions", "Ply material", "Database",
                          "Database SHA-256", "Software", "Model options", "Date"})
        EXPECT_TRUE(keys.contains(k)) << k;
    EXPECT_EQ(doc.titleBlock.back().second, "2024-06-01");
}

TEST_F(ReportComposer, Sha256IsTheFilesHash) {
    // Independent value: SHA-256 of "abc" (FIPS 180-2, appendix B.1).
    QFile f(path("abc.txt"));
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("abc");
    f.close();
    EXPECT_EQ(sha256OfFile(path("abc.txt")),
              "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    EXPECT_TRUE(sha256OfFile(path("missing")).isEmpty());
}

TEST_F(ReportComposer, NastySpecimenNameAppearsLiterallyInHtmlAndPdf) {
    const QString html = QString::fromUtf8(readAll(
        write(ReportScope::Specimen, test::kNastySpecimen, ReportFormat::Html, path("nasty.html"))
            .value(0)));
    EXPECT_TRUE(html.contains(htmlEscape(test::kNastySpecimen)));
    EXPECT_FALSE(html.contains("O'Brien"));
    QTextDocument rendered;
    rendered.setHtml(html);
    EXPECT_TRUE(rendered.toPlainText().contains("Correlation report: " + test::kNastySpecimen));
    const auto pdf =
        write(ReportScope::Specimen, test::kNastySpecimen, ReportFormat::Pdf, path("nasty.pdf"));
    const QString text = test::runTool("pdftotext", {"-raw", pdf.value(0), "-"}).out;
    EXPECT_TRUE(text.contains("Correlation report: " + test::kNastySpecimen)) << text.toStdString();
    EXPECT_TRUE(text.contains("Specimen " + test::kNastySpecimen));
    EXPECT_FALSE(text.contains("&amp;"));
}

TEST_F(ReportComposer, SeriesWithNoRunsSaysSo) {
    const auto doc = compose(ReportScope::Series, "P-0290 empty");
    const auto* runs = table(doc, "Runs: P-0290 empty");
    ASSERT_TRUE(runs);
    EXPECT_TRUE(runs->rows.empty());
    EXPECT_TRUE(doc.notes.contains("Series 'P-0290 empty' has no runs: nothing to correlate"));
    EXPECT_EQ(table(doc, "Flutter speed per root angle"), nullptr);
    const auto pdf =
        write(ReportScope::Series, "P-0290 empty", ReportFormat::Pdf, path("empty.pdf"));
    const QString text = test::runTool("pdftotext", {"-raw", pdf.value(0), "-"}).out;
    EXPECT_TRUE(text.contains(
        "Series P-0290 empty has no runs: there is no wind-tunnel data to correlate."))
        << text.toStdString();
    EXPECT_TRUE(text.contains("This series has no runs."));
}

TEST_F(ReportComposer, NonConvergedPredictionIsReportedAsSuchNeverAsANumber) {
    const auto doc = compose(ReportScope::Series, "P-0290 no boundary");
    for (const char* caption :
         {"Flutter speed per root angle", "Flutter frequency per root angle"}) {
        const auto* t = table(doc, caption);
        ASSERT_TRUE(t && t->rows.size() == 1) << caption;
        const auto& row = t->rows[0];
        EXPECT_EQ(row[2], caption[8] == 's' ? "24.00" : "27.50");  // the measurement is still there
        for (int i : {1, 3, 4}) {
            EXPECT_TRUE(row[i].startsWith(kNotConverged)) << row[i].toStdString();
            bool isNumber = false;
            row[i].toDouble(&isNumber);
            EXPECT_FALSE(isNumber);
        }
    }
    EXPECT_TRUE(doc.notes.join("\n").contains(
        "Did not converge: series 'P-0290 no boundary': flutter boundary"))
        << doc.notes.join("\n").toStdString();
    const auto pdf =
        write(ReportScope::Series, "P-0290 no boundary", ReportFormat::Pdf, path("nc.pdf"));
    const QString text = test::runTool("pdftotext", {"-raw", pdf.value(0), "-"}).out;
    // The table cell (wrapped by the layout) starts with the text, not a number.
    EXPECT_TRUE(
        text.contains("Root angle Predicted [m/s] Measured [m/s] Difference [m/s] Difference [%]\n"
                      "2.00° n/a — not"))
        << text.toStdString();
}

TEST_F(ReportComposer, PdfPagesRenderWithPdftoppm) {
    const QString pdf =
        write(ReportScope::Specimen, "P-0290", ReportFormat::Pdf, path("spec.pdf")).value(0);
    const int pages = test::pdfPageCount(pdf);
    ASSERT_GE(pages, 3);
    QDir().mkpath(path("png"));
    const auto r = test::runTool("pdftoppm", {"-r", "20", "-png", pdf, path("png/page")});
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.err.trimmed().isEmpty()) << r.err.toStdString();
    EXPECT_EQ(QDir(path("png")).entryList({"page*.png"}).size(), pages);
}

TEST_F(ReportComposer, SameDatabaseGivesByteIdenticalCsvAndIdenticalPdfText) {
    QDir().mkpath(path("a"));
    const auto a = write(ReportScope::Specimen, "P-0290", ReportFormat::Csv, path("a/r.csv"));
    QDir().mkpath(path("b"));
    const auto b = write(ReportScope::Specimen, "P-0290", ReportFormat::Csv, path("b/r.csv"));
    ASSERT_EQ(a.size(), b.size());
    ASSERT_GE(a.size(), 8);
    for (int i = 0; i < a.size(); ++i)
        EXPECT_EQ(readAll(a[i]), readAll(b[i])) << a[i].toStdString();
    const auto p1 = write(ReportScope::Specimen, "P-0290", ReportFormat::Pdf, path("1.pdf"));
    const auto p2 = write(ReportScope::Specimen, "P-0290", ReportFormat::Pdf, path("2.pdf"));
    EXPECT_EQ(test::runTool("pdftotext", {"-raw", p1.value(0), "-"}).out,
              test::runTool("pdftotext", {"-raw", p2.value(0), "-"}).out);
    EXPECT_EQ(readAll(p1.value(0)), readAll(p2.value(0)));
}

TEST_F(ReportComposer, ProgressAdvancesAndErrorsNameTheSelection) {
    db::Database database(dbPath().toStdString());
    std::vector<double> seen;
    QString error;
    ASSERT_TRUE(writeReport(
        database, {ReportScope::Series, "P-0290 root 2 deg"}, ReportFormat::Html, path("p.html"),
        context(),
        [&](double f, const std::string&) {
            seen.push_back(f);
            return true;
        },
        nullptr, &error));
    ASSERT_GE(seen.size(), 3u);
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
    EXPECT_DOUBLE_EQ(seen.back(), 1.0);
    EXPECT_FALSE(writeReport(database, {ReportScope::Series, "no such"}, ReportFormat::Pdf,
                             path("x.pdf"), context(), {}, nullptr, &error));
    EXPECT_TRUE(error.contains("series") && error.contains("no such")) << error.toStdString();
    EXPECT_FALSE(QFile::exists(path("x.pdf")));
    EXPECT_FALSE(writeReport(
        database, {ReportScope::Specimen, "P-0290"}, ReportFormat::Pdf, path("c.pdf"), context(),
        [](double, const std::string&) { return false; }, nullptr, &error));
    EXPECT_TRUE(error.contains("cancelled"));
    EXPECT_FALSE(QFile::exists(path("c.pdf")));
}

// Every plot of a series report, built as the screen and the paper build it, shows every
// measured point and the prediction over the measured range: the axis intervals are checked
// against the spec's own points (the flutter boundary's predicted point at the series' root
// angle lay above the axis before).
TEST_F(ReportComposer, PlotAxesHoldEveryMeasuredPointAndThePredictionOverTheMeasuredRange) {
    const auto doc = compose(ReportScope::Series, "P-0290 root 2 deg");
    bool boundaryChecked = false;
    for (const auto* p : doc.plots()) {
        const PlotSpec& spec = p->spec;
        auto plot = PlotBuilder::build(spec);
        const QwtInterval xi = plot->axisInterval(QwtPlot::xBottom);
        const QwtInterval yi = plot->axisInterval(QwtPlot::yLeft);
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (const auto& e : spec.experiments)
            for (const auto& pt : e.points) {
                EXPECT_TRUE(xi.contains(pt.x) && yi.contains(pt.y))
                    << spec.title.toStdString() << ": measured (" << pt.x << ", " << pt.y << ")";
                lo = std::min(lo, pt.x), hi = std::max(hi, pt.x);
            }
        int predicted = 0;
        for (const auto& s : spec.predictions)
            for (const auto& part : s.parts)
                for (const auto& pt : part) {
                    if (lo <= hi && (pt.x < lo || pt.x > hi)) continue;
                    ++predicted;
                    EXPECT_TRUE(xi.contains(pt.x) && yi.contains(pt.y))
                        << spec.title.toStdString() << ": " << s.name.toStdString() << " (" << pt.x
                        << ", " << pt.y << ")";
                }
        if (spec.title.startsWith("Flutter boundary")) {
            EXPECT_GE(predicted, 1) << "the boundary has a prediction at the runs' root angle";
            boundaryChecked = true;
        }
    }
    EXPECT_TRUE(boundaryChecked);
}

// The calibration section draws the version it lists with its fitted line: the stored line is
// deflection = 0.01 m per output unit, so the line reads output = w / 0.01 over the stored
// loads; its statistics follow as a paragraph, and the PDF shows the plot.
TEST_F(ReportComposer, CalibrationSectionPlotsTheVersionWithItsFittedLine) {
    const auto doc = compose(ReportScope::Specimen, "P-0290");
    const ReportSection* section = nullptr;
    for (const auto& s : doc.sections)
        if (s.heading == "Calibration versions") section = &s;
    ASSERT_NE(section, nullptr);
    const ReportPlot* plot = nullptr;
    const ReportParagraph* stats = nullptr;
    for (const auto& b : section->blocks) {
        if (const auto* p = std::get_if<ReportPlot>(&b)) plot = p;
        if (const auto* t = std::get_if<ReportParagraph>(&b); t && t->text.startsWith("R² ="))
            stats = t;
    }
    ASSERT_NE(plot, nullptr);
    EXPECT_TRUE(plot->spec.title.startsWith("P-0290 bending calibration, version "))
        << plot->spec.title.toStdString();
    EXPECT_EQ(plot->spec.x.label(), "Tip deflection [mm]");
    const PredictionSeries* line = nullptr;
    for (const auto& p : plot->spec.predictions)
        if (p.name == "fitted line") line = &p;
    ASSERT_NE(line, nullptr);
    EXPECT_NEAR(line->parts[0].front().x, 0.0, 1e-12);
    EXPECT_NEAR(line->parts[0].back().x, 20.0, 1e-9);  // mm
    EXPECT_NEAR(line->parts[0].back().y, 0.02 / 0.01, 1e-9);
    ASSERT_NE(stats, nullptr);
    EXPECT_TRUE(stats->text.startsWith("R² = 1.000000; slope = 0.1 ± 0 "))
        << stats->text.toStdString();
    const QString pdf =
        write(ReportScope::Specimen, "P-0290", ReportFormat::Pdf, path("cal.pdf")).value(0);
    EXPECT_TRUE(test::pdfText(pdf).contains("P-0290 bending calibration, version"));
}
