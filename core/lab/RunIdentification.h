#pragma once
// The modes identified from a run's time history, as the notebook stores them with the run
// (docs/modal-identification.md, "Stored with the run"; table run_identifications and run_modes,
// schema 6): the method and its settings, each mode asked for (found or why not) with its
// frequency, damping ratio, their uncertainty and the stabilisation evidence (the model orders
// at which it was stable). The stabilisation diagram's individual poles and the covariance are
// not stored: the evidence kept is which orders held the mode and the spread of its poles.
#include "core/signal/ModalIdentification.h"

#include <cstdint>
#include <string>
#include <vector>

namespace flutter::lab {

struct RunIdentifiedMode {
    std::string label;                    // "1B", "1T"
    double bandMinHz = 0, bandMaxHz = 0;  // the band it was looked for in
    bool found = false;
    std::string reason;  // why not found, or what limits the uncertainty
    double frequencyHz = 0, dampingRatio = 0, frequencySE = 0, dampingSE = 0;
    double frequencyHalfWidth = 0, dampingHalfWidth = 0;  // of the identification's coverage
    int dof = 0;
    int modelOrder = 0;
    std::vector<int> stableOrders;  // ascending
    double minFrequencyHz = 0, maxFrequencyHz = 0, minDampingRatio = 0, maxDampingRatio = 0;
};

struct RunIdentification {
    std::int64_t id = 0;
    std::int64_t runId = 0;
    signal::IdentificationMethod method = signal::IdentificationMethod::CovarianceSsi;
    SolverReason status = SolverReason::NotRun;  // Converged, Partial or NoSolution
    std::string statusReason;
    std::vector<std::string> channels;
    double sampleRateHz = 0, analysisRateHz = 0;
    int decimation = 1, blockRows = 0, segments = 0;
    double coverage = 0.95;
    double analysedStartS = 0, analysedDurationS = 0;
    int minOrder = 2, maxOrder = 32, orderStep = 2;
    double maxDampingRatio = 0.2;  // the identification's limit on |ζ| of a structural mode
    std::vector<RunIdentifiedMode> modes;  // in the order asked for; labels unique
    // InputError naming the field, the value and the rule.
    void validate() const;
};

// The record of `r`, identified with `options` (whose bands name the modes), for run `runId`.
RunIdentification toRunIdentification(std::int64_t runId, const signal::ModalIdentification& r,
                                      const signal::ModalIdentificationOptions& options);
// The identification as the analyses read it: its modes and settings (no diagram, covariance
// NaN: the stored record keeps the standard errors, not their correlation).
signal::ModalIdentification toModalIdentification(const RunIdentification& r);

// "2,4,6" and back (the stored form of stable orders); InputError for anything else.
std::string formatOrders(const std::vector<int>& orders);
std::vector<int> parseOrders(const std::string& field, const std::string& text);

}  // namespace flutter::lab
