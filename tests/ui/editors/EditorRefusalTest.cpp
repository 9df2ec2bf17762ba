// Every editor refuses what the repository refuses: typed into the real widgets (QTest key
// clicks, a click on the Save button), a value its record's validate() refuses is not written,
// and the rule's own message shows under the field it names, word-wrapped and whole. A layup
// names the column of its first bad character; a number typed in mm is quoted in mm.
#include "core/common/Units.h"
#include "core/structure/Specimen.h"
#include "db/GaugeRepository.h"
#include "db/MaterialRepository.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenRepository.h"
#include "db/StaticTestRepository.h"
#include "db/VibrationRepository.h"
#include "ui/data/DatabaseSession.h"
#include "ui/editors/Editors.h"
#include "ui/support/LabFixture.h"

#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTabWidget>
#include <QTest>
#include <QUndoStack>
#include <functional>

using namespace flutter;
using namespace flutter::ui;

namespace {

class EditorRefusal : public test::LabFixture {
protected:
    void SetUp() override {
        LabFixture::SetUp();
        window().resize(1280, 800);
        window().show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&window()));
    }
    db::Connection& conn() { return window().session().database().connection(); }

    // Types `text` into the field as a user does: select all, then the keys.
    static void type(EntityForm& form, const QString& key, const QString& text) {
        QWidget* w = form.field(key);
        ASSERT_NE(w, nullptr) << key.toStdString();
        w->setFocus();
        if (auto* e = qobject_cast<QLineEdit*>(w)) {
            e->selectAll();
            QTest::keyClick(e, Qt::Key_Backspace);
            QTest::keyClicks(e, text);
        } else if (auto* p = qobject_cast<QPlainTextEdit*>(w)) {
            p->selectAll();
            QTest::keyClick(p, Qt::Key_Backspace);
            QTest::keyClicks(p, text);
        } else {
            FAIL() << key.toStdString() << " is not a text field";
        }
    }
    // Clicks the editor's Save button (the one button whose text starts with "Save").
    static void clickSave(EntityForm& form) {
        for (auto* b : form.findChildren<QPushButton*>())
            if (b->text().startsWith("Save")) {
                QTest::mouseClick(b, Qt::LeftButton);
                return;
            }
        FAIL() << "no Save button";
    }
    // The field's message label: shown, word-wrapped, inside the editor and tall enough for
    // all of its lines at its width (nothing cut off).
    static void expectWholeUnderField(EntityForm& form, const QString& key) {
        auto* label = form.findChild<QLabel*>(key + "_error");
        ASSERT_NE(label, nullptr);
        QCoreApplication::processEvents();
        EXPECT_TRUE(label->isVisible());
        EXPECT_TRUE(label->wordWrap());
        EXPECT_GE(label->height(), label->heightForWidth(label->width())) << "cut off";
        const QRect inForm(label->mapTo(&form, QPoint(0, 0)), label->size());
        EXPECT_TRUE(form.rect().contains(inForm)) << "outside the editor";
        const QWidget* input = form.field(key);
        EXPECT_GE(inForm.top(), input->mapTo(&form, QPoint(0, input->height())).y())
            << "under its field";
    }
    // What the record's own rule says, for the message the editor must show.
    template <class F> static std::string ruleMessage(F validate) {
        try {
            validate();
        } catch (const InputError& e) {
            return e.what();
        }
        ADD_FAILURE() << "the record accepted it";
        return {};
    }
};

TEST_F(EditorRefusal, SpecimenEditorRefusesABadLayupAndSaysAtWhichColumn) {
    const std::size_t before = db::SpecimenRepository(conn()).all().size();
    auto* e = window().openEditor(EditorKind::Specimen);
    ASSERT_NE(e, nullptr);
    type(*e, "code", "L-1");
    const QString layup = "[0_2/9O]s";  // a letter O typed for the zero of 90
    type(*e, "layup", layup);
    clickSave(*e);
    EXPECT_EQ(db::SpecimenRepository(conn()).all().size(), before) << "nothing written";
    EXPECT_FALSE(db::SpecimenRepository(conn()).find("L-1"));
    const QString shown = e->errorText("layup");
    // The column counts characters from 1: where the letter O stands in what was typed.
    const int column = layup.indexOf('O') + 1;
    EXPECT_TRUE(shown.contains(QString("column %1").arg(column))) << shown.toStdString();
    // The words are the record's own (Specimen::validate), not the editor's.
    structure::Specimen sp;
    sp.code = "L-1", sp.layup = layup.toStdString(), sp.freeLength = 0.305, sp.chord = 0.076;
    EXPECT_EQ(shown.toStdString(), ruleMessage([&] { sp.validate(); }));
    expectWholeUnderField(*e, "layup");
    EXPECT_EQ(window().undoStack().count(), 0) << "no command for a refusal";
}

