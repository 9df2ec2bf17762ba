// The damping trend and the flutter margin of the demo's turbulence-driven W-0290 series at 2°
// (docs/modal-identification.md §8): the plots' items carry the numbers of
// db::analyzeSeriesMargin, computed here on its own (not through the GUI's MarginTrend), the
// error bars' half-widths are the stated intervals, the points carry their runs; the series
// view shows the "Damping trend" tab for that series and one sentence for a series without
// stored time histories; the report has the "Flutter margin" section, its tables and plots
// (also in the PDF's text).
#include "ui/views/DampingTrend.h"
#include "core/common/Units.h"
#include "core/numerics/StudentT.h"
#include "db/Database.h"
#include "db/RunRepository.h"
#include "db/SeriesMargin.h"
#include "db/SeriesRepository.h"
#include "db/TimeHistoryRepository.h"
#include "ui/analysis/AnalysisRunner.h"
#include "ui/analysis/ModelOptions.h"
#include "ui/data/DatabaseSession.h"
#include "ui/plots/MarginPlots.h"
#include "ui/plots/PlotBuilder.h"
#include "ui/plots/PlotView.h"
#include "ui/report/Comparison.h"
#include "ui/report/ReportComposer.h"
#include "ui/support/LabFixture.h"
#include "ui/support/TestSupport.h"
#include "ui/views/CorrelationPlots.h"
#include "ui/views/SeriesView.h"

#include <QLabel>
#include <QTabWidget>
#include <QTemporaryDir>
#include <cmath>
#include <gtest/gtest.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_plot_marker.h>

using namespace flutter;
using namespace flutter::ui;

namespace {

const std::string kTurbulence = "SIMULATED W-0290 turbulence root angle 2 deg";

// The demo database, the series, and the db layer's own result for it (no GUI code).
class DampingTrendDemo : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir_ = new QTemporaryDir;
        path_ = new QString(test::demoDatabaseCopy(*dir_));
        db::Database d(path_->toStdString());
        auto& c = d.connection();
        const auto s = db::SeriesRepository(c).find(kTurbulence);
        ASSERT_TRUE(s) << "the demo has no turbulence series";
        seriesId_ = s->id;
        margin_ = new db::SeriesMargin(
            db::analyzeSeriesMargin(c, s->id, loadModelOptions(c, s->id).config()));
        // What the GUI draws: through the job's JSON, as the prediction cache keeps it.
        trend_ = new MarginTrend(MarginTrend::fromJson(
            computeMarginTrend(c, s->id, loadModelOptions(c, s->id).config()).toJson()));
    }
    static void TearDownTestSuite() {
        delete trend_;
        delete margin_;
        delete path_;
        delete dir_;
    }
    static QTemporaryDir* dir_;
    static QString* path_;
    static std::int64_t seriesId_;
    static db::SeriesMargin* margin_;
    static MarginTrend* trend_;
};
QTemporaryDir* DampingTrendDemo::dir_ = nullptr;
QString* DampingTrendDemo::path_ = nullptr;
std::int64_t DampingTrendDemo::seriesId_ = 0;
db::SeriesMargin* DampingTrendDemo::margin_ = nullptr;
MarginTrend* DampingTrendDemo::trend_ = nullptr;

const QwtPlotCurve* curve(const QwtPlot& plot, const QString& title) {
    for (const auto* item : plot.itemList(QwtPlotItem::Rtti_PlotCurve))
        if (item->title().text() == title) return static_cast<const QwtPlotCurve*>(item);
    return nullptr;
}
const QwtPlotIntervalCurve* intervals(const QwtPlot& plot, const QString& title) {
    for (const auto* item : plot.itemList(QwtPlotItem::Rtti_PlotIntervalCurve))
        if (item->title().text() == title) return static_cast<const QwtPlotIntervalCurve*>(item);
    return nullptr;
}
const QwtPlotMarker* marker(const QwtPlot& plot, const QString& titleStart) {
    for (const auto* item : plot.itemList(QwtPlotItem::Rtti_PlotMarker))
        if (item->title().text().startsWith(titleStart))
            return static_cast<const QwtPlotMarker*>(item);
    return nullptr;
}

