#pragma once
// Linear flutter by the U-g (k) method and divergence (model.md §8; thesis (2-31)–(2-40)).
//
// With Q = ½ρU² A(k) q (StripAerodynamics::linearOperator) and harmonic motion at ω,
// K(1 + ig) q − ω² M q − ½ρU² A q = 0 and U = ωb/k give the complex eigenproblem
//   [M + ρb² A(k)/(2k²)] q = Z K q,   Z = (1 + ig)/ω²,  ω = 1/√Re Z,  g = Im Z / Re Z,
// solved as the eigenvalues of K⁻¹B(k). k is swept from kMax down to kMin on a log grid (U grows
// as k falls); branches are continued from one k to the next by eigenvector continuity (the
// assignment maximising Σ |v_prevᴴ v_new| over all permutations, n ≤ 5), not by sorting.
// A flutter point is where a branch's g rises through the structural damping g_s as U grows;
// it is refined by bisection in k, each trial continued from the bracket's eigenvector.
// Divergence (ω → 0 as k → 0) is found directly: det(K − ½ρU²A(0)) = 0, i.e. the real positive
// eigenvalues μ of K⁻¹A(0), U_D = √(2/(ρμ)) for the largest such μ.
#include "core/aeroelastic/AeroelasticModel.h"
#include "core/numerics/SolverStatus.h"

#include <optional>
#include <string>
#include <vector>

namespace flutter::aeroelastic {

struct UgOptions {
    double kMin = 0.02, kMax = 3.0;
    int kPoints = 160;               // log-spaced sweep points
    double structuralDamping = 0.0;  // g_s: flutter where g = g_s
    void validate() const;
};

struct UgPoint {
    double k = 0, velocity = 0, frequencyHz = 0, damping = 0;  // NaN velocity/frequency if Re Z ≤ 0
};

struct UgBranch {
    int index = 0;
    std::string startMode;        // the Ritz mode dominating the branch at kMax (lowest speed)
    std::vector<UgPoint> points;  // in sweep order (k falling)
};

struct FlutterPoint {
    double velocity = 0, frequencyHz = 0, k = 0;
    int branch = 0;
    std::string branchMode;
};

struct UgResult {
    SolverStatus status;
    std::vector<UgBranch> branches;            // the U-g and U-f curves (thesis Figure 19)
    std::vector<FlutterPoint> flutter;         // sorted by velocity
    std::optional<double> divergenceVelocity;  // [m/s]
    const FlutterPoint* lowestFlutter() const {
        return flutter.empty() ? nullptr : &flutter.front();
    }
};

UgResult analyzeUg(const AeroelasticModel& model, const UgOptions& options = {},
                   const ProgressCallback& progress = {});

// Divergence speed from the real positive eigenvalues of K⁻¹A(0); nullopt when none.
std::optional<double> divergenceVelocity(const AeroelasticModel& model);

// The U-g eigenvalues Z at one k (unsorted) and their eigenvectors (columns), for tests.
struct UgEigen {
    Eigen::VectorXcd Z;
    Eigen::MatrixXcd vectors;
};
UgEigen ugEigen(const AeroelasticModel& model, double k);

}  // namespace flutter::aeroelastic
