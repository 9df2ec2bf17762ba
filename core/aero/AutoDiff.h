#pragma once
// Forward-mode automatic differentiation scalars for the aerodynamics chain (stall Fourier
// harmonics → section harmonic balance → strip modal forces → harmonic-balance residual).
// Every templated routine of core/aero and core/aeroelastic is instantiated for double, AdScalar
// and AdScalarSmall (below; explicit instantiations in the .cpp files):
//   AdScalar — Eigen::AutoDiffScalar with a FIXED-size derivative vector of kMaxAdDerivatives
//              entries (≥ 3 × 5 modes harmonic-balance unknowns; unused entries stay 0), on the
//              stack, no heap.
// Why not Eigen::AutoDiffScalar<Eigen::VectorXd>: with dynamic derivative vectors a constant has
// an EMPTY derivative vector, and Eigen only reconciles sizes (make_coherent) when one operand's
// derivatives are a plain vector; in a product of two expressions (e.g. 2·b·(I_m − 2 I_{m+2}) in
// the stall Fourier sums with constant break phases) an empty and a full vector are combined,
// which Eigen does not check in Release builds and gives silently wrong derivatives (seen:
// d(ΔC_2)/dα0 = 0 instead of −0.025). Fixed-size derivatives are zero-initialised for constants,
// so every operation is coherent by construction — and they avoid the heap.
// In templated code use `const T x = ...` (never `auto`: AutoDiffScalar expressions hold
// references to temporaries) and compare values through valueOf().
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

namespace flutter::aero {

constexpr int kMaxAdDerivatives = 16;
using AdDerivatives = Eigen::Matrix<double, kMaxAdDerivatives, 1>;
using AdScalar = Eigen::AutoDiffScalar<AdDerivatives>;
// The seed of unknown j: value v, derivative e_j.
inline AdScalar adVariable(double v, int j) { return AdScalar(v, kMaxAdDerivatives, j); }
// A narrower variant for problems with at most 8 unknowns (the harmonic balance with ≤ 2 modes,
// the common case), where the 16-entry vector would carry 10 unused slots through every operation.
constexpr int kSmallAdDerivatives = 8;
using AdScalarSmall = Eigen::AutoDiffScalar<Eigen::Matrix<double, kSmallAdDerivatives, 1>>;

inline double valueOf(double x) { return x; }
template <class D> double valueOf(const Eigen::AutoDiffScalar<D>& x) { return x.value(); }

}  // namespace flutter::aero
