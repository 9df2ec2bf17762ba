// Golden text of the demo database's report tables: the CSV of every table of
// the W-0290 simulated-campaign series report, the W-0290 specimen report and the P-0290
// (reference, no tests) specimen report, written by `flutterlab report --format csv` from the
// test tree's demo database (FLUTTERLAB_TEST_DEMO_DB, built by the ctest fixture
// cli_build_test_demo_database), byte-compared with tests/ui/golden/demo_*.csv.
//
// The goldens are regression pins only. Each golden table is also checked here against an
// independent computation: measured cells against the records exported by `flutterlab db
// export` (least-squares slopes of the static points recomputed, runs, onsets, calibrations),
// predicted frequencies against the generalised eigenproblem K v = ω² M v solved directly
// with Eigen, predicted stiffnesses against K⁻¹Q solved directly, the divergence speed against
// a bisection on det(K − ½ρU²A(0)), and the difference columns recomputed from the two columns.
//
// Regenerate after an intended change:
//   FLUTTERLAB_UPDATE_GOLDEN=1 build/bin/flutterlab_cli_tests --gtest_filter='DemoReportGolden.*'
// then REVIEW `git diff tests/ui/golden/` line by line before committing: every changed cell is
// a changed result and must be explained in the commit message.
#include "CliRunner.h"
#include "DemoRecords.h"

#include "core/aeroelastic/AeroelasticModel.h"
#include "core/aeroelastic/StripAerodynamics.h"
#include "core/common/Units.h"
#include "core/laminate/Material.h"
#include "core/structure/FreeVibration.h"
#include "core/structure/Specimen.h"
#include "core/structure/StaticSolver.h"
#include "core/structure/StructuralModel.h"

#include <Eigen/Dense>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QTemporaryDir>
#include <cmath>
#include <gtest/gtest.h>
#include <map>
#include <optional>
#include <set>

using namespace flutter;
using namespace demotest;
using clitest::runCli;

namespace {

const char* kGoldenDir = FLUTTERLAB_SOURCE_DIR "/tests/ui/golden/";

class DemoReportGolden : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir_ = new QTemporaryDir;
        records_ = new QJsonObject(exportSpecimen(FLUTTERLAB_TEST_DEMO_DB, "W-0290", dir_->path()));
        reports_ = new std::map<std::string, Report>;
        const QJsonArray series = (*records_)["series"].toArray();
        if (!series.isEmpty()) seriesName_ = series[0].toObject()["name"].toString().toStdString();
    }
    static void TearDownTestSuite() {
        delete reports_;
        delete records_;
        delete dir_;
    }
    // The CSV report of a selection ("--series NAME" or "--specimen CODE"), written once.
    static const Report& report(const std::string& scopeOption, const std::string& name) {
        const std::string key = scopeOption + " " + name;
        auto it = reports_->find(key);
        if (it == reports_->end())
            it = reports_
                     ->emplace(key,
                               writeCsvReport(FLUTTERLAB_TEST_DEMO_DB, scopeOption, name,
                                              dir_->filePath(QString::number(reports_->size()))))
                     .first;
        return it->second;
    }
    static const Report& seriesReport() { return report("--series", seriesName_); }
    static const Report& w0290() { return report("--specimen", "W-0290"); }
    static const Report& p0290() { return report("--specimen", "P-0290"); }
    static QJsonArray records(const char* key) { return (*records_)[key].toArray(); }
    static QJsonArray runs() { return records("series")[0].toObject()["runs"].toArray(); }

    static void expectGolden(const Report& r, const std::string& goldenName) {
        ASSERT_FALSE(r.tables.empty()) << r.error;
        const QString path = QString(kGoldenDir) + QString::fromStdString(goldenName);
        if (qEnvironmentVariableIsSet(
                "FLUTTERLAB_UPDATE_GOLDEN")) {  // review the diff before committing
            QFile f(path);
            ASSERT_TRUE(f.open(QIODevice::WriteOnly));
            f.write(QByteArray::fromStdString(r.goldenText));
        }
        EXPECT_EQ(r.goldenText, clitest::slurp(path.toStdString())) << "golden " << goldenName;
    }

    static QTemporaryDir* dir_;
    static QJsonObject* records_;
    static std::map<std::string, Report>* reports_;
    static std::string seriesName_;
};
QTemporaryDir* DemoReportGolden::dir_ = nullptr;
QJsonObject* DemoReportGolden::records_ = nullptr;
std::map<std::string, Report>* DemoReportGolden::reports_ = nullptr;
std::string DemoReportGolden::seriesName_;

