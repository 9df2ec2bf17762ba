#pragma once
// Modal identification of a run's time history: the natural frequency and damping ratio of the
// first bending and first torsion modes, with their uncertainty and the stabilisation evidence
// (docs/modal-identification.md).
//
// Two methods on one pipeline:
//  - identifyOutputOnly: a turbulence-driven (stationary) record, by covariance-driven
//    stochastic subspace identification (SSI-cov, Peeters & De Roeck 1999; CovarianceSsi.h)
//    for the modes, refined by a least-squares fit of damped complex exponentials to the
//    output correlation functions (free decays of the same modes: NExT, James et al. 1993).
//    Uncertainty: jackknife over the record's segments — the refinement repeated with each of
//    J segments left out of the correlations in turn, var = (J−1)/J Σ (θ_j − θ̄)², on J − 1
//    degrees of freedom.
//  - identifyFreeDecay: a decay after a tap or release, by the Hankel matrix of the decay
//    itself (the eigensystem realisation algorithm, Juang & Pappa 1985) for the poles, refined
//    by a least-squares fit of damped complex exponentials (FreeDecay.h). Uncertainty: the
//    fit's covariance (JᵀWJ)⁻¹ with each channel weighted by its residual variance.
// Pipeline: channels → anti-alias low-pass and decimation to fs' ≥ 4 maxFrequencyHz
// (Decimation.h) → channels scaled to unit variance → poles for each model order → the
// stabilisation diagram (StabilisationDiagram.h) → modes, labelled by the frequency bands
// asked for → least-squares refinement → uncertainty → resolution check (a mode whose
// frequency SE is not below its half-power half-bandwidth max(|ζ|, 0.001) f, or whose damping
// is ≤ 0 in a stationary response, is not reported). Natural frequency f = |λ|/2π, damping
// ratio ζ = −Re λ/|λ| of the pole λ.
//
// Degenerate records (constant, too short, no stable mode, a mode missing) give a result with
// status.code NoSolution or Partial and the reason in words, never an exception; malformed
// input (bad rate, unknown channel, bad options) throws InputError.
#include "core/numerics/SolverStatus.h"
#include "core/signal/CovarianceSsi.h"
#include "core/signal/Decimation.h"
#include "core/signal/StabilisationDiagram.h"
#include "core/signal/TimeHistory.h"

#include <Eigen/Core>
#include <complex>
#include <memory>
#include <string>
#include <vector>

namespace flutter::signal {

// A mode asked for by name, looked for in [minHz, maxHz].
struct ModeBand {
    std::string label;  // "1B", "1T"
    double minHz = 0, maxHz = 0;
};

struct ModalIdentificationOptions {
    std::vector<std::string> channels;  // channel names; empty: all of the record's
    // Band of physical poles. maxFrequencyHz > 0 also sets the decimation (fs' ≥ 4 × it);
    // ≤ 0: no decimation, poles up to 0.4 fs.
    double minFrequencyHz = 0, maxFrequencyHz = 0;
    // The modes to report, each the best-supported mode within its band. Empty: the two modes
    // stable at the most orders, named "1B" (the lower) and "1T" (the higher frequency).
    std::vector<ModeBand> modes;
    int minOrder = 2, maxOrder = 32, orderStep = 2;  // model orders of the diagram
    int blockRows = 0;  // p; 0: one period of the band's lower edge (maxFrequency/10 if 0)
    StabilityCriteria stability;
    int minStableOrders = 6;       // a mode is stable at no fewer orders than this
    double maxDampingRatio = 0.2;  // |ζ| beyond this is not a structural mode
    double coverage = 0.95;        // of the stated intervals (Student t on the SE's dof)
    int segments = 8;              // output-only: jackknife segments
    double decayStartS = -1;       // free decay: start [s from the record's start]; < 0: auto
    double decayDurationS = 0;     // free decay: length analysed; ≤ 0: to the record's end
    void validate() const;
};

enum class IdentificationMethod { CovarianceSsi, FreeDecay };
std::string toString(IdentificationMethod m);  // "ssi_cov", "free_decay"

struct IdentifiedMode {
    std::string label;
    bool found = false;
    std::string reason;  // why not found, or what limits the uncertainty ("" if nothing)
    double frequencyHz = 0, dampingRatio = 0;  // f = |λ|/2π, ζ = −Re λ/|λ|
    double frequencySE = 0, dampingSE = 0;     // standard uncertainties (0 when not available)
    double frequencyHalfWidth = 0, dampingHalfWidth = 0;  // of the `coverage` interval
    int dof = 0;                              // of the Student t quantile (0: no uncertainty)
    int replicates = 0;                       // jackknife replicates in which it was found
    std::vector<std::complex<double>> shape;  // per channel, channel units, largest = 1
    std::vector<int> stableOrders;            // model orders at which it is stable
    int modelOrder = 0;  // order of the diagram's representative pole (the refinement's start)
    double minFrequencyHz = 0, maxFrequencyHz = 0;  // spread of its stable poles over orders
    double minDampingRatio = 0, maxDampingRatio = 0;
    // λ = β ± iω: decay rate β = −ζ 2πf [1/s] and damped frequency ω = 2πf √(1 − ζ²) [rad/s].
    double decayRate() const;
    double dampedAngularFrequency() const;
};

struct ModalIdentification {
    IdentificationMethod method = IdentificationMethod::CovarianceSsi;
    SolverStatus status;  // Converged: every mode asked for found, with its uncertainty
    std::vector<std::string> channels;
    double sampleRateHz = 0, analysisRateHz = 0;
    int decimation = 1, blockRows = 0, segments = 0;
    double coverage = 0.95;
    double analysedStartS = 0, analysedDurationS = 0;  // the part of the record used
    std::vector<IdentifiedMode> modes;                 // one per mode asked for, in that order
    std::vector<IdentifiedMode> otherModes;            // stable modes not asked for
    std::vector<DiagramPole> diagram;                  // every physical pole at every order
    // Covariance of (f₁, ζ₁, f₂, ζ₂, …) over `modes` (NaN rows for a mode not found).
    Eigen::MatrixXd covariance;
    const IdentifiedMode* mode(const std::string& label) const;  // found mode, or nullptr
};

ModalIdentification identifyOutputOnly(const TimeHistory& h,
                                       const ModalIdentificationOptions& options = {});
ModalIdentification identifyFreeDecay(const TimeHistory& h,
                                      const ModalIdentificationOptions& options = {});

// Output-only identification as the samples arrive (the live view): frames are decimated and
// their lagged products summed as they come (a few microseconds per frame at 2 kHz);
// identify() analyses what has arrived, in segments of segmentDurationS for the jackknife.
// Fed a whole record with the segment length identifyOutputOnly chooses, it gives the same.
class OutputOnlyIdentifier {
public:
    OutputOnlyIdentifier(double sampleRateHz, std::vector<std::string> channels,
                         const ModalIdentificationOptions& options, double segmentDurationS);
    ~OutputOnlyIdentifier();
    OutputOnlyIdentifier(OutputOnlyIdentifier&&) noexcept;
    OutputOnlyIdentifier& operator=(OutputOnlyIdentifier&&) noexcept;
    void push(const double* frame);         // one value per channel, in the constructor's order
    void append(const TimeHistory& chunk);  // its channels by name
    double receivedDurationS() const;
    ModalIdentification identify() const;

private:
    struct State;
    std::unique_ptr<State> s_;
};

}  // namespace flutter::signal
