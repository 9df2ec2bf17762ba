#include "ui/support/SamplePlots.h"

#include "core/common/Units.h"
#include "ui/plots/CalibrationPlots.h"
#include "ui/plots/PlotOverlay.h"
#include "ui/plots/TimeHistoryPlots.h"

#include <cmath>

namespace flutter::ui::test {
namespace {

std::vector<XY> sampled(double x0, double x1, int n, double (*f)(double)) {
    std::vector<XY> out;
    for (int i = 0; i < n; ++i) {
        const double x = x0 + (x1 - x0) * i / (n - 1);
        out.push_back({x, f(x)});
    }
    return out;
}

double linearDefl(double p) { return p / 1000.0; }  // 1000 N/m
double cubicDefl(double p) { return p / 1000.0 * (1.0 - 0.3 * std::pow(p / 40.0, 2)); }
double linearTwist(double m) { return m / 2.0; }  // 2 N·m/rad
double cubicTwist(double m) { return m / 2.0 * (1.0 - 0.35 * std::pow(m / 0.5, 2)); }

CorrelationData withPoints(double (*f)(double), double x1, int n, bool unsteadyAbove = false) {
    CorrelationData d;
    MeasuredSet m;
    m.name = "Measured";
    for (int i = 0; i < n; ++i) {
        const double x = x1 * (i + 0.5) / n;
        m.points.push_back(
            {x, f(x) * (1.0 + 0.04 * std::sin(3.0 * i)), unsteadyAbove && i > n / 2, false});
    }
    d.measured.push_back(m);
    return d;
}

}  // namespace

PlotSpec sampleLoadDeflection() {
    auto d = withPoints(cubicDefl, 40.0, 8);
    d.predicted.push_back({"Linear", sampled(0, 40, 30, linearDefl), LineStyle::Solid});
    d.predicted.push_back({"Cubic stiffening", sampled(0, 40, 30, cubicDefl), LineStyle::Dashed});
    d.badges << "assumed material: Styrofoam HD-300";
    return loadDeflectionPlot(d);
}

namespace {

PlotSpec sampleMomentTwist() {
    auto mt = withPoints(cubicTwist, 0.5, 7);
    mt.predicted.push_back({"Linear", sampled(0, 0.5, 30, linearTwist), LineStyle::Solid});
    mt.predicted.push_back(
        {"Cubic stiffening", sampled(0, 0.5, 30, cubicTwist), LineStyle::Dashed});
    return momentTwistPlot(mt);
}

PlotSpec sampleNodeLines() {
    NodeLineData nl;
    nl.lengthM = 0.305;
    nl.chordM = 0.076;
    ModeNodeLines t1{"1st torsion", 48.2, 50.1, {}, {{{0.05, 0.040}, {0.305, 0.036}}}};
    for (int i = 0; i < 5; ++i)
        t1.measuredNodePoints.push_back({0.07 + 0.05 * i, 0.041 - 0.001 * i});
    ModeNodeLines b2{"2nd bending", 63.0, 66.4, {}, {{{0.232, 0.0}, {0.236, 0.076}}}};
    for (int i = 0; i < 4; ++i)
        b2.measuredNodePoints.push_back({0.229 + 0.002 * i, 0.01 + 0.018 * i});
    nl.modes = {t1, b2};
    return nodeLinePlot(nl);
}

PlotSpec sampleAirfoilLoop() {
    using units::degToRad;
    CorrelationData loop;
    MeasuredSet ml{"Measured (frame 1)", {}, SymbolShape::Circle};
    std::vector<XY> onera;
    for (int i = 0; i < 36; ++i) {
        const double ph = 2 * units::kPi * i / 36.0;
        const double a = degToRad(12.0 + 8.0 * std::sin(ph));
        ml.points.push_back({a, 1.2 * std::sin(2 * a) + 0.15 * std::cos(ph), true, false});
    }
    for (int i = 0; i <= 72; ++i) {
        const double ph = 2 * units::kPi * i / 72.0;
        const double a = degToRad(12.0 + 8.0 * std::sin(ph));
        onera.push_back({a, 1.2 * std::sin(2 * a) + 0.12 * std::cos(ph)});
    }
    loop.measured.push_back(ml);
    loop.predicted.push_back({"ONERA", onera, LineStyle::Solid});
    return airfoilLoopPlot("C_L", loop);
}

PlotSpec sampleSteadyTipDeflection() {
    using units::degToRad;
    std::vector<VelocityLine> lines;
    for (double u : {10.0, 15.0, 20.0}) {
        VelocityLine l;
        l.velocity = u;
        for (int i = 0; i <= 6; ++i) {
            const double a = degToRad(2.0 * i);
            l.measured.push_back({a, 0.0004 * u * u * a * 1.05, u > 18 && i > 3, false});
        }
        for (int i = 0; i <= 24; ++i) {
            const double a = degToRad(0.5 * i);
            l.predicted.push_back({a, 0.0004 * u * u * a});
        }
        lines.push_back(l);
    }
    return steadyTipPlot(TipQuantity::Deflection, lines);
}

// U-g and U-f of the same two branches.
void addSampleUgUf(std::vector<std::pair<QString, PlotSpec>>& out) {
    CorrelationData vg, vf;
    std::vector<XY> gB, gT, fB, fT;
    for (int i = 0; i <= 40; ++i) {
        const double u = 1.0 * i;
        gB.push_back({u, -0.002 * u});
        gT.push_back({u, -0.03 + 0.0012 * u});
        fB.push_back({u, 8.5 + 0.01 * u});
        fT.push_back({u, 48.0 - 0.25 * u});
    }
    vg.predicted = {{"Bending branch", gB, LineStyle::Solid},
                    {"Torsion branch", gT, LineStyle::Dashed}};
    vf.predicted = {{"Bending branch", fB, LineStyle::Solid},
                    {"Torsion branch", fT, LineStyle::Dashed}};
    out.emplace_back("fig19_vg", vgPlot(vg));
    out.emplace_back("fig19_vf", vfPlot(vf));
}

// The flutter boundary and its frequency.
void addSampleFlutterBoundary(std::vector<std::pair<QString, PlotSpec>>& out) {
    using units::degToRad;
    CorrelationData fb, ff;
    MeasuredSet onset{"Flutter onset", {}, SymbolShape::Square};
    MeasuredSet none{"No flutter", {}, SymbolShape::Square};
    std::vector<XY> bl, bn, fl;
    for (int i = 0; i <= 7; ++i) {
        const double a = degToRad(2.0 * i);
        onset.points.push_back({a, 27.0 - 0.9 * i, true, i == 7});
        none.points.push_back({a, 20.0 - 0.9 * i, false, false});
    }
    for (int i = 0; i <= 28; ++i) {
        const double a = degToRad(0.5 * i);
        bl.push_back({a, 26.0});
        bn.push_back({a, 26.0 - 0.22 * i});
        fl.push_back({a, 30.0 + 0.4 * i});
    }
    fb.measured = {onset, none};
    fb.predicted = {{"Linear", bl, LineStyle::Dashed}, {"Nonlinear", bn, LineStyle::Solid}};
    out.emplace_back("fig20_flutter_boundary", flutterBoundaryPlot(fb));
    MeasuredSet fm{"Measured", {}, SymbolShape::Circle};
    for (int i = 0; i <= 7; ++i)
        fm.points.push_back({degToRad(2.0 * i), 31.0 + 0.7 * i, true, false});
    ff.measured = {fm};
    ff.predicted = {{"Nonlinear", fl, LineStyle::Solid}};
    out.emplace_back("fig20_flutter_frequency", flutterFrequencyPlot(ff));
}

// The four LCO quantities against velocity.
void addSampleLco(std::vector<std::pair<QString, PlotSpec>>& out) {
    const std::pair<LcoQuantity, const char*> lco[] = {
        {LcoQuantity::MeanTipDeflection, "fig21_lco_mean_deflection"},
        {LcoQuantity::TotalTipAngle, "fig21_lco_total_tip_angle"},
        {LcoQuantity::DeflectionAmplitude, "fig21_lco_deflection_amplitude"},
        {LcoQuantity::TwistAmplitude, "fig21_lco_twist_amplitude"}};
    for (const auto& [q, name] : lco) {
        CorrelationData d;
        MeasuredSet m{"Measured, root angle 6 deg", {}, SymbolShape::Circle};
        std::vector<XY> steady, lcoBranch;
        for (int i = 0; i <= 10; ++i) {
            const double u = 12.0 + 1.5 * i;
            const double v = (u < 22.0 ? 0.0005 * u : 0.011 + 0.002 * (u - 22.0)) * 0.01 *
                             (1 + 0.05 * std::sin(i));
            m.points.push_back({u, v, u >= 22.0, false});
        }
        for (int i = 0; i <= 30; ++i) {
            const double u = 12.0 + 0.5 * i;
            steady.push_back({u, 0.0005 * u * 0.01});
            if (u >= 22.0) lcoBranch.push_back({u, (0.011 + 0.002 * (u - 22.0)) * 0.01});
        }
        d.measured = {m};
        d.predicted = {{"Steady analysis", steady, LineStyle::Dashed},
                       {"Nonlinear flutter analysis", lcoBranch, LineStyle::Solid}};
        out.emplace_back(name, lcoPlot(q, d));
    }
}

}  // namespace

// A bending calibration with a flagged point over an earlier version, its residuals; a run's
// record (bending and torsion sines with noise-free drift-free samples) with the reduction's
// marks; two series' flutter boundaries overlaid.
void addSampleViews(std::vector<std::pair<QString, PlotSpec>>& out) {
    CalibrationPlotData cal;
    cal.outputUnit = "mV/V";
    cal.version.id = 5;
    cal.version.date = "2024-05-02";
    for (int i = 0; i < 15; ++i) {
        const double w = 0.0012 * i;  // m
        const double out0 = 0.05 + 30.0 * w + (i % 3 - 1) * 0.004 + (i == 9 ? 0.06 : 0.0);
        cal.version.points.push_back({out0, w});
    }
    CalibrationVersion old;
    old.id = 2;
    old.date = "2024-03-11";
    old.slope = 1.0 / 31.5;
    old.intercept = -0.04 / 31.5;
    cal.previous.push_back(old);
    out.emplace_back("calibration_version", calibrationPlot(cal));
    out.emplace_back("calibration_residuals", calibrationResidualPlot(cal));

    TimeHistoryPlotData th;
    th.title = "Run 6 (sample)";
    th.history.sampleRateHz = 250;
    th.history.channels = {{"bending", "mV/V", {}}, {"torsion", "mV/V", {}}};
    for (int i = 0; i < 250; ++i) {
        const double t = i / 250.0, w = units::hzToRadPerS(9.5);
        th.history.channels[0].samples.push_back(0.8 + 0.15 * std::sin(w * t + 0.4));
        th.history.channels[1].samples.push_back(-0.2 + 0.06 * std::sin(w * t + 1.6));
    }
    th.reduction = reduceForDisplay(th.history);
    const auto histories = timeHistoryPlots(th);
    out.emplace_back("time_history_bending", histories.at(0));
    out.emplace_back("time_history_torsion", histories.at(1));

    PlotSpec boundary;
    for (const auto& [stem, spec] : out)
        if (stem == "fig20_flutter_boundary") boundary = spec;
    PlotSpec other = boundary;  // a stiffer laminate: everything 12 % faster
    for (auto& e : other.experiments)
        for (auto& p : e.points) p.y *= 1.12;
    for (auto& pr : other.predictions)
        for (auto& part : pr.parts)
            for (auto& p : part) p.y *= 1.12;
    out.emplace_back("overlay_flutter_boundaries",
                     overlayPlot({{"P-0290", boundary}, {"P+1520", other}},
                                 "Flutter boundaries: P-0290 and P+1520 (sample)"));
}

std::vector<std::pair<QString, PlotSpec>> samplePlotKinds() {
    std::vector<std::pair<QString, PlotSpec>> out;
    out.emplace_back("fig14_load_deflection", sampleLoadDeflection());
    out.emplace_back("fig15_moment_twist", sampleMomentTwist());
    out.emplace_back("fig16_node_lines", sampleNodeLines());
    out.emplace_back("fig17_airfoil_loop", sampleAirfoilLoop());
    out.emplace_back("fig18_steady_tip_deflection", sampleSteadyTipDeflection());
    addSampleUgUf(out);
    addSampleFlutterBoundary(out);
    addSampleLco(out);
    addSampleViews(out);
    return out;
}

}  // namespace flutter::ui::test
