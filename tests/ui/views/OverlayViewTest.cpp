// View ▸ Overlay series… on a copy of the demo database: the chooser opens an overlay of two or
// more test series, kind by kind, each series with its own runs and its own prediction from the
// series views' runner and cache; one series or none is refused in the panel and opens nothing.
#include "ui/views/OverlayView.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "ui/analysis/AnalysisRunner.h"
#include "ui/data/DatabaseSession.h"
#include "ui/plots/PlotView.h"
#include "ui/support/LabFixture.h"
#include "ui/views/SeriesView.h"

#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QTabWidget>
#include <QTest>
#include <gtest/gtest.h>
#include <qwt_legend.h>
#include <qwt_legend_label.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>

#include <cmath>
#include <set>

using namespace flutter;
using namespace flutter::ui;

namespace {

class OverlayViewTest : public test::LabFixture {
protected:
    db::Connection& conn() { return window().session().database().connection(); }
    // The demo's two W-0290 series at a root angle of 2 deg (the campaign through flutter and
    // the turbulence-driven series below the onset): one specimen, one root angle, two "days".
    std::vector<lab::TestSeries> demoSeries() {
        return db::SeriesRepository(conn()).forSpecimen("W-0290");
    }
    OverlayChooser* chooserFromTheMenu() {
        for (QAction* a : window().menuBar()->findChildren<QAction*>())
            if (a->objectName() == "OverlaySeries") a->trigger();
        return qobject_cast<OverlayChooser*>(window().tabs().currentWidget());
    }
};

QString q(const std::string& s) { return QString::fromStdString(s); }

// Measured points of the overlay spec whose legend entries belong to `label`, and the run ids.
int pointsOf(const PlotSpec& spec, const QString& label, std::set<qint64>* runs = nullptr) {
    int n = 0;
    for (const auto& e : spec.experiments)
        if (e.name.startsWith(label + ": "))
            for (const auto& p : e.points) {
                ++n;
                if (runs && p.run) runs->insert(p.run->id);
            }
    return n;
}

int predictionsOf(const PlotSpec& spec, const QString& label) {
    int n = 0;
    for (const auto& p : spec.predictions) n += p.name.startsWith(label + ": ") ? 1 : 0;
    return n;
}

// The velocities of the steady prediction lines of `label` ("label: U = 20.0 m/s analysis").
std::set<double> predictedLines(const PlotSpec& spec, const QString& label) {
    std::set<double> out;
    const QString head = label + ": U = ";
    for (const auto& p : spec.predictions)
        if (p.name.startsWith(head))
            out.insert(p.name.mid(head.size()).section(' ', 0, 0).toDouble());
    return out;
}

QStringList legendTexts(QwtPlot& plot) {
    QStringList out;
    auto* legend = qobject_cast<QwtLegend*>(plot.legend());
    if (!legend) return out;
    for (auto* item : plot.itemList())
        for (QWidget* w : legend->legendWidgets(plot.itemToInfo(item)))
            if (auto* l = qobject_cast<QwtLegendLabel*>(w)) out << l->data().title().text();
    return out;
}

}  // namespace

