#pragma once
// Fills the project tree's ProjectSnapshot from an open database, through the
// repositories only.
// Numbers are shown in lab units (mm, g, deg, m/s) via core/common/Units.h; a material whose
// status is `assumed` and a record marked `simulated` carry that provenance (flagged in the
// tree), and a specimen built from an assumed material carries "assumed" too.
//
// Ids: specimens, tests, series, runs, gauges, calibrations: their row ids. Materials and
// airfoil frames have no id in the repositories' API: their position (1-based) in the
// repository's order (by name), which materialName()/frameName() map back.
#include "db/Database.h"
#include "ui/project/ProjectSnapshot.h"

namespace flutter::ui {

ProjectSnapshot loadSnapshot(db::Database& database);

// The material / frame shown with `id` in loadSnapshot's snapshot ("" when none).
std::string materialName(db::Database& database, std::int64_t id);
std::string frameName(db::Database& database, std::int64_t id);

}  // namespace flutter::ui
