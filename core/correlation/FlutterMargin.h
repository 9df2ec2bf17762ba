#pragma once
// Subcritical flutter prediction from identified modes (docs/modal-identification.md,
// "Flutter margin"): the Zimmerman–Weissenburger flutter-margin parameter F (Zimmerman &
// Weissenburger 1964, J. Aircraft 1(4)) of two modes, its trend against dynamic pressure
// extrapolated to F = 0, and the damping trend of each mode extrapolated to ζ = 0.
//
// Two modes with eigenvalues λ = β₁ ± iω₁, β₂ ± iω₂ (β = −ζ ωₙ, ω = ωₙ √(1 − ζ²)) have the
// characteristic quartic s⁴ + A₃s³ + A₂s² + A₁s + A₀ with
//   A₃ = −2(β₁+β₂),  A₂ = ω₁²+β₁² + ω₂²+β₂² + 4β₁β₂,
//   A₁ = −2β₁(ω₂²+β₂²) − 2β₂(ω₁²+β₁²),  A₀ = (ω₁²+β₁²)(ω₂²+β₂²).
// Routh–Hurwitz: stable iff all A > 0 and Δ₃ = A₁A₂A₃ − A₁² − A₀A₃² > 0, and
//   F = Δ₃ / A₃² = β₁β₂ [(β₁+β₂)² + (ω₁−ω₂)²] [(β₁+β₂)² + (ω₁+ω₂)²] / (β₁+β₂)²
// (the factored form of their expression): F > 0 for two damped modes, F = 0 when either
// mode's decay rate is zero (the flutter point), F < 0 beyond. For two degrees of freedom
// with quasi-steady aerodynamics (aerodynamic damping ∝ ρU, stiffness ∝ q = ½ρU²) F is a
// quadratic in q; the onset is the fitted quadratic's zero, and its interval is where the
// fit's pointwise confidence band contains F = 0 (inverse regression, as Fieller's interval).
// F is in (rad/s)⁴.
#include "core/numerics/SolverStatus.h"

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace flutter::correlation {

// One mode as identified: natural frequency f = |λ|/2π and damping ratio ζ = −Re λ/|λ|, with
// standard uncertainties and the correlation of their errors.
struct ModeEstimate {
    double frequencyHz = 0, dampingRatio = 0;
    double frequencySE = 0, dampingSE = 0;
    double correlation = 0;           // of the f and ζ errors, in [−1, 1]
    double decayRate() const;         // β = −ζ 2πf [1/s]
    double angularFrequency() const;  // ω = 2πf √(1 − ζ²) [rad/s]
};

// F from the two modes' decay rates β [1/s] and damped frequencies ω [rad/s].
double flutterMarginParameter(double beta1, double omega1, double beta2, double omega2);
// ∂F/∂(β₁, ω₁, β₂, ω₂).
Eigen::Vector4d flutterMarginGradient(double beta1, double omega1, double beta2, double omega2);

struct MarginValue {
    double value = 0, standardError = 0;  // [(rad/s)⁴]
};
// F of two identified modes, its standard error by first-order propagation of the modes'
// uncertainties (each mode's own f–ζ correlation; the two modes' errors taken independent
// unless `covariance` of (f₁, ζ₁, f₂, ζ₂) is given).
MarginValue flutterMargin(const ModeEstimate& a, const ModeEstimate& b,
                          const Eigen::Matrix4d* covariance = nullptr);

// A polynomial trend y(q) = Σ c_j q^j fitted by weighted least squares (weights 1/σ²; all 1
// when no σ is given). With more points than coefficients its covariance is s²(XᵀWX)⁻¹,
// s² = χ²/(n − m), on n − m degrees of freedom (the σ's are relative weights); with exactly m
// points and stated σ's it is (XᵀWX)⁻¹ with a normal quantile (dof = 0).
struct TrendFit {
    std::vector<double> coefficients;  // c₀, c₁, …
    Eigen::MatrixXd covariance;
    int dof = 0;
    double residualScale = 1;  // s (1 when the stated σ's are taken as they are)
    bool hasUncertainty = false;
    double value(double q) const;
    double slope(double q) const;
    double standardError(double q) const;  // of the fitted value
};

struct OnsetPrediction {
    SolverStatus status;   // Converged: onset with a closed interval; Partial: an interval
                           // open above or no uncertainty; NoSolution: no zero crossing
    std::string quantity;  // "flutter margin F", "damping of 1T", ...
    TrendFit fit;
    double dynamicPressurePa = 0;     // the fitted trend's first downward zero
    double lowerPa = 0, upperPa = 0;  // interval at `coverage`; upper may be +inf
    double velocity = 0, lowerVelocity = 0, upperVelocity = 0;  // U = √(2q/ρ) [m/s]
};

struct FlutterMarginOptions {
    int degree = 2;              // of the F(q) trend (2: the quasi-steady two-mode result)
    int dampingDegree = 2;       // of the ζ(q) trends
    double coverage = 0.95;      // of the onset intervals
    double airDensity = 1.226;   // [kg/m³], for the velocities (model.md §6)
    double searchFactor = 10.0;  // zero crossings looked for up to this × the largest q
    void validate() const;
};

// One subcritical run: its dynamic pressure and the two modes identified there (the critical
// pair, e.g. 1st bending and 1st torsion); covariance of (f₁, ζ₁, f₂, ζ₂) if known.
struct MarginPoint {
    double dynamicPressurePa = 0;
    ModeEstimate mode1, mode2;
    std::optional<Eigen::Matrix4d> covariance;
};

struct FlutterMarginAnalysis {
    std::vector<double> dynamicPressurePa;
    std::vector<MarginValue> margin;  // F per point
    OnsetPrediction fromMargin;       // F(q) → 0
    OnsetPrediction fromDamping[2];   // ζ₁(q) → 0, ζ₂(q) → 0
    int criticalMode = -1;            // 0 or 1: the mode whose damping trend reaches zero first
};

FlutterMarginAnalysis analyzeFlutterMargin(const std::vector<MarginPoint>& points,
                                           const FlutterMarginOptions& options = {});

// Building blocks, for other trends (a single mode's damping, a live estimate):
TrendFit fitTrend(const std::vector<double>& q, const std::vector<double>& y,
                  const std::vector<double>& sigma, int degree);
// The first zero of the trend above qFrom where it falls from positive to non-positive, with
// the interval where the band value ± t·SE contains zero, searched up to qTo.
OnsetPrediction extrapolateToZero(const TrendFit& fit, double qFrom, double qTo, double coverage,
                                  double airDensity);

double velocityFromDynamicPressure(double dynamicPressurePa, double airDensity);

}  // namespace flutter::correlation
