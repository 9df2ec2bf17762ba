// Subcritical flutter prediction for a stored series (SeriesMargin.h) on the demo's
// turbulence-driven W-0290 series at 2 deg: the simulated rig's truth is known, so the
// identified torsion-like damping must be the rig model's roots and the trend must point at the
// first instability. And the flutter margin F of both modes on a stored series whose records
// are those of a typical section, F(q) known in closed form (at the end).
#include "db/SeriesMargin.h"
#include "TestDb.h"
#include "core/common/Units.h"
#include "core/correlation/TypicalSection.h"
#include "core/lab/LabVocabulary.h"
#include "core/laminate/Material.h"
#include "core/structure/Specimen.h"
#include "db/Acquisition.h"
#include "db/Database.h"
#include "db/DemoDatabase.h"
#include "db/MaterialRepository.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SimulatedCampaign.h"
#include "db/SpecimenRepository.h"

#include <gtest/gtest.h>
#include <memory>
#include <random>

using namespace flutter;
using namespace flutter::db;

namespace {

class SeriesMarginDemo : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        file_ = std::make_unique<dbtest::TempFile>("series-margin");
        buildDemoDatabase(file_->path, "", nullptr);
    }
    static void TearDownTestSuite() { file_.reset(); }
    static std::unique_ptr<dbtest::TempFile> file_;
    Database db_{file_->path};
    Connection& c_ = db_.connection();
    std::int64_t turbulenceSeries() {
        const auto s = SeriesRepository(c_).find(demoTurbulenceSeries().name);
        EXPECT_TRUE(s);
        return s ? s->id : 0;
    }
    // The series' model options: 2 modes with cubic stiffening (the stored, fitted K22^C).
    static aeroelastic::AeroelasticConfig seriesConfig() {
        aeroelastic::AeroelasticConfig cfg;
        cfg.modes = 2;
        cfg.cubicStiffening = true;
        return cfg;
    }
};
std::unique_ptr<dbtest::TempFile> SeriesMarginDemo::file_;

}  // namespace

// The demo stores the turbulence series: five runs below flutter, simulated, none flagged as
// flutter (the gust's buffeting stays under the series' 0.04 V threshold), each with its record.
TEST_F(SeriesMarginDemo, DemoHasATurbulenceDrivenSeriesBelowFlutter) {
    const auto id = turbulenceSeries();
    const auto s = SeriesRepository(c_).find(id);
    ASSERT_TRUE(s);
    EXPECT_TRUE(s->simulated);
    EXPECT_NE(s->notes.find("random gust of 0.1 deg RMS in 2-100 Hz"), std::string::npos);
    const auto runs = RunRepository(c_).forSeries(id);
    ASSERT_EQ(runs.size(), demoTurbulenceSeries().velocities.size());
    for (const auto& r : runs) {
        EXPECT_TRUE(r.simulated);
        EXPECT_EQ(r.status, lab::RunStatus::Complete);
        EXPECT_FALSE(r.flutterObserved) << r.velocity;
        // A simulated run ends when its 20 s record does.
        EXPECT_NEAR(lab::isoTimeToSeconds(r.endedAt, "ended") -
                        lab::isoTimeToSeconds(r.startedAt, "started"),
                    demoTurbulenceSeries().durationS, 1e-3)
            << r.startedAt << " to " << r.endedAt;
    }
}

// Against the rig's own model (its true K22^C in the 2-mode basis): the torsion-like mode is
// identified at every run; up to 34 m/s (0.975 of the rig's onset) its frequency and damping lie
// within the identification's 99% intervals of the model's root there. Closer to the onset the
// linearised roots jump where steady stations cross a break of the piecewise-linear stall curves
// (ζ 0.057 at 34 m/s, 0.029 at 34.4 and 34.7), and the buffeting swing (0.006–0.01 V on the
// torsion bridge, twice that at 34 m/s) straddles the break, so there the identified damping is
// only required to fall below the 34 m/s one and stay positive. (The bending-like root has ζ ≈
// 0.35–0.5 at these speeds: no resonance to identify, so F of Zimmerman–Weissenburger is not
// available and the damping trend decides.)
TEST_F(SeriesMarginDemo, IdentifiedTorsionDampingIsTheRigModelsRoot) {
    auto truth = seriesConfig();
    truth.cubicTorsion = rigCubicTorsion(c_, kDemoCampaignSpecimen, truth.modes);
    SeriesMarginOptions o;
    o.coverage = 0.99;
    const auto m = analyzeSeriesMargin(c_, turbulenceSeries(), truth, o);
    ASSERT_EQ(m.runs.size(), 5u);
    double at34 = 0;
    for (const auto& r : m.runs) {
        SCOPED_TRACE("at " + std::to_string(r.velocity) + " m/s");
        const auto* t = r.identification.mode("1T");
        ASSERT_TRUE(t) << r.identification.status.reason;
        EXPECT_GT(r.model.at(0).dampingRatio, 0.3);
        if (r.velocity <= 34.0) {
            EXPECT_NEAR(t->dampingRatio, r.model.at(1).dampingRatio, t->dampingHalfWidth);
            EXPECT_NEAR(t->frequencyHz, r.model.at(1).frequencyHz, t->frequencyHalfWidth);
            at34 = t->dampingRatio;
        } else {
            EXPECT_LT(t->dampingRatio, at34);
            EXPECT_GT(t->dampingRatio, 0);
        }
    }
    EXPECT_FALSE(m.margin);
}

