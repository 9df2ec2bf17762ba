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
#include <cstdlib>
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

// The badge box is drawn over the top-left corner of the canvas. The highest point of the
// data, at the left edge, must still be seen at the report's drawing size (160 mm x 100 mm, the
// smallest canvas drawn), however many lines of badges there are: the rendered image (96 dpi,
// the layout's own pixels) is looked at where the plot's scale maps put that point.
TEST(PlotExport, BadgesNeverHideTheDataUnderThem) {
    for (int lines : {1, 2, 3, 5}) {
        SCOPED_TRACE(lines);
        PlotSpec spec;
        spec.title = "Badges over the data";
        spec.x = PlotAxis("Velocity", "m/s");
        spec.y = PlotAxis("Tip twist amplitude", "deg");
        ExperimentSeries s;
        s.name = "measured";
        s.points = {{15.0, 3.0, true, false}, {17.5, 2.0, true, false}, {20.0, 1.0, true, false}};
        spec.experiments = {s};
        for (int i = 0; i < lines; ++i)
            spec.badges << QString("badge %1: a provenance note long enough to cross the canvas "
                                   "from its left edge to beyond its right edge")
                               .arg(i + 1);
        auto plot = PlotBuilder::build(spec);
        const PlotExportOptions report{{160.0, 100.0}, 96};
        const QImage image = QImage::fromData(renderPlot(*plot, PlotFormat::Png, report));
        ASSERT_FALSE(image.isNull());
        // Where the highest point is drawn: the same layout as the rendering's (at 96 dpi).
        plot->resize(image.size());
        plot->updateLayout();
        plot->replot();
        const QRect canvas = plot->canvas()->geometry();
        const QPoint at(canvas.x() + qRound(plot->canvasMap(QwtPlot::xBottom).transform(15.0)),
                        canvas.y() + qRound(plot->canvasMap(QwtPlot::yLeft).transform(3.0)));
        const QColor box(255, 244, 214), point = spec.seriesColors().at(0);
        int boxPixels = 0, pointPixels = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x) boxPixels += image.pixelColor(x, y) == box;
        // The 8 px symbol, within the few pixels by which the renderer's layout may differ.
        for (int dy = -4; dy <= 4; ++dy)
            for (int dx = -4; dx <= 4; ++dx) {
                const QColor c = image.pixelColor(at + QPoint(dx, dy));
                pointPixels += std::abs(c.red() - point.red()) < 30 &&
                               std::abs(c.green() - point.green()) < 30 &&
                               std::abs(c.blue() - point.blue()) < 30;
            }
        EXPECT_GT(boxPixels, 100) << "no badge box drawn";
        EXPECT_GE(pointPixels, 20) << "the highest point, at (" << at.x() << ", " << at.y()
                                   << "), is hidden under the badge box";
    }
}
