#include "core/common/Units.h"
#include "db/SeriesRepository.h"
#include "db/StaticTestRepository.h"
#include "db/VibrationRepository.h"
#include "ui/editors/Editors.h"

#include <QDate>
#include <QPushButton>

namespace flutter::ui {

std::vector<std::vector<double>> parseNumberRows(const QString& text, const std::string& field,
                                                 int minColumns) {
    std::vector<std::vector<double>> rows;
    int lineNo = 0;
    for (const QString& raw : text.split('\n')) {
        ++lineNo;
        const QString line = raw.trimmed();
        if (line.isEmpty()) continue;
        std::vector<double> row;
        for (const QString& cell : line.split(QRegExp("[,;\\t ]+"), Qt::SkipEmptyParts)) {
            bool ok = false;
            const double v = cell.toDouble(&ok);
            if (!ok)
                throw InputError(field, line.toStdString(),
                                 "line " + std::to_string(lineNo) + ": '" + cell.toStdString() +
                                     "' is not a number");
            row.push_back(v);
        }
        if (static_cast<int>(row.size()) < minColumns)
            throw InputError(field, line.toStdString(),
                             "line " + std::to_string(lineNo) + " needs at least " +
                                 std::to_string(minColumns) + " numbers");
        rows.push_back(row);
    }
    return rows;
}

namespace {
std::string s(const QString& x) { return x.toStdString(); }
QString q(const std::string& x) { return QString::fromStdString(x); }
QString num(double v) { return QString::number(v, 'g', 10); }
QString today() { return QDate::currentDate().toString(Qt::ISODate); }

EntityEditor* staticTestEditor(DatabaseSession& ses, QUndoStack& u, const std::string& code,
                               QWidget* parent) {
    auto* e = new EntityEditor(
        EntityEditor::tr("New static test on %1").arg(QString::fromStdString(code)), ses, u,
        parent);
    e->addText("label", EntityEditor::tr("Label"), "bending 1", "label");
    e->addText("date", EntityEditor::tr("Date"), today(), "date");
    e->addText("operator", EntityEditor::tr("Operator"));
    e->addChoice("loadKind", EntityEditor::tr("Load"), {"force", "couple"}, "load kind");
    e->addNumber("loadChord", EntityEditor::tr("Load chord position"), "of chord", "0.25",
                 "load chord position");
    e->addChoice("outputUnit", EntityEditor::tr("Output unit"), {"mV/V", "V"}, "output unit");
    e->addLines("points", EntityEditor::tr("Points"),
                EntityEditor::tr("mass g, bending, torsion[, deflection mm, twist deg] per line"),
                "points");
    e->addText("notes", EntityEditor::tr("Notes"));
    QObject::connect(e->addButton(EntityEditor::tr("Save static test")), &QPushButton::clicked, e,
                     [e] { e->save(); });
    e->setBuilder(
        [e, code](const EntityRecord* base) -> EntityRecord {
            lab::StaticTest t = base ? std::get<lab::StaticTest>(*base) : lab::StaticTest{};
            if (!base) t.specimenCode = code;
            t.label = s(e->text("label"));
            t.date = s(e->text("date"));
            t.operatorName = s(e->text("operator"));
            t.loadKind = lab::staticLoadKindFromString(s(e->text("loadKind")), "load kind");
            t.loadChordPosition = e->number("loadChord");
            t.outputUnit = lab::outputUnitFromString(s(e->text("outputUnit")));
            t.notes = s(e->text("notes"));
            t.points.clear();
            int seq = 0;
            for (const auto& r : parseNumberRows(e->text("points"), "points", 3)) {
                lab::StaticTestPoint p;
                p.sequence = ++seq;
                p.weights = units::gToKg(r[0]);
                p.bendingOutput = r[1];
                p.torsionOutput = r[2];
                if (r.size() > 3) p.deflection = units::mmToM(r[3]);
                if (r.size() > 4) p.twist = units::degToRad(r[4]);
                t.points.push_back(p);
            }
            t.validate();
            return t;
        },
        [e](const EntityRecord& r) {
            const auto& t = std::get<lab::StaticTest>(r);
            e->setValue("label", q(t.label));
            e->setValue("date", q(t.date));
            e->setValue("operator", q(t.operatorName));
            e->setValue("loadKind", q(lab::toString(t.loadKind)));
            e->setValue("loadChord", num(t.loadChordPosition));
            e->setValue("outputUnit", q(lab::toString(t.outputUnit)));
            e->setValue("notes", q(t.notes));
            QStringList lines;  // mass g (a load in N as its mass), bending, torsion[, mm, deg]
            for (const auto& p : t.points) {
                const double kg =
                    p.weights ? *p.weights : p.load.value_or(0.0) / units::kStandardGravity;
                QStringList cells{num(units::kgToG(kg)), num(p.bendingOutput),
                                  num(p.torsionOutput)};
                if (p.deflection || p.twist) cells << num(units::mToMm(p.deflection.value_or(0.0)));
                if (p.twist) cells << num(units::radToDeg(*p.twist));
                lines << cells.join(", ");
            }
            e->setValue("points", lines.join("\n"));
        },
        [](const EntityRecord& r) {
            return EntityEditor::tr("static test %1").arg(q(std::get<lab::StaticTest>(r).label));
        });
    return e;
}

EntityEditor* vibrationTestEditor(DatabaseSession& ses, QUndoStack& u, const std::string& code,
                                  QWidget* parent) {
    auto* e = new EntityEditor(
        EntityEditor::tr("New vibration test on %1").arg(QString::fromStdString(code)), ses, u,
        parent);
    e->addChoice("method", EntityEditor::tr("Method"), {"sweep", "pluck"}, "method");
    e->addText("date", EntityEditor::tr("Date"), today(), "date");
    e->addText("operator", EntityEditor::tr("Operator"));
    e->addLines("modes", EntityEditor::tr("Modes"),
                EntityEditor::tr("label, frequency Hz[, damping ratio] per line, e.g. 1B, 8.1"),
                "frequency");
    e->addText("notes", EntityEditor::tr("Notes"));
    QObject::connect(e->addButton(EntityEditor::tr("Save vibration test")), &QPushButton::clicked,
                     e, [e] { e->save(); });
    e->setBuilder(
        [e, code](const EntityRecord* base) -> EntityRecord {
            lab::VibrationTest v =
                base ? std::get<lab::VibrationTest>(*base) : lab::VibrationTest{};
            if (!base) v.specimenCode = code;
            v.method = lab::vibrationMethodFromString(s(e->text("method")));
            v.date = s(e->text("date"));
            v.operatorName = s(e->text("operator"));
            v.notes = s(e->text("notes"));
            const auto stored =
                v.modes;  // node lines and shape points stay with their mode's label
            v.modes.clear();
            int lineNo = 0;
            for (const QString& raw : e->text("modes").split('\n')) {
                ++lineNo;
                // "label, Hz[, damping]"; a label may hold spaces ("mode 1") when commas separate
                // the cells, else the cells are separated by blanks ("1B 8.1").
                const QString line = raw.trimmed();
                QStringList cells = line.split(
                    QRegExp(line.contains(QRegExp("[,;\\t]")) ? "\\s*[,;\\t]\\s*" : "\\s+"),
                    Qt::SkipEmptyParts);
                if (cells.isEmpty()) continue;
                lab::VibrationMode m;
                m.label = s(cells[0]);
                for (const auto& old : stored)
                    if (old.label == m.label) m = old;
                m.dampingRatio.reset();
                bool ok = cells.size() >= 2;
                if (ok) m.frequency = cells[1].toDouble(&ok);
                if (!ok)
                    throw InputError("mode frequency", raw.toStdString(),
                                     "line " + std::to_string(lineNo) + " needs 'label, Hz'");
                if (cells.size() >= 3) m.dampingRatio = cells[2].toDouble();
                v.modes.push_back(m);
            }
            v.validate();
            return v;
        },
        [e](const EntityRecord& r) {
            const auto& v = std::get<lab::VibrationTest>(r);
            e->setValue("method", q(lab::toString(v.method)));
            e->setValue("date", q(v.date));
            e->setValue("operator", q(v.operatorName));
            e->setValue("notes", q(v.notes));
            QStringList lines;
            for (const auto& m : v.modes)
                lines << (q(m.label) + ", " + num(m.frequency) +
                          (m.dampingRatio ? ", " + num(*m.dampingRatio) : QString()));
            e->setValue("modes", lines.join("\n"));
        },
        [](const EntityRecord& r) {
            return EntityEditor::tr("vibration test %1")
                .arg(q(std::get<lab::VibrationTest>(r).date));
        });
    return e;
}

EntityEditor* seriesEditor(DatabaseSession& ses, QUndoStack& u, const std::string& code,
                           QWidget* parent) {
    auto* e = new EntityEditor(
        EntityEditor::tr("New test series on %1").arg(QString::fromStdString(code)), ses, u,
        parent);
    e->addText("name", EntityEditor::tr("Name"), {}, "name");
    e->addChoice("kind", EntityEditor::tr("Kind"), {"constant_velocity", "constant_root_angle"},
                 "series kind");
    e->addText("tunnel", EntityEditor::tr("Tunnel"), "MIT 1x1 ft", "tunnel");
    e->addText("date", EntityEditor::tr("Date"), today(), "date");
    e->addText("operator", EntityEditor::tr("Operator"));
    e->addText("notes", EntityEditor::tr("Notes"));
    QObject::connect(e->addButton(EntityEditor::tr("Save test series")), &QPushButton::clicked, e,
                     [e] { e->save(); });
    e->setBuilder(
        [e, code](const EntityRecord* base) -> EntityRecord {
            lab::TestSeries t = base ? std::get<lab::TestSeries>(*base) : lab::TestSeries{};
            if (!base) t.specimenCode = code;
            t.name = s(e->text("name"));
            t.kind = lab::seriesKindFromString(s(e->text("kind")));
            t.tunnel = s(e->text("tunnel"));
            t.date = s(e->text("date"));
            t.operatorName = s(e->text("operator"));
            t.notes = s(e->text("notes"));
            t.validate();
            return t;
        },
        [e](const EntityRecord& r) {
            const auto& t = std::get<lab::TestSeries>(r);
            e->setValue("name", q(t.name));
            e->setValue("kind", q(lab::toString(t.kind)));
            e->setValue("tunnel", q(t.tunnel));
            e->setValue("date", q(t.date));
            e->setValue("operator", q(t.operatorName));
            e->setValue("notes", q(t.notes));
        },
        [](const EntityRecord& r) {
            return EntityEditor::tr("test series %1").arg(q(std::get<lab::TestSeries>(r).name));
        });
    return e;
}

}  // namespace

bool editorNeedsSpecimen(EditorKind kind) {
    return kind != EditorKind::Material && kind != EditorKind::Specimen;
}

QString editorTitle(EditorKind kind, const std::string& specimenCode) {
    const QString on = QString::fromStdString(specimenCode);
    switch (kind) {
    case EditorKind::Material: return EntityEditor::tr("New material");
    case EditorKind::Specimen: return EntityEditor::tr("New specimen");
    case EditorKind::StrainGauge: return EntityEditor::tr("New gauge %1").arg(on);
    case EditorKind::StaticTest: return EntityEditor::tr("New static test %1").arg(on);
    case EditorKind::VibrationTest: return EntityEditor::tr("New vibration test %1").arg(on);
    case EditorKind::TestSeries: return EntityEditor::tr("New test series %1").arg(on);
    }
    return {};
}

EntityEditor* makeEditor(EditorKind kind, DatabaseSession& s, QUndoStack& u,
                         const std::string& code, QWidget* parent) {
    switch (kind) {
    case EditorKind::StaticTest: return staticTestEditor(s, u, code, parent);
    case EditorKind::VibrationTest: return vibrationTestEditor(s, u, code, parent);
    case EditorKind::TestSeries: return seriesEditor(s, u, code, parent);
    default: return detail::makeMaterialSideEditor(kind, s, u, code, parent);
    }
}

}  // namespace flutter::ui
