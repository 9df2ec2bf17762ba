#pragma once
// Provenance of a specimen's numbers, said on every plot of them (on screen and in reports):
// a material that is not measured — nominal (literature values), assumed, or not in the
// library at all (counted as assumed) — makes every stiffness, frequency and speed predicted
// from it an estimate, not a property of this specimen.
#include "core/laminate/Material.h"
#include "core/structure/Specimen.h"

#include <QStringList>

namespace flutter::ui {

// "<status> material: <name>" for the specimen's ply material and, when it has a fairing, the
// fairing's material, each only when its status is not `measured` (a material missing from
// `library` reads "assumed"). Ply first; empty when every material is measured.
QStringList provenanceBadges(const structure::Specimen& specimen,
                             const laminate::MaterialLibrary& library);

}  // namespace flutter::ui
