// A plot on screen tells the run of a measured point on hover, selects it on a click, rings the
// runs selected elsewhere (kept across a reload) and has a right-button menu that exports
// PNG/SVG/PDF through the one export path, copies the image and resets the zoom.
#include "core/common/Units.h"
#include "ui/plots/PlotBuilder.h"
#include "ui/plots/PlotView.h"
#include "ui/support/TestSupport.h"

#include <QApplication>
#include <QClipboard>
#include <QContextMenuEvent>
#include <QFile>
#include <QHelpEvent>
#include <QMenu>
#include <QSignalSpy>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTest>
#include <QToolTip>
#include <gtest/gtest.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_scale_map.h>

using namespace flutter;
using namespace flutter::ui;

namespace {

PointRun run(std::int64_t id, int number, double velocity, double rootAngleDeg,
             bool simulated = false) {
    return {id, number, velocity, units::degToRad(rootAngleDeg), "complete", simulated, "P-0290"};
}

// A boundary plot of three runs (axes in deg and m/s as the factories make them) and a line.
PlotSpec boundarySpec() {
    PlotSpec spec;
    spec.title = "P-0290: flutter boundary";
    spec.x = {"Root angle of attack", "deg"};
    spec.y = {"Flutter velocity", "m/s"};
    ExperimentSeries runs;
    runs.name = "runs";
    runs.points = {{2.0, 24.0, true, false, run(41, 7, 24.0, 2.0)},
                   {2.0, 20.0, false, false, run(42, 8, 20.0, 2.0)},
                   {4.0, 18.5, true, true, run(43, 9, 18.5, 4.0, true)}};
    spec.experiments.push_back(runs);
    PredictionSeries first;
    first.name = "first instability";
    first.parts = {{{0, 27}, {2, 24.5}, {4, 19}, {6, 17}}};
    spec.predictions.push_back(first);
    return spec;
}

// Canvas pixel of plot coordinates (x, y) on view's plot as drawn now.
QPoint canvasPoint(PlotView& view, double x, double y) {
    const QwtScaleMap xm = view.plot().canvasMap(QwtPlot::xBottom);
    const QwtScaleMap ym = view.plot().canvasMap(QwtPlot::yLeft);
    return QPoint(qRound(xm.transform(x)), qRound(ym.transform(y)));
}

QString hoverText(PlotView& view, const QPoint& pos) {
    QWidget* canvas = view.plot().canvas();
    QHelpEvent help(QEvent::ToolTip, pos, canvas->mapToGlobal(pos));
    QApplication::sendEvent(canvas, &help);
    return QToolTip::isVisible() ? QToolTip::text() : QString();
}

std::vector<QwtPlotCurve*> highlightCurves(QwtPlot& plot) {
    std::vector<QwtPlotCurve*> out;
    for (auto* item : plot.itemList(QwtPlotItem::Rtti_PlotCurve))
        if (item->title().text() == PlotBuilder::highlightItemTitle())
            out.push_back(static_cast<QwtPlotCurve*>(item));
    return out;
}

class PlotViewInteraction : public ::testing::Test {
protected:
    void SetUp() override {
        view_ = std::make_unique<PlotView>(boundarySpec());
        view_->resize(800, 560);
        view_->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(view_.get()));
        view_->plot().replot();
    }
    std::unique_ptr<PlotView> view_;
};

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

}  // namespace

TEST_F(PlotViewInteraction, HoverOverAPointShowsItsRun) {
    // The texts are the runs' own fields: number, series, velocity, root angle, status,
    // provenance (the third run is simulated).
    EXPECT_EQ(hoverText(*view_, canvasPoint(*view_, 2.0, 24.0)),
              "Run 7 (P-0290): U = 24.00 m/s, root angle 2.00°, complete, measured");
    // Two pixels off the symbol's centre still names it (within the 8 px symbol).
    EXPECT_EQ(hoverText(*view_, canvasPoint(*view_, 4.0, 18.5) + QPoint(2, -2)),
              "Run 9 (P-0290): U = 18.50 m/s, root angle 4.00°, complete, simulated");
    // Between the runs, on the prediction line only: the tooltip goes (Qt hides it after a
    // short delay).
    hoverText(*view_, canvasPoint(*view_, 1.0, 25.75));
    EXPECT_TRUE(QTest::qWaitFor([] { return !QToolTip::isVisible(); }, 3000));
    EXPECT_EQ(view_->toolTipAt(canvasPoint(*view_, 2.0, 20.0)),
              "Run 8 (P-0290): U = 20.00 m/s, root angle 2.00°, complete, measured");
}

TEST_F(PlotViewInteraction, ClickingAPointEmitsItsRunAndHiddenPointsAreNotClickable) {
    QSignalSpy spy(view_.get(), &PlotView::runClicked);
    QWidget* canvas = view_->plot().canvas();
    QTest::mouseClick(canvas, Qt::LeftButton, {}, canvasPoint(*view_, 2.0, 20.0));
    ASSERT_EQ(spy.count(), 1);
    EXPECT_EQ(spy.at(0).at(0).value<qint64>(), 42);
    EXPECT_FALSE(view_->isZoomed());  // a click is not a rubber band
    QTest::mouseClick(canvas, Qt::LeftButton, {}, canvasPoint(*view_, 5.0, 26.0));
    EXPECT_EQ(spy.count(), 1);  // nothing there
    // The run 7 point is the flutter ("runs (flutter)") set; hidden, it neither tells nor clicks.
    view_->setCurveVisible("runs (flutter)", false);
    QTest::mouseClick(canvas, Qt::LeftButton, {}, canvasPoint(*view_, 2.0, 24.0));
    EXPECT_EQ(spy.count(), 1);
    EXPECT_EQ(view_->toolTipAt(canvasPoint(*view_, 2.0, 24.0)), "");
}

