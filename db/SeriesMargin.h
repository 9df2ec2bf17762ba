#pragma once
// Subcritical flutter prediction for a stored test series (docs/modal-identification.md,
// "Per series"): each complete run below flutter with a stored time history is identified
// output-only (its bending-like and torsion-like modes, in bands set by the model's modes at the
// run's speed), the identified damping and frequency are put beside the model's linearised modes
// there (aeroelastic/LinearisedModes.h), and the trends are extrapolated to the onset:
// Zimmerman–Weissenburger's F(q) where both modes are found at three runs or more, and each
// mode's damping ζ(q); beside them the model's first instability at the series' root angle and
// the observed onset (the first run with flutter observed).
#include "core/aeroelastic/AeroelasticConfig.h"
#include "core/aeroelastic/FirstInstability.h"
#include "core/aeroelastic/LinearisedModes.h"
#include "core/correlation/FlutterMargin.h"
#include "core/signal/ModalIdentification.h"
#include "db/Connection.h"

#include <optional>
#include <string>
#include <vector>

namespace flutter::db {

struct SeriesMarginOptions {
    double coverage = 0.95;        // of the identification's and the onsets' intervals
    double maxDampingRatio = 0.6;  // aerodynamic damping makes the bending-like mode heavy
    correlation::FlutterMarginOptions margin;
    // Read a run's stored identification (RunIdentificationRepository) when it was made with
    // this coverage and damping limit, instead of identifying its history again.
    bool useStored = true;
    // Store each identification made (replacing the run's stored one): needs a writable database.
    bool store = false;
    void validate() const;
};

struct RunMargin {
    std::int64_t runId = 0;
    int sequence = 0;
    double velocity = 0, dynamicPressurePa = 0;
    signal::ModalIdentification identification;  // modes "1B", "1T"
    bool fromStore = false;  // read from the run's stored identification, not identified now
    std::vector<aeroelastic::LinearisedMode> model;  // the model's roots there (bending, torsion)
};

struct SeriesMargin {
    std::int64_t seriesId = 0;
    std::string seriesName, specimenCode;
    double rootAngleRad = 0;
    std::vector<RunMargin> runs;       // analysed, by sequence
    std::vector<std::string> skipped;  // runs left out, each with why
    // F(q) → 0 (when both modes are found at ≥ 3 runs) and ζ(q) → 0 per mode (≥ 3 runs each).
    std::optional<correlation::FlutterMarginAnalysis> margin;
    std::optional<correlation::OnsetPrediction> fromDamping[2];
    std::optional<aeroelastic::InstabilityOnset> modelOnset;  // the first instability
    std::string modelNote;                                    // why there is none, if none
    std::optional<double> observedOnset;  // velocity of the first run with flutter observed
    // The data's predicted onset: F's when it has one, else the lower of the damping trends'.
    const correlation::OnsetPrediction* predicted() const;
};

// The identification's options for a run whose model roots there are `model` (bending, torsion):
// channels bending and torsion, modes "1B" and "1T" in bands split at the roots' geometric mean,
// from half the lower to 1.5 times the higher frequency (the Live panel's estimate uses them too).
signal::ModalIdentificationOptions
identificationOptions(const std::vector<aeroelastic::LinearisedMode>& model,
                      const SeriesMarginOptions& options = {});

// InputError for a series that is not stored or not at constant root angle.
SeriesMargin analyzeSeriesMargin(Connection& c, std::int64_t seriesId,
                                 const aeroelastic::AeroelasticConfig& config,
                                 const SeriesMarginOptions& options = {});

}  // namespace flutter::db
