#include "ui/data/EntityRecord.h"

#include "core/common/Error.h"
#include "db/GaugeRepository.h"
#include "db/MaterialRepository.h"
#include "db/RepoSupport.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenRepository.h"
#include "db/StaticTestRepository.h"
#include "db/VibrationRepository.h"

namespace flutter::ui {
namespace {
template <class... F> struct Overload : F... { using F::operator()...; };
template <class... F> Overload(F...) -> Overload<F...>;
}  // namespace

std::int64_t insertRecord(db::Connection& c, const EntityRecord& r) {
    return std::visit(
        Overload{[&](const laminate::PlyMaterial& m) -> std::int64_t {
                     return db::MaterialRepository(c).insert(m), 0;
                 },
                 [&](const laminate::IsotropicMaterial& m) -> std::int64_t {
                     return db::MaterialRepository(c).insert(m), 0;
                 },
                 [&](const structure::Specimen& s) { return db::SpecimenRepository(c).insert(s); },
                 [&](const lab::StrainGauge& g) { return db::GaugeRepository(c).insert(g); },
                 [&](const lab::StaticTest& t) { return db::StaticTestRepository(c).insert(t); },
                 [&](const lab::VibrationTest& t) { return db::VibrationRepository(c).insert(t); },
                 [&](const lab::TestSeries& s) { return db::SeriesRepository(c).insert(s); },
                 [&](const lab::WindTunnelRun& x) { return db::RunRepository(c).insert(x); }},
        r);
}

std::int64_t updateRecord(db::Connection& c, const EntityRecord& r) {
    return std::visit(
        Overload{
            [&](const laminate::PlyMaterial& m) { return db::MaterialRepository(c).update(m); },
            [&](const laminate::IsotropicMaterial& m) {
                return db::MaterialRepository(c).update(m);
            },
            [&](const structure::Specimen& s) { return db::SpecimenRepository(c).update(s); },
            [&](const lab::StrainGauge& g) { return db::GaugeRepository(c).update(g); },
            [&](const lab::StaticTest& t) { return db::StaticTestRepository(c).update(t); },
            [&](const lab::VibrationTest& t) { return db::VibrationRepository(c).update(t); },
            [&](const lab::TestSeries& s) { return db::SeriesRepository(c).update(s); },
            [&](const lab::WindTunnelRun& x) { return db::RunRepository(c).update(x); }},
        r);
}

void removeRecord(db::Connection& c, const EntityRecord& r) {
    std::visit(
        Overload{
            [&](const laminate::PlyMaterial& m) { db::MaterialRepository(c).remove(m.name); },
            [&](const laminate::IsotropicMaterial& m) { db::MaterialRepository(c).remove(m.name); },
            [&](const structure::Specimen& s) { db::SpecimenRepository(c).remove(s.code); },
            [&](const lab::StrainGauge& g) { db::GaugeRepository(c).remove(g.id); },
            [&](const lab::StaticTest& t) { db::StaticTestRepository(c).remove(t.id); },
            [&](const lab::VibrationTest& t) { db::VibrationRepository(c).remove(t.id); },
            [&](const lab::TestSeries& s) { db::SeriesRepository(c).remove(s.id); },
            [&](const lab::WindTunnelRun& x) { db::RunRepository(c).remove(x.id); }},
        r);
}

std::optional<EntityRecord> findRecord(db::Connection& c, const EntityRecord& r) {
    const auto wrap = [](auto found) -> std::optional<EntityRecord> {
        if (!found) return std::nullopt;
        return EntityRecord(*found);
    };
    return std::visit(
        Overload{
            [&](const laminate::PlyMaterial& m) {
                return wrap(db::MaterialRepository(c).findPly(m.name));
            },
            [&](const laminate::IsotropicMaterial& m) {
                return wrap(db::MaterialRepository(c).findIsotropic(m.name));
            },
            [&](const structure::Specimen& s) {
                return wrap(db::SpecimenRepository(c).find(s.code));
            },
            [&](const lab::StrainGauge& g) { return wrap(db::GaugeRepository(c).find(g.id)); },
            [&](const lab::StaticTest& t) { return wrap(db::StaticTestRepository(c).find(t.id)); },
            [&](const lab::VibrationTest& t) {
                return wrap(db::VibrationRepository(c).find(t.id));
            },
            [&](const lab::TestSeries& s) { return wrap(db::SeriesRepository(c).find(s.id)); },
            [&](const lab::WindTunnelRun& x) { return wrap(db::RunRepository(c).find(x.id)); }},
        r);
}

std::int64_t recordId(const EntityRecord& r) {
    return std::visit(Overload{[](const laminate::PlyMaterial&) -> std::int64_t { return 0; },
                               [](const laminate::IsotropicMaterial&) -> std::int64_t { return 0; },
                               [](const structure::Specimen&) -> std::int64_t { return 0; },
                               [](const auto& x) -> std::int64_t { return x.id; }},
                      r);
}

void setRecordId(EntityRecord& r, std::int64_t id) {
    std::visit(Overload{[](laminate::PlyMaterial&) {}, [](laminate::IsotropicMaterial&) {},
                        [](structure::Specimen&) {}, [id](auto& x) { x.id = id; }},
               r);
}

std::int64_t recordRowVersion(const EntityRecord& r) {
    return std::visit([](const auto& x) { return x.rowVersion; }, r);
}

void setRecordRowVersion(EntityRecord& r, std::int64_t version) {
    std::visit([version](auto& x) { x.rowVersion = version; }, r);
}

bool sameContent(const EntityRecord& a, const EntityRecord& b) {
    if (a.index() != b.index()) return false;
    return std::visit(
        [&](const auto& x) {
            using T = std::decay_t<decltype(x)>;
            return db::fingerprint(x) == db::fingerprint(std::get<T>(b));  // no row version
        },
        a);
}

std::string recordName(const EntityRecord& r) {
    return std::visit(
        Overload{[](const laminate::PlyMaterial& m) { return "material " + m.name; },
                 [](const laminate::IsotropicMaterial& m) { return "material " + m.name; },
                 [](const structure::Specimen& s) { return "specimen " + s.code; },
                 [](const lab::StrainGauge& g) {
                     return "strain gauge '" + g.serial + "' of specimen " + g.specimenCode;
                 },
                 [](const lab::StaticTest& t) {
                     return "static test '" + t.label + "' of specimen " + t.specimenCode;
                 },
                 [](const lab::VibrationTest& t) {
                     return "vibration test " + std::to_string(t.id) + " of specimen " +
                            t.specimenCode;
                 },
                 [](const lab::TestSeries& s) { return "series '" + s.name + "'"; },
                 [](const lab::WindTunnelRun& x) {
                     return "run " + std::to_string(x.sequence) + " of series id " +
                            std::to_string(x.seriesId);
                 }},
        r);
}

std::optional<db::RowStamp> recordStamp(db::Connection& c, const EntityRecord& r) {
    return std::visit(
        Overload{
            [&](const laminate::PlyMaterial& m) {
                return db::rowStamp(c, "materials", "name", m.name);
            },
            [&](const laminate::IsotropicMaterial& m) {
                return db::rowStamp(c, "materials", "name", m.name);
            },
            [&](const structure::Specimen& s) {
                return db::rowStamp(c, "specimens", "code", s.code);
            },
            [&](const lab::StrainGauge& g) { return db::rowStamp(c, "strain_gauges", "id", g.id); },
            [&](const lab::StaticTest& t) { return db::rowStamp(c, "static_tests", "id", t.id); },
            [&](const lab::VibrationTest& t) {
                return db::rowStamp(c, "vibration_tests", "id", t.id);
            },
            [&](const lab::TestSeries& s) { return db::rowStamp(c, "test_series", "id", s.id); },
            [&](const lab::WindTunnelRun& x) { return db::rowStamp(c, "runs", "id", x.id); }},
        r);
}

}  // namespace flutter::ui