TEST_F(PlotViewInteraction, SelectedRunsAreRingedAcrossAReload) {
    view_->setHighlightedRuns({43, 41, 999});  // 999: a run not on this plot
    auto rings = highlightCurves(view_->plot());
    ASSERT_EQ(rings.size(), 1u);
    ASSERT_EQ(rings[0]->dataSize(), 2u);
    std::vector<QPointF> at = {rings[0]->sample(0), rings[0]->sample(1)};
    std::sort(at.begin(), at.end(), [](auto& a, auto& b) { return a.x() < b.x(); });
    EXPECT_EQ(at[0], QPointF(2.0, 24.0));
    EXPECT_EQ(at[1], QPointF(4.0, 18.5));
    EXPECT_FALSE(rings[0]->testItemAttribute(QwtPlotItem::Legend));
    // Drawn: pixels of the highlight colour around the ringed point, none elsewhere.
    const QImage before = view_->plot().canvas()->grab().toImage();
    const QPoint p = canvasPoint(*view_, 4.0, 18.5);
    EXPECT_GT(test::pixelsNear(before.copy(QRect(p - QPoint(14, 14), QSize(29, 29))),
                               {highlightColor()}, 40),
              20);
    // A reload of the same spec (a run added elsewhere, undo, redo) keeps the rings.
    view_->setSpec(boundarySpec());
    rings = highlightCurves(view_->plot());
    ASSERT_EQ(rings.size(), 1u);
    EXPECT_EQ(rings[0]->dataSize(), 2u);
    EXPECT_EQ(view_->highlightedRuns(), (QVector<qint64>{41, 43, 999}));
    view_->setHighlightedRuns({});
    EXPECT_TRUE(highlightCurves(view_->plot()).empty());
    const QImage after = view_->plot().canvas()->grab().toImage();
    EXPECT_EQ(test::pixelsNear(after, {highlightColor()}, 40), 0);
}

TEST_F(PlotViewInteraction, RightClickOpensTheMenuOfExportsCopyAndResetZoom) {
    QWidget* canvas = view_->plot().canvas();
    const QPoint pos(40, 40);
    QContextMenuEvent event(QContextMenuEvent::Mouse, pos, canvas->mapToGlobal(pos));
    QApplication::sendEvent(canvas, &event);
    auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
    ASSERT_NE(menu, nullptr);
    QStringList texts;
    for (QAction* a : menu->actions())
        if (!a->isSeparator()) texts << a->text();
    EXPECT_EQ(texts, (QStringList{"Export PNG…", "Export SVG…", "Export PDF…", "Copy image",
                                  "Reset zoom"}));
    menu->close();
}

TEST_F(PlotViewInteraction, MenuExportsWriteValidFilesCopyTheImageAndResetTheZoom) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    view_->setExportPathChooser([&](PlotFormat f) {
        return dir.filePath(f == PlotFormat::Png ? "b.png" : f == PlotFormat::Svg ? "b.svg" : "b");
    });
    std::unique_ptr<QMenu> menu(view_->createContextMenu(nullptr));
    auto action = [&](const QString& text) -> QAction* {
        for (QAction* a : menu->actions())
            if (a->text() == text) return a;
        return nullptr;
    };
    for (const char* text : {"Export PNG…", "Export SVG…", "Export PDF…"}) {
        ASSERT_NE(action(text), nullptr) << text;
        action(text)->trigger();
    }
    const QByteArray png = readAll(dir.filePath("b.png"));
    EXPECT_TRUE(png.startsWith("\x89PNG\r\n\x1a\n"));
    const QImage image = QImage::fromData(png, "PNG");
    EXPECT_EQ(image.size(), QSize(945, 591));  // 160 x 100 mm at 150 dpi
    const QByteArray svg = readAll(dir.filePath("b.svg"));
    EXPECT_TRUE(svg.startsWith("<?xml"));
    EXPECT_TRUE(QSvgRenderer(svg).isValid());
    // No suffix typed: the format's is added.
    const QString pdf = dir.filePath("b.pdf");
    EXPECT_TRUE(readAll(pdf).startsWith("%PDF-"));
    EXPECT_TRUE(test::pdfText(pdf).contains("P-0290: flutter boundary"));

    QApplication::clipboard()->clear();
    action("Copy image")->trigger();
    EXPECT_EQ(QApplication::clipboard()->image().size(), QSize(945, 591));

    view_->zoomTo(QRectF(1.0, 19.0, 2.0, 4.0));
    ASSERT_TRUE(view_->isZoomed());
    action("Reset zoom")->trigger();
    EXPECT_FALSE(view_->isZoomed());
}
