#include "ui/views/CorrelationPlots.h"

#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/lab/LabStaticTest.h"
#include "db/AirfoilRepository.h"
#include "db/MaterialRepository.h"
#include "db/SpecimenRepository.h"
#include "db/StaticTestRepository.h"
#include "db/VibrationRepository.h"
#include "ui/common/Provenance.h"
#include "ui/views/EntityPredictions.h"

#include <algorithm>

namespace flutter::ui {
namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

}  // namespace

StaticPlots staticTestPlots(db::Database& d, std::int64_t id, const Json* prediction,
                            const QString& state) {
    const auto all = db::StaticTestRepository(d.connection()).all();
    const auto it =
        std::find_if(all.begin(), all.end(), [&](const lab::StaticTest& t) { return t.id == id; });
    if (it == all.end())
        throw InputError("static test", std::to_string(id), "is not in the database");
    const auto spec = storedSpecimen(d, it->specimenCode);
    // Tip force and moment per unit load (core/lab/LabStaticTest.h). A plot with nothing to show
    // says why in one line instead of a stripe.
    const auto unit = calibration::tipLoadPerUnit(*it, spec.chord);
    const bool couple = unit.force == 0.0;
    const double arm = unit.moment;
    const bool noMoment = std::abs(arm) < 1e-9 * spec.chord;
    MeasuredSet defl{q(it->label), {}, SymbolShape::Circle},
        twist{q(it->label), {}, SymbolShape::Square};
    for (const auto& p : it->points) {
        const double F = p.load ? *p.load : p.weights.value_or(0.0) * units::kStandardGravity;
        if (p.deflection && !couple)
            defl.points.push_back({F, *p.deflection, false, it->simulated});
        if (p.twist && !noMoment) twist.points.push_back({F * arm, *p.twist, false, it->simulated});
    }
    CorrelationData cd, ct;
    cd.title = QString("Load–deflection %1 %2").arg(q(spec.code), q(it->label));
    ct.title = QString("Moment–twist %1 %2").arg(q(spec.code), q(it->label));
    cd.badges = ct.badges =
        provenanceBadges(spec, db::MaterialRepository(d.connection()).library());
    if (it->simulated) cd.badges << "simulated static test", ct.badges << "simulated static test";
    if (!defl.points.empty()) cd.measured.push_back(defl);
    if (!twist.points.empty()) ct.measured.push_back(twist);
    if (!spec.cubicTorsionStiffness) {
        cd.badges << "cubic stiffening: no K22^C fitted for this specimen";
        ct.badges << "cubic stiffening: no K22^C fitted for this specimen";
    }
    if (prediction) {
        cd.predicted = curvesFromJson(prediction->get("load_deflection"));
        ct.predicted = curvesFromJson(prediction->get("moment_twist"));
    } else {
        cd.badges << QString("prediction: %1").arg(state);
        ct.badges << QString("prediction: %1").arg(state);
    }
    StaticPlots out{loadDeflectionPlot(cd), momentTwistPlot(ct)};
    const auto nothing = [](PlotSpec& s, const QString& why) {
        s.experiments.clear();
        s.predictions.clear();
        s.emptyText = why;
    };
    if (couple)
        nothing(out.loadDeflection, "Nothing to plot: a couple test puts no force on the tip "
                                    "(its moment–twist tab has the data).");
    if (noMoment)
        nothing(out.momentTwist, "Nothing to plot: the load acts at mid-chord, so there is no "
                                 "tip moment (the load–deflection tab has the data).");
    return out;
}

VibrationPlots vibrationTestPlots(db::Database& d, std::int64_t id, const Json* prediction,
                                  const QString& state) {
    for (const auto& spec : db::SpecimenRepository(d.connection()).all())
        for (const auto& v : db::VibrationRepository(d.connection()).forSpecimen(spec.code)) {
            if (v.id != id) continue;
            NodeLineData nd;
            nd.title = QString("Node lines %1").arg(q(spec.code));
            nd.lengthM = spec.freeLength;
            nd.chordM = spec.chord;
            nd.badges = provenanceBadges(spec, db::MaterialRepository(d.connection()).library());
            if (v.simulated) nd.badges << "simulated vibration test";
            if (!prediction) nd.badges << QString("prediction: %1").arg(state);
            const Json::Array none;
            const auto& predicted = prediction && prediction->get("modes").isArray()
                                        ? prediction->at("modes").asArray()
                                        : none;
            VibrationPlots out;
            const int n = std::max<int>(static_cast<int>(v.modes.size()),
                                        std::min<int>(3, int(predicted.size())));
            for (int k = 0; k < n; ++k) {
                ModeNodeLines m;
                m.name =
                    k < int(v.modes.size()) ? q(v.modes[k].label) : QString("mode %1").arg(k + 1);
                if (k < int(v.modes.size())) {
                    m.measuredHz = v.modes[k].frequency;
                    for (const auto& p : v.modes[k].nodeLine)
                        m.measuredNodePoints.push_back(
                            {p.spanwise, p.chordwise, false, v.simulated});
                }
                if (k < int(predicted.size())) {
                    m.predictedHz = predicted[k].at("hz").asNumber();
                    for (const auto& line : predicted[k].get("lines").isArray()
                                                ? predicted[k].at("lines").asArray()
                                                : none) {
                        std::vector<XY> pts;
                        for (const auto& p : line.asArray())
                            pts.push_back(
                                {p.asArray().at(0).asNumber(), p.asArray().at(1).asNumber()});
                        m.predictedLines.push_back(pts);
                    }
                }
                out.frequencyRows.push_back(
                    {m.name, m.measuredHz ? QString::number(*m.measuredHz, 'f', 2) : "—",
                     m.predictedHz ? QString::number(*m.predictedHz, 'f', 2)
                                   : (prediction ? QString("—") : state)});
                nd.modes.push_back(m);
            }
            out.nodeLines = nodeLinePlot(nd);
            return out;
        }
    throw InputError("vibration test", std::to_string(id), "is not in the database");
}

PlotSpec airfoilFramePlot(db::Database& d, const std::string& name, const Json* prediction,
                          const QString& state) {
    const auto f = db::AirfoilRepository(d.connection()).frame(name);
    if (!f) throw InputError("airfoil frame", name, "is not in the database");
    CorrelationData cd;
    cd.title = QString("Frame %1: C_L loop").arg(q(name));
    MeasuredSet m{QString("measured %1").arg(q(name)), {}, SymbolShape::Circle};
    for (const auto& p : f->cl)
        m.points.push_back({units::degToRad(p.alphaDeg), p.value, !f->quasiStatic(), false});
    cd.measured.push_back(m);
    if (prediction)
        cd.predicted = curvesFromJson(prediction->get("loop"));
    else
        cd.badges << QString("prediction: %1").arg(state);
    return airfoilLoopPlot("C_L", cd);
}

}  // namespace flutter::ui