// Each run's identified value of mode k (db result) is a symbol at its velocity, and its error
// bar spans the stated interval: value ± half-width.
void expectPointsAndBars(const QwtPlot& plot, const db::SeriesMargin& m, int k, bool damping) {
    const QString name = identifiedName(k, 0.95);
    const auto* sym = curve(plot, name);
    const auto* bars = intervals(plot, name + " interval");
    int found = 0;
    for (const auto& r : m.runs) {
        const auto* im = r.identification.mode(kTrendModeLabel[k]);
        if (!im) continue;
        ASSERT_TRUE(sym && bars) << name.toStdString();
        const double v = damping ? im->dampingRatio : im->frequencyHz;
        const double h = damping ? im->dampingHalfWidth : im->frequencyHalfWidth;
        bool point = false, bar = false;
        for (size_t i = 0; i < sym->dataSize(); ++i)
            point |= sym->sample(i).x() == r.velocity && sym->sample(i).y() == v;
        for (size_t i = 0; i < bars->dataSize(); ++i) {
            const auto s = bars->sample(i);
            if (s.value != r.velocity) continue;
            bar = true;
            EXPECT_NEAR(0.5 * (s.interval.maxValue() - s.interval.minValue()), h, 1e-12 * v);
            EXPECT_NEAR(0.5 * (s.interval.maxValue() + s.interval.minValue()), v, 1e-12 * v);
        }
        EXPECT_TRUE(point && bar) << "run " << r.sequence;
        ++found;
    }
    if (sym) {
        EXPECT_EQ(sym->dataSize(), size_t(found));
    }
}

}  // namespace

// The stated interval is the Student-t interval of the jackknife's standard error: the
// half-width the plot draws is t(dof, 97.5%) × SE of the db's mode, recomputed here.
TEST_F(DampingTrendDemo, DampingPlotCarriesTheIdentifiedDampingWithItsStatedIntervals) {
    auto plot = PlotBuilder::build(dampingTrendPlot(*trend_));
    int torsion = 0;
    for (const auto& r : margin_->runs)
        if (const auto* t = r.identification.mode("1T")) {
            ++torsion;
            ASSERT_GT(t->dof, 0);
            EXPECT_NEAR(t->dampingHalfWidth, stats::studentTQuantile(0.975, t->dof) * t->dampingSE,
                        1e-9 * t->dampingHalfWidth);
        }
    EXPECT_EQ(torsion, 5);  // the torsion-like mode at every run of the series
    for (int k = 0; k < 2; ++k) expectPointsAndBars(*plot, *margin_, k, true);
    EXPECT_EQ(plot->axisTitle(QwtPlot::xBottom).text(), "Velocity [m/s]");
    EXPECT_EQ(plot->axisTitle(QwtPlot::yLeft).text(), "Damping ratio ζ");
}

TEST_F(DampingTrendDemo, FrequencyPlotCarriesTheIdentifiedFrequencies) {
    auto plot = PlotBuilder::build(frequencyTrendPlot(*trend_));
    for (int k = 0; k < 2; ++k) expectPointsAndBars(*plot, *margin_, k, false);
    EXPECT_EQ(plot->axisTitle(QwtPlot::yLeft).text(), "Frequency [Hz]");
}

