#include "ui/views/CorrelationPlots.h"

#include "core/common/Error.h"
#include "core/common/Units.h"
#include "db/MaterialRepository.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenJson.h"
#include "db/SpecimenRepository.h"
#include "ui/common/Provenance.h"
#include "ui/plots/PlotOverlay.h"
#include "ui/views/EntityPredictions.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace flutter::ui {
namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

std::vector<lab::WindTunnelRun> liveRuns(db::Database& d, std::int64_t seriesId) {
    return db::RunRepository(d.connection())
        .forSeries(seriesId);  // an undone run is removed (db/ remove)
}

double velocityBin(double u) { return std::round(u * 2.0) / 2.0; }

}  // namespace

SeriesAnalysisInputs seriesAnalysisInputs(db::Database& d, std::int64_t seriesId) {
    auto& c = d.connection();
    const auto series = db::SeriesRepository(c).find(seriesId);
    if (!series || series->specimenCode.empty())
        throw InputError("test series", std::to_string(seriesId), "has no specimen");
    SeriesAnalysisInputs in;
    in.specimen = storedSpecimen(d, series->specimenCode);
    in.materials = db::MaterialRepository(c).library();
    in.options = loadPredictionOptions(c, seriesId);
    in.specimenJson = specimenModelJson(d, series->specimenCode);
    std::vector<double> vs;
    double maxAngle = units::degToRad(10.0);
    const bool lco = series->kind == lab::SeriesKind::ConstantRootAngle &&
                     in.options.nonlinearAerodynamics && in.options.flutterBoundary;
    for (const auto& r : liveRuns(d, seriesId)) {
        const double b = velocityBin(r.velocity);
        if (b > 0 && std::find(vs.begin(), vs.end(), b) == vs.end()) vs.push_back(b);
        maxAngle = std::max(maxAngle, std::abs(r.rootAngle));
        // LCO lines: the series' root angles, to 0.01° (as the report groups them)
        const double a = units::degToRad(std::round(units::radToDeg(r.rootAngle) * 100) / 100);
        if (lco && r.status != lab::RunStatus::Aborted &&
            std::find(in.lcoRootAngles.begin(), in.lcoRootAngles.end(), a) ==
                in.lcoRootAngles.end())
            in.lcoRootAngles.push_back(a);
    }
    std::sort(in.lcoRootAngles.begin(), in.lcoRootAngles.end());
    std::sort(vs.begin(), vs.end());
    if (vs.empty()) vs.push_back(15.0);
    in.velocities = vs;
    const int n = static_cast<int>(std::ceil(units::radToDeg(maxAngle)));
    for (int i = 0; i <= n; ++i) in.rootAngles.push_back(units::degToRad(i));
    return in;
}

