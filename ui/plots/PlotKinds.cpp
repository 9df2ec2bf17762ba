#include "ui/plots/PlotKinds.h"

#include "core/common/Units.h"

#include <algorithm>
#include <limits>
#include <map>

namespace flutter::ui {
namespace {

using Convert = double (*)(double);
double same(double v) { return v; }
double toMm(double m) { return units::mToMm(m); }
double toDeg(double rad) { return units::radToDeg(rad); }

PlotPoint converted(const PlotPoint& p, Convert cx, Convert cy) {
    PlotPoint q = p;
    q.x = cx(p.x);
    q.y = cy(p.y);
    return q;
}

std::vector<XY> converted(const std::vector<XY>& pts, Convert cx, Convert cy) {
    std::vector<XY> out;
    out.reserve(pts.size());
    for (const auto& p : pts) out.push_back({cx(p.x), cy(p.y)});
    return out;
}

ExperimentSeries experiment(const QString& name, const std::vector<PlotPoint>& pts, Convert cx,
                            Convert cy, SymbolShape shape = SymbolShape::Circle) {
    ExperimentSeries s;
    s.name = name;
    s.shape = shape;
    for (const auto& p : pts) s.points.push_back(converted(p, cx, cy));
    return s;
}

PlotSpec correlation(const QString& defaultTitle, PlotAxis x, PlotAxis y, Convert cx, Convert cy,
                     const CorrelationData& data) {
    PlotSpec spec;
    spec.title = data.title.isEmpty() ? defaultTitle : data.title;
    spec.x = std::move(x);
    spec.y = std::move(y);
    spec.badges = data.badges;
    for (const auto& m : data.measured)
        spec.experiments.push_back(experiment(m.name, m.points, cx, cy, m.shape));
    for (const auto& p : data.predicted) {
        PredictionSeries s;
        s.name = p.name;
        s.style = p.style;
        s.parts.push_back(converted(p.points, cx, cy));
        spec.predictions.push_back(std::move(s));
    }
    return spec;
}

QString hz(const std::optional<double>& f) {
    return f ? QString::number(*f, 'f', 1) + " Hz" : QStringLiteral("n/a");
}

}  // namespace

PlotSpec loadDeflectionPlot(const CorrelationData& data) {
    return correlation("Static load–deflection", {"Tip load", "N"}, {"Tip deflection", "mm"}, same,
                       toMm, data);
}

PlotSpec momentTwistPlot(const CorrelationData& data) {
    return correlation("Static moment–twist", {"Tip moment", "N·m"}, {"Tip twist", "deg"}, same,
                       toDeg, data);
}

PlotSpec nodeLinePlot(const NodeLineData& data) {
    PlotSpec spec;
    spec.title =
        data.title.isEmpty() ? QStringLiteral("Node lines: measured vs predicted") : data.title;
    spec.x = {"Span from root", "mm"};
    spec.y = {"Chord from leading edge", "mm"};
    spec.badges = data.badges;
    const double L = units::mToMm(data.lengthM), c = units::mToMm(data.chordM);
    // Axis ranges with a 5 % margin around the plate so the outline is not on the frame.
    spec.x.min = -0.05 * L;
    spec.x.max = 1.05 * L;
    spec.y.min = -0.05 * c;
    spec.y.max = 1.05 * c;
    PredictionSeries outline;
    outline.name = "Plate outline";
    outline.color = QColor(60, 60, 60);
    outline.width = 1.0;
    outline.parts.push_back({{0, 0}, {L, 0}, {L, c}, {0, c}, {0, 0}});
    spec.predictions.push_back(outline);
    for (std::size_t i = 0; i < data.modes.size(); ++i) {
        const auto& m = data.modes[i];
        const QColor colour = paletteColor(static_cast<int>(i));
        ExperimentSeries e = experiment(QString("%1 measured (%2)").arg(m.name, hz(m.measuredHz)),
                                        m.measuredNodePoints, toMm, toMm);
        e.color = colour;
        if (!e.points.empty()) spec.experiments.push_back(e);
        PredictionSeries p;
        p.name = QString("%1 predicted (%2)").arg(m.name, hz(m.predictedHz));
        p.color = colour;
        p.style = LineStyle::Dashed;
        for (const auto& line : m.predictedLines) p.parts.push_back(converted(line, toMm, toMm));
        if (!p.parts.empty()) spec.predictions.push_back(p);
    }
    return spec;
}

PlotSpec airfoilLoopPlot(const QString& coefficient, const CorrelationData& data) {
    return correlation(QString("2-D %1 loop: measured vs ONERA").arg(coefficient),
                       {"Angle of attack", "deg"}, {coefficient, ""}, toDeg, same, data);
}

PlotSpec steadyTipPlot(TipQuantity quantity, const std::vector<VelocityLine>& lines,
                       const QString& title, const QStringList& badges) {
    const bool twist = quantity == TipQuantity::Twist;
    PlotSpec spec;
    spec.title = !title.isEmpty() ? title
                 : twist          ? QStringLiteral("Steady tip twist, lines of constant velocity")
                         : QStringLiteral("Steady tip deflection, lines of constant velocity");
    spec.x = {"Root angle of attack", "deg"};
    spec.y = twist ? PlotAxis{"Tip twist", "deg"} : PlotAxis{"Midchord tip deflection", "mm"};
    spec.badges = badges;
    const Convert cy = twist ? toDeg : toMm;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const auto& l = lines[i];
        const QColor colour = velocityColor(l.velocity);  // stable when a line is added
        const QString u = QString("U = %1 m/s").arg(l.velocity, 0, 'f', 1);
        // "runs", not "measured": a simulated run of the line is drawn in it with the
        // simulated cross (the one "simulated" legend entry says which).
        ExperimentSeries e = experiment(u + " runs", l.measured, toDeg, cy);
        e.color = colour;
        if (!e.points.empty()) spec.experiments.push_back(e);  // no empty legend entries
        if (l.predicted.empty()) continue;
        PredictionSeries p;
        p.name = u + " analysis";
        p.color = colour;
        p.parts.push_back(converted(l.predicted, toDeg, cy));
        spec.predictions.push_back(p);
    }
    return spec;
}

