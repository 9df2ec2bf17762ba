#pragma once
// The harmonic-balance residual of the stall-flutter limit cycle (model.md §9, thesis (2-73),
// Appendix F):
//   R = [K q_o + c_o − Q_o;  (K − ω²M) q_s + c_s − Q_s;  (K − ω²M) q_c + c_c − Q_c] / (½ρU²cl),
// ω = kU/b, with the cubic torsion terms (2-13) c_o = K22^C (q_o² + 1.5(q_s² + q_c²)) q_o,
// c_{s,c} = K22^C (3 q_o² + 0.75 (q_s² + q_c²)) q_{s,c} on the torsion row.
// Unknowns: the 3n amplitudes with one mode p's sine fixed by the amplitude parameter (tip twist
// amplitude through the torsion mode, or tip deflection amplitude through the bending mode)
// and its cosine set to 0 (this fixes the phase), replaced by k and either U² (lines of
// constant root angle) or θ_R (lines of constant velocity). The unknown vector is scaled:
//   x = [q_o/c (n), q_s/c (n−1, without p), q_c/c (n−1), k, U²/U_ref² or θ_R].
//
// Jacobian ∂R/∂x: by forward-mode automatic differentiation of the whole chain (the default;
// x seeded with unit derivatives, residual<T> evaluated with T = aero::AdScalarSmall for ≤ 8
// unknowns, else aero::AdScalar), or by
// central differences (numerics::JacobianMethod::CentralDifference). Every piece the residual uses
// is templated on the scalar: unpack (U = U_ref √x_last), the strip modal forces (2-72) with drag
// and the spanwise drop, the section harmonic balance (2-62)–(2-70), the stall-state law at the
// mean ΔC_L and the stall Fourier closed forms (2-50)–(2-55) with their break phases, and the
// cubic terms above. The AD Jacobian is exact to rounding wherever the residual is
// differentiable; it is only piecewise smooth (kinks where a stall or drag break sits exactly
// at a station's swing extreme α0 ± α_v, StallFourier.h), and there AD returns the one-sided
// derivative of the side the state lies on.
#include "core/aero/AutoDiff.h"
#include "core/aero/SectionTimeMarching.h"
#include "core/aeroelastic/AeroelasticModel.h"
#include "core/aeroelastic/StripAerodynamics.h"
#include "core/numerics/NewtonSolver.h"

#include <Eigen/Core>
#include <complex>
#include <memory>
#include <string>

namespace flutter::aeroelastic {

enum class AmplitudeParameter { TipTwist, TipDeflection };
enum class LcoLine { ConstantRootAngle, ConstantVelocity };

// How the harmonic balance evaluates the aerodynamics (model.md §9, §11):
//   Thesis — one harmonic, the closed-form Fourier sums (2-50)–(2-55) with the stall
//            coefficients a, r, e frozen at each station's mean ΔC_L (the thesis' method and
//            the default: harmonics must be 1);
//   Aft    — H harmonics by the alternating frequency–time method (MultiHarmonicResidual.h):
//            the cycle sampled at N points, the ONERA right-hand side evaluated there with the
//            stall coefficients at the instantaneous ΔC_L (as the time marching), so that the
//            HB converges to the time-marching model as H grows.
enum class HbMethod { Thesis, Aft };
const char* hbMethodName(HbMethod m);                // "thesis", "aft"
HbMethod hbMethodFromName(const std::string& name);  // throws InputError
struct HbSettings {
    int harmonics = 1;  // H, 1..kMaxHarmonics
    HbMethod method = HbMethod::Thesis;
    int samples = 0;  // AFT samples per cycle N (≥ 4H + 1); 0: automatic (sampleCount)
    // AFT only: Instantaneous (the time marching's rule, default) or Frozen at the sampled
    // mean ΔC_L (the thesis' approximation, for checks against the closed forms).
    aero::StallCoefficients stall = aero::StallCoefficients::Instantaneous;
    static constexpr int kMaxHarmonics = 7;
    void validate() const;  // throws InputError naming the field
    // N: `samples` when set, else the power of two ≥ 8H (twice the 4H + 1 floor, against the
    // aliasing of the stall curve's kinks; docs/validation-aeroelastic.md measures it).
    int sampleCount() const;
    bool isThesis() const { return method == HbMethod::Thesis; }
};

// A full harmonic state of the wing (templated on the scalar for the AD Jacobian).
// q holds the mean and the first harmonic; `higher` the harmonics 2..H (n × 2(H − 1): column
// 2(h − 2) the sin hkτ part, 2(h − 2) + 1 the cos hkτ part), empty with one harmonic.
template <class T> struct HarmonicStateT {
    ModalHarmonicsT<T> q;
    T k = 0, velocity = 0, rootAngle = 0;
    Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> higher;
    int harmonics() const { return 1 + int(higher.cols()) / 2; }
};
using HarmonicState = HarmonicStateT<double>;

// The first harmonic of the modal coordinates as a phasor, X = q_c − i q_s (model.md §1): the
// form the eigenvector rules of FirstInstability.h (torsion share, kind) read.
inline Eigen::VectorXcd firstHarmonicPhasor(const HarmonicState& s) {
    return s.q.cos.cast<std::complex<double>>() -
           std::complex<double>(0, 1) * s.q.sin.cast<std::complex<double>>();
}

class AftEvaluator;

class HarmonicBalanceProblem {
public:
    // amplitude: tip twist [rad] or tip deflection [m] amplitude of the sine part (≠ 0).
    // fixedValue: θ_R for ConstantRootAngle, U for ConstantVelocity. uRef scales U².
    HarmonicBalanceProblem(const AeroelasticModel& model, AmplitudeParameter parameter,
                           double amplitude, LcoLine line, double fixedValue, double uRef,
                           const HbSettings& hb = {});

