#pragma once
// Poles of a realisation for a range of model orders, and the stabilisation diagram that tells
// the physical modes from the numerical ones (docs/modal-identification.md, "Stabilisation").
//
// Both identification methods factor a block Hankel (or Toeplitz) matrix H of l-row blocks
// (l channels) as H = O Γ, O = [C; CA; CA²; ...] the observability matrix of a discrete state
// space model x_{k+1} = A x_k, y_k = C x_k at the analysis rate fs'. With the SVD H = U S Vᵀ
// and the model order n, O_n = U_n S_n^½; A solves the shift invariance
// O_n(first p−1 blocks) A = O_n(last p−1 blocks) in least squares, C is O_n's first block.
// Each eigenvalue μ of A gives the continuous pole λ = fs' ln μ = β + iω, and
//   natural frequency f = |λ| / 2π,   damping ratio ζ = −Re λ / |λ|,
// with the mode shape φ = C ψ (ψ the eigenvector; the channels' observed components).
//
// Physical poles: Im λ > 0, f within the band, ζ within [minDamping, maxDamping]. A pole of
// order n is stable when the previous order has a physical pole with
//   |Δf| ≤ εf f,  |Δζ| ≤ εζ max(|ζ|, ζ_floor),  1 − MAC(φ, φ') ≤ εφ
// (the classical criteria, 1%, 5%, 2%; the floor 0.01 keeps a mode near ζ = 0 findable).
// Stable poles whose frequencies lie within 2 εf of each other (chained in frequency order)
// form a cluster; a cluster stable at ≥ minStableOrders distinct orders is a mode. Its diagram
// estimate is one pole, the representative: the cluster's pole nearest the medians of f and ζ
// (in units of εf f and εζ max(|ζ|, ζ_floor)) — an actual pole with its shape, which starts
// the least-squares refinement of ModalIdentification.h.
#include <Eigen/Core>
#include <complex>
#include <vector>

namespace flutter::signal {

struct StabilityCriteria {
    double frequency = 0.01;  // |Δf| / f
    double damping = 0.10;    // |Δζ| / max(|ζ|, floor): looser than the classical 5%, below
    double shape = 0.02;      // 1 − MAC
    double dampingFloor = 0.01;  // |Δζ| ≤ εζ max(|ζ|, this): near ζ = 0 the tolerance stays finite
};

// The poles of one model order.
struct OrderPoles {
    int order = 0;
    std::vector<std::complex<double>> lambda;  // continuous poles [1/s]
    std::vector<Eigen::VectorXcd> shapes;      // φ per pole, one component per channel
};

// SVD of the block Hankel matrix (l·p rows) and the poles of each order n ≤ l(p − 1) that the
// singular values support (orders beyond the numerical rank are skipped).
std::vector<OrderPoles> realisationPoles(const Eigen::MatrixXd& blockHankel, int outputs,
                                         const std::vector<int>& orders, double rateHz);

struct DiagramSettings {
    double minFrequencyHz = 0, maxFrequencyHz = 0;  // maxFrequencyHz > 0 required
    double minDampingRatio = 0, maxDampingRatio = 0.2;
    StabilityCriteria criteria;
    int minStableOrders = 6;
};

// One physical pole in the stabilisation diagram.
struct DiagramPole {
    int order = 0;
    double frequencyHz = 0, dampingRatio = 0;
    bool stable = false;  // agrees with a pole of the previous order (see above)
    int cluster = -1;     // index into Diagram::clusters when it belongs to a mode
};

struct PoleCluster {
    std::vector<int> poles;                    // indices into Diagram::poles
    std::vector<int> orders;                   // distinct model orders, ascending
    int representative = -1, order = 0;        // the estimate's pole (index) and its order
    double frequencyHz = 0, dampingRatio = 0;  // of the representative pole
    double medianFrequencyHz = 0, medianDampingRatio = 0;  // over the cluster's poles
    double minFrequencyHz = 0, maxFrequencyHz = 0, minDampingRatio = 0, maxDampingRatio = 0;
    Eigen::VectorXcd shape;  // of the pole nearest the median frequency
};

struct Diagram {
    std::vector<DiagramPole> poles;
    std::vector<Eigen::VectorXcd> shapes;  // per pole
    std::vector<PoleCluster> clusters;     // modes only (≥ minStableOrders), by frequency
};

Diagram stabilisationDiagram(const std::vector<OrderPoles>& orders, const DiagramSettings& s);

// |aᴴb|² / (aᴴa · bᴴb): 1 for the same shape at any complex scale, 0 when orthogonal.
double modalAssurance(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b);

// Median of a non-empty list (mean of the middle two for an even count).
double median(std::vector<double> v);

}  // namespace flutter::signal