TEST_F(OverlayViewTest, TwoSeriesOfTheDemoOverlayWithTheirOwnRunsAndPredictions) {
    const auto series = demoSeries();
    ASSERT_EQ(series.size(), 2u);
    OverlayChooser* chooser = chooserFromTheMenu();
    ASSERT_NE(chooser, nullptr);
    // Every series with a specimen is offered (the McAlister frames series has none).
    std::set<qint64> offered;
    for (int i = 0; i < chooser->list().count(); ++i)
        offered.insert(chooser->list().item(i)->data(Qt::UserRole).toLongLong());
    EXPECT_EQ(offered, (std::set<qint64>{series[0].id, series[1].id}));

    const int tabs = window().tabs().count();
    chooser->setChecked({series[0].id, series[1].id});
    QTest::mouseClick(&chooser->overlayButton(), Qt::LeftButton);
    ASSERT_EQ(window().tabs().count(), tabs + 1);
    auto* view = qobject_cast<OverlayView*>(window().tabs().currentWidget());
    ASSERT_NE(view, nullptr);
    const QString a = q(series[0].name), b = q(series[1].name);
    EXPECT_EQ(window().tabs().tabText(window().tabs().currentIndex()), "Overlay: " + a + ", " + b);
    EXPECT_EQ(view->plotTabs().count(), 9);  // the series view's tabs, kind by kind

    window().runner().waitForIdle();
    ASSERT_TRUE(view->hasPredictions()) << view->message().toStdString();
    for (const auto& s : series) {
        const QString label = q(s.name);
        SCOPED_TRACE(label.toStdString());
        // The boundary plot holds each series' runs but the aborted ones, counted from the runs
        // as stored, and only that series' runs under its name.
        std::set<qint64> stored, drawn, bins;
        for (const auto& r : db::RunRepository(conn()).forSeries(s.id)) {
            if (r.status != lab::RunStatus::Aborted) stored.insert(r.id);
            bins.insert(std::round(r.velocity * 2.0) / 2.0);  // the model's velocity lines
        }
        ASSERT_FALSE(stored.empty());
        EXPECT_EQ(pointsOf(view->boundaryPlot().spec(), label, &drawn), int(stored.size()));
        EXPECT_EQ(drawn, stored);
        // Its own prediction: the steady lines are at its own runs' velocities, not the other's.
        const auto lines = predictedLines(view->plotViews()[0]->spec(), label);
        EXPECT_FALSE(lines.empty());
        for (double u : lines) EXPECT_TRUE(bins.count(u)) << u << " m/s is not a line of it";
        EXPECT_GT(predictionsOf(view->plotViews()[2]->spec(), label), 0);  // U-g branches
        EXPECT_GT(predictionsOf(view->boundaryPlot().spec(), label), 0);
        // The legend names the series.
        bool named = false;
        for (const QString& t : legendTexts(view->boundaryPlot().plot()))
            named = named || t.startsWith(label + ": ");
        EXPECT_TRUE(named);
    }
    // The two series differ in their velocities: each has a line the other has not.
    const auto la = predictedLines(view->plotViews()[0]->spec(), a);
    const auto lb = predictedLines(view->plotViews()[0]->spec(), b);
    EXPECT_NE(la, lb);

    // The same request and cache as the series view: its own view now opens on a cache hit.
    const int hits = window().runner().cacheHits();
    SeriesView* own = window().openSeries(series[1].id);
    ASSERT_NE(own, nullptr);
    EXPECT_EQ(window().runner().cacheHits(), hits + 1);
    EXPECT_TRUE(own->hasPrediction());
}

TEST_F(OverlayViewTest, OneSeriesOrNoneIsRefusedInThePanelAndOpensNothing) {
    const auto series = demoSeries();
    ASSERT_GE(series.size(), 1u);
    OverlayChooser* chooser = chooserFromTheMenu();
    ASSERT_NE(chooser, nullptr);
    const int tabs = window().tabs().count();
    QTest::mouseClick(&chooser->overlayButton(), Qt::LeftButton);  // nothing checked
    EXPECT_EQ(window().tabs().count(), tabs);
    EXPECT_TRUE(chooser->message().contains("0 chosen")) << chooser->message().toStdString();
    EXPECT_TRUE(chooser->message().contains("two or more"));
    chooser->setChecked({series[0].id});
    EXPECT_FALSE(chooser->requestOverlay());
    EXPECT_EQ(window().tabs().count(), tabs);
    EXPECT_TRUE(chooser->message().contains("1 chosen")) << chooser->message().toStdString();
    EXPECT_TRUE(chooser->message().contains(q(series[0].name)));
    EXPECT_EQ(window().tabs().currentWidget(), chooser);
    // Nor does the window open an overlay of one series asked for directly.
    EXPECT_EQ(window().openOverlay({series[0].id}), nullptr);
    EXPECT_EQ(window().tabs().count(), tabs);
}

TEST_F(OverlayViewTest, ChoosingTheSameSeriesAgainRaisesItsOverlay) {
    const auto series = demoSeries();
    ASSERT_EQ(series.size(), 2u);
    OverlayView* first = window().openOverlay({series[0].id, series[1].id});
    ASSERT_NE(first, nullptr);
    const int tabs = window().tabs().count();
    OverlayChooser* chooser = window().openOverlayChooser();
    chooser->setChecked({series[0].id, series[1].id});
    EXPECT_TRUE(chooser->requestOverlay());
    EXPECT_EQ(window().tabs().count(), tabs + 1);  // the chooser tab only
    EXPECT_EQ(window().tabs().currentWidget(), first);
    window().runner().waitForIdle();
}
