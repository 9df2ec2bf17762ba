// The shared aeroelastic configuration: its defaults are model.md §6's table, and bad input is
// rejected with the field named.
#include "core/aeroelastic/AeroelasticConfig.h"
#include "core/common/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace flutter;
using namespace flutter::aeroelastic;

// model.md §6, "Default configuration": Appendix C wing curves, Appendix D coefficients,
// spanwise drop on, finite-span reduction off, drag on, exact angle off, cubic stiffening off,
// 2 modes, 12 Gauss points, ρ = 1.226 kg/m³, μ = 1.78e-5 Pa s.
TEST(AeroelasticConfig, DefaultsAreTheModelsDefaultConfiguration) {
    const AeroelasticConfig c;
    EXPECT_EQ(c.curveSet, "appendix-c-wing");
    EXPECT_EQ(c.oneraSet, "appendix-d");
    EXPECT_TRUE(c.spanwiseLiftDrop);
    EXPECT_FALSE(c.finiteSpanReduction);
    EXPECT_TRUE(c.drag);
    EXPECT_FALSE(c.exactAngle);
    EXPECT_FALSE(c.cubicStiffening);
    EXPECT_FALSE(c.cubicTorsion.has_value());
    EXPECT_EQ(c.modes, 2);
    EXPECT_EQ(c.gaussPoints, 12);
    EXPECT_EQ(c.airDensity, 1.226);
    EXPECT_EQ(c.airViscosity, 1.78e-5);
    EXPECT_NO_THROW(c.validate());
}

// Every rule names its field.
TEST(AeroelasticConfig, RejectsBadInputNamingTheField) {
    const std::vector<std::pair<std::string, std::function<void(AeroelasticConfig&)>>> cases = {
        {"modes", [](AeroelasticConfig& c) { c.modes = 6; }},
        {"modes", [](AeroelasticConfig& c) { c.modes = 0; }},
        {"gauss_points", [](AeroelasticConfig& c) { c.gaussPoints = 1; }},
        {"gauss_points", [](AeroelasticConfig& c) { c.gaussPoints = 65; }},
        {"air_density", [](AeroelasticConfig& c) { c.airDensity = -1; }},
        {"air_density", [](AeroelasticConfig& c) { c.airDensity = NAN; }},
        {"air_viscosity", [](AeroelasticConfig& c) { c.airViscosity = 0; }},
        {"fairing_bending_knockdown", [](AeroelasticConfig& c) { c.fairingBendingKnockdown = 0; }},
        {"fairing_torsion_knockdown", [](AeroelasticConfig& c) { c.fairingTorsionKnockdown = -1; }},
        {"cubic_torsion", [](AeroelasticConfig& c) { c.cubicTorsion = INFINITY; }},
        {"curve_set", [](AeroelasticConfig& c) { c.curveSet.clear(); }},
        {"onera_set", [](AeroelasticConfig& c) { c.oneraSet.clear(); }},
    };
    for (const auto& [field, spoil] : cases) {
        AeroelasticConfig c;
        spoil(c);
        try {
            c.validate();
            ADD_FAILURE() << field << " was accepted";
        } catch (const InputError& e) {
            EXPECT_EQ(e.field(), field) << e.what();
        }
    }
}
