#include "ui/report/ReportHtml.h"
#include "ui/support/SampleReport.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTextDocument>
#include <QXmlStreamReader>
#include <gtest/gtest.h>

using namespace flutter::ui;

TEST(ReportHtml, EscapesEveryUserStringAndRendersItLiterally) {
    const QString html = QString::fromUtf8(renderReportHtml(test::sampleReport()));
    EXPECT_EQ(htmlEscape(test::kNastySpecimen),
              "&lt;b&gt;&quot;O&#39;Brien&quot; &amp; co&lt;b&gt;");
    EXPECT_FALSE(html.contains("<b>")) << "a user string reached the markup unescaped";
    EXPECT_FALSE(html.contains("O'Brien"))
        << html.mid(html.indexOf("O'Brien") - 300, 400).toStdString();
    EXPECT_TRUE(html.contains(htmlEscape(test::kNastySpecimen)));
    // Rendered (parsed by an HTML engine) the specimen name reads literally.
    QTextDocument rendered;
    rendered.setHtml(html);
    const QString plain = rendered.toPlainText();
    EXPECT_TRUE(plain.contains("Correlation report: " + test::kNastySpecimen))
        << plain.toStdString();
    EXPECT_TRUE(plain.contains("Static load–deflection, " + test::kNastySpecimen));
    EXPECT_FALSE(plain.contains("&amp;"));
}

TEST(ReportHtml, SelfContainedWithInlineSvgPlots) {
    const QByteArray html = renderReportHtml(test::sampleReport());
    EXPECT_EQ(html.count("<svg"), 1);
    EXPECT_FALSE(html.contains("<?xml"));
    EXPECT_FALSE(html.contains("src=\"http")) << "no external resources";
    EXPECT_FALSE(html.contains("<img"));
    // The inline SVG is well-formed XML with drawn paths.
    const int start = html.indexOf("<svg"), end = html.indexOf("</svg>") + 6;
    QXmlStreamReader xml(html.mid(start, end - start));
    int paths = 0;
    while (!xml.atEnd())
        if (xml.readNext() == QXmlStreamReader::StartElement && xml.name() == QLatin1String("path"))
            ++paths;
    EXPECT_FALSE(xml.hasError()) << xml.errorString().toStdString();
    EXPECT_GE(paths, 3);
}

TEST(ReportHtml, MissingPredictionAndEmptySeriesAreSaid) {
    const QString html = QString::fromUtf8(renderReportHtml(test::sampleReport()));
    EXPECT_TRUE(html.contains(
        "<td>2nd bending</td><td class=\"missing\">n/a — not converged</td><td>63.00</td>"));
    const QString empty = QString::fromUtf8(renderReportHtml(test::emptySeriesReport()));
    EXPECT_TRUE(empty.contains("<td colspan=\"5\" class=\"missing\">No runs in this series.</td>"));
    EXPECT_GE(empty.count("No runs in this series."), 2);
}

TEST(ReportHtml, DeterministicAndWrittenAtomically) {
    EXPECT_EQ(renderReportHtml(test::sampleReport()), renderReportHtml(test::sampleReport()));
    QTemporaryDir dir;
    const QString path = dir.filePath("r.html");
    QString error;
    ASSERT_TRUE(writeReportHtml(test::sampleReport(), path, &error)) << error.toStdString();
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_EQ(f.readAll(), renderReportHtml(test::sampleReport()));
}