structure::StructuralModel w0290Structure() {
    return structure::buildStructuralModel(structure::bundledSpecimen("W-0290"),
                                           laminate::MaterialLibrary::bundled(),
                                           structure::StructuralOptions{});
}

}  // namespace

TEST_F(DemoReportGolden, SeriesReportTablesMatchGoldenText) {
    ASSERT_FALSE(seriesName_.empty()) << "the demo database has no series of W-0290";
    expectGolden(seriesReport(), "demo_series_W-0290_tables.csv");
}

TEST_F(DemoReportGolden, W0290SpecimenReportTablesMatchGoldenText) {
    expectGolden(w0290(), "demo_specimen_W-0290_tables.csv");
}

TEST_F(DemoReportGolden, P0290SpecimenReportTablesMatchGoldenText) {
    expectGolden(p0290(), "demo_specimen_P-0290_tables.csv");
}

TEST_F(DemoReportGolden, EveryDifferenceIsRecomputedFromItsTwoColumns) {
    int checked = 0;
    for (const Report* r : {&seriesReport(), &w0290(), &p0290()})
        for (const auto& t : r->tables)
            if (t.isComparison()) checked += expectConsistentDifferences(t);
    EXPECT_GE(checked, 10);  // the campaign's static, frequency, flutter and LCO rows
}

// The torsional-stiffness row of a static test by its label (a couple test has a second row,
// "<label> (with K22^C)", right after it).
const std::vector<std::string>& torsionRow(const CsvTable& t, const std::string& label) {
    for (const auto& row : t.rows)
        if (row[0] == label) return row;
    ADD_FAILURE() << "no torsional-stiffness row for " << label;
    static const std::vector<std::string> none(5, "n/a");
    return none;
}

TEST_F(DemoReportGolden, StaticStiffnessAgainstTheStaticPointsAndADirectSolve) {
    const auto model = w0290Structure();
    for (const Report* r : {&seriesReport(), &w0290()}) {
        const auto* bend = r->find("bending-stiffness");
        const auto* tors = r->find("torsional-stiffness");
        ASSERT_TRUE(bend && tors);
        const QJsonArray tests = records("static_tests");
        ASSERT_EQ(bend->rows.size(), static_cast<size_t>(tests.size()));
        for (int i = 0; i < tests.size(); ++i) {
            const auto t = tests[i].toObject();
            const auto& row = bend->rows[static_cast<size_t>(i)];
            EXPECT_EQ(row[0], t["label"].toString().toStdString());
            if (t["load_kind"].toString() == "couple") {
                // Couple test (±F at the edges): no tip force, M = F c. Predicted k_t = M/θ of
                // K q = Q(0, c) solved directly; measured = 1 / least-squares slope of (F c, θ).
                EXPECT_EQ(row[1], "n/a — couple test: no tip force");
                const auto& trow = torsionRow(*tors, t["label"].toString().toStdString());
                const Eigen::VectorXd q =
                    model.K.ldlt().solve(structure::tipLoadVector(model, {0.0, model.chord}));
                EXPECT_NEAR(number(trow[1]), model.chord / model.pitch(q, model.length, 0),
                            0.0005 + 1e-9);
                const auto pts = couplePoints(t, model.chord);
                ASSERT_GE(pts.size(), 3u);
                EXPECT_NEAR(number(trow[2]), 1.0 / lsSlope(pts, false), 0.0005 + 1e-9);
                continue;
            }
            const double a = t["load_chord_fraction"].toDouble(0.25);
            const double arm = model.chord * (0.5 - a);
            // Predicted: K q = Q for a unit tip force at arm, solved directly (linear model).
            const Eigen::VectorXd q =
                model.K.ldlt().solve(structure::tipLoadVector(model, {1.0, arm}));
            EXPECT_NEAR(number(row[1]), 1.0 / model.deflection(q, model.length, 0), 0.05 + 1e-9);
            // Measured: the reciprocal least-squares slope of the exported points (with intercept).
            const auto pts = staticPoints(t);
            if (pts.size() >= 2 && isNumber(row[2])) {
                EXPECT_NEAR(number(row[2]), 1.0 / lsSlope(pts, false), 0.05 + 1e-9);
            }
            const auto& trow = torsionRow(*tors, t["label"].toString().toStdString());
            if (std::abs(arm) > 1e-12 && isNumber(trow[1])) {
                const double theta = model.pitch(q, model.length, 0);
                EXPECT_NEAR(number(trow[1]), arm / theta, 0.0005 + 1e-9);
            }
        }
    }
}

