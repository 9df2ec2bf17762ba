// A tunnel day from end to end, through the window as a user drives it: a fresh database, a new
// ply material, specimen and series in their editors, five runs logged in the run form (one reduced
// from a time-history CSV through the form's import path), undo and redo, every run completed, the
// series' report exported (the Export report job, headless) — then the database is read back
// through the repositories: five complete runs with their provenance, and a report on disk.
#include "core/common/Units.h"
#include "core/io/TimeHistoryCsv.h"
#include "db/Database.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "ui/LabWindow.h"
#include "ui/analysis/AnalysisRunner.h"
#include "ui/analysis/ReportExportJob.h"
#include "ui/data/DatabaseSession.h"
#include "ui/editors/RunLogForm.h"
#include "ui/support/LabFixture.h"
#include "ui/views/ModelOptionsPanel.h"
#include "ui/views/RunsGrid.h"
#include "ui/views/RunsGridModel.h"
#include "ui/views/SeriesView.h"

#include <QCheckBox>
#include <QFile>
#include <QFileInfo>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QUndoStack>
#include <cmath>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::ui;
using flutter::ui::test::fill;

namespace {

// Bending 0.3 + 0.04 sin(2π 7.5 t) mV/V, torsion 0.02 sin(2π 7.5 t + 0.3) mV/V: 1 kHz for 4 s
// (30 whole cycles), written as the rig's CSV. Measured, not simulated.
QString writeRecord(const QString& path) {
    signal::TimeHistory h;
    h.sampleRateHz = 1000;
    h.channels = {{"bending", "mV/V", {}}, {"torsion", "mV/V", {}}};
    const double w = units::hzToRadPerS(7.5);
    for (int i = 0; i < 4000; ++i) {
        const double t = i / h.sampleRateHz;
        h.channels[0].samples.push_back(0.3 + 0.04 * std::sin(w * t));
        h.channels[1].samples.push_back(0.02 * std::sin(w * t + 0.3));
    }
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly)) return {};
    f.write(QByteArray::fromStdString(signal::formatTimeHistoryCsv(h)));
    return path;
}

class TunnelDay : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(dir_.isValid());
        QSettings().remove("lastDatabase");
        path_ = dir_.filePath("tunnel-day.flab");
        QString error;
        ASSERT_TRUE(window_.openDatabase(path_, true, &error)) << error.toStdString();
    }
    // A fresh database holds no materials: the ply first, then specimen and series, each in
    // its editor; the series' tab open.
    void prepare() {
        auto* m = window_.openEditor(EditorKind::Material);
        ASSERT_NE(m, nullptr);
        for (auto [k, v] : {std::pair{"name", "AS4/3501-6 (flexural)"},
                            {"E_L", "98"},
                            {"E_T", "7.9"},
                            {"nu_LT", "0.28"},
                            {"G_LT", "5.6"},
                            {"plyThickness", "0.134"},
                            {"density", "1520"}})
            fill(*m, k, v);
        ASSERT_TRUE(m->save()) << m->generalError().toStdString();
        auto* sp = window_.openEditor(EditorKind::Specimen);
        ASSERT_NE(sp, nullptr);
        fill(*sp, "code", "TD-1");
        fill(*sp, "fairingMaterial", "");
        ASSERT_TRUE(sp->save()) << sp->generalError().toStdString();
        auto* se = window_.openEditor(EditorKind::TestSeries, "TD-1");
        ASSERT_NE(se, nullptr);
        fill(*se, "name", "TD-1 root angle 2 deg");
        fill(*se, "kind", "constant_root_angle");
        ASSERT_TRUE(se->save()) << se->generalError().toStdString();
        const auto series = db::SeriesRepository(conn()).find("TD-1 root angle 2 deg");
        ASSERT_TRUE(series);
        seriesId_ = series->id;
        view_ = window_.openSeries(seriesId_);
        ASSERT_NE(view_, nullptr);
        view_->optionsPanel().findChild<QCheckBox*>("flutterBoundary")->setChecked(false);
    }
    // Five runs in the run form: four typed and completed, the fifth from its time-history
    // record, left running.
    void logRuns() {
        RunLogForm& form = view_->runForm();
        const QString record = writeRecord(dir_.filePath("run5.csv"));
        ASSERT_FALSE(record.isEmpty());
        for (int i = 0; i < 5; ++i) {
            SCOPED_TRACE(i + 1);
            fill(form, "velocity", QString::number(kVelocities[i]));
            fill(form, "rootAngle", "2");
            fill(form, "tipDeflection", i < 4 ? QString::number(2.0 + i) : QString());
            fill(form, "tipTwist", i < 4 ? "0.25" : "");
            fill(form, "timeHistory", i == 4 ? record : QString());
            ASSERT_TRUE(form.saveRunning()) << form.generalError().toStdString();
            if (i < 4) ASSERT_TRUE(form.complete()) << form.generalError().toStdString();
        }
    }
    void exportReport(const QString& report) {
        QSignalSpy done(&window_.reportJob(), &ReportExportJob::finished);
        QString error;
        ASSERT_TRUE(window_.exportReport({ReportScope::Series, "TD-1 root angle 2 deg"},
                                         ReportFormat::Html, report, &error))
            << error.toStdString();
        window_.reportJob().waitForIdle();
        ASSERT_EQ(done.count(), 1);
        EXPECT_TRUE(done.at(0).at(0).toBool()) << done.at(0).at(2).toString().toStdString();
    }
    std::size_t stored() { return db::RunRepository(conn()).forSeries(seriesId_).size(); }
    db::Connection& conn() { return window_.session().database().connection(); }

    static constexpr double kVelocities[5] = {10, 12, 14, 16, 18};
    QTemporaryDir dir_;
    QString path_;
    LabWindow window_;
    std::int64_t seriesId_ = 0;
    SeriesView* view_ = nullptr;
};

