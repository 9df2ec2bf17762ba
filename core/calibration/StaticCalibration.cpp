#include "core/calibration/StaticCalibration.h"

#include "core/common/Error.h"
#include "core/numerics/StudentT.h"

#include <cmath>
#include <complex>

namespace flutter::calibration {

namespace {

ChannelCalibration fitChannel(const std::vector<double>& x, const std::vector<double>& y,
                              const char* physical, const char* output, double threshold) {
    ChannelCalibration c;
    c.physicalQuantity = physical;
    c.outputQuantity = output;
    LineFitDiagnostics d;
    try {
        c.line = fitLine(x, y, &d, threshold);
    } catch (const InputError& e) {
        throw InputError(std::string(output) + " vs " + physical + ": " + e.field(), e.value(),
                         e.rule());
    }
    c.studentizedResiduals = d.studentizedResiduals;
    c.flaggedPoints = d.flagged;
    return c;
}

// Inverse of the 2x2 sensitivity matrix; InputError when (numerically) singular.
Eigen::Matrix2d invertSensitivity(const Eigen::Matrix2d& S) {
    const double det = S.determinant();
    if (!(std::fabs(det) > 1e-14 * S.cwiseAbs().maxCoeff() * S.cwiseAbs().maxCoeff()))
        throw InputError("coupled calibration matrix", "singular",
                         "must be invertible to convert a reading");
    Eigen::Matrix2d inv;
    inv << S(1, 1), -S(0, 1), -S(1, 0), S(0, 0);
    return inv / det;
}

}  // namespace

CalibrationFit fitStaticCalibration(const StaticReadings& test,
                                    const StaticCalibrationOptions& opt) {
    requirePositive("flag threshold", opt.flagThreshold);
    CalibrationFit f;
    f.specimenCode = test.specimenCode;
    f.outputUnit = test.outputUnit;
    f.flagThreshold = opt.flagThreshold;
    std::vector<double> w, th, b, t;
    for (const auto& p : test.points) {
        w.push_back(p.tipDeflectionM);
        th.push_back(p.tipTwistRad);
        b.push_back(p.bendingOutput);
        t.push_back(p.torsionOutput);
    }
    f.bending = fitChannel(w, b, "tip_deflection", "bending_output", opt.flagThreshold);
    f.torsion = fitChannel(th, t, "tip_twist", "torsion_output", opt.flagThreshold);
    if (opt.crossCoupled) f.coupled = fitCoupledCalibration(test.points);
    return f;
}

CoupledCalibration fitCoupledCalibration(const std::vector<StaticReading>& pts) {
    const int n = static_cast<int>(pts.size());
    if (n < 4)
        throw InputError("coupled calibration points", InputError::str(n),
                         "need at least 4 points");
    Eigen::MatrixXd X(n, 3);
    Eigen::MatrixXd Y(n, 2);
    for (int i = 0; i < n; ++i) {
        const auto& p = pts[i];
        for (double v : {p.tipDeflectionM, p.tipTwistRad, p.bendingOutput, p.torsionOutput})
            requireFinite("coupled calibration point " + std::to_string(i + 1), v);
        X.row(i) << 1.0, p.tipDeflectionM, p.tipTwistRad;
        Y.row(i) << p.bendingOutput, p.torsionOutput;
    }
    // Column-pivoted QR of the design, columns scaled to unit norm so that the rank test is
    // independent of units (m versus rad).
    Eigen::Vector3d scale = X.colwise().norm().transpose();
    for (int j = 0; j < 3; ++j)
        if (!(scale(j) > 0)) scale(j) = 1.0;
    const Eigen::MatrixXd Xs = X * scale.cwiseInverse().asDiagonal();
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Xs);
    qr.setThreshold(1e-10);
    if (qr.rank() < 3)
        throw InputError("coupled calibration points",
                         "deflection and twist not varied independently",
                         "the design [1, w, theta] must have full rank");
    const Eigen::MatrixXd betaS = qr.solve(Y);  // 3 x 2, scaled
    const Eigen::MatrixXd beta = scale.cwiseInverse().asDiagonal() * betaS;
    const Eigen::Matrix3d XtXs_inv = (Xs.transpose() * Xs).inverse();
    CoupledCalibration c;
    c.n = n;
    c.designInverse =
        scale.cwiseInverse().asDiagonal() * XtXs_inv * scale.cwiseInverse().asDiagonal();
    const Eigen::MatrixXd E = Y - X * beta;
    for (int k = 0; k < 2; ++k) {
        const double sse = E.col(k).squaredNorm();
        const double s2 = sse / (n - 3);
        c.residualSE(k) = std::sqrt(s2);
        const double ybar = Y.col(k).mean();
        const double syy = (Y.col(k).array() - ybar).square().sum();
        c.rSquared(k) = syy > 0 ? 1.0 - sse / syy : 1.0;
        c.offset(k) = beta(0, k);
        c.offsetSE(k) = std::sqrt(s2 * c.designInverse(0, 0));
        for (int j = 0; j < 2; ++j) {
            c.sensitivity(k, j) = beta(1 + j, k);
            c.sensitivitySE(k, j) = std::sqrt(s2 * c.designInverse(1 + j, 1 + j));
        }
    }
    return c;
}