// The onsets: the predicted onset (the db's predicted(), here the torsion-like damping trend)
// with its interval on the zero line, the model's first instability, the zero line.
TEST_F(DampingTrendDemo, OnsetsAreMarkedAndNamedInTheLegend) {
    auto plot = PlotBuilder::build(dampingTrendPlot(*trend_));
    const auto* p = margin_->predicted();
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(p->quantity, "damping of 1T");
    const QString name = predictedOnsetName(0.95);
    const auto* sym = curve(*plot, name);
    ASSERT_NE(sym, nullptr) << name.toStdString();
    ASSERT_EQ(sym->dataSize(), 1u);
    EXPECT_EQ(sym->sample(0).x(), p->velocity);
    EXPECT_EQ(sym->sample(0).y(), 0.0);
    EXPECT_TRUE(sym->testItemAttribute(QwtPlotItem::Legend));
    const auto* bar = intervals(*plot, name + " interval");
    ASSERT_NE(bar, nullptr);
    EXPECT_EQ(bar->sample(0).interval.minValue(), p->lowerVelocity);
    EXPECT_EQ(bar->sample(0).interval.maxValue(), p->upperVelocity);
    EXPECT_LT(p->lowerVelocity, p->velocity);
    EXPECT_GT(p->upperVelocity, p->velocity);
    ASSERT_TRUE(margin_->modelOnset);
    const auto* model = marker(*plot, "model's first instability");
    ASSERT_NE(model, nullptr);
    EXPECT_EQ(model->xValue(), margin_->modelOnset->velocity);
    EXPECT_EQ(model->lineStyle(), QwtPlotMarker::VLine);
    EXPECT_TRUE(model->testItemAttribute(QwtPlotItem::Legend));
    // The demo's turbulence series stays below flutter: no observed onset, none drawn.
    EXPECT_FALSE(margin_->observedOnset);
    EXPECT_EQ(marker(*plot, "observed onset"), nullptr);
    bool zeroLine = false;
    for (const auto* item : plot->itemList(QwtPlotItem::Rtti_PlotMarker)) {
        const auto* mk = static_cast<const QwtPlotMarker*>(item);
        zeroLine |= mk->lineStyle() == QwtPlotMarker::HLine && mk->yValue() == 0.0;
    }
    EXPECT_TRUE(zeroLine);
    // The x axis shows the onset's interval and every run.
    const auto x = plot->axisScaleDiv(QwtPlot::xBottom);
    EXPECT_LT(x.lowerBound(), margin_->runs.front().velocity);
    EXPECT_GT(x.upperBound(), p->upperVelocity);
}

// The model lines are the linearised roots on a dense velocity grid: at each run's speed below
// the stall break (34 m/s and lower) they interpolate to the db's roots computed at that speed
// (a second continuation with other steps), within the interpolation error of an 80-point grid.
TEST_F(DampingTrendDemo, ModelLinesPassThroughTheModelsRootsAtTheRuns) {
    auto plot = PlotBuilder::build(dampingTrendPlot(*trend_));
    auto fplot = PlotBuilder::build(frequencyTrendPlot(*trend_));
    for (int k = 0; k < 2; ++k) {
        const auto* z = curve(*plot, modelRootName(k));
        const auto* f = curve(*fplot, modelRootName(k));
        ASSERT_TRUE(z && f);
        ASSERT_GT(z->dataSize(), 40u);
        for (const auto& r : margin_->runs) {
            if (r.velocity > 34.01) continue;
            for (size_t i = 1; i < z->dataSize(); ++i) {
                const QPointF a = z->sample(i - 1), b = z->sample(i);
                if (!(a.x() <= r.velocity && r.velocity <= b.x())) continue;
                const double w = (r.velocity - a.x()) / (b.x() - a.x());
                const double zeta = a.y() + w * (b.y() - a.y());
                const double fa = f->sample(i - 1).y(), fb = f->sample(i).y();
                EXPECT_NEAR(zeta, r.model[size_t(k)].dampingRatio, 0.003) << r.sequence;
                EXPECT_NEAR(fa + w * (fb - fa), r.model[size_t(k)].frequencyHz,
                            0.005 * r.model[size_t(k)].frequencyHz)
                    << r.sequence;
            }
        }
    }
}

// A point carries its run: hover finds it, a selection rings it.
TEST_F(DampingTrendDemo, PointsCarryTheirRuns) {
    auto plot = PlotBuilder::build(dampingTrendPlot(*trend_));
    plot->resize(800, 500);
    plot->replot();
    const auto& r = margin_->runs.at(2);
    const auto* t = r.identification.mode("1T");
    ASSERT_NE(t, nullptr);
    const QPoint at(
        static_cast<int>(std::lround(plot->transform(QwtPlot::xBottom, r.velocity))),
        static_cast<int>(std::lround(plot->transform(QwtPlot::yLeft, t->dampingRatio))));
    const auto hit = measuredPointAt(*plot, at);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->run.id, r.runId);
    EXPECT_EQ(hit->run.number, r.sequence);
    EXPECT_EQ(hit->run.velocity, r.velocity);
    EXPECT_TRUE(hit->run.simulated);
    highlightRuns(*plot, {r.runId});
    const auto* ring = curve(*plot, PlotBuilder::highlightItemTitle());
    ASSERT_NE(ring, nullptr);
    EXPECT_EQ(ring->dataSize(), 1u);  // 1B is not found at this run: one point to ring
    EXPECT_EQ(ring->sample(0), QPointF(r.velocity, t->dampingRatio));
}

