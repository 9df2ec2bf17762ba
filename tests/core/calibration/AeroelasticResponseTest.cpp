// The simulated rig's response from the aeroelastic time marching (model.md §11): where the
// record starts, how many samples it has, and that below flutter the wing settles back onto
// its steady deflection.
#include "core/calibration/AeroelasticResponse.h"

#include "core/aeroelastic/SteadyDeflection.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::calibration;

namespace {
// [+15_2/0]s: wash-out, no divergence in the way; 1st bending and 1st torsion.
std::shared_ptr<const aeroelastic::AeroelasticModel> plate() {
    static const auto m = std::make_shared<const aeroelastic::AeroelasticModel>(
        structure::bundledSpecimen("P+1520"), aeroelastic::AeroelasticConfig{});
    return m;
}
constexpr double kU = 12.0;  // m/s, well below this plate's flutter speed
const double kRoot = units::degToRad(3);

void expectRefused(const AeroelasticResponseOptions& o, const std::string& field) {
    try {
        aeroelasticResponse(plate(), o);
        ADD_FAILURE() << field << " accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), field) << e.what();
    }
}
}  // namespace

// With no settling time the first sample is the start: the steady deflection (solved on its
// own here) with the tip twist raised by exactly the perturbation (the twist is linear in the
// modal amplitudes); the record has round(duration × rate) samples.
TEST(AeroelasticResponse, RecordStartsOnTheSteadyDeflectionPlusThePerturbation) {
    const auto steady = aeroelastic::solveSteady(*plate(), kU, kRoot);
    ASSERT_TRUE(steady.status.converged) << steady.status.reason;
    AeroelasticResponseOptions o;
    o.settleS = 0;
    o.perturbationTwistRad = units::degToRad(1);
    const TipResponse r = aeroelasticResponse(plate(), o)(kU, kRoot, 0.2005, 1000);
    EXPECT_TRUE(r.converged) << r.message;
    ASSERT_EQ(r.tipTwistRad.size(), 201u);  // 200.5 samples round to 201
    ASSERT_EQ(r.tipDeflectionM.size(), 201u);
    EXPECT_NEAR(r.tipTwistRad[0] - steady.tipTwist, units::degToRad(1), 1e-12);
    EXPECT_NEAR(r.tipDeflectionM[0], steady.tipDeflection, 1e-9 * std::abs(steady.tipDeflection));
    EXPECT_NE(r.model.find("P+1520"), std::string::npos);
    EXPECT_NE(r.model.find("2 modes"), std::string::npos);
}

// The steady deflection is an equilibrium of the marched system: without a perturbation the
// record stays on it (to the equilibrium's own residual, 1e-9 of q, integrated over the record).
TEST(AeroelasticResponse, UnperturbedRecordStaysOnTheSteadyDeflection) {
    const auto steady = aeroelastic::solveSteady(*plate(), kU, kRoot);
    ASSERT_TRUE(steady.status.converged) << steady.status.reason;
    AeroelasticResponseOptions o;
    o.settleS = 0.05;
    o.perturbationTwistRad = 0;
    const TipResponse r = aeroelasticResponse(plate(), o)(kU, kRoot, 0.2, 500);
    ASSERT_EQ(r.tipTwistRad.size(), 100u);
    for (size_t i = 0; i < r.tipTwistRad.size(); ++i) {
        EXPECT_NEAR(r.tipTwistRad[i], steady.tipTwist, 1e-6 * std::abs(steady.tipTwist)) << i;
        EXPECT_NEAR(r.tipDeflectionM[i], steady.tipDeflection,
                    1e-6 * std::abs(steady.tipDeflection))
            << i;
    }
}

// Below flutter the perturbation dies away: after the settling time the record's departure
// from the steady twist is a small fraction of the 2 degrees put in.
TEST(AeroelasticResponse, PerturbationDiesAwayBelowFlutter) {
    const auto steady = aeroelastic::solveSteady(*plate(), kU, kRoot);
    ASSERT_TRUE(steady.status.converged) << steady.status.reason;
    const AeroelasticResponseOptions o;  // settle 1.5 s, 2 degrees
    const TipResponse r = aeroelasticResponse(plate(), o)(kU, kRoot, 0.25, 400);
    ASSERT_TRUE(r.converged) << r.message;
    double worst = 0;
    for (double th : r.tipTwistRad) worst = std::max(worst, std::abs(th - steady.tipTwist));
    EXPECT_LT(worst, 0.1 * o.perturbationTwistRad);
}

TEST(AeroelasticResponse, BadSettingsNameTheField) {
    try {
        aeroelasticResponse(nullptr);
        ADD_FAILURE() << "no model accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "aeroelastic model");
    }
    AeroelasticResponseOptions o;
    o.settleS = -1;
    expectRefused(o, "settling time");
    o = {};
    o.perturbationTwistRad = std::nan("");
    expectRefused(o, "perturbation twist");
    o = {};
    o.march.recordEvery = 0;
    expectRefused(o, "record_every");
}
