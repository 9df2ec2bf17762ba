#include "core/lab/CalibrationRecord.h"

#include "core/calibration/StaticReadings.h"
#include "core/common/Error.h"

#include <algorithm>
#include <cmath>

namespace flutter::calibration {
namespace {

lab::Calibration record(const ChannelCalibration& ch, lab::GaugeChannel which,
                        const StaticReadings& test, bool bending) {
    const LineFit& f = ch.line;
    if (f.slope == 0)
        throw InputError(ch.outputQuantity + " slope", "0", "must not be zero to invert");
    lab::Calibration c;
    c.specimenCode = test.specimenCode;
    c.channel = which;
    const double a = f.intercept, b = f.slope;
    c.slope = 1 / b;
    c.intercept = -a / b;
    c.slopeStdError = f.slopeSE / (b * b);
    const double var = f.interceptSE * f.interceptSE / (b * b) +
                       a * a * f.slopeSE * f.slopeSE / (b * b * b * b) -
                       2 * a * f.slopeInterceptCov / (b * b * b);
    c.interceptStdError = std::sqrt(std::max(0.0, var));
    c.rSquared = std::clamp(f.rSquared, 0.0, 1.0);
    c.residualStdError = f.residualSE / std::abs(b);
    c.n = f.n;
    for (const auto& p : test.points)
        c.points.emplace_back(bending ? p.bendingOutput : p.torsionOutput,
                              bending ? p.tipDeflectionM : p.tipTwistRad);
    return c;
}

ChannelCalibration refit(const lab::Calibration& c, const char* phys, const char* out, double thr) {
    if (c.points.size() < 3)
        throw InputError("calibration " + std::to_string(c.id) + " points",
                         std::to_string(c.points.size()),
                         "need at least 3 stored points to reconstruct the fit");
    std::vector<double> x, y;
    for (const auto& [output, physical] : c.points) {
        x.push_back(physical);
        y.push_back(output);
    }
    ChannelCalibration ch;
    ch.physicalQuantity = phys;
    ch.outputQuantity = out;
    LineFitDiagnostics d;
    ch.line = fitLine(x, y, &d, thr);
    ch.studentizedResiduals = d.studentizedResiduals;
    ch.flaggedPoints = d.flagged;
    return ch;
}

}  // namespace

CalibrationRecords toCalibrationRecords(const CalibrationFit& fit, const StaticReadings& test) {
    if (static_cast<int>(test.points.size()) != fit.bending.line.n)
        throw InputError("static test points", std::to_string(test.points.size()),
                         "must be the " + std::to_string(fit.bending.line.n) +
                             " points of the fit");
    return {record(fit.bending, lab::GaugeChannel::Bending, test, true),
            record(fit.torsion, lab::GaugeChannel::Torsion, test, false)};
}

CalibrationFit fitFromRecords(const lab::Calibration& b, const lab::Calibration& t,
                              const std::string& unit, double thr) {
    if (b.channel != lab::GaugeChannel::Bending || t.channel != lab::GaugeChannel::Torsion)
        throw InputError("calibration channels",
                         lab::toString(b.channel) + "/" + lab::toString(t.channel),
                         "must be bending then torsion");
    CalibrationFit f;
    f.specimenCode = b.specimenCode;
    f.outputUnit = unit;
    f.flagThreshold = thr;
    f.bending = refit(b, "tip_deflection", "bending_output", thr);
    f.torsion = refit(t, "tip_twist", "torsion_output", thr);
    return f;
}

}  // namespace flutter::calibration
