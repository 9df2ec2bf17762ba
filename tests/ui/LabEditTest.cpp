// The window on the database's repositories: File > Save copy through db::saveCopy, undo
// of a creation removes the entity through its repository (redo inserts it again), editors
// edit stored entities (update through the repository, undo/redo, field messages and nothing
// written on invalid input), and the simulated flags of the records are on screen.
#include "core/common/Units.h"
#include "db/CalibrationRepository.h"
#include "db/Database.h"
#include "db/GaugeRepository.h"
#include "db/MaterialRepository.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenRepository.h"
#include "db/StaticTestRepository.h"
#include "db/VibrationRepository.h"
#include "ui/data/DatabaseSession.h"
#include "ui/editors/Editors.h"
#include "ui/plots/PlotView.h"
#include "ui/support/LabFixture.h"
#include "ui/views/CorrelationPlots.h"
#include "ui/views/SeriesView.h"

#include <QAction>
#include <QFileInfo>
#include <QTabWidget>
#include <QTreeView>
#include <QUndoStack>

using namespace flutter;
using namespace flutter::ui;
using flutter::ui::test::fill;

namespace {

class LabEdit : public test::LabFixture {
protected:
    db::Connection& conn() { return window().session().database().connection(); }
    QUndoStack& undo() { return window().undoStack(); }
    std::int64_t specimenId(const std::string& code) {
        return db::SpecimenRepository(conn()).idOf(code);
    }
    // A static test made through its editor; 0 (and a failure) when it was not stored.
    std::int64_t newStaticTest(const std::string& code) {
        auto* st = window().openEditor(EditorKind::StaticTest, code);
        if (!st) {
            ADD_FAILURE() << "no static-test editor for " << code;
            return 0;
        }
        fill(*st, "label", "edit me");
        fill(*st, "points", "0, 0, 0, 0, 0\n100, 0.1, 0.01, 1.2, 0.1");
        const bool saved = st->save();
        EXPECT_TRUE(saved) << st->generalError().toStdString();
        const auto tests = db::StaticTestRepository(conn()).forSpecimen(code);
        return saved && !tests.empty() ? tests.back().id : 0;
    }

    // The steps of the editors test, one entity each: an invalid value is refused next to its
    // field and writes nothing, a valid one is stored, undo writes the previous record back and
    // redo the edited one (the mode-shape step checks what an edit keeps).

    // Specimen: the chord; then Lab > Edit selected opens that same editor.
    void editSpecimen() {
        auto& c = conn();
        const auto before = *db::SpecimenRepository(c).find("P-0290");
        auto* sp = window().editEntity(NodeKind::Specimen, specimenId("P-0290"));
        ASSERT_NE(sp, nullptr);
        EXPECT_TRUE(sp->isEditing());
        EXPECT_NEAR(sp->number("chord"), units::mToMm(before.chord), 1e-9);
        fill(*sp, "chord", "-5");
        EXPECT_FALSE(sp->save());
        EXPECT_FALSE(sp->errorText("chord").isEmpty()) << sp->generalError().toStdString();
        EXPECT_DOUBLE_EQ(db::SpecimenRepository(c).find("P-0290")->chord, before.chord)
            << "nothing written";
        fill(*sp, "chord", "80");
        ASSERT_TRUE(sp->save()) << sp->generalError().toStdString();
        EXPECT_NEAR(db::SpecimenRepository(c).find("P-0290")->chord, 0.080, 1e-12);
        EXPECT_EQ(db::SpecimenRepository(c).find("P-0290")->layup, before.layup)
            << "the other fields kept";
        undo().undo();
        EXPECT_DOUBLE_EQ(db::SpecimenRepository(c).find("P-0290")->chord, before.chord);
        undo().redo();
        EXPECT_NEAR(db::SpecimenRepository(c).find("P-0290")->chord, 0.080, 1e-12);

        // Lab > Edit selected (Ctrl+E) opens the same editor for the node selected in the tree.
        window().projectTree().setCurrentIndex(
            window().projectModel().find(NodeKind::Specimen, specimenId("P-0290")));
        auto* action = window().findChild<QAction*>("EditSelected");
        ASSERT_NE(action, nullptr);
        action->trigger();
        EXPECT_EQ(window().tabs().currentWidget(), sp);
    }