TEST_F(DemoReportGolden, PredictedFrequenciesAreTheGeneralisedEigenvaluesAndMeasuredTheRecords) {
    const auto model = w0290Structure();
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(model.K, model.M);
    ASSERT_EQ(eig.info(), Eigen::Success);
    std::vector<double> hz;
    for (int i = 0; i < eig.eigenvalues().size(); ++i)
        hz.push_back(std::sqrt(eig.eigenvalues()(i)) / (2 * units::kPi));
    // freeVibration (the report's path) agrees with the direct solve to rounding.
    const auto fv = structure::freeVibration(model);
    ASSERT_EQ(fv.frequenciesHz.size(), static_cast<long>(hz.size()));
    for (size_t i = 0; i < hz.size(); ++i)
        EXPECT_NEAR(fv.frequenciesHz(static_cast<long>(i)), hz[i], 1e-9 * hz[i]);
    const QJsonArray tests = records("vibration_tests");
    ASSERT_EQ(tests.size(), 1);
    const QJsonArray modes = tests[0].toObject()["modes"].toArray();
    for (const Report* r : {&seriesReport(), &w0290()}) {
        const auto* t = r->find("natural-frequencies");
        ASSERT_TRUE(t);
        ASSERT_EQ(t->rows.size(), static_cast<size_t>(modes.size()));
        std::set<std::string> predictedModes;
        for (size_t i = 0; i < t->rows.size(); ++i) {
            const auto& row = t->rows[i];
            const auto m = modes[static_cast<int>(i)].toObject();
            EXPECT_EQ(row[0], m["label"].toString().toStdString());
            EXPECT_NEAR(number(row[2]), m["frequency_hz"].toDouble(), 0.005 + 1e-9);
            double nearest = 1e300;
            for (double f : hz) nearest = std::min(nearest, std::abs(f - number(row[1])));
            EXPECT_LE(nearest, 0.005 + 1e-9) << row[1];
            predictedModes.insert(row[5]);
            // MAC: the measured shape points against the paired eigenvector (the direct solve's,
            // matched by frequency) sampled there, w(x, c/2 − y), recomputed here.
            const QJsonArray pts = m["shape_points"].toArray();
            if (pts.isEmpty()) {
                EXPECT_EQ(row[6], "n/a — no measured mode shape");
                continue;
            }
            ASSERT_TRUE(isNumber(row[6])) << row[6];
            long k = 0;
            for (long j = 0; j < static_cast<long>(hz.size()); ++j)
                if (std::abs(hz[static_cast<size_t>(j)] - number(row[1])) <
                    std::abs(hz[static_cast<size_t>(k)] - number(row[1])))
                    k = j;
            const Eigen::VectorXd q = eig.eigenvectors().col(k);
            double ab = 0, aa = 0, bb = 0;
            for (const auto& x : pts) {
                const auto p = x.toArray();
                const double a = p[2].toDouble(),
                             b = model.deflection(q, p[0].toDouble(),
                                                  model.chord / 2 - p[1].toDouble());
                ab += a * b, aa += a * a, bb += b * b;
            }
            EXPECT_NEAR(number(row[6]), ab * ab / (aa * bb), 0.0005 + 1e-9) << row[0];
            // The simulated rig samples the predicted modes (with noise): the first modes match.
            if (i < 2) {
                EXPECT_GT(number(row[6]), 0.9) << row[0];
            }
        }
        EXPECT_EQ(predictedModes.size(), t->rows.size());  // each predicted mode paired once
    }
}

