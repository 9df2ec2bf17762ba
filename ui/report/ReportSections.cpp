#include "ui/report/ReportSections.h"

#include "core/common/Units.h"
#include "core/structure/ModeShape.h"
#include "ui/plots/CalibrationPlots.h"
#include "ui/plots/PlotKinds.h"
#include "ui/report/Comparison.h"

#include <algorithm>
#include <cmath>

namespace flutter::ui::reportsections {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }
QString deg(double rad, int decimals = 2) {
    return formatNumber(units::radToDeg(rad), decimals) + "°";
}
// A missing value stays missing; a value is converted to the lab unit (core/common/Units.h).
std::optional<double> inDegrees(const std::optional<double>& rad) {
    return rad ? std::optional<double>(units::radToDeg(*rad)) : std::nullopt;
}
std::optional<double> inMillimetres(const std::optional<double>& m) {
    return m ? std::optional<double>(units::mToMm(*m)) : std::nullopt;
}

}  // namespace

QString missingText(const std::string& reason) {
    return reason.empty() ? kNotConverged : "n/a — " + q(reason);
}

void addStaticSection(ReportDocument& doc, const std::vector<correlation::StaticCorrelation>& tests,
                      const QStringList& badges) {
    auto& s = doc.addSection("Static stiffness");
    if (tests.empty()) s.paragraph("No static test of this specimen is in the database.");
    s.paragraph(
        "Measured: reciprocal least-squares slopes of tip deflection against tip load and of tip "
        "twist against tip moment (M = F c (1/2 − a), a the load's chord fraction from the leading "
        "edge). Predicted: the linear Rayleigh–Ritz solution for the same tip load; for a "
        "specimen with a fitted K22^C also the stiffening model's secant over the measured "
        "twists (rows 'with K22^C', in the modes of the fit).");
    ReportTable bend{"Bending stiffness (tip load / tip deflection)",
                     comparisonHeaders("Static test", "N/m"),
                     {}};
    ReportTable tors{"Torsional stiffness (tip moment / tip twist)",
                     comparisonHeaders("Static test", "N·m/rad"),
                     {}};
    CorrelationData ld, mt;
    ld.badges = mt.badges = badges;
    for (const auto& t : tests) {
        const QString label = q(t.testLabel);
        bend.rows.push_back(comparisonRow(label, t.bending.predicted, t.bending.measured, 1,
                                          missingText(t.bending.missingReason)));
        tors.rows.push_back(comparisonRow(label, t.torsion.predicted, t.torsion.measured, 3,
                                          missingText(t.torsion.missingReason)));
        if (t.withCubic && t.torsion.measured)  // the same test against the stiffening model
            tors.rows.push_back(comparisonRow(label + " (with K22^C)", t.withCubic->predicted,
                                              t.torsion.measured, 3,
                                              missingText(t.withCubic->missingReason)));
        MeasuredSet a{label, {}}, b{label, {}};
        for (const auto& [f, d] : t.loadDeflection) a.points.push_back({f, d});
        for (const auto& [m, th] : t.momentTwist) b.points.push_back({m, th});
        ld.measured.push_back(a);
        mt.measured.push_back(b);
        PredictedCurve pa{label + " (predicted)", {}}, pb{label + " (predicted)", {}};
        for (const auto& [f, d] : t.predictedLoadDeflection) pa.points.push_back({f, d});
        for (const auto& [m, th] : t.predictedMomentTwist) pb.points.push_back({m, th});
        if (!pa.points.empty()) ld.predicted.push_back(pa);
        if (!pb.points.empty()) mt.predicted.push_back(pb);
        if (t.withCubic && !t.withCubic->momentTwist.empty() && !t.momentTwist.empty()) {
            PredictedCurve pc{label + " (predicted with K22^C)", {}, LineStyle::Dashed};
            for (const auto& [m, th] : t.withCubic->momentTwist) pc.points.push_back({m, th});
            mt.predicted.push_back(pc);
        }
    }
    s.table(bend).table(tors);
    s.plot(loadDeflectionPlot(ld),
           "Tip deflection against tip load: measured (symbols), predicted (lines).");
    s.plot(momentTwistPlot(mt),
           "Tip twist against tip moment: measured (symbols), predicted (lines).");
}