// The report's "Flutter margin" section: the modes table (two rows per run), the onsets
// beside the model's first instability, both plots; in the PDF's text as well.
TEST_F(DampingTrendDemo, ReportHasTheFlutterMarginSectionTablesAndPlots) {
    db::Database d(path_->toStdString());
    const ReportContext ctx{"2026-12-18", "demo.flab", "0"};
    const auto doc =
        composeReport(d, {ReportScope::Series, QString::fromStdString(kTurbulence)}, ctx);
    const ReportSection* s = nullptr;
    for (const auto& sec : doc.sections)
        if (sec.heading == "Flutter margin: " + QString::fromStdString(kTurbulence)) s = &sec;
    ASSERT_NE(s, nullptr);
    std::vector<const ReportTable*> tables;
    std::vector<const ReportPlot*> plots;
    for (const auto& b : s->blocks) {
        if (const auto* t = std::get_if<ReportTable>(&b)) tables.push_back(t);
        if (const auto* p = std::get_if<ReportPlot>(&b)) plots.push_back(p);
    }
    ASSERT_EQ(tables.size(), 2u);
    ASSERT_EQ(plots.size(), 2u);
    const ReportTable& modes = *tables[0];
    ASSERT_EQ(modes.rows.size(), 2 * margin_->runs.size());
    for (size_t i = 0; i < margin_->runs.size(); ++i) {
        const auto& r = margin_->runs[i];
        for (int k = 0; k < 2; ++k) {
            const QStringList& row = modes.rows[2 * i + size_t(k)];
            EXPECT_EQ(row[0], QString::number(r.sequence));
            EXPECT_EQ(row[1], formatNumber(r.velocity, 2));
            EXPECT_EQ(row[2], formatNumber(0.5 * 1.226 * r.velocity * r.velocity, 1));
            EXPECT_EQ(row[3], kTrendModeLabel[k]);
            if (const auto* m = r.identification.mode(kTrendModeLabel[k])) {
                EXPECT_EQ(row[4], formatNumber(m->frequencyHz, 3) + " ± " +
                                      formatNumber(m->frequencyHalfWidth, 3));
                EXPECT_EQ(row[5], formatNumber(m->dampingRatio, 4) + " ± " +
                                      formatNumber(m->dampingHalfWidth, 4));
            } else {
                EXPECT_EQ(row[4], "n/a — not found");
                EXPECT_EQ(row[5], "n/a — not found");
            }
            EXPECT_EQ(row[6], formatNumber(r.model[size_t(k)].frequencyHz, 3));
            EXPECT_EQ(row[7], formatNumber(r.model[size_t(k)].dampingRatio, 4));
            EXPECT_EQ(row[8], "n/a — needs both modes");  // 1B is not found in this series
        }
    }
    const ReportTable& onsets = *tables[1];
    const auto* p = margin_->predicted();
    ASSERT_TRUE(p && margin_->modelOnset);
    bool predicted = false, model = false;
    for (const auto& row : onsets.rows) {
        if (row[0].endsWith("— predicted onset")) {
            predicted = true;
            EXPECT_TRUE(row[0].startsWith("damping of 1T"));
            EXPECT_EQ(row[1], formatNumber(p->velocity, 2));
            EXPECT_EQ(row[2], formatNumber(p->lowerVelocity, 2));
            EXPECT_EQ(row[3], formatNumber(p->upperVelocity, 2));
            const double pct =
                100 * (p->velocity - margin_->modelOnset->velocity) / margin_->modelOnset->velocity;
            EXPECT_EQ(row[4], formatNumber(pct, 1));
        }
        if (row[0].startsWith("model's first instability")) {
            model = true;
            EXPECT_EQ(row[1], formatNumber(margin_->modelOnset->velocity, 2));
        }
    }
    EXPECT_TRUE(predicted && model);
    EXPECT_EQ(plots[0]->spec.title, "Damping trend");
    EXPECT_EQ(plots[1]->spec.title, "Frequency trend");

    QTemporaryDir out;
    QString error;
    QStringList files;
    ASSERT_TRUE(writeReport(d, {ReportScope::Series, QString::fromStdString(kTurbulence)},
                            ReportFormat::Pdf, out.filePath("margin.pdf"), ctx, {}, &files, &error))
        << error.toStdString();
    const QString text = test::runTool("pdftotext", {"-raw", files.value(0), "-"}).out;
    EXPECT_TRUE(text.contains("Flutter margin: " + QString::fromStdString(kTurbulence)));
    EXPECT_TRUE(text.contains("Identified modes: " + QString::fromStdString(kTurbulence)));
    EXPECT_TRUE(text.contains("Frequency trend\n"));    // the plot's title, drawn in the PDF
    EXPECT_TRUE(text.contains("1T identified, ±95%"));  // its legend
    EXPECT_TRUE(text.contains("Velocity [m/s]"));       // its axis
    EXPECT_TRUE(text.contains(formatNumber(p->velocity, 2)));
}