    // Material: the first ply material's E_T.
    void editPlyMaterial() {
        auto& c = conn();
        const auto ply = db::MaterialRepository(c).library().plies.at(0);
        auto* m = window().editEntity(NodeKind::Material, 1);
        ASSERT_NE(m, nullptr);
        fill(*m, "E_T", "-1");
        EXPECT_FALSE(m->save());
        EXPECT_FALSE(m->errorText("E_T").isEmpty()) << m->generalError().toStdString();
        EXPECT_DOUBLE_EQ(db::MaterialRepository(c).findPly(ply.name)->E_T, ply.E_T);
        fill(*m, "E_T", "11");
        ASSERT_TRUE(m->save()) << m->generalError().toStdString();
        EXPECT_NEAR(db::MaterialRepository(c).findPly(ply.name)->E_T, 11e9, 1);
        undo().undo();
        EXPECT_DOUBLE_EQ(db::MaterialRepository(c).findPly(ply.name)->E_T, ply.E_T);
        undo().redo();
        EXPECT_NEAR(db::MaterialRepository(c).findPly(ply.name)->E_T, 11e9, 1);
    }

    // Static test: the label and a point.
    void editStaticTest() {
        auto& c = conn();
        const auto sid = newStaticTest("P-0290");
        ASSERT_NE(sid, 0);
        auto* st = window().editEntity(NodeKind::StaticTest, sid);
        ASSERT_NE(st, nullptr);
        fill(*st, "points", "0, 0, 0\nfifty, 0.1, 0.01");
        EXPECT_FALSE(st->save());
        EXPECT_FALSE(st->errorText("points").isEmpty());
        EXPECT_EQ(db::StaticTestRepository(c).find(sid)->points.size(), 2u);
        fill(*st, "points", "0, 0, 0\n100, 0.1, 0.01\n200, 0.2, 0.02");
        fill(*st, "label", "edited");
        ASSERT_TRUE(st->save()) << st->generalError().toStdString();
        EXPECT_EQ(db::StaticTestRepository(c).find(sid)->label, "edited");
        EXPECT_EQ(db::StaticTestRepository(c).find(sid)->points.size(), 3u);
        undo().undo();
        EXPECT_EQ(db::StaticTestRepository(c).find(sid)->label, "edit me");
        EXPECT_EQ(db::StaticTestRepository(c).find(sid)->points.size(), 2u);
        undo().redo();
        EXPECT_EQ(db::StaticTestRepository(c).find(sid)->label, "edited");
    }

    // Vibration test: a frequency.
    void editVibrationTest() {
        auto& c = conn();
        auto* vn = window().openEditor(EditorKind::VibrationTest, "P-0290");
        fill(*vn, "modes", "1B, 7.9\n1T, 40");
        ASSERT_TRUE(vn->save()) << vn->generalError().toStdString();
        const auto vid = db::VibrationRepository(c).forSpecimen("P-0290").back().id;
        auto* v = window().editEntity(NodeKind::VibrationTest, vid);
        ASSERT_NE(v, nullptr);
        fill(*v, "modes", "1B, -7.9\n1T, 40");
        EXPECT_FALSE(v->save());
        EXPECT_FALSE(v->errorText("modes").isEmpty()) << v->generalError().toStdString();
        EXPECT_DOUBLE_EQ(db::VibrationRepository(c).find(vid)->modes.at(0).frequency, 7.9);
        fill(*v, "modes", "1B, 8.1\n1T, 40");
        ASSERT_TRUE(v->save()) << v->generalError().toStdString();
        EXPECT_DOUBLE_EQ(db::VibrationRepository(c).find(vid)->modes.at(0).frequency, 8.1);
        undo().undo();
        EXPECT_DOUBLE_EQ(db::VibrationRepository(c).find(vid)->modes.at(0).frequency, 7.9);
        undo().redo();
        EXPECT_DOUBLE_EQ(db::VibrationRepository(c).find(vid)->modes.at(0).frequency, 8.1);
    }

