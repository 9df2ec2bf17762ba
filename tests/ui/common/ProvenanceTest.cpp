// The provenance badges of a specimen's plots: one badge per material that is not measured
// (nominal, assumed, or missing from the library, which counts as assumed), ply first, the
// fairing's only when the specimen has a fairing; and the plots on screen and in the reports
// carry the same badges.
#include "ui/common/Provenance.h"
#include "core/common/Units.h"
#include "db/Database.h"
#include "db/MaterialRepository.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenRepository.h"
#include "db/StaticTestRepository.h"
#include "ui/report/ReportComposer.h"
#include "ui/support/ReportTestDatabase.h"
#include "ui/views/CorrelationPlots.h"

#include <QTemporaryDir>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::ui;

namespace {

laminate::MaterialLibrary library() {
    laminate::MaterialLibrary lib;
    for (const auto& [name, status] : {std::pair<const char*, laminate::MaterialStatus>{
                                           "ply measured", laminate::MaterialStatus::Measured},
                                       {"ply nominal", laminate::MaterialStatus::Nominal},
                                       {"ply assumed", laminate::MaterialStatus::Assumed}}) {
        laminate::PlyMaterial p;
        p.name = name;
        p.status = status;
        lib.plies.push_back(p);
    }
    for (const auto& [name, status] : {std::pair<const char*, laminate::MaterialStatus>{
                                           "foam measured", laminate::MaterialStatus::Measured},
                                       {"foam nominal", laminate::MaterialStatus::Nominal}}) {
        laminate::IsotropicMaterial f;
        f.name = name;
        f.status = status;
        lib.isotropic.push_back(f);
    }
    return lib;
}

structure::Specimen specimen(const std::string& ply, const std::string& fairing,
                             const std::string& fairingMaterial) {
    structure::Specimen s;
    s.code = "S-1";
    s.plyMaterial = ply;
    s.fairing = fairing;
    s.fairingMaterial = fairingMaterial;
    return s;
}

}  // namespace

TEST(Provenance, EveryMaterialThatIsNotMeasuredIsBadgedPlyFirst) {
    const auto lib = library();
    EXPECT_TRUE(provenanceBadges(specimen("ply measured", "none", ""), lib).isEmpty());
    EXPECT_TRUE(provenanceBadges(specimen("ply measured", "foam", "foam measured"), lib).isEmpty());
    EXPECT_EQ(provenanceBadges(specimen("ply nominal", "none", ""), lib),
              QStringList{"nominal material: ply nominal"});
    EXPECT_EQ(provenanceBadges(specimen("ply assumed", "foam", "foam nominal"), lib),
              (QStringList{"assumed material: ply assumed", "nominal material: foam nominal"}));
    EXPECT_EQ(provenanceBadges(specimen("ply measured", "foam", "foam nominal"), lib),
              QStringList{"nominal material: foam nominal"});
}

TEST(Provenance, AMissingMaterialCountsAsAssumedAndNoFairingMeansNoFairingBadge) {
    const auto lib = library();
    EXPECT_EQ(provenanceBadges(specimen("unobtainium", "none", ""), lib),
              QStringList{"assumed material: unobtainium"});
    EXPECT_EQ(provenanceBadges(specimen("ply measured", "foam", "no such foam"), lib),
              QStringList{"assumed material: no such foam"});
    // A fairing material named on a specimen without a fairing is not used: no badge.
    EXPECT_TRUE(provenanceBadges(specimen("ply measured", "none", "foam nominal"), lib).isEmpty());
    // A ply material looked up among the isotropic ones is not found: plies and foams are
    // different kinds.
    EXPECT_EQ(provenanceBadges(specimen("foam measured", "none", ""), lib),
              QStringList{"assumed material: foam measured"});
}

TEST(Provenance, PlotsOnScreenAndInTheReportCarryTheSameBadges) {
    QTemporaryDir dir;
    const QString path = dir.filePath("prov.flab");
    test::buildReportTestDatabase(path);
    db::Database d(path.toStdString());
    auto& c = d.connection();
    const auto sp = *db::SpecimenRepository(c).find("P-0290");
    const auto lib = db::MaterialRepository(c).library();
    const auto expected = provenanceBadges(sp, lib);
    // The bundled P-0290 is built from a literature-nominal ply: its badge comes first.
    ASSERT_NE(lib.findPly(sp.plyMaterial), nullptr);
    ASSERT_EQ(lib.findPly(sp.plyMaterial)->status, laminate::MaterialStatus::Nominal);
    ASSERT_FALSE(expected.isEmpty());
    EXPECT_EQ(expected.front(), QString::fromStdString("nominal material: " + sp.plyMaterial));
    const auto has = [&](const QStringList& badges) {
        for (const auto& b : expected)
            if (!badges.contains(b)) return false;
        return true;
    };
    const auto tests = db::StaticTestRepository(c).forSpecimen("P-0290");
    ASSERT_FALSE(tests.empty());
    const auto screen = staticTestPlots(d, tests[0].id);
    EXPECT_TRUE(has(screen.loadDeflection.badges))
        << screen.loadDeflection.badges.join("; ").toStdString();
    const auto series = db::SeriesRepository(c).find("P-0290 root 2 deg");
    ASSERT_TRUE(series.has_value());
    const auto seriesScreen = seriesPlots(d, series->id, nullptr, "computing…");
    EXPECT_TRUE(has(seriesScreen.vg.badges)) << seriesScreen.vg.badges.join("; ").toStdString();
    // The series without runs: the report has the specimen's static and vibration plots and
    // no aeroelastic analysis to wait for.
    const auto doc =
        composeReport(d, {ReportScope::Series, "P-0290 empty"}, {"2024-05-01", "prov.flab", "0"});
    const auto plots = doc.plots();
    ASSERT_FALSE(plots.empty());
    for (const auto* plot : plots)
        EXPECT_TRUE(has(plot->spec.badges))
            << plot->spec.title.toStdString() << ": " << plot->spec.badges.join("; ").toStdString();
}

// One rule for what is simulated, the same as the tree's and the report's: a run is simulated
// when its own record says so. A run logged by hand into a simulated series is drawn as
// measured (no "simulated" cross), the series' own runs as simulated.
TEST(Provenance, ARunIsSimulatedWhenItsOwnRecordSaysSo) {
    QTemporaryDir dir;
    const QString path = dir.filePath("sim.flab");
    test::buildReportTestDatabase(path);
    db::Database d(path.toStdString());
    auto& c = d.connection();
    auto series = *db::SeriesRepository(c).find("P-0290 root 2 deg");
    series.simulated = true;
    db::SeriesRepository(c).update(series);
    lab::WindTunnelRun typed;
    typed.seriesId = series.id;
    typed.sequence = 99;
    typed.startedAt = "2026-12-18T10:00:00Z";
    typed.endedAt = "2026-12-18T10:05:00Z";
    typed.status = lab::RunStatus::Complete;
    typed.velocity = 17.25;
    typed.rootAngle = units::degToRad(2);
    typed.simulated = false;
    db::RunRepository(c).insert(typed);
    const auto plots = seriesPlots(d, series.id, nullptr, "computing…");
    bool seen = false;
    for (const auto& e : plots.flutterBoundary.experiments)
        for (const auto& p : e.points)
            if (std::abs(p.y - 17.25) < 1e-9) {
                seen = true;
                EXPECT_FALSE(p.simulated) << "a typed run drawn as simulated";
            }
    EXPECT_TRUE(seen);
    EXPECT_TRUE(plots.flutterBoundary.badges.contains("simulated series"));
}