PlotSpec vgPlot(const CorrelationData& data) {
    return correlation("U-g diagram", {"Velocity", "m/s"}, {"Damping g", ""}, same, same, data);
}

PlotSpec vfPlot(const CorrelationData& data) {
    return correlation("U-f diagram", {"Velocity", "m/s"}, {"Frequency", "Hz"}, same, same, data);
}

PlotSpec flutterBoundaryPlot(const CorrelationData& data) {
    return correlation("Flutter boundary", {"Root angle of attack", "deg"},
                       {"Flutter velocity", "m/s"}, toDeg, same, data);
}

PlotSpec flutterFrequencyPlot(const CorrelationData& data) {
    return correlation("Flutter frequency", {"Root angle of attack", "deg"},
                       {"Flutter frequency", "Hz"}, toDeg, same, data);
}

std::vector<PredictedCurve>
boundaryCurves(const std::vector<correlation::BoundaryCurvePoint>& branches, bool frequency) {
    std::vector<correlation::BoundaryCurvePoint> sorted = branches;
    std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) {
        return a.rootAngle < b.rootAngle || (a.rootAngle == b.rootAngle && a.velocity < b.velocity);
    });
    PredictedCurve first{"first instability", {}, LineStyle::Solid};
    std::vector<std::pair<std::string, PredictedCurve>> others;  // keyed "kind#j"
    std::map<std::string, int> atAngle;                          // branches of a kind so far
    double angle = std::numeric_limits<double>::quiet_NaN();
    for (const auto& b : sorted) {
        if (b.rootAngle != angle) atAngle.clear(), angle = b.rootAngle;
        const bool divergence = b.kind == "divergence";
        if (frequency && divergence) continue;
        const XY xy{b.rootAngle, frequency ? b.frequencyHz : b.velocity};
        if (b.first) first.points.push_back(xy);
        const int j = ++atAngle[b.kind];
        const std::string key = b.kind + "#" + std::to_string(j);
        auto it = std::find_if(others.begin(), others.end(),
                               [&](const auto& o) { return o.first == key; });
        if (it == others.end()) {
            QString name = QString::fromStdString(b.kind) + (divergence ? "" : " branch");
            if (j > 1) name += QString(" %1").arg(j);
            others.push_back({key, PredictedCurve{name, {}, LineStyle::Dashed}});
            it = others.end() - 1;
        }
        it->second.points.push_back(xy);
    }
    std::vector<PredictedCurve> out;
    if (!first.points.empty()) out.push_back(first);
    for (auto& o : others) out.push_back(std::move(o.second));
    return out;
}

PlotSpec lcoPlot(LcoQuantity quantity, const CorrelationData& data) {
    switch (quantity) {
    case LcoQuantity::MeanTipDeflection:
        return correlation("Averaged midchord tip deflection", {"Velocity", "m/s"},
                           {"Mean tip deflection", "mm"}, same, toMm, data);
    case LcoQuantity::TotalTipAngle:
        return correlation("Averaged total tip angle", {"Velocity", "m/s"},
                           {"Total tip angle", "deg"}, same, toDeg, data);
    case LcoQuantity::DeflectionAmplitude:
        return correlation("Deflection oscillation amplitude", {"Velocity", "m/s"},
                           {"Tip deflection amplitude", "mm"}, same, toMm, data);
    case LcoQuantity::TwistAmplitude: break;
    }
    return correlation("Twist oscillation amplitude", {"Velocity", "m/s"},
                       {"Tip twist amplitude", "deg"}, same, toDeg, data);
}

}  // namespace flutter::ui
