#pragma once
// The readings of a static test, one StaticReading per load step (thesis §3.2: weights in 5 g
// steps over pulleys at the tip, deflections read off millimetre rulers, bridge outputs read at
// the same time). SI inside. The lab's record (lab::StaticTest, core/lab/TestRecords.h) becomes
// these through core/lab/LabStaticTest.h. The static calibration (StaticCalibration.h) uses the
// deflection/twist and the outputs; the stiffness correlation (K22^C fit,
// StiffnessCorrelation.h) uses the loads and the deflection/twist.
#include <string>
#include <vector>

namespace flutter::calibration {

struct StaticReading {
    double tipForceN = 0;       // applied tip force (bending load) [N]
    double tipMomentNm = 0;     // applied tip torque [N m]
    double tipDeflectionM = 0;  // measured tip deflection w [m]
    double tipTwistRad = 0;     // measured tip twist theta [rad]
    double bendingOutput = 0;   // bending bridge output, in the static test's output unit
    double torsionOutput = 0;   // torsion bridge output, same unit
};

struct StaticReadings {
    std::string specimenCode;      // e.g. "W-0290"
    std::string outputUnit = "V";  // unit of the outputs: "V" (amplifier), "mV/V" or "strain"
    std::vector<StaticReading> points;
};

}  // namespace flutter::calibration
