#pragma once
// The editors of every entity the project tree shows (docs/ui/application.md, Editors and
// undo), made by makeEditor: an EntityEditor with the kind's fields, its builder and its
// shower — a new entity, or a stored one after EntityEditor::edit(record), strain gauges
// included (GaugeRepository::update). Each one takes lab units (mm, g, deg, GPa/MPa for
// moduli) and stores SI via core/common/Units.h; the records' validate() and the repositories
// decide what is valid (the same rules as db/).
//   Material: ply or isotropic.  Specimen.  StrainGauge, StaticTest (points one per line:
//   "load_g, bending, torsion[, deflection_mm, twist_deg]", the load as the mass hung in grams),
//   VibrationTest (modes one per line: "label, frequency_Hz[, damping_ratio]"), TestSeries:
//   these four belong to a specimen.
#include "ui/editors/EntityEditor.h"

#include <vector>

namespace flutter::ui {

enum class EditorKind { Material, Specimen, StrainGauge, StaticTest, VibrationTest, TestSeries };

bool editorNeedsSpecimen(EditorKind kind);
QString editorTitle(EditorKind kind, const std::string& specimenCode);
EntityEditor* makeEditor(EditorKind kind, DatabaseSession& session, QUndoStack& undo,
                         const std::string& specimenCode, QWidget* parent = nullptr);

// Rows of comma-separated numbers (blank lines skipped); InputError(field, line, rule) otherwise.
std::vector<std::vector<double>> parseNumberRows(const QString& text, const std::string& field,
                                                 int minColumns);

namespace detail {  // the material and specimen side (MaterialEditors.cpp); makeEditor is in
                    // TestEditors.cpp
EntityEditor* makeMaterialSideEditor(EditorKind kind, DatabaseSession& s, QUndoStack& u,
                                     const std::string& code, QWidget* parent);
}

}  // namespace flutter::ui
