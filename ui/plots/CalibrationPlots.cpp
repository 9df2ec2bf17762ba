#include "ui/plots/CalibrationPlots.h"

#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/numerics/StudentT.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flutter::ui {
namespace {

// The axis unit of the physical quantity and its conversion from SI.
double shown(const CalibrationVersion& v, double si) {
    return v.twist ? units::radToDeg(si) : units::mToMm(si);
}
QString physicalUnit(const CalibrationVersion& v) { return v.twist ? "deg" : "mm"; }
PlotAxis physicalAxis(const CalibrationVersion& v) {
    return v.twist ? PlotAxis{"Tip twist", "deg"} : PlotAxis{"Tip deflection", "mm"};
}

QString versionName(const CalibrationVersion& v) {
    QString s = QString("version %1").arg(v.id);
    if (!v.date.isEmpty()) s += QString(" (%1)").arg(v.date);
    return s;
}

QString defaultTitle(const CalibrationPlotData& d, const QString& what) {
    if (!d.title.isEmpty()) return d.title + what;
    return QString("%1 calibration, %2%3")
        .arg(d.version.twist ? "Torsion" : "Bending", versionName(d.version), what);
}

// The physical values the points span (SI).
std::pair<double, double> physicalRange(const CalibrationVersion& v) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& p : v.points) lo = std::min(lo, p.second), hi = std::max(hi, p.second);
    return {lo, hi};
}

// The version's points (x the physical value in the axes' unit, y the output, or its residual
// against the output), split into kept and flagged.
void addPoints(PlotSpec& spec, const CalibrationPlotData& d, const CalibrationAnalysis* a,
               bool residuals) {
    const auto& v = d.version;
    ExperimentSeries kept, flagged;
    kept.name = "calibration points";
    flagged.name = QString("flagged outlier (|t| > %1)").arg(d.flagThreshold, 0, 'g', 3);
    flagged.shape = SymbolShape::Diamond;
    flagged.color = QColor(200, 20, 20);
    flagged.symbolSize = 11.0;
    for (std::size_t i = 0; i < v.points.size(); ++i) {
        const auto [output, physical] = v.points[i];
        const bool isFlagged =
            a && std::find(a->diagnostics.flagged.begin(), a->diagnostics.flagged.end(),
                           static_cast<int>(i)) != a->diagnostics.flagged.end();
        PlotPoint p{shown(v, physical), output, isFlagged, v.simulated};  // flagged: filled
        if (residuals) p = {output, a->diagnostics.residuals[i], isFlagged, v.simulated};
        (isFlagged ? flagged : kept).points.push_back(p);
    }
    if (!kept.points.empty()) spec.experiments.push_back(kept);
    if (!flagged.points.empty()) spec.experiments.push_back(flagged);
}

constexpr int kLineSamples = 41;

}  // namespace

CalibrationVersion calibrationVersion(const lab::Calibration& c) {
    CalibrationVersion v;
    v.id = c.id;
    v.twist = c.channel == lab::GaugeChannel::Torsion;
    v.date = QString::fromStdString(c.date);
    v.simulated = c.simulated;
    v.slope = c.slope;
    v.intercept = c.intercept;
    v.points = c.points;
    return v;
}

CalibrationPlotData calibrationPlotData(const lab::Calibration& version,
                                        const std::vector<lab::Calibration>& all,
                                        const QString& outputUnit) {
    CalibrationPlotData d;
    d.version = calibrationVersion(version);
    d.outputUnit = outputUnit;
    d.title =
        QString("%1 %2 calibration, %3")
            .arg(QString::fromStdString(version.specimenCode),
                 QString::fromStdString(lab::toString(version.channel)), versionName(d.version));
    std::vector<lab::Calibration> earlier;
    for (const auto& c : all)
        if (c.specimenCode == version.specimenCode && c.channel == version.channel &&
            c.id < version.id)
            earlier.push_back(c);
    std::sort(earlier.begin(), earlier.end(), [](auto& a, auto& b) { return a.id < b.id; });
    for (const auto& c : earlier) d.previous.push_back(calibrationVersion(c));
    if (version.simulated) d.badges << "simulated calibration";
    return d;
}

std::optional<CalibrationAnalysis> analyseCalibration(const CalibrationVersion& v,
                                                      double flagThreshold, QString* reason) {
    std::vector<double> x, y;
    for (const auto& [output, physical] : v.points) x.push_back(physical), y.push_back(output);
    try {
        CalibrationAnalysis a;
        a.fit = calibration::fitLine(x, y, &a.diagnostics, flagThreshold);
        return a;
    } catch (const InputError& e) {
        if (reason) *reason = QString::fromStdString(e.what());
        return std::nullopt;
    }
}