void addVibrationSection(ReportDocument& doc, const structure::StructuralModel& model,
                         const std::vector<VibrationTestRows>& tests, const QStringList& badges) {
    auto& s = doc.addSection("Natural frequencies");
    if (tests.empty()) s.paragraph("No vibration test of this specimen is in the database.");
    const auto predicted = correlation::predictedModes(model);
    for (const auto& t : tests) {
        QStringList headers = comparisonHeaders("Mode", "Hz");
        headers << "Predicted mode"
                << "MAC";
        ReportTable table{"Natural frequencies: " + t.title, headers, {}};
        NodeLineData nl;
        nl.title = "Node lines: " + t.title;
        nl.lengthM = model.length;
        nl.chordM = model.chord;
        nl.badges = badges;
        for (size_t i = 0; i < t.modes.size(); ++i) {
            const auto& m = t.modes[i];
            QStringList row = comparisonRow(q(m.label), m.predictedHz, m.measuredHz, 2,
                                            missingText(m.missingReason));
            row << (m.predictedMode.empty() ? QString("—") : q(m.predictedMode))
                << (m.mac ? formatNumber(*m.mac, 3) : missingText(m.missingReason));
            table.rows.push_back(row);
            ModeNodeLines mode;
            mode.name = q(m.label);
            mode.measuredHz = m.measuredHz;
            mode.predictedHz = m.predictedHz;
            if (i < t.measured.size())
                for (const auto& p : t.measured[i].nodeLine)
                    mode.measuredNodePoints.push_back({p.spanwise, p.chordwise});
            for (const auto& pm : predicted) {
                if (pm.name != m.predictedMode) continue;
                for (const auto& line :
                     structure::nodeLines(structure::sampleModeShape(model, pm.shape))) {
                    std::vector<XY> xy;
                    for (const auto& v : line) xy.push_back({v.x(), model.chord / 2 - v.y()});
                    mode.predictedLines.push_back(xy);
                }
            }
            nl.modes.push_back(mode);
        }
        s.table(table);
        s.plot(nodeLinePlot(nl), "Node lines: measured points (symbols), predicted (lines).");
    }
}