TEST_F(TunnelDay, OpenLogUndoCompleteExportAndTheDatabaseHoldsIt) {
    ASSERT_NO_FATAL_FAILURE(prepare());
    ASSERT_NO_FATAL_FAILURE(logRuns());
    // Undo the fifth run, redo it: back, still running; then completed.
    RunLogForm& form = view_->runForm();
    const std::int64_t fifth = form.currentRunId();
    window_.undoStack().undo();
    EXPECT_EQ(stored(), 4u);
    EXPECT_EQ(view_->runsGrid().model().rowCount(), 4);
    window_.undoStack().redo();
    EXPECT_EQ(stored(), 5u);
    EXPECT_EQ(view_->runsGrid().model().rowCount(), 5);
    ASSERT_TRUE(form.complete()) << form.generalError().toStdString();
    window_.runner().waitForIdle();
    const QString report = dir_.filePath("tunnel-day.html");
    ASSERT_NO_FATAL_FAILURE(exportReport(report));

    // The database afterwards, read through the repositories on a connection of its own.
    db::OpenOptions readOnly;
    readOnly.readOnly = true;
    db::Database after(path_.toStdString(), readOnly);
    const auto runs = db::RunRepository(after.connection()).forSeries(seriesId_);
    ASSERT_EQ(runs.size(), 5u);
    for (int i = 0; i < 5; ++i) {
        SCOPED_TRACE(i + 1);
        EXPECT_EQ(runs[i].sequence, i + 1);
        EXPECT_EQ(runs[i].status, lab::RunStatus::Complete);
        EXPECT_FALSE(runs[i].endedAt.empty());
        EXPECT_FALSE(runs[i].simulated) << "typed or recorded in the tunnel: measured";
        EXPECT_DOUBLE_EQ(runs[i].velocity, kVelocities[i]);
        EXPECT_NEAR(runs[i].rootAngle, units::degToRad(2.0), 1e-15);
    }
    EXPECT_NEAR(*runs[0].tipDeflectionMean, 0.002, 1e-15);  // typed 2 mm
    // The record's reduction: 30 whole cycles of a noiseless sine, so the mean, the amplitudes
    // and the frequency come back to rounding level.
    EXPECT_EQ(runs[4].id, fifth);
    ASSERT_TRUE(runs[4].meanBending && runs[4].oscBending && runs[4].oscTorsion);
    EXPECT_NEAR(*runs[4].meanBending, 0.3, 1e-6);
    EXPECT_NEAR(*runs[4].oscBending, 0.04, 1e-6);
    EXPECT_NEAR(*runs[4].oscTorsion, 0.02, 1e-6);
    ASSERT_TRUE(runs[4].frequency);
    EXPECT_NEAR(*runs[4].frequency, 7.5, 1e-6);
    EXPECT_GT(QFileInfo(report).size(), 0) << "the report exists and is not empty";
    QFile html(report);
    ASSERT_TRUE(html.open(QIODevice::ReadOnly));
    EXPECT_TRUE(html.readAll().contains("TD-1 root angle 2 deg")) << "the report is the series'";
}

}  // namespace