TEST_F(DemoReportGolden, MeasuredDivergenceIsTheLowestRunThatDiverged) {
    const auto* dt = seriesReport().find("divergence-speed");
    ASSERT_TRUE(dt && dt->rows.size() == 1);
    std::optional<double> lowest;
    int run = 0;
    for (const auto& x : runs()) {
        const auto r = x.toObject();
        if (r["divergence_observed"].toBool() &&
            (!lowest || r["velocity_mps"].toDouble() < *lowest))
            lowest = r["velocity_mps"].toDouble(), run = r["sequence"].toInt();
    }
    ASSERT_TRUE(lowest) << "the demo campaign's wing diverges";
    EXPECT_NEAR(number(dt->rows[0][2]), *lowest, 0.005 + 1e-9);
    EXPECT_EQ(dt->rows[0][0].rfind(
                  "U-g divergence (run " + std::to_string(run) + " diverged; measured bracket ", 0),
              0u)
        << dt->rows[0][0];
}

TEST_F(DemoReportGolden, RunsOnsetLcoAndCalibrationsAreTheRecords) {
    const auto& r = seriesReport();
    const auto* rt = r.find("runs-");
    ASSERT_TRUE(rt);
    const QJsonArray rs = runs();
    ASSERT_EQ(rt->rows.size(), static_cast<size_t>(rs.size()));
    std::optional<double> onset;
    std::map<int, double> twistDeg;
    for (int i = 0; i < rs.size(); ++i) {
        const auto run = rs[i].toObject();
        const auto& row = rt->rows[static_cast<size_t>(i)];
        EXPECT_EQ(row[0], std::to_string(run["sequence"].toInt()));
        EXPECT_EQ(row[1], run["status"].toString().toStdString());
        EXPECT_NEAR(number(row[2]), run["velocity_mps"].toDouble(), 0.005 + 1e-9);
        const bool flutter = run["flutter_observed"].toBool();
        EXPECT_EQ(row[4], flutter ? "yes" : "no");
        EXPECT_EQ(row[8], run["simulated"].toBool() ? "simulated" : "measured");
        if (flutter && run["status"].toString() == "complete") {
            const double u = run["velocity_mps"].toDouble();
            if (!onset || u < *onset) onset = u;
            if (run.contains("tip_twist_amplitude_rad") && !run["tip_twist_amplitude_rad"].isNull())
                twistDeg[run["sequence"].toInt()] =
                    units::radToDeg(run["tip_twist_amplitude_rad"].toDouble());
        }
    }
    // The measured onset: the lowest-velocity complete run with flutter.
    const auto* fu = r.find("flutter-speed-per-root-angle");
    ASSERT_TRUE(fu && fu->rows.size() == 1);
    ASSERT_TRUE(onset) << "the demo campaign should flutter";
    EXPECT_NEAR(number(fu->rows[0][2]), *onset, 0.005 + 1e-9);
    EXPECT_EQ(fu->rows[0][0], "2.00° (torsion-like)");  // the first instability there
    // LCO: one row per fluttering run with an amplitude, the run's amplitude in degrees.
    const auto* lt = r.find("lco-tip-twist-amplitude");
    ASSERT_TRUE(lt);
    ASSERT_EQ(lt->rows.size(), twistDeg.size());
    size_t i = 0;
    for (const auto& [seq, deg] : twistDeg) {
        EXPECT_EQ(lt->rows[i][0].rfind("run " + std::to_string(seq) + " ", 0), 0u)
            << lt->rows[i][0];
        EXPECT_NEAR(number(lt->rows[i][2]), deg, 0.005 + 1e-9);
        ++i;
    }
    // Calibration versions: those the runs used, with their use counts.
    const auto* ct = r.find("calibration-versions-used");
    ASSERT_TRUE(ct && !ct->rows.empty());
    for (const auto& row : ct->rows) {
        int used = 0;
        for (const auto& x : rs) {
            const auto run = x.toObject();
            used += run["bending_calibration_id"].toInt() == std::stoi(row[0]) ||
                    run["torsion_calibration_id"].toInt() == std::stoi(row[0]);
        }
        EXPECT_EQ(row.back(), std::to_string(used));
        bool found = false;
        for (const auto& c : records("calibrations"))
            if (c.toObject()["id"].toInt() == std::stoi(row[0])) {
                found = true;
                EXPECT_NEAR(std::stod(row[2]), c.toObject()["slope"].toDouble(),
                            1e-5 * std::abs(c.toObject()["slope"].toDouble()));
            }
        EXPECT_TRUE(found) << row[0];
    }
}

