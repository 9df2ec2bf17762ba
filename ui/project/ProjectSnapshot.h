#pragma once
// What the project tree shows, as plain data (no Qt, no SQLite): the database layer fills it,
// the UI displays it. Labels and properties are already formatted for display (lab units).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace flutter::ui {

struct SnapshotItem {
    std::int64_t id = 0;  // database row id of the entity
    std::string label;    // e.g. "SP-01 [0_2/90]_s"
    // "" (measured), "assumed" (a material, or a specimen built from one) or "simulated" (a
    // test, calibration, series or run marked simulated): flagged in the tree.
    std::string provenance;
    std::vector<std::pair<std::string, std::string>> properties;  // shown in the properties dock
};

struct TestSeriesItem : SnapshotItem {
    std::vector<SnapshotItem> runs;
};

struct SpecimenItem : SnapshotItem {
    std::vector<SnapshotItem> staticTests;
    std::vector<SnapshotItem> calibrations;
    std::vector<SnapshotItem> vibrationTests;
    std::vector<TestSeriesItem> testSeries;
    std::vector<SnapshotItem> gauges;  // strain gauges (shown last under the specimen)
};

struct ProjectSnapshot {
    std::string databasePath;
    std::vector<SnapshotItem> materials;
    std::vector<SpecimenItem> specimens;
    std::vector<SnapshotItem> airfoilFrames;

    std::size_t runCount() const;
};

}  // namespace flutter::ui
