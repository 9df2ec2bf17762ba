#pragma once
// Covariance-driven stochastic subspace identification (SSI-cov; Peeters & De Roeck 1999,
// docs/modal-identification.md, "Output-only"). For a stationary response y_k (l channels)
// of a linear time-invariant system driven by white noise, the output correlations
//   R_i = E[y_{k+i} y_kᵀ] = C A^{i−1} G,   i ≥ 1,
// so the block Toeplitz matrix of lags s0 … s0 + 2p − 2,
//   T = [R_{s0+p−1+a−b}]_{a,b = 0…p−1}  (l p × l p)  =  O_p A^{s0−1} Γ_p,
// has the observability matrix O_p as its column space (StabilisationDiagram.h gives the poles).
// Lag 0 is left out: white measurement noise adds to R_0 only.
//
// CorrelationSums accumulates the lagged products in one pass, per segment of the record (a
// pair y_{k+i} y_kᵀ counts in the segment of k), so that the correlations of the whole record
// and of the record less any one segment (the jackknife replicates of ModalIdentification.h)
// come from the same sums. The estimate at lag i is the unbiased
//   R_i = Σ (y_{k+i} − m)(y_k − m)ᵀ / n_i   over the pairs of the segments taken,
// m their samples' mean. (The biased 1/N estimate would add a damping rate of 1/T to every
// mode: 0.1 s⁻¹ for a 10 s record, a third of a 0.5% mode's 0.28 s⁻¹ at 9 Hz.)
#include "core/signal/StabilisationDiagram.h"

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace flutter::signal {

class CorrelationSums {
public:
    // segmentLength: samples per segment (the last one may be shorter).
    CorrelationSums(std::size_t channels, int maxLag, std::size_t segmentLength);
    void push(const double* frame);
    std::size_t channels() const { return channels_; }
    int maxLag() const { return maxLag_; }
    std::size_t samples() const { return samples_; }
    std::size_t segmentLength() const { return segmentLength_; }
    std::size_t segmentCount() const { return segments_.size(); }
    // R_0 … R_maxLag over every segment except `leaveOut` (−1: all of them).
    std::vector<Eigen::MatrixXd> correlations(int leaveOut = -1) const;

private:
    // Per lag i (flat, lag-major): Σ y_{k+i} y_kᵀ (l × l, row = later sample's channel),
    // Σ y_k, Σ y_{k+i} and the pair count n_i; and Σ y, count over the segment's samples.
    struct Segment {
        std::vector<double> products, starts, ends, pairs, sum;
        double count = 0;
    };
    Segment& segment(std::size_t index);
    std::size_t channels_;
    int maxLag_;
    std::size_t segmentLength_, samples_ = 0;
    std::vector<double> shift_;  // first frame, subtracted from all (rounding)
    std::vector<double> ring_;   // the last maxLag + 1 frames (shifted), frame-major
    std::vector<Segment> segments_;
};

// T of lags s0 … s0 + 2p − 2 (needs R up to that lag).
Eigen::MatrixXd blockToeplitz(const std::vector<Eigen::MatrixXd>& r, int startLag, int blockRows);

}  // namespace flutter::signal
