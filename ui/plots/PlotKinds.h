#pragma once
// PlotSpec factories, one per correlation plot kind (the thesis' Figures 14-26).
// Inputs are plain vectors in SI units (m, rad, N, N·m, m/s, Hz); the factories convert to the
// lab units the axes show (mm, deg) through core/common/Units.h and set titles, axes and styles.
#include "core/correlation/AeroelasticCorrelation.h"
#include "ui/plots/PlotSpec.h"

namespace flutter::ui {

// A measured data set (SI). PlotPoint::unsteady -> filled symbol, ::simulated -> flagged.
struct MeasuredSet {
    QString name;
    std::vector<PlotPoint> points;
    SymbolShape shape = SymbolShape::Circle;
};

// A predicted curve (SI), e.g. "linear" solid and "cubic stiffening" dashed.
struct PredictedCurve {
    QString name;
    std::vector<XY> points;
    LineStyle style = LineStyle::Solid;
};

struct CorrelationData {
    QString title;  // empty: the kind's default title
    std::vector<MeasuredSet> measured;
    std::vector<PredictedCurve> predicted;
    QStringList badges;  // provenance, e.g. "assumed material: Styrofoam HD-300"
};

// Figures 14-15. x: tip load [N] -> N; y: tip deflection [m] -> mm.
PlotSpec loadDeflectionPlot(const CorrelationData& data);
// Figures 14-15. x: tip moment [N·m]; y: tip twist [rad] -> deg.
PlotSpec momentTwistPlot(const CorrelationData& data);

// Figure 16: node lines of each mode over the plate outline (plan view, x spanwise from the root,
// y chordwise from the leading edge; all in metres, shown in mm).
struct ModeNodeLines {
    QString name;                      // "1st torsion"
    std::optional<double> measuredHz;  // shown in the legend
    std::optional<double> predictedHz;
    std::vector<PlotPoint> measuredNodePoints;    // measured node locations [m]
    std::vector<std::vector<XY>> predictedLines;  // predicted node-line polylines [m]
};
struct NodeLineData {
    QString title;
    double lengthM = 0.0;  // plate span
    double chordM = 0.0;
    std::vector<ModeNodeLines> modes;
    QStringList badges;
};
PlotSpec nodeLinePlot(const NodeLineData& data);

// Figure 17: 2-D hysteresis loop, measured (filled symbols: unsteady) against the ONERA model
// (lines). x: angle of attack [rad] -> deg; y: the coefficient named (e.g. "C_L", "C_M").
PlotSpec airfoilLoopPlot(const QString& coefficient, const CorrelationData& data);

// Figure 18: steady tip response against root angle on lines of constant velocity.
enum class TipQuantity { Deflection, Twist };
struct VelocityLine {
    double velocity = 0.0;            // m/s, labels the line
    std::vector<PlotPoint> measured;  // x root angle [rad], y deflection [m] or twist [rad]
    std::vector<XY> predicted;
};
PlotSpec steadyTipPlot(TipQuantity quantity, const std::vector<VelocityLine>& lines,
                       const QString& title = {}, const QStringList& badges = {});

// Figure 19: U-g (damping, dimensionless) and U-f (frequency, Hz) per mode branch. x: U [m/s].
PlotSpec vgPlot(const CorrelationData& data);
PlotSpec vfPlot(const CorrelationData& data);

// Figures 20 and 25: flutter boundary (x root angle [rad] -> deg, y velocity [m/s]) and flutter
// frequency (y [Hz]). Measured onset points are unsteady (filled), no-flutter points steady.
PlotSpec flutterBoundaryPlot(const CorrelationData& data);
PlotSpec flutterFrequencyPlot(const CorrelationData& data);

// The stability boundary's branches (model.md §11) as the predicted curves of those two plots:
// "first instability" solid (the boundary), then each kind's branches dashed and named by kind
// ("torsion-like branch", "bending-like branch", a second branch of one kind at the same root
// angle "… branch 2", "divergence"). y: velocity, or frequency (divergence has none: left out).
std::vector<PredictedCurve>
boundaryCurves(const std::vector<correlation::BoundaryCurvePoint>& branches, bool frequency);

// Figures 21-24 and 26: LCO quantities against velocity (x [m/s]).
enum class LcoQuantity { MeanTipDeflection, TotalTipAngle, DeflectionAmplitude, TwistAmplitude };
PlotSpec lcoPlot(LcoQuantity quantity, const CorrelationData& data);

}  // namespace flutter::ui