    // A stored vibration test with measured node lines and mode shapes (the demo's simulated
    // campaign): editing a frequency keeps them, and its simulated flag.
    void editStoredModeShapes() {
        auto& c = conn();
        for (const auto& sp : db::SpecimenRepository(c).all())
            for (const auto& stored : db::VibrationRepository(c).forSpecimen(sp.code)) {
                if (stored.modes.empty() || stored.modes[0].shapePoints.empty()) continue;
                auto* ve = window().editEntity(NodeKind::VibrationTest, stored.id);
                ASSERT_NE(ve, nullptr);
                QStringList lines = ve->text("modes").split('\n');
                lines[0] = QString::fromStdString(stored.modes[0].label) + ", 12.5";
                fill(*ve, "modes", lines.join('\n'));
                ASSERT_TRUE(ve->save()) << ve->generalError().toStdString();
                const auto after = *db::VibrationRepository(c).find(stored.id);
                EXPECT_DOUBLE_EQ(after.modes[0].frequency, 12.5);
                ASSERT_EQ(after.modes.size(), stored.modes.size());
                for (std::size_t k = 0; k < after.modes.size(); ++k) {
                    EXPECT_EQ(after.modes[k].shapePoints.size(),
                              stored.modes[k].shapePoints.size());
                    EXPECT_EQ(after.modes[k].nodeLine.size(), stored.modes[k].nodeLine.size());
                }
                EXPECT_EQ(after.simulated, stored.simulated);
                return;
            }
        ADD_FAILURE() << "the demo has no vibration test with mode shapes";
    }

    // Series: the name (model options and the other fields the form does not show are kept).
    void editSeries() {
        auto& c = conn();
        const auto series = db::SeriesRepository(c).forSpecimen("W-0290").at(0);
        auto* se = window().editEntity(NodeKind::TestSeries, series.id);
        ASSERT_NE(se, nullptr);
        fill(*se, "name", "");
        EXPECT_FALSE(se->save());
        EXPECT_FALSE(se->errorText("name").isEmpty()) << se->generalError().toStdString();
        EXPECT_EQ(db::SeriesRepository(c).find(series.id)->name, series.name);
        fill(*se, "name", "renamed series");
        ASSERT_TRUE(se->save()) << se->generalError().toStdString();
        const auto renamed = *db::SeriesRepository(c).find(series.id);
        EXPECT_EQ(renamed.name, "renamed series");
        EXPECT_EQ(renamed.modelOptionsJson, series.modelOptionsJson);
        EXPECT_EQ(renamed.simulated, series.simulated);
        undo().undo();
        EXPECT_EQ(db::SeriesRepository(c).find(series.id)->name, series.name);
        undo().redo();
        EXPECT_EQ(db::SeriesRepository(c).find(series.id)->name, "renamed series");
    }
};

}  // namespace

TEST_F(LabEdit, SaveCopyOpensAndHoldsTheNewEntities) {
    auto* sp = window().openEditor(EditorKind::Specimen);
    fill(*sp, "code", "C-0001");
    fill(*sp, "freeLength", "300");
    fill(*sp, "chord", "80");
    ASSERT_TRUE(sp->save()) << sp->generalError().toStdString();
    const QString copy = dir_.filePath("copy.flab");
    QString error;
    ASSERT_TRUE(window().saveCopy(copy, &error)) << error.toStdString();
    ASSERT_TRUE(QFileInfo::exists(copy));
    // The open database is still the working one; the copy is a database of its own.
    EXPECT_NE(window().session().path(), copy);
    db::Database d(copy.toStdString(), {});
    const auto s = db::SpecimenRepository(d.connection()).find("C-0001");
    ASSERT_TRUE(s.has_value());
    EXPECT_NEAR(s->chord, 0.080, 1e-12);
    EXPECT_EQ(db::SpecimenRepository(d.connection()).all().size(),
              db::SpecimenRepository(conn()).all().size());
    // Onto the open file itself: refused, said, nothing broken.
    EXPECT_FALSE(window().saveCopy(window().session().path(), &error));
    EXPECT_FALSE(error.isEmpty());
    EXPECT_TRUE(db::SpecimenRepository(conn()).find("C-0001").has_value());
}

