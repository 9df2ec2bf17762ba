#include "ui/views/DampingTrend.h"

#include "core/aeroelastic/AeroelasticModel.h"
#include "core/aeroelastic/LinearisedModes.h"
#include "core/common/Error.h"
#include "db/Database.h"
#include "db/MaterialRepository.h"
#include "db/RunRepository.h"
#include "db/SeriesMargin.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenRepository.h"
#include "db/TimeHistoryRepository.h"
#include "ui/analysis/ModelOptions.h"

#include <algorithm>
#include <map>

namespace flutter::ui {

QString dampingTrendUnavailable(db::Connection& c, std::int64_t seriesId) {
    const auto series = db::SeriesRepository(c).find(seriesId);
    if (!series) return QObject::tr("The series is not in the database.");
    if (series->kind != lab::SeriesKind::ConstantRootAngle)
        return QObject::tr("No damping trend: it is identified along a series at constant root "
                           "angle, and this one is %1.")
            .arg(QString::fromStdString(lab::toString(series->kind)));
    const auto runs = db::RunRepository(c).forSeries(seriesId);
    if (runs.empty()) return QObject::tr("No damping trend: the series has no runs yet.");
    db::TimeHistoryRepository histories(c);
    for (const auto& r : runs)
        if (!histories.channels(r.id).empty()) return {};
    return QObject::tr("No damping trend: no run of this series has a stored time history, and "
                       "the modes' damping is identified from the measured response (record the "
                       "runs, or import their signals).");
}

namespace {

TrendOnset onset(const correlation::OnsetPrediction& p) {
    TrendOnset o;
    o.quantity = p.quantity;
    o.found = p.status.code != SolverReason::NoSolution;
    o.closed = p.status.converged;
    o.reason = p.status.reason;
    o.velocity = p.velocity;
    o.lowerVelocity = p.lowerVelocity;
    o.upperVelocity = p.upperVelocity;
    o.coefficients = p.fit.coefficients;
    return o;
}

TrendMode mode(const signal::IdentifiedMode& m) {
    TrendMode t;
    t.found = m.found;
    t.note = m.reason;
    if (!m.found) return t;
    t.frequencyHz = m.frequencyHz;
    t.frequencyHalfWidth = m.frequencyHalfWidth;
    t.dampingRatio = m.dampingRatio;
    t.dampingHalfWidth = m.dampingHalfWidth;
    return t;
}

// Each analysed run with its record's provenance, modes, the model's roots there and F.
void addRuns(MarginTrend& t, const db::SeriesMargin& m, db::Connection& c) {
    std::map<std::int64_t, lab::WindTunnelRun> records;
    for (const auto& r : db::RunRepository(c).forSeries(m.seriesId)) records[r.id] = r;
    for (const auto& r : m.runs) {
        TrendRun tr;
        const auto rec = records.find(r.runId);
        tr.run = PointRun{r.runId, r.sequence, r.velocity, t.rootAngle, {}, false, t.series};
        if (rec != records.end()) {
            tr.run.rootAngle = rec->second.rootAngle;
            tr.run.status = QString::fromStdString(lab::toString(rec->second.status));
            tr.run.simulated = rec->second.simulated;
        }
        tr.dynamicPressurePa = r.dynamicPressurePa;
        for (int k = 0; k < 2; ++k) {
            if (const auto* im = r.identification.mode(kTrendModeLabel[k]))
                tr.modes[k] = mode(*im);
            else
                for (const auto& x : r.identification.modes)
                    if (x.label == kTrendModeLabel[k]) tr.modes[k] = mode(x);
            if (static_cast<int>(r.model.size()) > k) {
                tr.modelFrequencyHz[k] = r.model[static_cast<size_t>(k)].frequencyHz;
                tr.modelDampingRatio[k] = r.model[static_cast<size_t>(k)].dampingRatio;
            }
        }
        if (m.margin)  // F at the runs where both modes were found (same q, computed alike)
            for (size_t i = 0; i < m.margin->dynamicPressurePa.size(); ++i)
                if (m.margin->dynamicPressurePa[i] == r.dynamicPressurePa) {
                    tr.margin = m.margin->margin[i].value;
                    tr.marginSE = m.margin->margin[i].standardError;
                }
        t.runs.push_back(tr);
        if (t.method.empty()) {
            t.method = signal::toString(r.identification.method);
            t.segments = r.identification.segments;
        }
    }
}

// The model's roots dense in velocity (see computeMarginTrend).
void addModelLines(MarginTrend& t, const db::SeriesMargin& m, db::Connection& c,
                   const aeroelastic::AeroelasticConfig& config) {
    const auto spec = db::SpecimenRepository(c).find(m.specimenCode);
    if (!spec) return;
    double lo = 0, hi = m.modelOnset ? m.modelOnset->velocity : 0;
    for (const auto& r : m.runs) {
        lo = lo > 0 ? std::min(lo, r.velocity) : r.velocity;
        hi = std::max(hi, r.velocity);
    }
    if (!(lo > 0 && hi > 0)) return;
    lo *= 0.85;
    hi *= 1.01;
    std::vector<double> vs;
    for (int i = 0; i < kTrendModelPoints; ++i)
        vs.push_back(lo + (hi - lo) * i / (kTrendModelPoints - 1));
    const aeroelastic::AeroelasticModel model(*spec, db::MaterialRepository(c).library(), config);
    const auto lm = aeroelastic::linearisedModes(model, m.rootAngleRad, vs);
    for (const auto& p : lm.points) {
        if (p.modes.size() < 2) break;
        t.model.velocity.push_back(p.velocity);
        for (int k = 0; k < 2; ++k) {
            t.model.frequencyHz[k].push_back(p.modes[static_cast<size_t>(k)].frequencyHz);
            t.model.dampingRatio[k].push_back(p.modes[static_cast<size_t>(k)].dampingRatio);
        }
    }
    if (!lm.status.converged) t.model.note = lm.status.reason;
}

}  // namespace

MarginTrend computeMarginTrend(db::Connection& c, std::int64_t seriesId,
                               const aeroelastic::AeroelasticConfig& config,
                               const ProgressCallback& progress) {
    auto step = [&](double f, const std::string& what) {
        if (progress && !progress(f, what)) throw Cancelled();
    };
    step(0.02, "identifying the modes of the series' runs");
    db::SeriesMarginOptions options;
    options.margin.airDensity = config.airDensity;  // q = ½ρU² of the data, the model's ρ
    const auto m = db::analyzeSeriesMargin(c, seriesId, config, options);
    step(0.7, "the model's roots against velocity");
    MarginTrend t;
    t.series = QString::fromStdString(m.seriesName);
    t.specimen = QString::fromStdString(m.specimenCode);
    t.rootAngle = m.rootAngleRad;
    t.coverage = options.coverage;
    t.airDensity = options.margin.airDensity;
    t.skipped = m.skipped;
    addRuns(t, m, c);
    if (m.margin) t.fromMargin = onset(m.margin->fromMargin);
    for (int k = 0; k < 2; ++k)
        if (m.fromDamping[k]) t.fromDamping[k] = onset(*m.fromDamping[k]);
    if (const auto* p = m.predicted()) {
        if (m.margin && p == &m.margin->fromMargin) t.predicted = 0;
        for (int k = 0; k < 2; ++k)
            if (m.fromDamping[k] && p == &*m.fromDamping[k]) t.predicted = k + 1;
    }
    if (m.modelOnset) {
        t.modelOnsetVelocity = m.modelOnset->velocity;
        t.modelOnsetFrequencyHz = m.modelOnset->frequencyHz;
        t.modelOnsetKind = aeroelastic::toString(m.modelOnset->kind);
    }
    t.modelNote = m.modelNote;
    t.observedOnset = m.observedOnset;
    addModelLines(t, m, c, config);
    step(1.0, "damping trend");
    return t;
}

PredictionRequest seriesMarginRequest(db::Database& d, std::int64_t seriesId) {
    auto& c = d.connection();
    const auto series = db::SeriesRepository(c).find(seriesId);
    if (!series) throw InputError("test series", std::to_string(seriesId), "is not stored");
    const ModelOptions options = loadPredictionOptions(c, seriesId);
    Json key{Json::Object{}};
    key["specimen"] = specimenModelJson(d, series->specimenCode);
    key["options"] = options.toJson();
    Json::Array runs;
    db::TimeHistoryRepository histories(c);
    for (const auto& r : db::RunRepository(c).forSeries(seriesId)) {
        Json o{Json::Object{}};
        o["id"] = Json(static_cast<double>(r.id));
        o["sequence"] = Json(r.sequence);
        o["velocity"] = Json(r.velocity);
        o["root_angle"] = Json(r.rootAngle);
        o["status"] = Json(lab::toString(r.status));
        o["flutter"] = Json(r.flutterObserved);
        Json::Array channels;
        for (const auto& name : histories.channels(r.id))
            if (const auto info = histories.info(r.id, name))
                channels.push_back(
                    Json(Json::Object{{"channel", Json(info->channel)},
                                      {"id", Json(static_cast<double>(info->id))},
                                      {"rate", Json(info->sampleRate)},
                                      {"samples", Json(static_cast<double>(info->samples))}}));
        o["channels"] = Json(channels);
        runs.push_back(o);
    }
    key["runs"] = Json(runs);
    PredictionRequest r{"series_margin_v1", key, {}};
    r.job = [path = d.path(), seriesId, config = options.config()](const ProgressCallback& p) {
        db::OpenOptions oo;
        oo.readOnly = true;
        db::Database own(path, oo);
        return computeMarginTrend(own.connection(), seriesId, config, p).toJson();
    };
    return r;
}

}  // namespace flutter::ui