// With the series' own model options (the fitted K22^C): the damping trend of the torsion-like
// mode extrapolated to ζ = 0 lies within 5% of the model's first instability at 2 deg (here
// within 0.3%), and no run is skipped.
TEST_F(SeriesMarginDemo, DampingTrendPredictsTheFirstInstability) {
    const auto m = analyzeSeriesMargin(c_, turbulenceSeries(), seriesConfig());
    EXPECT_TRUE(m.skipped.empty());
    ASSERT_TRUE(m.modelOnset);
    const auto* p = m.predicted();
    ASSERT_TRUE(p);
    EXPECT_EQ(p->quantity, "damping of 1T");
    EXPECT_NEAR(p->velocity, m.modelOnset->velocity, 0.05 * m.modelOnset->velocity);
    EXPECT_NEAR(units::radToDeg(m.rootAngleRad), 2.0, 1e-9);
    EXPECT_FALSE(m.observedOnset);
}

// The campaign's series through flutter: runs at and above the first oscillating one are left
// out with the reason, and the observed onset is that run's speed.
TEST_F(SeriesMarginDemo, RunsFromTheObservedOnsetOnAreLeftOut) {
    const auto s = SeriesRepository(c_).find(demoCampaignSeries().name.empty()
                                                 ? "SIMULATED W-0290 root angle 2 deg"
                                                 : demoCampaignSeries().name);
    ASSERT_TRUE(s);
    const auto m = analyzeSeriesMargin(c_, s->id, seriesConfig());
    ASSERT_TRUE(m.observedOnset);
    EXPECT_EQ(*m.observedOnset, 35.5);
    bool saw = false;
    for (const auto& k : m.skipped) saw = saw || k.find("flutter observed") != std::string::npos;
    EXPECT_TRUE(saw);
    for (const auto& r : m.runs) EXPECT_LT(r.velocity, 35.5);
}

TEST_F(SeriesMarginDemo, UnknownSeriesIsRefused) {
    try {
        analyzeSeriesMargin(c_, 9999, seriesConfig());
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "series id");
    }
}

// ---------------------------------------------------------------------------------------------
// The flutter margin F of Zimmerman–Weissenburger at series level, on records whose two modes
// are known in closed form: a stored series of W-0290 whose runs' tip motion is that of a
// typical section (tests/core/correlation/TypicalSection.h: quasi-steady aerodynamics, for
// which F(q) is exactly a quadratic in q) shaken by a white gust, recorded through the rig's
// bridges with their noise, stored, identified output-only and fitted by analyzeSeriesMargin.

namespace {

// A section with W-0290's modes (in-vacuo 12 and 45 Hz, so that its coupled modes fall in the
// bands the series' model sets: 1B about 12.5–14 Hz, 1T 44–35 Hz over the runs), semi-chord
// 5 cm and mass ratio 35: flutter at q_F ≈ 562 Pa (30.3 m/s), the bending-like mode's damping
// 0.18–0.35 over the runs, the torsion-like 0.036–0.01.
test::TypicalSection section() {
    test::TypicalSection t;
    t.bendingHz = 12;
    t.torsionHz = 45;
    t.massRatio = 35;
    t.b = 0.05;
    return t;
}

// Characteristic polynomial of the section's state matrix (Faddeev–LeVerrier, no eigenvalue
// solver) and its Routh–Hurwitz discriminant Δ₃/A₃²: F of the two modes in closed form.
double closedFormMargin(const test::TypicalSection& t, double q) {
    const Eigen::Matrix4d a = t.stateMatrix(q);
    std::vector<double> c(5, 0.0);
    c[0] = 1;
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    for (int k = 1; k <= 4; ++k) {
        m = a * m + c[size_t(k - 1)] * Eigen::Matrix4d::Identity();
        c[size_t(k)] = -(a * m).trace() / k;
    }
    return (c[1] * c[2] * c[3] - c[3] * c[3] - c[4] * c[1] * c[1]) / (c[1] * c[1]);
}

// The rig's response model: at speed U the section at q = ½ ρ U² (ρ = 1.226 kg/m³, the margin's
// air density), 1 mm RMS of tip deflection and 0.2° of tip twist (the gust's intensity only
// scales the records), each run its own seeded gust.
calibration::ResponseModel sectionResponse(const test::TypicalSection& t, unsigned seed) {
    return [t, seed](double u, double, double duration, double fs) {
        std::mt19937 rng(1000 * seed + static_cast<unsigned>(std::lround(100 * u)));
        const auto h = t.turbulenceResponse(0.5 * 1.226 * u * u, duration, fs, 0.02, rng);
        calibration::TipResponse r;
        r.model = "typical section (quasi-steady, closed-form F), white gust";
        auto scaled = [](const std::vector<double>& x, double rms) {
            double ms = 0;
            for (double v : x) ms += v * v;
            const double s = rms / std::sqrt(ms / double(x.size()));
            std::vector<double> y;
            for (double v : x) y.push_back(s * v);
            return y;
        };
        r.tipDeflectionM = scaled(h.channels[0].samples, 1e-3);
        r.tipTwistRad = scaled(h.channels[1].samples, units::degToRad(0.2));
        return r;
    };
}

}  // namespace