// The model's first instability is one figure in the report: the "Flutter speed per root angle"
// row and the "Flutter margin" section's model onset are the same search (model.md §11), so
// their printed cells are equal; and both are the onset of the dense-eigenvalue search (a
// second method: every eigenvalue of the time-marching Jacobian, not the tracked roots) to the
// bisection tolerance (each bracket at most 0.01 m/s wide, so the two onsets within 0.01 m/s)
// plus the cell's rounding.
TEST_F(DemoReportGolden, FlutterSpeedIsTheMarginsModelFirstInstability) {
    const auto& r = seriesReport();
    const auto* fu = r.find("flutter-speed-per-root-angle");
    const auto* ff = r.find("flutter-frequency-per-root-angle");
    const auto* on = r.find("flutter-onset");
    ASSERT_TRUE(fu && ff && on && fu->rows.size() == 1 && ff->rows.size() == 1);
    const std::vector<std::string>* model = nullptr;
    for (const auto& row : on->rows)
        if (row[0].rfind("model's first instability", 0) == 0) model = &row;
    ASSERT_TRUE(model) << "no model onset row in the flutter margin section";
    EXPECT_EQ(fu->rows[0][1], (*model)[1]);
    // The margin's label names the onset's frequency: "(torsion-like, 46.59 Hz)".
    EXPECT_NE((*model)[0].find(", " + ff->rows[0][1] + " Hz)"), std::string::npos)
        << (*model)[0] << " vs " << ff->rows[0][1];
    // The series' model options (stored with the demo series): 2 modes, K22^C, 3 harmonics AFT.
    const auto dense = clitest::jsonObject(
        runCli({"analyze", "flutter-boundary", "--specimen", "W-0290", "--root-angles-deg", "2:2:1",
                "--cubic", "--harmonics", "3", "--hb", "aft", "--no-continued", "--eigenvalues",
                "dense", "--json"}));
    const QJsonArray onsets = dense["points"].toArray()[0].toObject()["onsets"].toArray();
    ASSERT_FALSE(onsets.isEmpty()) << "the dense search found no onset at 2°";
    const auto first = onsets[0].toObject();
    EXPECT_EQ(first["kind"].toString().toStdString(), "torsion-like");
    EXPECT_NEAR(number(fu->rows[0][1]), first["velocity_mps"].toDouble(),
                0.01 + halfUlp(fu->rows[0][1]) + 1e-9);
}

TEST_F(DemoReportGolden, DivergenceSpeedIsTheRootOfTheSteadyDeterminant) {
    const auto& r = seriesReport();
    const auto* dt = r.find("divergence-speed");
    ASSERT_TRUE(dt && dt->rows.size() == 1);
    if (!isNumber(dt->rows[0][1])) GTEST_SKIP() << "no divergence predicted: " << dt->rows[0][1];
    // The report's model: model.md §6 defaults, air density = mean of the runs' records.
    double rho = 0;
    int n = 0;
    for (const auto& x : runs())
        if (x.toObject().contains("air_density_kg_m3") &&
            !x.toObject()["air_density_kg_m3"].isNull())
            rho += x.toObject()["air_density_kg_m3"].toDouble(), ++n;
    aeroelastic::AeroelasticConfig config;
    if (n > 0) config.airDensity = rho / n;
    const aeroelastic::AeroelasticModel model(structure::bundledSpecimen("W-0290"),
                                              laminate::MaterialLibrary::bundled(), config);
    const Eigen::MatrixXd a0 = aeroelastic::linearOperator(model, 0).real();
    const Eigen::MatrixXd& k = model.structure().K;
    auto det = [&](double u) { return (k - 0.5 * config.airDensity * u * u * a0).determinant(); };
    // The lowest sign change of det on a fine grid, refined by bisection (a second method to the
    // eigenvalues of K⁻¹A(0) the report uses).
    const double uReport = number(dt->rows[0][1]);
    double lo = 0, hi = 0;
    for (double u = 0.5; u < 3 * uReport; u += 0.5)
        if (det(u) * det(0.0) <= 0) {
            hi = u, lo = u - 0.5;
            break;
        }
    ASSERT_GT(hi, 0) << "det(K − ½ρU²A(0)) has no root below 3 U_D";
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (det(mid) * det(0.0) <= 0 ? hi : lo) = mid;
    }
    EXPECT_NEAR(uReport, 0.5 * (lo + hi), 0.005 + 1e-6);
}