// The demo's ordinary series (0.6 s records, no turbulence): no run's record is long enough to
// identify, so the report's "Flutter margin" section says so in one sentence, with the record
// length read from the stored histories and the length needed recomputed from the
// identification's setup (8 samples per block row after decimation), and keeps only the
// model's first instability and the observed onset; no table of "not found", no plots.
TEST(DampingTrendShortRecords, ReportSaysTheRecordsAreTooShortInsteadOfAnEmptyTable) {
    QTemporaryDir dir;
    const QString path = test::demoDatabaseCopy(dir);
    db::Database d(path.toStdString());
    auto& c = d.connection();
    const std::string name = "SIMULATED W-0290 root angle 2 deg";
    const auto series = db::SeriesRepository(c).find(name);
    ASSERT_TRUE(series);
    const auto m = db::analyzeSeriesMargin(c, series->id, loadModelOptions(c, series->id).config());
    ASSERT_FALSE(m.runs.empty());
    double recordS = 0, needLo = INFINITY, needHi = 0;
    for (const auto& r : m.runs) {
        const auto info = db::TimeHistoryRepository(c).info(r.runId, "bending");
        ASSERT_TRUE(info);
        recordS = double(info->samples) / info->sampleRate;
        const auto& id = r.identification;
        EXPECT_EQ(id.status.code, SolverReason::NoSolution) << "run " << r.sequence;
        ASSERT_GT(id.blockRows, 0);
        const double need = 8.0 * id.blockRows / id.analysisRateHz;
        EXPECT_LT(recordS, need) << "run " << r.sequence;  // too short by the rule itself
        needLo = std::min(needLo, need), needHi = std::max(needHi, need);
    }
    auto sec = [](double x) { return QString::number(x, 'f', 2); };
    const QString needText =
        sec(needLo) == sec(needHi) ? sec(needLo) : sec(needLo) + "–" + sec(needHi);

    const ReportContext ctx{"2026-12-18", "demo.flab", "0"};
    const auto doc = composeReport(d, {ReportScope::Series, QString::fromStdString(name)}, ctx);
    const ReportSection* s = nullptr;
    for (const auto& x : doc.sections)
        if (x.heading == "Flutter margin: " + QString::fromStdString(name)) s = &x;
    ASSERT_NE(s, nullptr);
    std::vector<const ReportTable*> tables;
    std::vector<QString> paragraphs;
    int plots = 0;
    for (const auto& b : s->blocks) {
        if (const auto* t = std::get_if<ReportTable>(&b)) tables.push_back(t);
        if (const auto* p = std::get_if<ReportParagraph>(&b)) paragraphs.push_back(p->text);
        plots += std::holds_alternative<ReportPlot>(b);
    }
    EXPECT_EQ(plots, 0);
    ASSERT_FALSE(paragraphs.empty());
    EXPECT_EQ(paragraphs[0].toStdString(),
              ("No flutter margin from this series: its records of " + sec(recordS) +
               " s are shorter than the " + needText +
               " s the identification needs (8 samples per block row at " +
               QString::number(m.runs[0].identification.analysisRateHz) +
               " Hz after decimation, a block row one period of the band's "
               "lower edge).")
                  .toStdString());
    ASSERT_EQ(tables.size(), 1u);  // the onsets: only the model's and the observed one
    ASSERT_EQ(tables[0]->rows.size(), 2u);
    ASSERT_TRUE(m.modelOnset && m.observedOnset);
    EXPECT_TRUE(tables[0]->rows[0][0].startsWith("model's first instability"));
    EXPECT_EQ(tables[0]->rows[0][1], formatNumber(m.modelOnset->velocity, 2));
    EXPECT_EQ(tables[0]->rows[1][1], formatNumber(*m.observedOnset, 2));
}

