#pragma once
// The time-marching system (TimeMarching.h) linearised about a steady state, in transfer-function
// form: the eigenvalues of the first-instability analysis (model.md §11, "first instability").
//
// With δq = Q e^{st}, τ = Ut/b and σ = s b/U, each station's ONERA states answer its motion
// through rational functions of σ (' = d/dτ):
//   δα = f (pitch − σ heave/b)·Q,  δθ' = f σ pitch·Q,  δθ'' = f σ² pitch·Q,
//   C_zγ = Γ_z(σ) (a0z δα + σ_z δθ'),  Γ_z = (λ_z + α_z σ)/(σ + λ_z)  (α_z when λ_z = 0),
//   C_z2 = −r_z D_z (1 + e_z σ)/(σ² + a_z σ + r_z) δα,  D_z = dΔC_z/dα at the steady angle,
//   δC_z = s_z σ δα + k_vz δθ'' + C_zγ + C_z2,  δC_D = C_D'(α) δα (the static polar),
// with a, r, e of the stall law at the steady ΔC_L (their own variation multiplies C_z2' and
// C_z2 + ΔC_z + e ΔC_z', which vanish at a steady state). The structure's equation becomes
//   T(σ) Q = 0,  T = σ² (U/b)² M + K_t
//                    − ½ρU² Σ_st w [c (cos θ_R F δC_L + sin θ_R δC_D) heave + c² δC_M pitch] / Q,
// K_t = K + 3 K22^C q_t² on the torsion diagonal (the tangent stiffness). The zeros of det T are
// the eigenvalues of the linearised state matrix except ONERA poles that the structure does not
// see: a pole shared by several stations (the lift lag −λ_L U/b at every station, the stall
// oscillator σ² + aσ + r = 0 of stations at the same ΔC_L, e.g. all attached ones) remains an
// eigenvalue for the combinations of their states that the n modes do not drive, and so does
// the stall pole of a station with D_z = 0. All of them lie in the left half-plane (λ, a, r > 0),
// so the tracked structural zeros and det T(0) decide stability (the search's dense check says
// when they do not). T(0) is the steady Jacobian: a real eigenvalue crosses zero (static
// divergence of the branch) where det T(0) changes sign.
#include "core/aeroelastic/AeroelasticModel.h"

#include <Eigen/Core>
#include <complex>
#include <vector>

namespace flutter::aeroelastic {

class SteadyLinearisation {
public:
    // q: the steady modal amplitudes at (U, θ_R) (a converged SteadyPoint's q).
    SteadyLinearisation(const AeroelasticModel& model, double velocity, double rootAngle,
                        const Eigen::VectorXd& q);

    // T at the physical eigenvalue s [1/s] (s = σ U/b), in N/m.
    Eigen::MatrixXcd matrix(std::complex<double> s) const;
    std::complex<double> determinant(std::complex<double> s) const;
    // det T(0) [(N/m)^n], real.
    double staticDeterminant() const;

    struct Root {
        std::complex<double> s;  // [1/s]
        bool converged = false;
        int iterations = 0;
    };
    // The zero of det T nearest the guess s0 that Newton's iteration reaches (steps capped at a
    // third of |s0|, relative tolerance 1e-12).
    Root root(std::complex<double> s0) const;
    // The modal part of the eigenvector at an eigenvalue s: the right singular vector of T(s)
    // of its smallest singular value (unit norm, the largest component real and positive).
    Eigen::VectorXcd mode(std::complex<double> s) const;

    // Per station, which pieces of the lift and moment curves its steady angle lies on (a code:
    // 0 attached on both). A change between two speeds means a station crossed a break, where
    // the eigenvalues jump.
    const std::vector<int>& curvePieces() const { return pieces_; }
    double velocity() const { return U_; }

private:
    struct Station {
        double weight = 0, liftFactor = 1;
        Eigen::VectorXd heave, pitch;
        double dLift = 0, dMoment = 0, dragSlope = 0;  // D_L, D_M, C_D'(α) at the steady angle
        double aL = 0, rL = 0, eL = 0, aM = 0, rM = 0, eM = 0;
    };
    const AeroelasticModel* m_;
    double U_, thetaR_;
    Eigen::MatrixXd stiffness_, mass_;  // K_t and (U/b)² M
    std::vector<Station> st_;
    std::vector<int> pieces_;
};

}  // namespace flutter::aeroelastic