namespace {

// The tables of the divergence and flutter section. Measured divergence (runs'
// divergenceObserved): the lowest velocity of a run that diverged; the row names that run and
// the bracket from the highest velocity below it without divergence.
void addFlutterTables(ReportSection& s, const QString& series,
                      const correlation::AeroelasticCorrelation& c) {
    ReportTable div{"Divergence speed: " + series, comparisonHeaders("Analysis", "m/s"), {}};
    const auto& md = c.measuredDivergence;
    QString divLabel = "U-g divergence";
    if (md.velocity)
        divLabel +=
            QString(" (run %1 diverged; measured bracket %2)")
                .arg(md.run)
                .arg(md.lastSteadyVelocity > 0 ? formatNumber(md.lastSteadyVelocity, 2) + "–" +
                                                     formatNumber(*md.velocity, 2) + " m/s"
                                               : "below " + formatNumber(*md.velocity, 2) + " m/s");
    div.rows.push_back(comparisonRow(divLabel, c.predictedDivergence, md.velocity, 2,
                                     "n/a — no divergence predicted"));
    ReportTable ug{
        "Linear flutter (U-g, zero root angle): " + series, comparisonHeaders("Quantity", ""), {}};
    std::optional<double> u0, f0;
    for (const auto& r : c.flutter)
        if (std::abs(r.rootAngle) < 1e-9) u0 = r.measuredVelocity, f0 = r.measuredFrequency;
    ug.rows.push_back(comparisonRow("Flutter speed [m/s]", c.ugFlutterVelocity, u0, 2));
    ug.rows.push_back(comparisonRow("Flutter frequency [Hz]", c.ugFlutterFrequency, f0, 2));
    ReportTable fu{
        "Flutter speed per root angle: " + series, comparisonHeaders("Root angle", "m/s"), {}};
    ReportTable ff{
        "Flutter frequency per root angle: " + series, comparisonHeaders("Root angle", "Hz"), {}};
    fu.emptyText = ff.emptyText = "No data: the series has no complete runs.";
    for (const auto& r : c.flutter) {
        const QString label =
            deg(r.rootAngle) +
            (r.predictedKind.empty() ? QString() : " (" + q(r.predictedKind) + ")");
        const QString miss = missingText(r.missingReason);
        QStringList a = comparisonRow(label, r.predictedVelocity, r.measuredVelocity, 2, miss);
        QStringList b = comparisonRow(label, r.predictedFrequency, r.measuredFrequency, 2, miss);
        if (!r.measuredVelocity) {
            a[2] = b[2] = "n/a — no flutter observed up to " +
                          formatNumber(r.highestSteadyVelocity, 2) + " m/s";
        }
        fu.rows.push_back(a);
        ff.rows.push_back(b);
    }
    s.table(div).table(ug).table(fu).table(ff);
}

// The plots of the divergence and flutter section: U-g and U-f branches (zero root angle),
// the flutter boundary and its frequency against the measured onsets.
void addFlutterPlots(ReportSection& s, const correlation::AeroelasticCorrelation& c,
                     const QStringList& badges) {
    CorrelationData vg, vf, fb, fq;
    vg.badges = vf.badges = fb.badges = fq.badges = badges;
    for (const auto& br : c.ug.branches) {
        PredictedCurve g{q(br.startMode) + " branch", {}}, f{q(br.startMode) + " branch", {}};
        for (const auto& p : br.points) {
            if (!std::isfinite(p.velocity)) continue;
            g.points.push_back({p.velocity, p.damping});
            f.points.push_back({p.velocity, p.frequencyHz});
        }
        vg.predicted.push_back(g);
        vf.predicted.push_back(f);
    }
    fb.predicted = boundaryCurves(c.boundary, false);
    fq.predicted = boundaryCurves(c.boundary, true);
    MeasuredSet onset{"measured onset", {}}, freq{"measured onset", {}};
    for (const auto& r : c.flutter) {
        if (!r.measuredVelocity) continue;
        onset.points.push_back({r.rootAngle, *r.measuredVelocity, true, r.measuredSimulated});
        if (r.measuredFrequency)
            freq.points.push_back({r.rootAngle, *r.measuredFrequency, true, r.measuredSimulated});
        if (std::abs(r.rootAngle) < 1e-9 && r.measuredFrequency) {
            MeasuredSet m{"measured onset",
                          {{*r.measuredVelocity, *r.measuredFrequency, true, r.measuredSimulated}}};
            vf.measured.push_back(m);
        }
    }
    fb.measured.push_back(onset);
    fq.measured.push_back(freq);
    s.plot(vgPlot(vg), "U-g: damping of each branch against velocity (zero root angle).");
    s.plot(vfPlot(vf), "U-f: frequency of each branch against velocity (zero root angle).");
    s.plot(flutterBoundaryPlot(fb),
           "Flutter boundary: measured onset (filled); the model's first instability (solid) "
           "and every branch of flutter started at each root angle (dashed, named by kind).");
    s.plot(flutterFrequencyPlot(fq),
           "Flutter frequency: measured onset (filled); first instability (solid), other "
           "branches (dashed).");
}

// Limit-cycle amplitudes of the runs against the harmonic-balance cycles of each root angle.
void addLcoSection(ReportDocument& doc, const QString& series,
                   const correlation::AeroelasticCorrelation& c, const QStringList& badges) {
    auto& l = doc.addSection("Limit-cycle amplitudes: " + series);
    ReportTable lt{"LCO tip-twist amplitude: " + series, comparisonHeaders("Run", "deg"), {}};
    ReportTable ld{"LCO tip-deflection amplitude: " + series, comparisonHeaders("Run", "mm"), {}};
    ReportTable lf{"LCO frequency: " + series, comparisonHeaders("Run", "Hz"), {}};
    lt.emptyText = ld.emptyText = lf.emptyText =
        "No data: no run of the series has a measured limit cycle.";
    CorrelationData tw;
    tw.badges = badges;
    MeasuredSet meas{"measured", {}};
    for (const auto& r : c.lco) {
        const QString label = QString("run %1 (θ_R %2, U %3 m/s)")
                                  .arg(r.run)
                                  .arg(deg(r.rootAngle), formatNumber(r.velocity, 2));
        const QString miss = missingText(r.missingReason);
        lt.rows.push_back(comparisonRow(label, inDegrees(r.predictedTwistAmplitude),
                                        inDegrees(r.measuredTwistAmplitude), 2, miss));
        ld.rows.push_back(comparisonRow(label, inMillimetres(r.predictedDeflectionAmplitude),
                                        inMillimetres(r.measuredDeflectionAmplitude), 2, miss));
        lf.rows.push_back(comparisonRow(label, r.predictedFrequency, r.measuredFrequency, 2, miss));
        meas.points.push_back({r.velocity, *r.measuredTwistAmplitude, true, r.simulated});
    }
    l.table(lt).table(ld).table(lf);
    tw.measured.push_back(meas);
    for (const auto& curve : c.lcoCurves) {
        PredictedCurve p{"harmonic balance, θ_R " + deg(curve.rootAngle), {}};
        for (const auto& pt : curve.points)
            p.points.push_back({pt.state.velocity, pt.tipTwist.amplitude()});
        tw.predicted.push_back(p);
    }
    if (!c.lco.empty())
        l.plot(lcoPlot(LcoQuantity::TwistAmplitude, tw),
               "Tip-twist amplitude of the limit cycles against velocity.");
}

}  // namespace