// The report's flutter speed at the series' root angle and its "Flutter margin" section's
// model onset are one figure even where the runs record their air density (which the report's
// model takes, their mean): the margin section uses the model of the series' correlation.
TEST(DampingTrendReport, MarginModelOnsetIsTheFlutterSpeedWithTheRunsAirDensity) {
    QTemporaryDir dir;
    const QString path = test::demoDatabaseCopy(dir);
    db::Database d(path.toStdString());
    auto& c = d.connection();
    const std::string name = "SIMULATED W-0290 root angle 2 deg";
    const auto series = db::SeriesRepository(c).find(name);
    ASSERT_TRUE(series);
    for (auto r : db::RunRepository(c).forSeries(series->id)) {
        r.airDensity = 1.15;  // a warm day: 6% below the default 1.226 kg/m³
        db::RunRepository(c).update(r);
    }
    const ReportContext ctx{"2026-12-18", "demo.flab", "0"};
    const auto doc = composeReport(d, {ReportScope::Series, QString::fromStdString(name)}, ctx);
    QString speed, onset;
    for (const auto* t : doc.tables()) {
        if (t->caption.startsWith("Flutter speed per root angle") && t->rows.size() == 1)
            speed = t->rows[0][1];
        if (t->caption.startsWith("Flutter onset"))
            for (const auto& row : t->rows)
                if (row[0].startsWith("model's first instability")) onset = row[1];
    }
    ASSERT_FALSE(speed.isEmpty() || onset.isEmpty());
    EXPECT_EQ(speed.toStdString(), onset.toStdString());
    // The density moved the figure (dynamic pressure ½ρU²): above the default density's.
    const auto atDefault =
        db::analyzeSeriesMargin(c, series->id, loadModelOptions(c, series->id).config());
    ASSERT_TRUE(atDefault.modelOnset);
    EXPECT_GT(speed.toDouble(), atDefault.modelOnset->velocity + 0.5);
    // The GUI's Damping trend tab (its background job) and its series plots predict with the
    // same density: the tab's model onset is the report's figure, and ρ is in the cache keys.
    const Json trend = seriesMarginRequest(d, series->id).job({});
    const MarginTrend t = MarginTrend::fromJson(trend);
    EXPECT_DOUBLE_EQ(t.airDensity, 1.15);
    ASSERT_TRUE(t.modelOnsetVelocity);
    EXPECT_EQ(formatNumber(*t.modelOnsetVelocity, 2).toStdString(), speed.toStdString());
    const auto in = seriesAnalysisInputs(d, series->id);
    ASSERT_TRUE(in.options.airDensity);
    EXPECT_DOUBLE_EQ(*in.options.airDensity, 1.15);
    EXPECT_DOUBLE_EQ(in.cacheKey().at("options").at("air_density").asNumber(), 1.15);
}

// The series view: the tab for the demo's turbulence series (computed in the background), one
// sentence for a constant-root-angle series whose runs have no stored time history.
class DampingTrendView : public test::LabFixture {
protected:
    db::Connection& conn() { return window().session().database().connection(); }
    int tabIndex(SeriesView& v) {
        for (int i = 0; i < v.plotTabs().count(); ++i)
            if (v.plotTabs().tabText(i) == "Damping trend") return i;
        return -1;
    }
};

