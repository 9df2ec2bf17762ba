#include "ui/support/ReportTestDatabase.h"

#include "core/common/Units.h"
#include "core/laminate/Material.h"
#include "core/structure/Specimen.h"
#include "db/CalibrationRepository.h"
#include "db/Database.h"
#include "db/MaterialRepository.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenRepository.h"
#include "db/StaticTestRepository.h"
#include "db/VibrationRepository.h"

namespace flutter::ui::test {

namespace {

std::int64_t addSeries(db::Connection& c, const std::string& name, const std::string& code,
                       const std::string& options = "{}") {
    lab::TestSeries s;
    s.name = name;
    s.specimenCode = code;
    s.kind = lab::SeriesKind::ConstantRootAngle;
    s.tunnel = "MIT 1x1 ft";
    s.date = "2024-05-02";
    s.modelOptionsJson = options;
    return db::SeriesRepository(c).insert(s);
}

void addRuns(db::Connection& c, std::int64_t series, std::int64_t calibration, bool simulated) {
    db::RunRepository runs(c);
    int seq = 0;
    for (double u : {20.0, 22.0, 24.0, 26.0}) {
        lab::WindTunnelRun r;
        r.seriesId = series;
        r.sequence = ++seq;
        r.startedAt = "2024-05-02T10:0" + std::to_string(seq) + ":00Z";
        r.endedAt = "2024-05-02T10:0" + std::to_string(seq) + ":30Z";
        r.status = lab::RunStatus::Complete;
        r.velocity = u;
        r.rootAngle = units::degToRad(2.0);
        r.airDensity = 1.226;
        r.flutterObserved = u >= 24.0;
        if (r.flutterObserved) {
            r.frequency = kFlutterFrequency;
            r.tipTwistAmplitude = units::degToRad(u == 24.0 ? 1.0 : 3.0);
            r.tipDeflectionAmplitude = 0.002;
        }
        r.simulated = simulated;
        r.bendingCalibrationId = calibration;
        runs.insert(r);
    }
}

}  // namespace

void buildReportTestDatabase(const QString& path, const QString& nastyCode) {
    db::Database database(path.toStdString());
    auto& c = database.connection();
    db::Transaction tx(c);
    db::MaterialRepository mats(c);
    const auto& lib = laminate::MaterialLibrary::bundled();
    for (const auto& m : lib.plies) mats.insert(m);
    for (const auto& m : lib.isotropic) mats.insert(m);
    db::SpecimenRepository specs(c);
    const std::string code = "P-0290";
    specs.insert(structure::bundledSpecimen(code));

    lab::StaticTest st;
    st.specimenCode = code;
    st.label = "bending 1";
    st.date = "2024-05-01";
    st.loadChordPosition = 0.25;
    const double arm = structure::bundledSpecimen(code).chord * 0.25;
    for (int i = 0; i <= 4; ++i) {
        lab::StaticTestPoint p;
        p.sequence = i + 1;
        p.load = 0.5 * i;
        p.deflection = *p.load / kBendingStiffness + 1e-4;  // a pointer zero offset of 0.1 mm
        p.twist = *p.load * arm / kTorsionStiffness;
        p.bendingOutput = 0.1 * i;
        p.torsionOutput = 0.05 * i;
        st.points.push_back(p);
    }
    db::StaticTestRepository(c).insert(st);

    lab::Calibration cal;
    cal.specimenCode = code;
    cal.slope = 0.01;
    cal.rSquared = 0.999;
    cal.n = 3;
    cal.points = {{0, 0}, {1, 0.01}, {2, 0.02}};
    cal.date = "2024-05-01";
    const auto calId = db::CalibrationRepository(c).insert(cal);

    lab::VibrationTest vt;
    vt.specimenCode = code;
    vt.date = "2024-05-01";
    vt.modes.push_back({"1B", kMeasured1B, 0.01, {}});
    vt.modes.push_back({"1T", kMeasured1T, std::nullopt, {{0.2, 0.038}, {0.3, 0.038}}});
    db::VibrationRepository(c).insert(vt);

    addRuns(c, addSeries(c, "P-0290 root 2 deg", code), calId, true);
    addSeries(c, "P-0290 empty", code);
    addRuns(c, addSeries(c, "P-0290 no boundary", code, R"({"newton_max_iterations": 1})"), calId,
            false);

    if (!nastyCode.isEmpty()) {
        auto s = structure::bundledSpecimen(code);
        s.code = nastyCode.toStdString();
        specs.insert(s);
        addSeries(c, "nasty series", s.code);
    }
    tx.commit();
}

}  // namespace flutter::ui::test
