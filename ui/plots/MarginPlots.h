#pragma once
// The damping trend and the frequency trend of a constant-root-angle series
// (docs/modal-identification.md §8, docs/ui/plots-and-reports.md "Flutter margin"): the damping
// ratio ζ and the natural frequency f of the bending-like (1B) and torsion-like (1T) modes
// identified at each run below flutter, with the error bars of their stated intervals, on the
// model's roots of the system linearised about the steady branch (lines, dense in velocity);
// the zero line, the data's predicted onset with its interval, the model's first instability
// and the observed onset. U-g's g is −2ζ only near g = 0, so the model lines are the
// linearised roots' ζ, not g/2.
//
// MarginTrend is plain data (SI, JSON for the prediction cache), filled from
// db::analyzeSeriesMargin (ui/views/DampingTrend.h); the two factories make PlotSpecs, drawn
// by PlotBuilder on screen and in the report alike.
#include "core/io/Json.h"
#include "ui/plots/PlotSpec.h"

#include <optional>
#include <string>
#include <vector>

namespace flutter::ui {

struct TrendMode {  // one mode as identified at a run
    bool found = false;
    double frequencyHz = 0, frequencyHalfWidth = 0;  // half-widths of the `coverage` intervals
    double dampingRatio = 0, dampingHalfWidth = 0;
    std::string note;  // why it was not found, or what limits its uncertainty
};

struct TrendRun {
    PointRun run;
    double dynamicPressurePa = 0;
    TrendMode modes[2];  // 1B (bending-like), 1T (torsion-like)
    double modelFrequencyHz[2] = {0, 0}, modelDampingRatio[2] = {0, 0};  // the roots there
    // Zimmerman–Weissenburger's F [(rad/s)⁴] and its standard error, where both modes are found.
    std::optional<double> margin, marginSE;
};

struct TrendOnset {
    std::string quantity;  // "flutter margin F", "damping of 1T"
    bool found = false;    // a zero crossing of the fitted trend
    bool closed = false;   // its interval is closed (converged)
    std::string reason;    // the solver's words
    double velocity = 0, lowerVelocity = 0, upperVelocity = 0;  // [m/s]; upper may be +inf
    std::vector<double> coefficients;  // of the fitted trend in q [Pa] (c₀, c₁, …)
};

struct TrendModelLines {  // the model's linearised roots against velocity
    std::vector<double> velocity, frequencyHz[2], dampingRatio[2];
    std::string note;  // where and why the roots stop, if they do
};

struct MarginTrend {
    QString series, specimen;
    double rootAngle = 0;       // [rad]
    double coverage = 0.95;     // of every interval
    double airDensity = 1.226;  // [kg/m³] of q = ½ρU²
    std::string method;         // "ssi_cov"
    int segments = 0;           // jackknife segments
    std::vector<TrendRun> runs;
    std::vector<std::string> skipped;  // runs left out, each with why
    TrendModelLines model;
    std::optional<TrendOnset> fromMargin, fromDamping[2];
    int predicted = -1;  // the data's onset: 0 F, 1 ζ of 1B, 2 ζ of 1T; −1 none
    std::optional<double> modelOnsetVelocity, modelOnsetFrequencyHz;
    std::string modelOnsetKind, modelNote;
    std::optional<double> observedOnset;  // [m/s]

    const TrendOnset* predictedOnset() const;
    Json toJson() const;
    static MarginTrend fromJson(const Json& j);
};

inline constexpr const char* kTrendModeLabel[2] = {"1B", "1T"};

// "35.00 m/s [34.95, 35.06]" ("open" for an infinite bound).
QString onsetText(const TrendOnset& onset);

// The onsets in words: the data's predicted onset with its interval and method, the model's
// first instability, the observed onset, and the runs left out.
QString marginSummary(const MarginTrend& trend);
// Why no analysed run of the trend has a record the identification can use, in one sentence
// without its full stop ("" when a mode is identified at some run, or no run was analysed):
// records shorter than the identification needs (its own rule, read from its reason), or the
// identification's reason at the first run. The report's "Flutter margin" section and the
// "Damping trend" tab say it instead of a table or plots of nothing found.
QString unusableRecordsText(const MarginTrend& trend);
// That sentence, then the model's first instability, the observed onset and the runs left out
// (as marginSummary says them); "" when the records are usable.
QString unusableRecordsSummary(const MarginTrend& trend);
// "SSI-cov (covariance-driven stochastic subspace identification), jackknife over 8 segments"
QString methodText(const MarginTrend& trend);

// ζ against U [m/s]. badges: provenance.
PlotSpec dampingTrendPlot(const MarginTrend& trend, const QStringList& badges = {});
// f [Hz] against U [m/s].
PlotSpec frequencyTrendPlot(const MarginTrend& trend, const QStringList& badges = {});

// Legend names, for the items' titles (tests and the report captions find them by these).
// Short, so that the legend of a plot half a window wide takes two columns.
QString identifiedName(int mode, double coverage);  // "1T identified, ±95%"
QString modelRootName(int mode);                    // "model, torsion-like"
QString predictedOnsetName(double coverage);        // "predicted onset, ±95%"

}  // namespace flutter::ui