TEST_F(LabEdit, UndoOfACreationRemovesItAndRedoInsertsItAgain) {
    const auto id = newStaticTest("P-0290");
    ASSERT_NE(id, 0);
    ASSERT_TRUE(window().projectModel().find(NodeKind::StaticTest, id).isValid());
    undo().undo();
    EXPECT_FALSE(db::StaticTestRepository(conn()).find(id).has_value());
    EXPECT_FALSE(window().projectModel().find(NodeKind::StaticTest, id).isValid());
    undo().redo();
    const auto back = db::StaticTestRepository(conn()).forSpecimen("P-0290");
    ASSERT_EQ(back.size(), 1u);
    EXPECT_EQ(back[0].label, "edit me");
    EXPECT_EQ(back[0].points.size(), 2u);
    EXPECT_TRUE(window().projectModel().find(NodeKind::StaticTest, back[0].id).isValid());

    // A specimen with a series: undoing the specimen first would leave the series without it;
    // the stack undoes the series first, then the specimen, and db/ agrees.
    auto* sp = window().openEditor(EditorKind::Specimen);
    fill(*sp, "code", "U-0001");
    ASSERT_TRUE(sp->save()) << sp->generalError().toStdString();
    auto* se = window().openEditor(EditorKind::TestSeries, "U-0001");
    fill(*se, "name", "U-0001 series");
    ASSERT_TRUE(se->save()) << se->generalError().toStdString();
    undo().undo();
    EXPECT_FALSE(db::SeriesRepository(conn()).find("U-0001 series").has_value());
    undo().undo();
    EXPECT_FALSE(db::SpecimenRepository(conn()).find("U-0001").has_value());
    undo().redo();
    undo().redo();
    const auto series = db::SeriesRepository(conn()).find("U-0001 series");
    ASSERT_TRUE(series.has_value());
    EXPECT_EQ(series->specimenCode, "U-0001");
}

TEST_F(LabEdit, UndoThatDbRefusesIsSaidAndKeepsTheEntity) {
    // A static test created, then (outside the stack) something refers to its specimen's test:
    // a calibration fitted on it. Undoing the creation is refused by db/ and said.
    const auto id = newStaticTest("P-0290");
    ASSERT_NE(id, 0);
    lab::Calibration cal;
    cal.specimenCode = "P-0290";
    cal.channel = lab::GaugeChannel::Bending;
    cal.staticTestId = id;
    cal.slope = 0.01;
    cal.points = {{0, 0}, {1, 0.01}, {2, 0.02}};
    cal.n = 3;
    cal.rSquared = 1;
    cal.date = "2026-01-01";
    // The fixture's own calibration must be stored: without it there is nothing for db/ to
    // refuse, and the test would prove nothing.
    try {
        db::CalibrationRepository(conn()).insert(cal);
    } catch (const std::exception& e) {
        FAIL() << "the fixture's calibration was not stored: " << e.what();
    }
    QString said;
    QObject::connect(&window().session(), &DatabaseSession::failed,
                     [&](const QString& m) { said = m; });
    undo().undo();
    EXPECT_TRUE(db::StaticTestRepository(conn()).find(id).has_value());
    EXPECT_FALSE(said.isEmpty());
}

