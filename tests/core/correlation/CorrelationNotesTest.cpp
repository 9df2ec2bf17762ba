#include "core/correlation/CorrelationNotes.h"

#include <gtest/gtest.h>

using namespace flutter;

TEST(CorrelationNotes, AssumedMaterialsSimulatedRunsAndNonConvergenceOnceEach) {
    correlation::CorrelationNotes n;
    const auto& lib = laminate::MaterialLibrary::bundled();
    const auto& wing = structure::bundledSpecimen("W-0290");
    n.addMaterials(wing, lib);
    n.addMaterials(wing, lib);
    const auto* foam = lib.findIsotropic(wing.fairingMaterial);
    ASSERT_TRUE(foam);
    ASSERT_EQ(foam->status,
              laminate::MaterialStatus::Assumed);  // the bundled foam is a placeholder
    const std::string assumed = "Assumed material: " + foam->name;
    int found = 0;
    for (const auto& l : n.lines()) found += l.rfind(assumed, 0) == 0;
    EXPECT_EQ(found, 1);
    std::vector<lab::WindTunnelRun> runs(3);
    runs[1].simulated = true;
    n.addSimulatedRuns("S", runs);
    n.addSimulatedRuns("T", std::vector<lab::WindTunnelRun>(2));
    n.addNotConverged("flutter boundary", "iteration limit");
    const auto& l = n.lines();
    EXPECT_NE(std::find(l.begin(), l.end(),
                        "Simulated data: 1 of 3 runs of series 'S' are simulated, not measured"),
              l.end());
    EXPECT_EQ(l.back(), "Did not converge: flutter boundary: iteration limit");
    for (const auto& x : l) EXPECT_EQ(x.find("series 'T'"), std::string::npos);
}
