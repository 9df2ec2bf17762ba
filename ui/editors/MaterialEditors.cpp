#include "core/common/Units.h"
#include "core/io/NumberText.h"
#include "db/GaugeRepository.h"
#include "db/MaterialRepository.h"
#include "db/SpecimenRepository.h"
#include "ui/editors/Editors.h"

#include <QDate>
#include <QPushButton>

namespace flutter::ui {
namespace {
// Moduli are typed in GPa / MPa: 1 GPa = 1e6 kPa, 1 MPa = 1e3 kPa (units::kpaToPa).
double gpaToPa(double v) { return units::kpaToPa(v * 1e6); }
double mpaToPa(double v) { return units::kpaToPa(v * 1e3); }
std::string s(const QString& x) { return x.toStdString(); }
// The number of plies as typed: a whole number (6.7 is refused, not cut to 6); empty = 0,
// not stated. The record's validate() judges the count itself.
int plyCount(const QString& typed) {
    if (typed.isEmpty()) return 0;
    std::string why;
    const auto n = numtext::parseInteger(typed.toStdString(), &why);
    if (!n || *n > 100000 || *n < -100000)
        throw InputError("plies", s(typed), n ? "is too large" : why);
    return static_cast<int>(*n);
}
QString q(const std::string& x) { return QString::fromStdString(x); }

EntityEditor* materialEditor(DatabaseSession& ses, QUndoStack& u, QWidget* parent) {
    auto* e = new EntityEditor(EntityEditor::tr("New material"), ses, u, parent);
    e->addChoice("kind", EntityEditor::tr("Kind"), {"ply", "isotropic"});
    e->addText("name", EntityEditor::tr("Name"), {}, "material name");
    e->addNumber("E_L", EntityEditor::tr("E_L (ply)"), "GPa", {}, "e_l");
    e->addNumber("E_T", EntityEditor::tr("E_T (ply)"), "GPa", {}, "e_t");
    e->addNumber("nu_LT", EntityEditor::tr("ν_LT (ply)"), "", {}, "nu_lt");
    e->addNumber("G_LT", EntityEditor::tr("G_LT (ply)"), "GPa", {}, "g_lt");
    e->addNumber("plyThickness", EntityEditor::tr("Ply thickness"), "mm", {}, "ply thickness");
    e->addNumber("E", EntityEditor::tr("E (isotropic)"), "MPa", {}, "e");
    e->addNumber("nu", EntityEditor::tr("ν (isotropic)"), "", {}, "nu");
    e->addNumber("density", EntityEditor::tr("Density"), "kg/m³", {}, "density");
    e->addChoice("status", EntityEditor::tr("Status"), {"nominal", "measured", "assumed"});
    e->addText("source", EntityEditor::tr("Source"));
    QObject::connect(e->addButton(EntityEditor::tr("Save material")), &QPushButton::clicked, e,
                     [e] { e->save(); });
    e->setBuilder(
        [e](const EntityRecord* base) -> EntityRecord {
            const auto status = laminate::materialStatusFromString(s(e->text("status")));
            if (e->text("kind") == "ply") {
                auto m = base && std::holds_alternative<laminate::PlyMaterial>(*base)
                             ? std::get<laminate::PlyMaterial>(*base)
                             : laminate::PlyMaterial{};
                m.name = s(e->text("name"));
                m.E_L = gpaToPa(e->number("E_L"));
                m.E_T = gpaToPa(e->number("E_T"));
                m.nu_LT = e->number("nu_LT");
                m.G_LT = gpaToPa(e->number("G_LT"));
                m.density = e->number("density");
                m.plyThickness = units::mmToM(e->number("plyThickness"));
                m.status = status;
                m.source = s(e->text("source"));
                m.validate();
                return m;
            }
            auto m = base && std::holds_alternative<laminate::IsotropicMaterial>(*base)
                         ? std::get<laminate::IsotropicMaterial>(*base)
                         : laminate::IsotropicMaterial{};
            m.name = s(e->text("name"));
            m.E = mpaToPa(e->number("E"));
            m.nu = e->number("nu");
            m.G = m.E / (2 * (1 + m.nu));
            m.density = e->number("density");
            m.status = status;
            m.source = s(e->text("source"));
            m.validate();
            return m;
        },
        [e](const EntityRecord& r) {
            const auto num = [](double v) { return QString::number(v, 'g', 10); };
            e->field("kind")->setEnabled(false);  // a material keeps its kind
            e->field("name")->setEnabled(false);  // and its name (the key)
            if (const auto* m = std::get_if<laminate::PlyMaterial>(&r)) {
                e->setValue("kind", "ply");
                e->setValue("name", q(m->name));
                e->setValue("E_L", num(m->E_L / 1e9));
                e->setValue("E_T", num(m->E_T / 1e9));
                e->setValue("nu_LT", num(m->nu_LT));
                e->setValue("G_LT", num(m->G_LT / 1e9));
                e->setValue("density", num(m->density));
                e->setValue("plyThickness", num(units::mToMm(m->plyThickness)));
                e->setValue("status", q(laminate::toString(m->status)));
                e->setValue("source", q(m->source));
            } else if (const auto* f = std::get_if<laminate::IsotropicMaterial>(&r)) {
                e->setValue("kind", "isotropic");
                e->setValue("name", q(f->name));
                e->setValue("E", num(f->E / 1e6));
                e->setValue("nu", num(f->nu));
                e->setValue("density", num(f->density));
                e->setValue("status", q(laminate::toString(f->status)));
                e->setValue("source", q(f->source));
            }
        },
        [](const EntityRecord& r) {
            const auto* p = std::get_if<laminate::PlyMaterial>(&r);
            return EntityEditor::tr("material %1")
                .arg(q(p ? p->name : std::get<laminate::IsotropicMaterial>(r).name));
        });
    return e;
}

EntityEditor* specimenEditor(DatabaseSession& ses, QUndoStack& u, QWidget* parent) {
    auto* e = new EntityEditor(EntityEditor::tr("New specimen"), ses, u, parent);
    e->addText("code", EntityEditor::tr("Code"), {}, "specimen code");
    e->addText("layup", EntityEditor::tr("Layup"), "[0_2/90]s", "layup");
    e->addChoice("kind", EntityEditor::tr("Kind"), {"plate", "wing"}, "kind");
    e->addNumber("freeLength", EntityEditor::tr("Free length"), "mm", "305", "free length");
    e->addNumber("chord", EntityEditor::tr("Chord"), "mm", "76", "chord");
    e->addNumber("plies", EntityEditor::tr("Plies"), "", "6", "plies");
    e->addText("plyMaterial", EntityEditor::tr("Ply material"), "AS4/3501-6 (flexural)",
               "ply material");
    e->addText("fairing", EntityEditor::tr("Fairing"), "none", "fairing");
    e->addText("fairingMaterial", EntityEditor::tr("Fairing material"), "Styrofoam HD-300",
               "fairing material");
    e->addNumber("thickness", EntityEditor::tr("Measured thickness"), "mm", {}, "thickness");
    e->addNumber("mass", EntityEditor::tr("Measured mass"), "g", {}, "mass");
    e->addText("notes", EntityEditor::tr("Notes"));
    QObject::connect(e->addButton(EntityEditor::tr("Save specimen")), &QPushButton::clicked, e,
                     [e] { e->save(); });
    e->setBuilder(
        [e](const EntityRecord* base) -> EntityRecord {
            structure::Specimen sp =
                base ? std::get<structure::Specimen>(*base) : structure::Specimen{};
            sp.code = s(e->text("code"));
            sp.layup = s(e->text("layup"));
            sp.kind = structure::specimenKindFromString(s(e->text("kind")));
            sp.freeLength = units::mmToM(e->number("freeLength"));
            sp.chord = units::mmToM(e->number("chord"));
            sp.plies = plyCount(e->text("plies"));
            sp.plyMaterial = s(e->text("plyMaterial"));
            sp.fairing = e->text("fairing").isEmpty() ? "none" : s(e->text("fairing"));
            sp.fairingMaterial = s(e->text("fairingMaterial"));
            // NACA 00tt: tt is the thickness in per cent of the chord; the record judges the rest.
            if (sp.hasFairing() && sp.fairing.rfind("NACA00", 0) == 0)
                if (const auto tt = numtext::parseInteger(sp.fairing.substr(6)))
                    sp.thicknessRatio = static_cast<double>(*tt) / 100.0;
            sp.measuredThickness.reset();
            sp.measuredMass.reset();
            if (auto t = e->optNumber("thickness")) sp.measuredThickness = units::mmToM(*t);
            if (auto m = e->optNumber("mass")) sp.measuredMass = units::gToKg(*m);
            sp.notes = s(e->text("notes"));
            sp.validate();
            return sp;
        },
        [e](const EntityRecord& r) {
            const auto& sp = std::get<structure::Specimen>(r);
            const auto num = [](double v) { return QString::number(v, 'g', 10); };
            e->field("code")->setEnabled(false);  // the key
            e->setValue("code", q(sp.code));
            e->setValue("layup", q(sp.layup));
            e->setValue("kind", q(structure::toString(sp.kind)));
            e->setValue("freeLength", num(units::mToMm(sp.freeLength)));
            e->setValue("chord", num(units::mToMm(sp.chord)));
            e->setValue("plies", QString::number(sp.plies));
            e->setValue("plyMaterial", q(sp.plyMaterial));
            e->setValue("fairing", q(sp.fairing));
            e->setValue("fairingMaterial", q(sp.fairingMaterial));
            e->setValue("thickness", sp.measuredThickness ? num(units::mToMm(*sp.measuredThickness))
                                                          : QString());
            e->setValue("mass", sp.measuredMass ? num(units::kgToG(*sp.measuredMass)) : QString());
            e->setValue("notes", q(sp.notes));
        },
        [](const EntityRecord& r) {
            return EntityEditor::tr("specimen %1").arg(q(std::get<structure::Specimen>(r).code));
        });
    return e;
}

EntityEditor* gaugeEditor(DatabaseSession& ses, QUndoStack& u, const std::string& code,
                          QWidget* parent) {
    auto* e = new EntityEditor(
        EntityEditor::tr("New strain gauge on %1").arg(QString::fromStdString(code)), ses, u,
        parent);
    e->addChoice("channel", EntityEditor::tr("Channel"), {"bending", "torsion"}, "channel");
    e->addText("model", EntityEditor::tr("Model"), {}, "model");
    e->addText("serial", EntityEditor::tr("Serial"), {}, "serial");
    e->addNumber("gaugeFactor", EntityEditor::tr("Gauge factor"), "", "2.0", "gauge factor");
    e->addChoice("bridge", EntityEditor::tr("Bridge"), {"full", "half", "quarter"}, "bridge type");
    e->addNumber("excitation", EntityEditor::tr("Excitation"), "V", "5", "excitation");
    e->addNumber("gain", EntityEditor::tr("Amplifier gain"), "", "1", "amplifier gain");
    e->addNumber("position", EntityEditor::tr("Spanwise position"), "mm", "0", "spanwise position");
    e->addText("location", EntityEditor::tr("Location"));
    e->addText("calibrationDue", EntityEditor::tr("Calibration due"), {}, "calibration due");
    QObject::connect(e->addButton(EntityEditor::tr("Save gauge")), &QPushButton::clicked, e,
                     [e] { e->save(); });
    e->setBuilder(
        [e, code](const EntityRecord* base) -> EntityRecord {
            lab::StrainGauge g = base ? std::get<lab::StrainGauge>(*base) : lab::StrainGauge{};
            if (!base) g.specimenCode = code;
            g.channel = lab::gaugeChannelFromString(s(e->text("channel")));
            g.model = s(e->text("model"));
            g.serial = s(e->text("serial"));
            g.gaugeFactor = e->number("gaugeFactor");
            g.bridge = lab::bridgeTypeFromString(s(e->text("bridge")));
            g.excitation = e->number("excitation");
            g.amplifierGain = e->number("gain");
            g.spanwisePosition = units::mmToM(e->number("position"));
            g.location = s(e->text("location"));
            g.calibrationDue = s(e->text("calibrationDue"));
            g.validate();
            return g;
        },
        [e](const EntityRecord& r) {
            const auto& g = std::get<lab::StrainGauge>(r);
            const auto num = [](double v) { return QString::number(v, 'g', 10); };
            e->setValue("channel", q(lab::toString(g.channel)));
            e->setValue("model", q(g.model));
            e->setValue("serial", q(g.serial));
            e->setValue("gaugeFactor", num(g.gaugeFactor));
            e->setValue("bridge", q(lab::toString(g.bridge)));
            e->setValue("excitation", num(g.excitation));
            e->setValue("gain", num(g.amplifierGain));
            e->setValue("position", num(units::mToMm(g.spanwisePosition)));
            e->setValue("location", q(g.location));
            e->setValue("calibrationDue", q(g.calibrationDue));
        },
        [](const EntityRecord& r) {
            return EntityEditor::tr("gauge %1").arg(q(std::get<lab::StrainGauge>(r).serial));
        });
    return e;
}

}  // namespace

namespace detail {
EntityEditor* makeMaterialSideEditor(EditorKind kind, DatabaseSession& s, QUndoStack& u,
                                     const std::string& code, QWidget* parent) {
    switch (kind) {
    case EditorKind::Material: return materialEditor(s, u, parent);
    case EditorKind::Specimen: return specimenEditor(s, u, parent);
    case EditorKind::StrainGauge: return gaugeEditor(s, u, code, parent);
    default: return nullptr;
    }
}
}  // namespace detail

}  // namespace flutter::ui
