#include "core/common/Units.h"
#include "db/GaugeRepository.h"
#include "db/MaterialRepository.h"
#include "db/SpecimenRepository.h"
#include "ui/data/Retraction.h"
#include "ui/editors/Editors.h"

#include <QDate>
#include <QPushButton>

namespace flutter::ui {
namespace {
// Moduli are typed in GPa / MPa: 1 GPa = 1e6 kPa, 1 MPa = 1e3 kPa (units::kpaToPa).
double gpaToPa(double v) { return units::kpaToPa(v * 1e6); }
double mpaToPa(double v) { return units::kpaToPa(v * 1e3); }
std::string s(const QString& q) { return q.toStdString(); }

EntityEditor* materialEditor(DatabaseSession& ses, QUndoStack& u, const std::string& code, QWidget* parent) {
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
    QObject::connect(e->addButton(EntityEditor::tr("Save material")), &QPushButton::clicked, e, [e] { e->save(); });
    e->setWriter([e, code](db::Connection& c) -> EntityEditor::Written {
        db::MaterialRepository repo(c);
        const auto status = laminate::materialStatusFromString(s(e->text("status")));
        if (e->text("kind") == "ply") {
            laminate::PlyMaterial m;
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
            repo.insert(m);
            return {retractionKey("materials", m.name), EntityEditor::tr("new material %1").arg(e->text("name")), 0};
        }
        laminate::IsotropicMaterial m;
        m.name = s(e->text("name"));
        m.E = mpaToPa(e->number("E"));
        m.nu = e->number("nu");
        m.G = m.E / (2 * (1 + m.nu));
        m.density = e->number("density");
        m.status = status;
        m.source = s(e->text("source"));
        m.validate();
        repo.insert(m);
        return {retractionKey("materials", m.name), EntityEditor::tr("new material %1").arg(e->text("name")), 0};
    });
    return e;
}

EntityEditor* specimenEditor(DatabaseSession& ses, QUndoStack& u, const std::string& code, QWidget* parent) {
    auto* e = new EntityEditor(EntityEditor::tr("New specimen"), ses, u, parent);
    e->addText("code", EntityEditor::tr("Code"), {}, "specimen code");
    e->addText("layup", EntityEditor::tr("Layup"), "[0_2/90]s", "layup");
    e->addChoice("kind", EntityEditor::tr("Kind"), {"plate", "wing"}, "kind");
    e->addNumber("freeLength", EntityEditor::tr("Free length"), "mm", "305", "free length");
    e->addNumber("chord", EntityEditor::tr("Chord"), "mm", "76", "chord");
    e->addNumber("plies", EntityEditor::tr("Plies"), "", "6", "plies");
    e->addText("plyMaterial", EntityEditor::tr("Ply material"), "AS4/3501-6 (flexural)", "ply material");
    e->addText("fairing", EntityEditor::tr("Fairing"), "none", "fairing");
    e->addText("fairingMaterial", EntityEditor::tr("Fairing material"), "Styrofoam HD-300", "fairing material");
    e->addNumber("thickness", EntityEditor::tr("Measured thickness"), "mm", {}, "thickness");
    e->addNumber("mass", EntityEditor::tr("Measured mass"), "g", {}, "mass");
    e->addText("notes", EntityEditor::tr("Notes"));
    QObject::connect(e->addButton(EntityEditor::tr("Save specimen")), &QPushButton::clicked, e, [e] { e->save(); });
    e->setWriter([e, code](db::Connection& c) -> EntityEditor::Written {
        structure::Specimen sp;
        sp.code = s(e->text("code"));
        sp.layup = s(e->text("layup"));
        sp.kind = structure::specimenKindFromString(s(e->text("kind")));
        sp.freeLength = units::mmToM(e->number("freeLength"));
        sp.chord = units::mmToM(e->number("chord"));
        sp.plies = static_cast<int>(e->optNumber("plies").value_or(0));
        sp.plyMaterial = s(e->text("plyMaterial"));
        sp.fairing = e->text("fairing").isEmpty() ? "none" : s(e->text("fairing"));
        sp.fairingMaterial = s(e->text("fairingMaterial"));
        if (sp.hasFairing() && sp.fairing.size() >= 8 && sp.fairing.rfind("NACA00", 0) == 0)
            sp.thicknessRatio = std::stoi(sp.fairing.substr(6)) / 100.0;
        if (auto t = e->optNumber("thickness")) sp.measuredThickness = units::mmToM(*t);
        if (auto m = e->optNumber("mass")) sp.measuredMass = units::gToKg(*m);
        sp.notes = s(e->text("notes"));
        sp.validate();
        db::SpecimenRepository repo(c);
        const auto id = repo.insert(sp);
        return {retractionKey("specimens", id), EntityEditor::tr("new specimen %1").arg(e->text("code")), id};
    });
    return e;
}

EntityEditor* gaugeEditor(DatabaseSession& ses, QUndoStack& u, const std::string& code, QWidget* parent) {
    auto* e = new EntityEditor(EntityEditor::tr("New strain gauge on %1").arg(QString::fromStdString(code)), ses, u, parent);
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
    QObject::connect(e->addButton(EntityEditor::tr("Save gauge")), &QPushButton::clicked, e, [e] { e->save(); });
    e->setWriter([e, code](db::Connection& c) -> EntityEditor::Written {
        lab::StrainGauge g;
        g.specimenCode = code;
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
        const auto id = db::GaugeRepository(c).insert(g);
        return {retractionKey("strain_gauges", id), EntityEditor::tr("new gauge %1").arg(e->text("serial")), id};
    });
    return e;
}


}  // namespace

namespace detail {
EntityEditor* makeMaterialSideEditor(EditorKind kind, DatabaseSession& s, QUndoStack& u, const std::string& code,
                                     QWidget* parent) {
    switch (kind) {
        case EditorKind::Material: return materialEditor(s, u, code, parent);
        case EditorKind::Specimen: return specimenEditor(s, u, code, parent);
        case EditorKind::StrainGauge: return gaugeEditor(s, u, code, parent);
        default: return nullptr;
    }
}
}  // namespace detail

}  // namespace flutter::ui