TEST_F(EditorRefusal, ValuesTypedInMillimetresAreQuotedInMillimetres) {
    auto* e = window().openEditor(EditorKind::Specimen);
    ASSERT_NE(e, nullptr);
    type(*e, "code", "L-2");
    type(*e, "freeLength", "-305");
    clickSave(*e);
    EXPECT_FALSE(db::SpecimenRepository(conn()).find("L-2"));
    const QString shown = e->errorText("freeLength");
    EXPECT_TRUE(shown.contains("= -305 mm:")) << shown.toStdString();
    EXPECT_FALSE(shown.contains("0.305")) << "not the SI value: " << shown.toStdString();
    // The rule is requirePositive's, the one the record applies.
    std::string rule;
    try {
        requirePositive("x", units::mmToM(-305));
    } catch (const InputError& x) {
        rule = x.rule();
    }
    ASSERT_FALSE(rule.empty());
    EXPECT_TRUE(shown.endsWith(QString::fromStdString(rule))) << shown.toStdString();
    expectWholeUnderField(*e, "freeLength");

    // A ply thickness in mm, in the material editor.
    const auto lib = db::MaterialRepository(conn()).library();
    auto* m = window().openEditor(EditorKind::Material);
    ASSERT_NE(m, nullptr);
    type(*m, "name", "thin ply");
    for (auto [k, v] : {std::pair{"E_L", "140"},
                        {"E_T", "10"},
                        {"nu_LT", "0.3"},
                        {"G_LT", "6"},
                        {"plyThickness", "-0.13"},
                        {"density", "1600"}})
        type(*m, k, v);
    clickSave(*m);
    EXPECT_TRUE(m->errorText("plyThickness").contains("= -0.13 mm:"))
        << m->errorText("plyThickness").toStdString();
    expectWholeUnderField(*m, "plyThickness");
    EXPECT_EQ(db::MaterialRepository(conn()).library().plies.size(), lib.plies.size());
}

// The specimen's ply count is a whole number: 6.7 is refused, not stored as 6.
TEST_F(EditorRefusal, PlyCountIsAWholeNumber) {
    auto* e = window().openEditor(EditorKind::Specimen);
    ASSERT_NE(e, nullptr);
    type(*e, "code", "L-3");
    type(*e, "plies", "6.7");
    clickSave(*e);
    EXPECT_FALSE(db::SpecimenRepository(conn()).find("L-3"));
    EXPECT_TRUE(e->errorText("plies").contains("6.7")) << e->generalError().toStdString();
    // A count the layup does not have: the record's rule, under the field.
    type(*e, "plies", "7");
    clickSave(*e);
    EXPECT_FALSE(db::SpecimenRepository(conn()).find("L-3"));
    structure::Specimen sp;
    sp.code = "L-3", sp.layup = "[0_2/90]s", sp.freeLength = 0.305, sp.chord = 0.076, sp.plies = 7;
    EXPECT_EQ(e->errorText("plies").toStdString(), ruleMessage([&] { sp.validate(); }));
    expectWholeUnderField(*e, "plies");
}

// The editors of a specimen's tests and gauges: one refused value each, under its field,
// nothing written.
TEST_F(EditorRefusal, EveryEditorShowsItsRecordsRefusalUnderTheField) {
    const std::string code = "P-0290";
    auto& c = conn();
    const auto counts = [&] {
        return std::vector<std::size_t>{db::GaugeRepository(c).forSpecimen(code).size(),
                                        db::StaticTestRepository(c).forSpecimen(code).size(),
                                        db::VibrationRepository(c).forSpecimen(code).size(),
                                        db::SeriesRepository(c).forSpecimen(code).size()};
    };
    const auto before = counts();
    struct Case {
        EditorKind kind;
        QString key, typed, expected;  // `expected`: a part of the shown message
    };
    const Case cases[] = {
        {EditorKind::StrainGauge, "gaugeFactor", "0", "gauge factor = 0"},
        {EditorKind::StrainGauge, "position", "-20", "= -20 mm:"},
        {EditorKind::StaticTest, "date", "last Tuesday", "last Tuesday"},
        {EditorKind::VibrationTest, "modes", "1B, -8", "-8"},
        {EditorKind::TestSeries, "name", "", "(empty)"},
    };
    for (const auto& k : cases) {
        SCOPED_TRACE(k.key.toStdString());
        auto* e = window().openEditor(k.kind, code);
        ASSERT_NE(e, nullptr);
        if (k.kind == EditorKind::StrainGauge) type(*e, "serial", "G-" + k.key);
        type(*e, k.key, k.typed);
        clickSave(*e);
        EXPECT_TRUE(e->errorText(k.key).contains(k.expected))
            << e->errorText(k.key).toStdString() << " | " << e->generalError().toStdString();
        expectWholeUnderField(*e, k.key);
        window().closeTab(window().tabs().currentIndex());
    }
    EXPECT_EQ(counts(), before) << "nothing written";
}

}  // namespace