void addAeroelasticSections(ReportDocument& doc, const QString& series,
                            const correlation::AeroelasticCorrelation& c,
                            const QStringList& badges) {
    auto& s = doc.addSection("Divergence and flutter: " + series);
    addFlutterTables(s, series, c);
    addFlutterPlots(s, c, badges);
    addLcoSection(doc, series, c, badges);
}

void addRunsSection(ReportDocument& doc, const QString& series,
                    const std::vector<lab::WindTunnelRun>& runs) {
    auto& s = doc.addSection("Runs: " + series);
    if (runs.empty())
        s.paragraph("Series " + series +
                    " has no runs: there is no wind-tunnel data to correlate.");
    ReportTable t{"Runs: " + series,
                  {"Run", "Status", "U [m/s]", "Root angle [deg]", "Flutter", "Frequency [Hz]",
                   "Tip-twist amplitude [deg]", "Tip-deflection amplitude [mm]", "Data"},
                  {}};
    t.emptyText = "This series has no runs.";
    auto opt = [](const std::optional<double>& v) {
        return v ? formatNumber(*v, 2) : QString("—");
    };
    for (const auto& r : runs)
        t.rows.push_back(
            {QString::number(r.sequence), q(lab::toString(r.status)), formatNumber(r.velocity, 2),
             formatNumber(units::radToDeg(r.rootAngle), 2), r.flutterObserved ? "yes" : "no",
             opt(r.frequency), opt(inDegrees(r.tipTwistAmplitude)),
             opt(inMillimetres(r.tipDeflectionAmplitude)), r.simulated ? "simulated" : "measured"});
    s.table(t);
}

namespace {

// The newest given version of each specimen channel, plotted over its earlier versions.
void addCalibrationPlots(ReportSection& s, const std::vector<lab::Calibration>& cals,
                         const std::vector<lab::Calibration>& history,
                         const std::map<std::int64_t, QString>& outputUnits) {
    std::vector<const lab::Calibration*> newest;
    for (const auto& c : cals) {
        auto same = std::find_if(newest.begin(), newest.end(), [&](const lab::Calibration* n) {
            return n->specimenCode == c.specimenCode && n->channel == c.channel;
        });
        if (same == newest.end())
            newest.push_back(&c);
        else if (c.id > (*same)->id)
            *same = &c;
    }
    for (const lab::Calibration* c : newest) {
        std::vector<lab::Calibration> all = history;
        all.insert(all.end(), cals.begin(), cals.end());  // earlier ones given, if not in history
        std::sort(all.begin(), all.end(), [](auto& a, auto& b) { return a.id < b.id; });
        all.erase(
            std::unique(all.begin(), all.end(), [](auto& a, auto& b) { return a.id == b.id; }),
            all.end());
        const auto it = outputUnits.find(c->id);
        const auto data =
            calibrationPlotData(*c, all, it == outputUnits.end() ? "output unit" : it->second);
        s.plot(calibrationPlot(data),
               QString("Calibration of the %1 bridge, version %2: the points it was fitted to, "
                       "the fitted line with its 95 % confidence band (dashed), earlier versions "
                       "dotted, flagged outliers as filled diamonds.")
                   .arg(q(lab::toString(c->channel)))
                   .arg(c->id));
        s.paragraph(calibrationStatistics(data).join("; ") + ".");
    }
}

}  // namespace

