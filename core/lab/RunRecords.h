#pragma once
// Test series, their wind-tunnel runs and the time histories recorded during a run.
#include "core/lab/LabVocabulary.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace flutter::lab {

struct TestSeries {
    std::int64_t id = 0;
    std::string name;          // unique
    std::string specimenCode;  // empty only for airfoil-frame series
    SeriesKind kind = SeriesKind::ConstantVelocity;
    std::string tunnel, date, operatorName;
    std::string modelOptionsJson = "{}";  // model options for the predictions (a JSON object)
    std::string notes;
    bool simulated = false;  // a series of the simulated rig, never data
    // The stored version this copy was read as (a database's row version; 0: not read from
    // one). An update of a version that is no longer the stored one is refused.
    std::int64_t rowVersion = 0;

    void validate() const;
};

struct WindTunnelRun {
    std::int64_t id = 0;
    std::int64_t seriesId = 0;
    // The specimen the run's source names (a CSV row's `specimen`); empty: not stated. Never
    // stored: the run's specimen is its series'. When stated, the repository refuses a run
    // whose series belongs to another specimen.
    std::string specimenCode;
    int sequence = 0;
    std::string startedAt, endedAt;  // ISO; endedAt empty while running
    RunStatus status = RunStatus::Running;
    std::string abortReason;
    double velocity = 0;  // [m/s]
    std::optional<double> manometerReading;
    std::string manometerUnit;  // as read ("inH2O", "mmH2O", "Pa")
    std::optional<double> airTemperature, airPressure, airDensity;  // [K], [Pa], [kg/m^3]
    double rootAngle = 0;                                           // [rad]
    OutputUnit outputUnit = OutputUnit::MilliVoltPerVolt;
    std::optional<double> zeroBendingBefore, zeroTorsionBefore, zeroBendingAfter, zeroTorsionAfter;
    std::optional<double> meanBending, meanTorsion, oscBending, oscTorsion;  // raw bridge outputs
    std::optional<double> tipDeflectionMean, tipDeflectionAmplitude;         // [m]
    std::optional<double> tipTwistMean, tipTwistAmplitude;                   // [rad]
    bool flutterObserved = false;
    bool divergenceObserved = false;  // the wing diverged statically during the run
    std::optional<double> frequency;  // [Hz]
    bool simulated = false;
    std::int64_t bendingCalibrationId = 0, torsionCalibrationId = 0;  // versions used, 0 = none
    std::string notes;
    // The stored version this copy was read as (a database's row version; 0: not read from
    // one). An update of a version that is no longer the stored one is refused.
    std::int64_t rowVersion = 0;

    void validate() const;
};

// Checks the runs of one series together: unique sequences, start times monotone in sequence.
void validateRunSequence(const std::vector<WindTunnelRun>& runs);

struct TimeHistory {
    std::int64_t id = 0;
    std::int64_t runId = 0;
    std::string channel;    // "bending", "torsion", "velocity", ...
    std::string unit;       // unit of the samples ("mV/V", "V", "m", "rad")
    double sampleRate = 0;  // [Hz]
    std::vector<double> samples;
    void validate() const;
};

}  // namespace flutter::lab