// Another station (another program on the same notebook, another author) changes a record
// while it is open in an editor: saving the editor's version is refused naming that author and
// writes nothing; reloaded, the edit is stored; its undo is refused once the other station has
// changed the record again (db/RowVersion.h) — nothing of theirs is overwritten unseen.
TEST_F(LabEdit, AnotherStationsChangeIsNeverOverwrittenByAnEditOrAnUndo) {
    auto& c = conn();
    const auto before = *db::SpecimenRepository(c).find("P-0290");
    auto* sp = window().editEntity(NodeKind::Specimen, specimenId("P-0290"));
    ASSERT_NE(sp, nullptr);
    const auto otherStation = [&](const std::string& notes) {
        db::Database other(window().session().database().path());
        other.connection().setAuthor("bo@office");
        auto s = *db::SpecimenRepository(other.connection()).find("P-0290");
        s.notes = notes;
        db::SpecimenRepository(other.connection()).update(s);
    };
    otherStation("re-weighed in the office");
    fill(*sp, "chord", "80");
    EXPECT_FALSE(sp->save());
    EXPECT_NE(sp->generalError().indexOf("bo@office"), -1) << sp->generalError().toStdString();
    EXPECT_DOUBLE_EQ(db::SpecimenRepository(c).find("P-0290")->chord, before.chord);
    EXPECT_EQ(db::SpecimenRepository(c).find("P-0290")->notes, "re-weighed in the office");

    ASSERT_TRUE(sp->edit(EntityRecord(*db::SpecimenRepository(c).find("P-0290"))));  // reload
    fill(*sp, "chord", "80");
    ASSERT_TRUE(sp->save()) << sp->generalError().toStdString();
    EXPECT_NEAR(db::SpecimenRepository(c).find("P-0290")->chord, 0.080, 1e-12);
    EXPECT_EQ(db::SpecimenRepository(c).find("P-0290")->notes, "re-weighed in the office");
    // Undo and redo of this station's own edit work while nobody else writes.
    undo().undo();
    EXPECT_DOUBLE_EQ(db::SpecimenRepository(c).find("P-0290")->chord, before.chord);
    undo().redo();
    EXPECT_NEAR(db::SpecimenRepository(c).find("P-0290")->chord, 0.080, 1e-12);

    otherStation("re-measured in the office");
    QString said;
    QObject::connect(&window().session(), &DatabaseSession::failed,
                     [&](const QString& m) { said = m; });
    const int commands = undo().count();
    undo().undo();
    EXPECT_NE(said.indexOf("bo@office"), -1) << said.toStdString();
    EXPECT_EQ(undo().count(), commands - 1) << "the refused command is dropped from the stack";
    EXPECT_FALSE(undo().canRedo()) << "nothing to redo: the edit was never undone";
    EXPECT_NEAR(db::SpecimenRepository(c).find("P-0290")->chord, 0.080, 1e-12) << "not undone";
    EXPECT_EQ(db::SpecimenRepository(c).find("P-0290")->notes, "re-measured in the office");
}

TEST_F(LabEdit, EditorsEditStoredEntitiesWithUndoRedoAndRejectInvalidEdits) {
    ASSERT_NO_FATAL_FAILURE(editSpecimen());
    ASSERT_NO_FATAL_FAILURE(editPlyMaterial());
    ASSERT_NO_FATAL_FAILURE(editStaticTest());
    ASSERT_NO_FATAL_FAILURE(editVibrationTest());
    ASSERT_NO_FATAL_FAILURE(editStoredModeShapes());
    ASSERT_NO_FATAL_FAILURE(editSeries());
}