void addCalibrationSection(ReportDocument& doc, const std::vector<lab::Calibration>& cals,
                           const std::vector<lab::WindTunnelRun>& runs,
                           const std::vector<lab::Calibration>& history,
                           const std::map<std::int64_t, QString>& outputUnits) {
    auto& s = doc.addSection("Calibration versions");
    ReportTable t{"Calibration versions used",
                  {"Version", "Channel", "Slope", "Intercept", "R²", "Points", "Date", "Status",
                   "Runs using it"},
                  {}};
    t.emptyText = "No calibration version is recorded.";
    for (const auto& c : cals) {
        int used = 0;
        for (const auto& r : runs)
            used += (r.bendingCalibrationId == c.id || r.torsionCalibrationId == c.id);
        const QString unit =
            c.channel == lab::GaugeChannel::Bending ? " m per output unit" : " rad per output unit";
        t.rows.push_back(
            {QString::number(c.id), q(lab::toString(c.channel)),
             QString::number(c.slope, 'g', 6) + unit, QString::number(c.intercept, 'g', 6),
             formatNumber(c.rSquared, 5), QString::number(c.n), q(c.date),
             c.supersededBy ? QString("superseded by %1").arg(c.supersededBy) : "current",
             QString::number(used)});
    }
    s.table(t);
    addCalibrationPlots(s, cals, history, outputUnits);
}

}  // namespace flutter::ui::reportsections

