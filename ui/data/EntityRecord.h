#pragma once
// One stored entity of the lab database as the undo commands keep it: the core
// record with its id (or its name / code for materials and specimens). insert / update /
// remove go through the entity's repository (db/ validates and names what depends on an
// entity it refuses to remove).
#include "core/lab/LabRecords.h"
#include "core/laminate/Material.h"
#include "core/structure/Specimen.h"
#include "db/Connection.h"
#include "db/RowVersion.h"

#include <optional>
#include <variant>

namespace flutter::ui {

using EntityRecord = std::variant<laminate::PlyMaterial, laminate::IsotropicMaterial,
                                  structure::Specimen, lab::StrainGauge, lab::StaticTest,
                                  lab::VibrationTest, lab::TestSeries, lab::WindTunnelRun>;

// Inserts the record; returns its new id (0 for materials, which are keyed by name).
std::int64_t insertRecord(db::Connection& c, const EntityRecord& r);
// By id / name / code; refused (db::ConflictError) when r's row version is no longer the
// stored one. Returns the new row version.
std::int64_t updateRecord(db::Connection& c, const EntityRecord& r);
void removeRecord(db::Connection& c, const EntityRecord& r);
// The record as stored now under r's id (name / code); nullopt when it is gone.
std::optional<EntityRecord> findRecord(db::Connection& c, const EntityRecord& r);
// The id the record carries (0 for materials); setRecordId sets it (not for materials/specimens).
std::int64_t recordId(const EntityRecord& r);
void setRecordId(EntityRecord& r, std::int64_t id);
// The row version the record was read as (db/RowVersion.h), and setting it.
std::int64_t recordRowVersion(const EntityRecord& r);
void setRecordRowVersion(EntityRecord& r, std::int64_t version);
// Every stored field equal (the row version aside): what an undo compares, to tell whether
// another station has changed the record since this one wrote it.
bool sameContent(const EntityRecord& a, const EntityRecord& b);
// The record as messages name it ("specimen W-0290", "series 'S-1'", "run 3 of series id 2").
std::string recordName(const EntityRecord& r);
// The stored row version and author of the record; nullopt when it is not stored.
std::optional<db::RowStamp> recordStamp(db::Connection& c, const EntityRecord& r);

}  // namespace flutter::ui