namespace {

// A series' plots while they are filled: the measured runs first, then the prediction over
// them. Steady tip lines per velocity bin; the LCO arrays in LcoQuantity order.
struct SeriesCurves {
    std::map<double, VelocityLine> deflectionLines, twistLines;
    CorrelationData vg, vf, fb, lco[4];
    MeasuredSet flutterAtZero{"measured flutter onset", {}, SymbolShape::Diamond};
    MeasuredSet freq{"measured", {}, SymbolShape::Circle};
    MeasuredSet boundary{"runs", {}, SymbolShape::Circle};
    MeasuredSet lcoRuns[4];
};

// Every run but the aborted ones: its steady tip deflection and twist on its velocity line
// (0.5 m/s bins), flutter onsets (U-g), frequencies (U-f), the runs on the boundary plot, and
// the LCO quantities (the total tip angle is root angle + mean tip twist, thesis §5).
void addMeasuredRuns(SeriesCurves& d, const std::vector<lab::WindTunnelRun>& runs,
                     const QString& series) {
    for (const auto& r : runs) {
        if (r.status == lab::RunStatus::Aborted) continue;
        const PointRun run{r.id,        r.sequence, r.velocity, r.rootAngle, q(toString(r.status)),
                           r.simulated, series};
        const bool fl = r.flutterObserved, sim = r.simulated;
        const double bin = velocityBin(r.velocity);
        auto& dl = d.deflectionLines[bin];
        auto& tl = d.twistLines[bin];
        dl.velocity = tl.velocity = bin;
        if (r.tipDeflectionMean)
            dl.measured.push_back({r.rootAngle, *r.tipDeflectionMean, fl, sim, run});
        if (r.tipTwistMean) tl.measured.push_back({r.rootAngle, *r.tipTwistMean, fl, sim, run});
        if (r.flutterObserved) d.flutterAtZero.points.push_back({r.velocity, 0.0, true, sim, run});
        if (r.frequency) d.freq.points.push_back({r.velocity, *r.frequency, fl, sim, run});
        d.boundary.points.push_back({r.rootAngle, r.velocity, fl, sim, run});
        const std::optional<double> lcoValues[4] = {
            r.tipDeflectionMean,
            r.tipTwistMean ? std::optional<double>(r.rootAngle + *r.tipTwistMean) : std::nullopt,
            r.tipDeflectionAmplitude, r.tipTwistAmplitude};
        for (int k = 0; k < 4; ++k)
            if (lcoValues[k])
                d.lcoRuns[k].points.push_back({r.velocity, *lcoValues[k], fl, sim, run});
    }
}

// The steady lines, the U-g/U-f branches and the stability boundary of the prediction.
void addSteadyAndFlutterPrediction(SeriesCurves& d, const SeriesPrediction& pred) {
    for (const auto& s : pred.steady) {
        auto& dl = d.deflectionLines[s.velocity];
        auto& tl = d.twistLines[s.velocity];
        dl.velocity = tl.velocity = s.velocity;
        for (std::size_t i = 0; i < s.rootAngle.size(); ++i) {
            dl.predicted.push_back({s.rootAngle[i], s.tipDeflection[i]});
            tl.predicted.push_back({s.rootAngle[i], s.tipTwist[i]});
        }
    }
    for (const auto& b : pred.ug) {
        PredictedCurve g{q(b.name), {}, LineStyle::Solid}, f = g;
        for (std::size_t i = 0; i < b.velocity.size(); ++i) {
            g.points.push_back({b.velocity[i], b.damping[i]});
            f.points.push_back({b.velocity[i], b.frequencyHz[i]});
        }
        d.vg.predicted.push_back(g);
        d.vf.predicted.push_back(f);
    }
    if (!pred.boundary.empty()) {
        for (auto& c : boundaryCurves(pred.boundary, false)) d.fb.predicted.push_back(c);
    } else {
        d.fb.badges << "flutter boundary prediction not available (see model options)";
    }
    for (const auto& n : pred.notes) d.vg.badges << q(n);
}

// The harmonic-balance limit cycles of each root angle, dotted; a line that did not converge
// is absent and its note is a badge.
void addLcoPrediction(SeriesCurves& d, const SeriesPrediction& pred, lab::SeriesKind kind) {
    for (const auto& l : pred.lco) {
        const QString name = QString("harmonic balance, root angle %1°")
                                 .arg(units::radToDeg(l.rootAngle), 0, 'f', 1);
        const std::vector<double>* ys[4] = {&l.meanTipDeflection, &l.totalTipAngle,
                                            &l.deflectionAmplitude, &l.twistAmplitude};
        for (int k = 0; k < 4; ++k) {
            if (!l.note.empty()) d.lco[k].badges << q(l.note);
            if (l.velocity.empty()) continue;  // not converged: absent, the note says so
            PredictedCurve c{name, {}, LineStyle::Dotted};
            for (std::size_t i = 0; i < l.velocity.size(); ++i)
                c.points.push_back({l.velocity[i], (*ys[k])[i]});
            d.lco[k].predicted.push_back(c);
        }
    }
    if (pred.lco.empty())
        for (auto& l : d.lco)
            l.badges << (kind == lab::SeriesKind::ConstantRootAngle
                             ? "LCO prediction not computed (model options: nonlinear "
                               "aerodynamics and HB boundary)"
                             : "LCO prediction: computed for constant-root-angle series only");
}

std::vector<VelocityLine> nonEmptyLines(const std::map<double, VelocityLine>& m) {
    std::vector<VelocityLine> v;
    for (const auto& [k, l] : m)
        if (!l.measured.empty() || !l.predicted.empty()) v.push_back(l);
    return v;
}

// A plot whose runs all lie at one abscissa (the quantity the series holds constant: the
// velocity of a constant-velocity series on an LCO plot, the root angle of a constant-root-angle
// series on the boundary) and that has no prediction is a vertical stripe: one line says so.
void noteIfStripe(PlotSpec& spec) {
    if (!spec.predictions.empty()) return;
    std::optional<double> x;
    int n = 0;
    for (const auto& e : spec.experiments)
        for (const auto& p : e.points) {
            if (x && std::abs(p.x - *x) > 1e-9 * std::max(1.0, std::abs(*x))) return;
            x = p.x;
            ++n;
        }
    if (n < 2) return;
    spec.experiments.clear();
    spec.emptyText = QString("All %1 runs at %2 = %3 %4: nothing to plot against it (the series "
                             "holds it constant).")
                         .arg(n)
                         .arg(spec.x.title.toLower())
                         .arg(*x, 0, 'g', 4)
                         .arg(spec.x.unit);
}

SeriesPlots buildPlots(SeriesCurves& d, const QString& name, const QStringList& badges) {
    if (!d.flutterAtZero.points.empty()) d.vg.measured.push_back(d.flutterAtZero);
    if (!d.freq.points.empty()) d.vf.measured.push_back(d.freq);
    if (!d.boundary.points.empty()) d.fb.measured.push_back(d.boundary);
    for (int k = 0; k < 4; ++k)
        if (!d.lcoRuns[k].points.empty()) {
            d.lcoRuns[k].name = "measured";
            d.lco[k].measured.push_back(d.lcoRuns[k]);
        }
    SeriesPlots out;
    out.steadyDeflection = steadyTipPlot(TipQuantity::Deflection, nonEmptyLines(d.deflectionLines),
                                         name + ": steady tip deflection", badges);
    out.steadyTwist = steadyTipPlot(TipQuantity::Twist, nonEmptyLines(d.twistLines),
                                    name + ": steady tip twist", badges);
    d.vg.title = name + ": U-g";
    d.vf.title = name + ": U-f";
    d.fb.title = name + ": flutter boundary";
    const char* lcoTitles[4] = {": LCO mean tip deflection", ": LCO total tip angle",
                                ": LCO deflection amplitude", ": LCO twist amplitude"};
    for (int k = 0; k < 4; ++k) d.lco[k].title = name + lcoTitles[k];
    out.vg = vgPlot(d.vg);
    out.vf = vfPlot(d.vf);
    out.flutterBoundary = flutterBoundaryPlot(d.fb);
    const LcoQuantity kinds[4] = {LcoQuantity::MeanTipDeflection, LcoQuantity::TotalTipAngle,
                                  LcoQuantity::DeflectionAmplitude, LcoQuantity::TwistAmplitude};
    for (int k = 0; k < 4; ++k) out.lco[k] = lcoPlot(kinds[k], d.lco[k]);
    return out;
}

}  // namespace