namespace flutter::ui::reportsections {

namespace {

// "22.10 ± 0.05" of an identified value and its interval's half-width.
QString withHalfWidth(double v, double half, int decimals) {
    return formatNumber(v, decimals) + " ± " + formatNumber(half, decimals);
}

// F and its standard error in (rad/s)⁴, four significant digits.
QString marginText(const TrendRun& r) {
    if (!r.margin) return "n/a — needs both modes";
    return QString::number(*r.margin, 'e', 3) + " ± " +
           QString::number(r.marginSE.value_or(0), 'e', 1);
}

ReportTable modesTable(const MarginTrend& t) {
    const QString cov = formatNumber(100 * t.coverage, 0) + "%";
    ReportTable tab{"Identified modes: " + t.series,
                    {"Run", "U [m/s]", "q [Pa]", "Mode", "f [Hz] (± " + cov + ")",
                     "ζ (± " + cov + ")", "Model f [Hz]", "Model ζ", "F [(rad/s)⁴] (± SE)"},
                    {}};
    tab.emptyText = "No data: no run of the series was identified (see the runs left out).";
    for (const auto& r : t.runs)
        for (int k = 0; k < 2; ++k) {
            const auto& m = r.modes[k];
            const QString missing = "n/a — not found";  // why: under the table
            tab.rows.push_back(
                {QString::number(r.run.number), formatNumber(r.run.velocity, 2),
                 formatNumber(r.dynamicPressurePa, 1), kTrendModeLabel[k],
                 m.found ? withHalfWidth(m.frequencyHz, m.frequencyHalfWidth, 3) : missing,
                 m.found ? withHalfWidth(m.dampingRatio, m.dampingHalfWidth, 4) : missing,
                 formatNumber(r.modelFrequencyHz[k], 3), formatNumber(r.modelDampingRatio[k], 4),
                 marginText(r)});
        }
    return tab;
}

QString velocityCell(double v) { return std::isfinite(v) ? formatNumber(v, 2) : "open"; }

// The data's onsets, the model's first instability and the observed onset; differences from
// the model's first instability.
// withData: the rows of the onsets extrapolated from the identified modes (off where no run's
// record could be identified: only the model's first instability and the observed onset).
ReportTable onsetTable(const MarginTrend& t, bool withData = true) {
    ReportTable tab{
        "Flutter onset: " + t.series,
        {"Onset", "U [m/s]", "Lower [m/s]", "Upper [m/s]", "Difference from the model [%]", "Note"},
        {}};
    auto diff = [&](double v) {
        return t.modelOnsetVelocity && std::isfinite(v)
                   ? formatNumber(100 * (v - *t.modelOnsetVelocity) / *t.modelOnsetVelocity, 1)
                   : QString("—");
    };
    const std::optional<TrendOnset>* data[3] = {&t.fromMargin, &t.fromDamping[0],
                                                &t.fromDamping[1]};
    const char* names[3] = {"flutter margin F(q) → 0 (Zimmerman–Weissenburger)",
                            "damping of 1B, ζ(q) → 0", "damping of 1T, ζ(q) → 0"};
    for (int i = 0; i < 3 && withData; ++i) {
        const QString label = QString(names[i]) + (t.predicted == i ? " — predicted onset" : "");
        if (!*data[i]) {
            tab.rows.push_back({label, "—", "—", "—", "—",
                                i == 0 ? "n/a — both modes at fewer than three runs"
                                       : "n/a — the mode at fewer than three runs"});
            continue;
        }
        const TrendOnset& o = **data[i];
        if (!o.found) {
            tab.rows.push_back({label, "—", "—", "—", "—", "n/a — " + q(o.reason)});
            continue;
        }
        tab.rows.push_back({label, velocityCell(o.velocity), velocityCell(o.lowerVelocity),
                            velocityCell(o.upperVelocity), diff(o.velocity),
                            o.closed ? QString() : q(o.reason)});
    }
    if (t.modelOnsetVelocity)
        tab.rows.push_back({"model's first instability (" + q(t.modelOnsetKind) + ", " +
                                formatNumber(t.modelOnsetFrequencyHz.value_or(0), 2) + " Hz)",
                            formatNumber(*t.modelOnsetVelocity, 2), "—", "—", "—", ""});
    else
        tab.rows.push_back(
            {"model's first instability", "—", "—", "—", "—", "n/a — " + q(t.modelNote)});
    tab.rows.push_back({"observed onset (first run with flutter)",
                        t.observedOnset ? formatNumber(*t.observedOnset, 2) : QString("—"), "—",
                        "—", t.observedOnset ? diff(*t.observedOnset) : QString("—"),
                        t.observedOnset ? QString() : QString("no flutter observed")});
    return tab;
}

}  // namespace

namespace {
// What closes the section: the runs left out and where the model's roots stop.
void addMarginNotes(ReportSection& s, const MarginTrend& t) {
    if (!t.skipped.empty()) {
        QStringList left;
        for (const auto& x : t.skipped) left << q(x);
        s.paragraph("Runs left out: " + left.join("; ") + ".");
    }
    if (!t.model.note.empty()) s.paragraph("The model's roots: " + q(t.model.note) + ".");
}
}  // namespace

void addFlutterMarginSection(ReportDocument& doc, const MarginTrend& t, const QStringList& badges) {
    auto& s = doc.addSection("Flutter margin: " + t.series);
    if (const QString why = unusableRecordsText(t); !why.isEmpty()) {
        // Nothing identified anywhere: one sentence why, not a table of "not found".
        s.paragraph(why + ".");
        s.table(onsetTable(t, false));
        addMarginNotes(s, t);
        return;
    }
    const QString cov = formatNumber(100 * t.coverage, 0) + "%";
    s.paragraph(
        "Subcritical flutter prediction from the measured responses (root angle " +
        deg(t.rootAngle) +
        "). At each complete run below the observed onset with a stored "
        "time history, the bending-like (1B) and torsion-like (1T) modes are identified "
        "output-only by " +
        methodText(t) + "; intervals at " + cov +
        " (Student t on the "
        "jackknife's degrees of freedom). The model beside them: the roots of the system "
        "linearised about the steady branch, ζ = −Re s/|s| and f = |s|/2π (U-g's g equals −2ζ "
        "only near g = 0), of the model of this report's predictions for the series (its model "
        "options, the air density its runs record). The onset: Zimmerman–Weissenburger's "
        "flutter-margin parameter F(q) where both "
        "modes are found at three runs or more, else each mode's damping ζ(q), fitted by weighted "
        "least squares (quadratic in q = ½ρU², ρ = " +
        formatNumber(t.airDensity, 3) +
        " kg/m³) and extrapolated to zero; its interval is where the fit's " + cov +
        " confidence band contains zero.");
    s.table(modesTable(t));
    QStringList notFound;
    for (const auto& r : t.runs)
        for (int k = 0; k < 2; ++k)
            if (!r.modes[k].found)
                notFound << QString("run %1, %2: %3")
                                .arg(r.run.number)
                                .arg(kTrendModeLabel[k])
                                .arg(r.modes[k].note.empty() ? QString("no reason given")
                                                             : q(r.modes[k].note));
    if (!notFound.isEmpty()) s.paragraph("Modes not found: " + notFound.join("; ") + ".");
    s.table(onsetTable(t));
    s.plot(dampingTrendPlot(t, badges),
           "Damping trend: identified damping ratio with its " + cov +
               " interval (symbols, error bars), the model's linearised roots (lines), the "
               "predicted onset with its interval on the zero line, the model's first "
               "instability (dashed) and the observed onset (dotted).");
    s.plot(frequencyTrendPlot(t, badges),
           "Frequency trend: identified natural frequency with its " + cov +
               " interval on the model's frequency branches.");
    addMarginNotes(s, t);
}

}  // namespace flutter::ui::reportsections
