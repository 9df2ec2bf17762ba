#pragma once
// The result of a static calibration: a plain value the db layer stores as one immutable
// calibration version, and from which readings are converted back to tip deflection and
// twist (StaticCalibration.h). Every field is needed to reconvert a reading with its interval
// without the original points.
#include "core/calibration/LineFit.h"

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

namespace flutter::calibration {

// output = intercept + slope * physical, for one bridge.
struct ChannelCalibration {
    std::string physicalQuantity;  // "tip_deflection" [m] or "tip_twist" [rad]
    std::string outputQuantity;    // "bending_output" or "torsion_output"
    LineFit line;
    std::vector<double> studentizedResiduals;  // per static-test point, in point order
    std::vector<int> flaggedPoints;  // indices with |t_i| > flagThreshold (kept in the fit)
};

// Cross-coupled calibration [B; T] = offset + S [w; theta], fitted by least squares on the
// design X = [1, w, theta] for each output separately (same X).
struct CoupledCalibration {
    Eigen::Matrix2d sensitivity = Eigen::Matrix2d::Zero();  // S: rows B, T; columns w, theta
    Eigen::Vector2d offset = Eigen::Vector2d::Zero();
    Eigen::Matrix2d sensitivitySE = Eigen::Matrix2d::Zero();  // standard errors of S
    Eigen::Vector2d offsetSE = Eigen::Vector2d::Zero();
    Eigen::Vector2d residualSE = Eigen::Vector2d::Zero();  // s_B, s_T with n - 3 dof
    Eigen::Vector2d rSquared = Eigen::Vector2d::Zero();
    Eigen::Matrix3d designInverse = Eigen::Matrix3d::Zero();  // (X^T X)^-1, order (1, w, theta)
    int n = 0;
};

struct CalibrationFit {
    std::string specimenCode;
    std::string outputUnit = "V";  // of the bridge outputs: "V", "mV/V" or "strain"
    double flagThreshold = 3.0;    // |studentised residual| above which points were flagged
    ChannelCalibration bending;    // bending output vs tip deflection
    ChannelCalibration torsion;    // torsion output vs tip twist
    std::optional<CoupledCalibration> coupled;
};

}  // namespace flutter::calibration