ConvertedReading convertReading(const CalibrationFit& fit, double b, double t, double confidence,
                                int m, bool useCoupled) {
    ConvertedReading r;
    if (!(useCoupled && fit.coupled)) {
        r.tipDeflectionM = calibrationInterval(fit.bending.line, b, confidence, m);
        r.tipTwistRad = calibrationInterval(fit.torsion.line, t, confidence, m);
        return r;
    }
    const CoupledCalibration& c = *fit.coupled;
    requireFinite("bending reading", b);
    requireFinite("torsion reading", t);
    if (!(confidence > 0 && confidence < 1))
        throw InputError("confidence", InputError::str(confidence), "must lie in (0, 1)");
    if (m < 1) throw InputError("readings averaged", InputError::str(m), "must be at least 1");
    if (c.n < 4)
        throw InputError("coupled calibration n", InputError::str(c.n), "must be at least 4");
    const Eigen::Matrix2d Si = invertSensitivity(c.sensitivity);
    const Eigen::Vector2d x = Si * (Eigen::Vector2d(b, t) - c.offset);
    const Eigen::Vector3d z(1.0, x(0), x(1));
    const double lever = z.dot(c.designInverse * z);
    Eigen::Matrix2d V = Eigen::Matrix2d::Zero();
    for (int k = 0; k < 2; ++k) V(k, k) = c.residualSE(k) * c.residualSE(k) * (1.0 / m + lever);
    const Eigen::Matrix2d covX = Si * V * Si.transpose();
    const double tq = stats::studentTQuantile(0.5 + 0.5 * confidence, c.n - 3);
    auto interval = [&](int j) {
        Interval iv;
        iv.estimate = x(j);
        const double h = tq * std::sqrt(covX(j, j));
        iv.lower = x(j) - h;
        iv.upper = x(j) + h;
        return iv;
    };
    r.tipDeflectionM = interval(0);
    r.tipTwistRad = interval(1);
    r.coupled = true;
    return r;
}

ConvertedReading convertZeroedReading(const CalibrationFit& fit, double db, double dt,
                                      double confidence, int m, bool useCoupled) {
    if (useCoupled && fit.coupled)
        return convertReading(fit, db + fit.coupled->offset(0), dt + fit.coupled->offset(1),
                              confidence, m, true);
    return convertReading(fit, db + fit.bending.line.intercept, dt + fit.torsion.line.intercept,
                          confidence, m, false);
}

PhysicalOscillation convertOscillation(const CalibrationFit& fit, double ab, double pb, double at,
                                       double pt, bool useCoupled) {
    using C = std::complex<double>;
    for (double v : {ab, pb, at, pt}) requireFinite("oscillation amplitude/phase", v);
    const C yb = std::polar(ab, pb), yt = std::polar(at, pt);
    C w, th;
    if (useCoupled && fit.coupled) {
        const Eigen::Matrix2d Si = invertSensitivity(fit.coupled->sensitivity);
        w = Si(0, 0) * yb + Si(0, 1) * yt;
        th = Si(1, 0) * yb + Si(1, 1) * yt;
    } else {
        if (fit.bending.line.slope == 0.0 || fit.torsion.line.slope == 0.0)
            throw InputError("calibration slope", "0", "must not be zero to convert a reading");
        w = yb / fit.bending.line.slope;
        th = yt / fit.torsion.line.slope;
    }
    PhysicalOscillation o;
    o.tipDeflectionAmplitudeM = std::abs(w);
    o.tipDeflectionPhaseRad = std::arg(w);
    o.tipTwistAmplitudeRad = std::abs(th);
    o.tipTwistPhaseRad = std::arg(th);
    return o;
}

}  // namespace flutter::calibration