TEST_F(LabEdit, SimulatedRecordsAreFlaggedFromTheirFields) {
    auto& c = conn();
    int flagged = 0;
    auto label = [&](NodeKind k, std::int64_t id) {
        const QModelIndex i = window().projectModel().find(k, id);
        EXPECT_TRUE(i.isValid());
        return i.data().toString();
    };
    for (const auto& sp : db::SpecimenRepository(c).all()) {
        for (const auto& t : db::StaticTestRepository(c).forSpecimen(sp.code)) {
            EXPECT_EQ(label(NodeKind::StaticTest, t.id).contains("[simulated]"), t.simulated)
                << t.label;
            flagged += t.simulated;
            if (t.simulated) {
                const auto p = staticTestPlots(window().session().database(), t.id);
                EXPECT_TRUE(p.loadDeflection.badges.join(" ").contains("simulated"));
            }
        }
        for (const auto& v : db::VibrationRepository(c).forSpecimen(sp.code)) {
            EXPECT_EQ(label(NodeKind::VibrationTest, v.id).contains("[simulated]"), v.simulated);
            flagged += v.simulated;
        }
        for (const auto& k : db::CalibrationRepository(c).forSpecimen(sp.code)) {
            EXPECT_EQ(label(NodeKind::Calibration, k.id).contains("[simulated]"), k.simulated);
            flagged += k.simulated;
        }
        for (const auto& s : db::SeriesRepository(c).forSpecimen(sp.code)) {
            if (s.simulated) {
                EXPECT_TRUE(label(NodeKind::TestSeries, s.id).contains("[simulated]")) << s.name;
            }
            flagged += s.simulated;
        }
    }
    EXPECT_GT(flagged, 0) << "the demo's simulated campaign";
    // The flag is the field, not the words: a measured static test named SIMULATED is not flagged.
    auto* st = window().openEditor(EditorKind::StaticTest, "P-0290");
    fill(*st, "label", "SIMULATED in name only");
    fill(*st, "points", "0, 0, 0\n100, 0.1, 0.01");
    ASSERT_TRUE(st->save()) << st->generalError().toStdString();
    const auto id = db::StaticTestRepository(c).forSpecimen("P-0290").back().id;
    EXPECT_FALSE(label(NodeKind::StaticTest, id).contains("[simulated]"));
}

TEST_F(LabEdit, StrainGaugesAreEditedAndTheirCreationUndoneThroughTheRepository) {
    auto* g = window().openEditor(EditorKind::StrainGauge, "P-0290");
    fill(*g, "serial", "G-7");
    fill(*g, "gaugeFactor", "2.05");
    fill(*g, "position", "12.5");
    ASSERT_TRUE(g->save()) << g->generalError().toStdString();
    auto gauges = db::GaugeRepository(conn()).forSpecimen("P-0290");
    ASSERT_EQ(gauges.size(), 1u);
    const auto id = gauges[0].id;
    EXPECT_NEAR(gauges[0].spanwisePosition, 0.0125, 1e-15);  // mm at the edge, m stored

    // Edit: the stored gauge is shown, changed and updated; undo writes the previous one back.
    auto* e = window().editEntity(NodeKind::StrainGauge, id);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->text("serial"), "G-7");
    fill(*e, "gaugeFactor", "-1");
    EXPECT_FALSE(e->save());  // invalid: said next to the field, nothing written
    EXPECT_FALSE(e->errorText("gaugeFactor").isEmpty());
    EXPECT_NEAR(db::GaugeRepository(conn()).find(id)->gaugeFactor, 2.05, 1e-12);
    fill(*e, "gaugeFactor", "2.10");
    ASSERT_TRUE(e->save()) << e->generalError().toStdString();
    EXPECT_NEAR(db::GaugeRepository(conn()).find(id)->gaugeFactor, 2.10, 1e-12);
    undo().undo();
    EXPECT_NEAR(db::GaugeRepository(conn()).find(id)->gaugeFactor, 2.05, 1e-12);

    // Undo of the creation removes the row itself (no retraction any more); redo brings it back.
    undo().undo();
    EXPECT_TRUE(db::GaugeRepository(conn()).forSpecimen("P-0290").empty());
    undo().redo();
    gauges = db::GaugeRepository(conn()).forSpecimen("P-0290");
    ASSERT_EQ(gauges.size(), 1u);
    EXPECT_EQ(gauges[0].serial, "G-7");
}