SeriesPlots seriesPlots(db::Database& d, std::int64_t seriesId, const SeriesPrediction* pred,
                        const QString& state) {
    auto& c = d.connection();
    const auto series = db::SeriesRepository(c).find(seriesId);
    if (!series)
        throw InputError("test series", std::to_string(seriesId), "is not in the database");
    QStringList badges;
    if (!series->specimenCode.empty())
        badges = provenanceBadges(storedSpecimen(d, series->specimenCode),
                                  db::MaterialRepository(c).library());
    if (!pred) badges << QString("prediction: %1").arg(state);
    if (series->simulated) badges << "simulated series";
    // One rule with the tree and the report: a run is simulated when its own record says so (a
    // run typed or reduced by hand into a simulated series is measured).
    const auto runs = liveRuns(d, seriesId);

    SeriesCurves curves;
    curves.vg.badges = curves.vf.badges = curves.fb.badges = badges;
    for (auto& l : curves.lco) l.badges = badges;
    addMeasuredRuns(curves, runs, q(series->name));
    if (pred) {
        addSteadyAndFlutterPrediction(curves, *pred);
        addLcoPrediction(curves, *pred, series->kind);
    }
    SeriesPlots out = buildPlots(curves, q(series->name), badges);
    // Only once the prediction is in (or, for the LCO of a series that is not at a constant
    // root angle, never comes): a stripe while computing may still get its curves.
    if (pred)
        for (PlotSpec* p :
             {&out.steadyDeflection, &out.steadyTwist, &out.vg, &out.vf, &out.flutterBoundary})
            noteIfStripe(*p);
    for (auto& l : out.lco)
        if (pred || series->kind != lab::SeriesKind::ConstantRootAngle) noteIfStripe(l);
    return out;
}

SeriesPlots overlaySeriesPlots(const std::vector<std::pair<QString, SeriesPlots>>& series) {
    QStringList labels;
    for (const auto& entry : series) labels << entry.first;
    // "P-0290 root 2 deg: flutter boundary" -> "P-0290 root 2 deg, P+1520 root 2 deg: flutter
    // boundary": every series' name, the kind once.
    auto overlay = [&](auto member) {
        std::vector<OverlayPart> parts;
        for (const auto& [label, plots] : series) parts.push_back({label, member(plots)});
        if (parts.empty()) return overlayPlot(parts);
        const QString first = parts.front().spec.title, prefix = labels.front() + ": ";
        return overlayPlot(parts, first.startsWith(prefix)
                                      ? labels.join(", ") + ": " + first.mid(prefix.size())
                                      : first);
    };
    SeriesPlots out;
    out.steadyDeflection = overlay([](const SeriesPlots& p) { return p.steadyDeflection; });
    out.steadyTwist = overlay([](const SeriesPlots& p) { return p.steadyTwist; });
    out.vg = overlay([](const SeriesPlots& p) { return p.vg; });
    out.vf = overlay([](const SeriesPlots& p) { return p.vf; });
    out.flutterBoundary = overlay([](const SeriesPlots& p) { return p.flutterBoundary; });
    for (int k = 0; k < 4; ++k)
        out.lco[k] = overlay([k](const SeriesPlots& p) { return p.lco[k]; });
    return out;
}

}  // namespace flutter::ui
