#pragma once
// One stored entity of the lab database as the undo commands keep it: the core
// record with its id (or its name / code for materials and specimens). insert / update /
// remove go through the entity's repository (db/ validates and names what depends on an
// entity it refuses to remove).
#include "core/lab/LabRecords.h"
#include "core/laminate/Material.h"
#include "core/structure/Specimen.h"
#include "db/Connection.h"

#include <optional>
#include <variant>

namespace flutter::ui {

using EntityRecord = std::variant<laminate::PlyMaterial, laminate::IsotropicMaterial,
                                  structure::Specimen, lab::StrainGauge, lab::StaticTest,
                                  lab::VibrationTest, lab::TestSeries, lab::WindTunnelRun>;

// Inserts the record; returns its new id (0 for materials, which are keyed by name).
std::int64_t insertRecord(db::Connection& c, const EntityRecord& r);
void updateRecord(db::Connection& c, const EntityRecord& r);  // by id / name / code
void removeRecord(db::Connection& c, const EntityRecord& r);
// The record as stored now under r's id (name / code); nullopt when it is gone.
std::optional<EntityRecord> findRecord(db::Connection& c, const EntityRecord& r);
// The id the record carries (0 for materials); setRecordId sets it (not for materials/specimens).
std::int64_t recordId(const EntityRecord& r);
void setRecordId(EntityRecord& r, std::int64_t id);

}  // namespace flutter::ui
