#include "ui/plots/PlotBuilder.h"
#include "ui/plots/PlotExporter.h"
#include "ui/plots/PlotView.h"
#include "ui/support/SamplePlots.h"
#include "ui/support/TestSupport.h"

#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QRegularExpression>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <gtest/gtest.h>
#include <qwt_plot.h>

using namespace flutter::ui;
using flutter::ui::test::pdfText;

namespace {

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// The path data ("d" attributes) of an SVG, in document order.
QStringList svgPaths(const QByteArray& svg, QString* error) {
    QStringList out;
    QXmlStreamReader xml(svg);
    while (!xml.atEnd()) {
        if (xml.readNext() == QXmlStreamReader::StartElement && xml.name() == QLatin1String("path"))
            out << xml.attributes().value("d").toString();
    }
    if (xml.hasError()) *error = xml.errorString();
    return out;
}

}  // namespace

TEST(PlotExport, WritesPngSvgPdfThatAreNotBlank) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const PlotSpec spec = test::sampleLoadDeflection();
    PlotView view(spec);
    for (const char* ext : {"png", "svg", "pdf"}) {
        QString error;
        const QString path = dir.filePath(QString("plot.%1").arg(ext));
        ASSERT_TRUE(view.exportTo(path, {}, &error)) << error.toStdString();
        EXPECT_GT(QFileInfo(path).size(), 500) << ext;
    }
    // PNG: 160 x 100 mm at 150 dpi, not blank.
    QImage png(dir.filePath("plot.png"));
    ASSERT_FALSE(png.isNull());
    EXPECT_EQ(png.size(), QSize(945, 591));
    EXPECT_GT(test::greyVariance(png), 100.0);
    EXPECT_GT(test::pixelsNear(png, {paletteColor(0), paletteColor(1), paletteColor(2)}), 200);

    // SVG: well-formed XML, one path per curve at least, no cosmetic (non-scaling) strokes.
    const QByteArray svg = readAll(dir.filePath("plot.svg"));
    QString xmlError;
    const QStringList paths = svgPaths(svg, &xmlError);
    EXPECT_TRUE(xmlError.isEmpty()) << xmlError.toStdString();
    EXPECT_GE(paths.size(), 3);
    EXPECT_TRUE(QSvgRenderer(svg).isValid());
    EXPECT_FALSE(svg.contains("non-scaling-stroke"));

    // PDF: the text is there and poppler renders the page.
    const QString text = pdfText(dir.filePath("plot.pdf"));
    EXPECT_TRUE(text.contains("Static load–deflection")) << text.toStdString();
    EXPECT_TRUE(text.contains("Tip load [N]"));
    EXPECT_TRUE(text.contains("Tip deflection [mm]"));
    EXPECT_TRUE(text.contains("Cubic stiffening"));
    EXPECT_TRUE(text.contains("assumed material: Styrofoam HD-300"));
    EXPECT_EQ(test::pdfPageCount(dir.filePath("plot.pdf")), 1);
    const auto r = test::runTool(
        "pdftoppm", {"-r", "50", "-png", dir.filePath("plot.pdf"), dir.filePath("page")});
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    QImage page(dir.filePath("page-1.png"));
    ASSERT_FALSE(page.isNull());
    EXPECT_GT(test::greyVariance(page), 50.0);
}

TEST(PlotExport, ScreenPlotAndReportPathAreTheSameDrawing) {
    const PlotSpec spec = test::sampleLoadDeflection();
    // On screen: the interactive view, shown at another size than the export size.
    PlotView view(spec);
    view.resize(1000, 700);
    view.show();
    const QByteArray screen = view.render(PlotFormat::Svg);
    // Report path: a fresh plot from the same builder, never shown.
    auto report = PlotBuilder::build(spec);
    const QByteArray paper = renderPlot(*report, PlotFormat::Svg);
    EXPECT_EQ(screen, paper);
    // The widget on screen itself, rendered directly, draws the same curves and symbols.
    const QByteArray widget = renderPlot(view.plot(), PlotFormat::Svg);
    EXPECT_EQ(view.plot().size(), view.size()) << "rendering must restore the widget size";
    QString e1, e2;
    const QStringList a = svgPaths(widget, &e1), b = svgPaths(paper, &e2);
    ASSERT_FALSE(a.isEmpty());
    EXPECT_EQ(a, b);

    // Sanity of the comparison: a different spec is a different drawing ...
    PlotSpec other = spec;
    other.predictions.pop_back();
    auto changed = PlotBuilder::build(other);
    EXPECT_NE(svgPaths(renderPlot(*changed, PlotFormat::Svg), &e1), b);
    // ... and so is a zoomed view, whose export keeps the zoom.
    view.zoomTo(QRectF(0.0, 0.0, 10.0, 10.0));
    ASSERT_TRUE(view.isZoomed());
    EXPECT_NE(view.render(PlotFormat::Svg), paper);
    view.resetZoom();
    EXPECT_FALSE(view.isZoomed());
    EXPECT_EQ(view.render(PlotFormat::Svg), paper);
}

TEST(PlotExport, UnknownSuffixAndUnwritablePathFailWithMessage) {
    auto plot = PlotBuilder::build(test::sampleLoadDeflection());
    QString error;
    EXPECT_FALSE(exportPlot(*plot, "/tmp/plot.bmp", {}, &error));
    EXPECT_TRUE(error.contains("unknown plot format"));
    EXPECT_FALSE(exportPlot(*plot, "/nonexistent-dir/plot.svg", {}, &error));
    EXPECT_TRUE(error.contains("/nonexistent-dir/plot.svg"));
}