    // n (2H + 1): the mean and H harmonics of each mode, less the fixed sine and cosine, plus
    // k and U² (or θ_R). Scaled unknowns after the first harmonic: q_sh/c, q_ch/c (n each).
    int unknowns() const { return (2 * hb_.harmonics + 1) * n_; }
    const HbSettings& settings() const { return hb_; }
    int fixedMode() const { return p_; }
    Eigen::VectorXd pack(const HarmonicState& s) const;
    HarmonicState unpack(const Eigen::VectorXd& x) const;
    Eigen::VectorXd residual(const Eigen::VectorXd& x) const;
    // Residual of a full state (n (2H + 1) rows, same scaling: mean, sin 1, cos 1, sin 2, …)
    // — used by tests and verification.
    Eigen::VectorXd stateResidual(const HarmonicState& s) const;
    // The same in any scalar T (double or aero::AdScalar).
    template <class T> HarmonicStateT<T> unpack(const Eigen::Matrix<T, Eigen::Dynamic, 1>& x) const;
    template <class T>
    Eigen::Matrix<T, Eigen::Dynamic, 1>
    residual(const Eigen::Matrix<T, Eigen::Dynamic, 1>& x) const;
    template <class T>
    Eigen::Matrix<T, Eigen::Dynamic, 1> stateResidual(const HarmonicStateT<T>& s) const;
    // ∂R/∂x in the scaled unknowns, by AD (default) or central differences (steps in the .cpp).
    Eigen::MatrixXd
    jacobian(const Eigen::VectorXd& x,
             numerics::JacobianMethod method = numerics::JacobianMethod::AutoDiff) const;
    Eigen::MatrixXd centralDifferenceJacobian(const Eigen::VectorXd& x) const;
    Eigen::MatrixXd forwardDifferenceJacobian(const Eigen::VectorXd& x) const;

    const AeroelasticModel& model() const { return *m_; }
    double amplitude() const { return amp_; }
    void setAmplitude(double a);
    LcoLine line() const { return line_; }
    AmplitudeParameter parameter() const { return par_; }
    double fixedValue() const { return fixed_; }
    void setFixedValue(double v) { fixed_ = v; }
    double uRef() const { return uRef_; }

private:
    const AeroelasticModel* m_;
    AmplitudeParameter par_;
    double amp_;
    LcoLine line_;
    double fixed_, uRef_;
    int n_, p_;
    double shape_;  // tip twist (or deflection) per unit q_p
    HbSettings hb_;
    std::shared_ptr<const AftEvaluator> aft_;  // set in AFT mode
};

}  // namespace flutter::aeroelastic