TEST_F(DampingTrendView, TurbulenceSeriesShowsTheTrendsComputedInTheBackground) {
    const auto s = db::SeriesRepository(conn()).find(kTurbulence);
    ASSERT_TRUE(s);
    SeriesView* view = window().openSeries(s->id);
    ASSERT_NE(view, nullptr);
    ASSERT_GE(tabIndex(*view), 0);
    EXPECT_EQ(view->plotTabs().widget(tabIndex(*view)), &view->dampingTrendTab());
    EXPECT_TRUE(view->dampingTrendShown());
    window().runner().waitForIdle();
    ASSERT_TRUE(view->hasDampingTrend());
    const PlotSpec& spec = view->dampingTrendPlot().spec();
    ASSERT_EQ(spec.experiments.size(), 1u);  // 1B is found at no run: no symbols, a badge
    EXPECT_EQ(spec.experiments[0].name, identifiedName(1, 0.95));
    EXPECT_EQ(spec.experiments[0].points.size(), 5u);  // 1T at every run
    EXPECT_TRUE(spec.badges.join("\n").contains("1B not identified"));
    EXPECT_FALSE(view->frequencyTrendPlot().spec().isEmpty());
    EXPECT_TRUE(
        view->dampingTrendSummary().text().startsWith("Predicted onset from the damping of 1T"));
}

// The demo's ordinary series: records too short to identify; the tab says so (computed in the
// background) with the model's first instability and the observed onset, not empty plots.
TEST_F(DampingTrendView, SeriesWithTooShortRecordsSaysWhyInsteadOfEmptyPlots) {
    const auto s = db::SeriesRepository(conn()).find("SIMULATED W-0290 root angle 2 deg");
    ASSERT_TRUE(s);
    SeriesView* view = window().openSeries(s->id);
    ASSERT_NE(view, nullptr);
    window().runner().waitForIdle();
    ASSERT_TRUE(view->hasDampingTrend());
    EXPECT_FALSE(view->dampingTrendShown());
    const QString text = view->dampingTrendNote().text();
    EXPECT_TRUE(text.startsWith("No flutter margin from this series: its records of 0.60 s are "
                                "shorter than the "))
        << text.toStdString();
    EXPECT_TRUE(text.contains("Model's first instability: ")) << text.toStdString();
    EXPECT_TRUE(text.contains("Observed onset: 35.50 m/s.")) << text.toStdString();
    EXPECT_FALSE(text.contains("No onset predicted from the data")) << text.toStdString();
}

TEST_F(DampingTrendView, SeriesWithoutTimeHistoriesSaysWhyInsteadOfAnEmptyPlot) {
    lab::TestSeries s;
    s.name = "W-0290 typed runs";
    s.specimenCode = "W-0290";
    s.kind = lab::SeriesKind::ConstantRootAngle;
    const auto id = db::SeriesRepository(conn()).insert(s);
    for (int i = 0; i < 3; ++i) {
        lab::WindTunnelRun r;
        r.seriesId = id;
        r.sequence = i + 1;
        r.startedAt = "2026-12-18T10:0" + std::to_string(i) + ":00Z";
        r.endedAt = "2026-12-18T10:0" + std::to_string(i) + ":30Z";
        r.status = lab::RunStatus::Complete;
        r.velocity = 20.0 + 4 * i;
        r.rootAngle = units::degToRad(2.0);
        db::RunRepository(conn()).insert(r);
    }
    SeriesView* view = window().openSeries(id);
    ASSERT_NE(view, nullptr);
    ASSERT_GE(tabIndex(*view), 0);
    window().runner().waitForIdle();
    EXPECT_FALSE(view->dampingTrendShown());
    EXPECT_FALSE(view->hasDampingTrend());
    EXPECT_TRUE(
        view->dampingTrendNote().text().contains("no run of this series has a stored time history"))
        << view->dampingTrendNote().text().toStdString();
}