PlotSpec calibrationPlot(const CalibrationPlotData& d) {
    const auto& v = d.version;
    PlotSpec spec;
    spec.title = defaultTitle(d, "");
    spec.x = physicalAxis(v);
    spec.y = {"Bridge output", d.outputUnit};
    spec.badges = d.badges;
    QString reason;
    const auto a = analyseCalibration(v, d.flagThreshold, &reason);
    addPoints(spec, d, a ? &*a : nullptr, false);
    if (!a) {
        spec.badges << "no line to draw: " + reason;
        return spec;
    }
    const auto& f = a->fit;
    const auto [lo, hi] = physicalRange(v);
    const double t = stats::studentTQuantile(0.5 + d.confidence / 2.0, f.degreesOfFreedom());
    PredictionSeries line, band;
    line.name = "fitted line";
    line.color = paletteColor(0);
    band.name = QString("%1 % confidence band of the line").arg(100.0 * d.confidence, 0, 'g', 3);
    band.style = LineStyle::Dashed;
    band.color = paletteColor(0);
    band.width = 1.0;
    std::vector<XY> mid, upper, lower;
    for (int i = 0; i < kLineSamples; ++i) {
        const double x = lo + (hi - lo) * i / (kLineSamples - 1);
        const double dx = x - f.meanX;
        const double half = t * f.residualSE * std::sqrt(1.0 / f.n + dx * dx / f.sxx);
        mid.push_back({shown(v, x), f.predict(x)});
        upper.push_back({shown(v, x), f.predict(x) + half});
        lower.push_back({shown(v, x), f.predict(x) - half});
    }
    line.parts = {mid};
    band.parts = {upper, lower};
    spec.predictions.push_back(line);
    spec.predictions.push_back(band);
    int k = 1;
    for (const auto& p : d.previous) {
        if (p.slope == 0) continue;  // not invertible: no line of output against load
        PredictionSeries old;
        old.name = "earlier " + versionName(p);
        old.style = LineStyle::Dotted;
        old.color = paletteColor(k++);
        auto output = [&p](double x) { return (x - p.intercept) / p.slope; };
        old.parts = {{{shown(v, lo), output(lo)}, {shown(v, hi), output(hi)}}};
        spec.predictions.push_back(old);
    }
    return spec;
}

PlotSpec calibrationResidualPlot(const CalibrationPlotData& d) {
    const auto& v = d.version;
    PlotSpec spec;
    spec.title = defaultTitle(d, ": residuals");
    spec.x = {"Bridge output", d.outputUnit};
    spec.y = {"Residual of the output", d.outputUnit};
    spec.badges = d.badges;
    QString reason;
    const auto a = analyseCalibration(v, d.flagThreshold, &reason);
    if (!a) {
        spec.emptyText = "No residuals: " + reason;
        return spec;
    }
    addPoints(spec, d, &*a, true);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& p : v.points) lo = std::min(lo, p.first), hi = std::max(hi, p.first);
    PredictionSeries zero;
    zero.name = "fitted line (zero residual)";
    zero.color = QColor(90, 90, 90);
    zero.width = 1.0;
    zero.parts = {{{lo, 0.0}, {hi, 0.0}}};
    spec.predictions.push_back(zero);
    // The scatter the fit expects: ±3 s (the flags use the studentised residual, which also
    // weighs each point's leverage; a point far outside these lines is the one to look at).
    PredictionSeries band;
    const double s3 = 3.0 * a->fit.residualSE;
    band.name = "±3 s (residual standard error)";
    band.style = LineStyle::Dotted;
    band.color = paletteColor(0);
    band.parts = {{{lo, s3}, {hi, s3}}, {{lo, -s3}, {hi, -s3}}};
    spec.predictions.push_back(band);
    return spec;
}

QStringList calibrationStatistics(const CalibrationPlotData& d) {
    const auto& v = d.version;
    QString reason;
    const auto a = analyseCalibration(v, d.flagThreshold, &reason);
    if (!a) return {"No fit: " + reason};
    const auto& f = a->fit;
    const QString u = physicalUnit(v), out = d.outputUnit;
    // The slope per unit shown: output per mm (per deg) is the SI slope times m per mm.
    const double perShown = 1.0 / shown(v, 1.0);
    QStringList flagged;
    for (int i : a->diagnostics.flagged)
        flagged << QString("point %1 (t = %2)")
                       .arg(i + 1)
                       .arg(a->diagnostics.studentizedResiduals[i], 0, 'f', 2);
    return {QString("R² = %1").arg(f.rSquared, 0, 'f', 6),
            QString("slope = %1 ± %2 %3 per %4 (standard error)")
                .arg(f.slope * perShown, 0, 'g', 6)
                .arg(f.slopeSE * perShown, 0, 'g', 3)
                .arg(out, u),
            QString("intercept = %1 ± %2 %3 (standard error)")
                .arg(f.intercept, 0, 'g', 6)
                .arg(f.interceptSE, 0, 'g', 3)
                .arg(out),
            QString("residual standard error s = %1 %2, n = %3")
                .arg(f.residualSE, 0, 'g', 3)
                .arg(out)
                .arg(f.n),
            QString("flagged (|t| > %1): %2")
                .arg(d.flagThreshold, 0, 'g', 3)
                .arg(flagged.isEmpty() ? QStringLiteral("none") : flagged.join(", "))};
}

}  // namespace flutter::ui