// Ten runs at 0.4–0.85 of q_F (120 s at 250 Hz each; fewer runs leave the quadratic's interval
// open above, on 2 degrees of freedom): both modes are identified at every run; each run's F lies
// within three of its standard errors (first-order propagation of the identification's uncertainty)
// of the closed form F(q); and F(q) → 0 extrapolated from them, the series' predicted onset,
// has a 95% interval holding q_F (the closed form's zero, checked against a second method: the
// largest real part of the section's eigenvalues changing sign).
TEST(SeriesMarginClosedForm, FlutterMarginOfTwoModesMeetsTheClosedForm) {
    dbtest::TempFile file("series-margin-section");
    Database db(file.path);
    Connection& c = db.connection();
    MaterialRepository mr(c);
    const auto& lib = laminate::MaterialLibrary::bundled();
    for (const auto& m : lib.plies) mr.insert(m);
    for (const auto& m : lib.isotropic) mr.insert(m);
    SpecimenRepository(c).insert(structure::bundledSpecimen("W-0290"));
    // The rig's static tests and the calibration from them (the runs are reduced through it:
    // complete, steady below the 10 V threshold).
    const auto st = simulateStaticTests(c, "W-0290");
    calibrateFromStaticTests(c, "W-0290", {st.forceTestId, st.momentTestId}, "simulated rig",
                             "2026-01-01");

    const auto t = section();
    const double qf = t.flutterDynamicPressure(100, 3000);
    // The closed form falls with q and vanishes where the eigenvalues cross (two methods).
    const double f0 = closedFormMargin(t, 0.2 * qf);
    EXPECT_GT(f0, closedFormMargin(t, 0.6 * qf));
    EXPECT_NEAR(closedFormMargin(t, qf), 0, 1e-6 * f0) << "F vanishes where the section flutters";
    int held = 0, points = 0, within2 = 0, within3 = 0;
    for (unsigned seed = 0; seed < 4; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        SeriesRigOptions o;
        o.name = "typical section " + std::to_string(seed);
        o.rootAngleRad = 0;
        for (double r : {0.4, 0.45, 0.5, 0.55, 0.6, 0.65, 0.7, 0.75, 0.8, 0.85})
            o.velocities.push_back(std::sqrt(2 * r * qf / 1.226));
        o.durationS = 120;
        o.sampleRateHz = 250;
        o.amplitudeThresholdV = 10;
        const auto s = simulateSeries(c, "W-0290", o, sectionResponse(t, seed));
        ASSERT_TRUE(s.abortedRunIds.empty());
        const auto m = analyzeSeriesMargin(c, s.seriesId, aeroelastic::AeroelasticConfig{});
        EXPECT_TRUE(m.skipped.empty()) << (m.skipped.empty() ? "" : m.skipped.front());
        ASSERT_EQ(m.runs.size(), o.velocities.size());
        ASSERT_TRUE(m.margin);
        const auto& a = *m.margin;
        EXPECT_GE(a.margin.size(), 6u) << "both modes at six runs or more";
        for (size_t i = 0; i < a.margin.size(); ++i) {
            const double z = (a.margin[i].value - closedFormMargin(t, a.dynamicPressurePa[i])) /
                             a.margin[i].standardError;
            ++points;
            within2 += std::abs(z) <= 2;
            within3 += std::abs(z) <= 3;
        }
        const auto& p = a.fromMargin;
        ASSERT_NE(p.status.code, SolverReason::NoSolution) << p.status.reason;
        EXPECT_EQ(p.quantity, "flutter margin F");
        const double uf = std::sqrt(2 * qf / 1.226);
        EXPECT_NEAR(p.velocity, uf, 0.05 * uf);
        held += p.lowerPa <= qf && qf <= p.upperPa;  // upper +inf when open above
        ASSERT_TRUE(m.predicted());
        EXPECT_EQ(m.predicted()->quantity, "flutter margin F") << "F's onset when it has one";
    }
    EXPECT_GE(held, 3);
    // The runs' F against the closed form, in their standard errors: a normal error puts 95.4%
    // within 2 and 99.7% within 3 (here 32 and 35 of 36 runs).
    EXPECT_GE(points, 24);
    EXPECT_GE(within2, 0.8 * points);
    EXPECT_GE(within3, 0.9 * points);
}
