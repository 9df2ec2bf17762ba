#include "ui/plots/MarginPlots.h"

#include "core/common/Units.h"

#include <QRegularExpression>
#include <algorithm>
#include <cmath>
#include <limits>

namespace flutter::ui {

namespace {

// Non-finite numbers (an interval open above) are null in JSON.
Json num(double v) { return std::isfinite(v) ? Json(v) : Json(); }
double numOr(const Json& j, double ifNull) { return j.isNumber() ? j.asNumber() : ifNull; }
std::optional<double> optNum(const Json& j) {
    return j.isNumber() ? std::optional<double>(j.asNumber()) : std::nullopt;
}
Json optJson(const std::optional<double>& v) { return v ? num(*v) : Json(); }
bool flag(const Json& j) { return j.type() == Json::Type::Bool && j.asBool(); }
std::string str(const Json& j) { return j.isString() ? j.asString() : std::string(); }
const Json::Array& arr(const Json& j) {
    static const Json::Array none;
    return j.isArray() ? j.asArray() : none;
}

Json onsetJson(const std::optional<TrendOnset>& o) {
    if (!o) return Json();
    Json j{Json::Object{}};
    j["quantity"] = Json(o->quantity);
    j["found"] = Json(o->found);
    j["closed"] = Json(o->closed);
    j["reason"] = Json(o->reason);
    j["velocity"] = num(o->velocity);
    j["lower_velocity"] = num(o->lowerVelocity);
    j["upper_velocity"] = num(o->upperVelocity);
    j["coefficients"] = Json::numbers(o->coefficients);
    return j;
}

std::optional<TrendOnset> onsetFromJson(const Json& j) {
    if (!j.isObject()) return std::nullopt;
    TrendOnset o;
    o.quantity = str(j.get("quantity"));
    o.found = flag(j.get("found"));
    o.closed = flag(j.get("closed"));
    o.reason = str(j.get("reason"));
    const double inf = std::numeric_limits<double>::infinity();
    o.velocity = numOr(j.get("velocity"), std::nan(""));
    o.lowerVelocity = numOr(j.get("lower_velocity"), std::nan(""));
    o.upperVelocity = numOr(j.get("upper_velocity"), inf);
    if (j.get("coefficients").isArray()) o.coefficients = j.at("coefficients").asNumbers();
    return o;
}

Json runJson(const TrendRun& r) {
    Json j{Json::Object{}};
    j["run_id"] = Json(static_cast<double>(r.run.id));
    j["sequence"] = Json(r.run.number);
    j["velocity"] = Json(r.run.velocity);
    j["root_angle"] = Json(r.run.rootAngle);
    j["status"] = Json(r.run.status.toStdString());
    j["simulated"] = Json(r.run.simulated);
    j["dynamic_pressure"] = Json(r.dynamicPressurePa);
    Json::Array modes;
    for (int k = 0; k < 2; ++k) {
        const auto& m = r.modes[k];
        Json o{Json::Object{}};
        o["found"] = Json(m.found);
        o["frequency_hz"] = num(m.frequencyHz);
        o["frequency_half_width"] = num(m.frequencyHalfWidth);
        o["damping_ratio"] = num(m.dampingRatio);
        o["damping_half_width"] = num(m.dampingHalfWidth);
        o["note"] = Json(m.note);
        o["model_frequency_hz"] = num(r.modelFrequencyHz[k]);
        o["model_damping_ratio"] = num(r.modelDampingRatio[k]);
        modes.push_back(o);
    }
    j["modes"] = Json(modes);
    j["margin"] = optJson(r.margin);
    j["margin_se"] = optJson(r.marginSE);
    return j;
}

TrendRun runFromJson(const Json& j, const QString& series) {
    TrendRun r;
    r.run.id = static_cast<std::int64_t>(j.at("run_id").asNumber());
    r.run.number = static_cast<int>(j.at("sequence").asNumber());
    r.run.velocity = j.at("velocity").asNumber();
    r.run.rootAngle = j.at("root_angle").asNumber();
    r.run.status = QString::fromStdString(str(j.get("status")));
    r.run.simulated = flag(j.get("simulated"));
    r.run.series = series;
    r.dynamicPressurePa = j.at("dynamic_pressure").asNumber();
    const auto& modes = arr(j.get("modes"));
    for (int k = 0; k < 2 && k < static_cast<int>(modes.size()); ++k) {
        const Json& o = modes[static_cast<size_t>(k)];
        auto& m = r.modes[k];
        m.found = flag(o.get("found"));
        m.frequencyHz = numOr(o.get("frequency_hz"), 0);
        m.frequencyHalfWidth = numOr(o.get("frequency_half_width"), 0);
        m.dampingRatio = numOr(o.get("damping_ratio"), 0);
        m.dampingHalfWidth = numOr(o.get("damping_half_width"), 0);
        m.note = str(o.get("note"));
        r.modelFrequencyHz[k] = numOr(o.get("model_frequency_hz"), std::nan(""));
        r.modelDampingRatio[k] = numOr(o.get("model_damping_ratio"), std::nan(""));
    }
    r.margin = optNum(j.get("margin"));
    r.marginSE = optNum(j.get("margin_se"));
    return r;
}

}  // namespace

const TrendOnset* MarginTrend::predictedOnset() const {
    if (predicted == 0 && fromMargin) return &*fromMargin;
    if ((predicted == 1 || predicted == 2) && fromDamping[predicted - 1])
        return &*fromDamping[predicted - 1];
    return nullptr;
}

Json MarginTrend::toJson() const {
    Json j{Json::Object{}};
    j["series"] = Json(series.toStdString());
    j["specimen"] = Json(specimen.toStdString());
    j["root_angle"] = Json(rootAngle);
    j["coverage"] = Json(coverage);
    j["air_density"] = Json(airDensity);
    j["method"] = Json(method);
    j["segments"] = Json(segments);
    Json::Array rs, sk;
    for (const auto& r : runs) rs.push_back(runJson(r));
    for (const auto& s : skipped) sk.push_back(Json(s));
    j["runs"] = Json(rs);
    j["skipped"] = Json(sk);
    Json m{Json::Object{}};
    m["velocity"] = Json::numbers(model.velocity);
    for (int k = 0; k < 2; ++k) {
        m[std::string("frequency_hz_") + kTrendModeLabel[k]] = Json::numbers(model.frequencyHz[k]);
        m[std::string("damping_ratio_") + kTrendModeLabel[k]] =
            Json::numbers(model.dampingRatio[k]);
    }
    m["note"] = Json(model.note);
    j["model"] = m;
    j["from_margin"] = onsetJson(fromMargin);
    j["from_damping_1B"] = onsetJson(fromDamping[0]);
    j["from_damping_1T"] = onsetJson(fromDamping[1]);
    j["predicted"] = Json(predicted);
    j["model_onset_velocity"] = optJson(modelOnsetVelocity);
    j["model_onset_frequency_hz"] = optJson(modelOnsetFrequencyHz);
    j["model_onset_kind"] = Json(modelOnsetKind);
    j["model_note"] = Json(modelNote);
    j["observed_onset"] = optJson(observedOnset);
    return j;
}

MarginTrend MarginTrend::fromJson(const Json& j) {
    MarginTrend t;
    t.series = QString::fromStdString(str(j.get("series")));
    t.specimen = QString::fromStdString(str(j.get("specimen")));
    t.rootAngle = numOr(j.get("root_angle"), 0);
    t.coverage = numOr(j.get("coverage"), 0.95);
    t.airDensity = numOr(j.get("air_density"), 1.226);
    t.method = str(j.get("method"));
    t.segments = static_cast<int>(numOr(j.get("segments"), 0));
    for (const auto& r : arr(j.get("runs"))) t.runs.push_back(runFromJson(r, t.series));
    for (const auto& s : arr(j.get("skipped"))) t.skipped.push_back(str(s));
    const Json& m = j.get("model");
    if (m.isObject()) {
        t.model.velocity = m.at("velocity").asNumbers();
        for (int k = 0; k < 2; ++k) {
            t.model.frequencyHz[k] =
                m.at(std::string("frequency_hz_") + kTrendModeLabel[k]).asNumbers();
            t.model.dampingRatio[k] =
                m.at(std::string("damping_ratio_") + kTrendModeLabel[k]).asNumbers();
        }
        t.model.note = str(m.get("note"));
    }
    t.fromMargin = onsetFromJson(j.get("from_margin"));
    t.fromDamping[0] = onsetFromJson(j.get("from_damping_1B"));
    t.fromDamping[1] = onsetFromJson(j.get("from_damping_1T"));
    t.predicted = static_cast<int>(numOr(j.get("predicted"), -1));
    t.modelOnsetVelocity = optNum(j.get("model_onset_velocity"));
    t.modelOnsetFrequencyHz = optNum(j.get("model_onset_frequency_hz"));
    t.modelOnsetKind = str(j.get("model_onset_kind"));
    t.modelNote = str(j.get("model_note"));
    t.observedOnset = optNum(j.get("observed_onset"));
    return t;
}

QString onsetText(const TrendOnset& o) {
    auto v = [](double x) {
        return std::isfinite(x) ? QString::number(x, 'f', 2) : QStringLiteral("open");
    };
    return QString("%1 m/s [%2, %3]").arg(v(o.velocity), v(o.lowerVelocity), v(o.upperVelocity));
}

QString methodText(const MarginTrend& t) {
    const QString m = t.method == "ssi_cov"
                          ? QStringLiteral("SSI-cov (covariance-driven stochastic subspace "
                                           "identification, Peeters & De Roeck 1999)")
                          : QString::fromStdString(t.method);
    return QString("%1, uncertainty by jackknife over %2 segments").arg(m).arg(t.segments);
}

namespace {

// A duration [s] or a range of them: "0.60 s", "1.03–1.44 s".
QString secondsText(double lo, double hi) {
    const QString a = QString::number(lo, 'f', 2), b = QString::number(hi, 'f', 2);
    return (a == b ? a : a + "–" + b) + " s";
}

// The model's first instability and the observed onset, then the runs left out and where the
// model's roots stop (marginSummary's sentences after the data's onset).
QStringList modelAndObserved(const MarginTrend& t) {
    QStringList parts;
    if (t.modelOnsetVelocity)
        parts << QString("Model's first instability: %1 m/s, %2 Hz (%3).")
                     .arg(*t.modelOnsetVelocity, 0, 'f', 2)
                     .arg(t.modelOnsetFrequencyHz.value_or(0.0), 0, 'f', 2)
                     .arg(QString::fromStdString(t.modelOnsetKind));
    else
        parts << QString("Model's first instability: none (%1).")
                     .arg(QString::fromStdString(t.modelNote));
    parts << (t.observedOnset ? QString("Observed onset: %1 m/s.").arg(*t.observedOnset, 0, 'f', 2)
                              : QString("No flutter observed in the series."));
    if (!t.skipped.empty()) {
        QStringList s;
        for (const auto& x : t.skipped) s << QString::fromStdString(x);
        parts << "Left out: " + s.join("; ") + ".";
    }
    if (!t.model.note.empty())
        parts << "Model roots: " + QString::fromStdString(t.model.note) + ".";
    return parts;
}

}  // namespace

QString unusableRecordsText(const MarginTrend& t) {
    if (t.runs.empty()) return {};
    for (const auto& r : t.runs)
        if (r.modes[0].found || r.modes[1].found) return {};
    // The identification's own rule, as its reason states it (core/signal/ModalIdentification:
    // the record after decimation needs 8 samples per block row, a block row one period of the
    // band's lower edge).
    static const QRegularExpression tooShort(
        "^record too short: (\\d+) samples at ([0-9.eE+-]+) Hz after decimation, needs at least "
        "(\\d+) for (\\d+) block rows");
    double recLo = INFINITY, recHi = 0, needLo = INFINITY, needHi = 0, rate = 0;
    for (const auto& r : t.runs) {
        const auto m = tooShort.match(QString::fromStdString(r.modes[0].note));
        if (!m.hasMatch()) {
            const std::string& why = r.modes[0].note.empty() ? r.modes[1].note : r.modes[0].note;
            return QString("No flutter margin from this series: the identification found no "
                           "mode at any run (run %1: %2)")
                .arg(r.run.number)
                .arg(why.empty() ? QStringLiteral("no reason given") : QString::fromStdString(why));
        }
        rate = m.captured(2).toDouble();
        const double rec = m.captured(1).toDouble() / rate, need = m.captured(3).toDouble() / rate;
        recLo = std::min(recLo, rec), recHi = std::max(recHi, rec);
        needLo = std::min(needLo, need), needHi = std::max(needHi, need);
    }
    return QString("No flutter margin from this series: its records of %1 are shorter than the "
                   "%2 the identification needs (8 samples per block row at %3 Hz after "
                   "decimation, a block row one period of the band's lower edge)")
        .arg(secondsText(recLo, recHi), secondsText(needLo, needHi), QString::number(rate, 'g', 4));
}

QString marginSummary(const MarginTrend& t) {
    QStringList parts;
    const QString cov = QString::number(100 * t.coverage, 'g', 3) + "%";
    if (const TrendOnset* o = t.predictedOnset(); o && o->found)
        parts << QString("Predicted onset from the %1: %2 (%3 interval; modes by %4).")
                     .arg(QString::fromStdString(o->quantity), onsetText(*o), cov, methodText(t));
    else
        parts << QString("No onset predicted from the data (a mode found at fewer than three "
                         "runs, or its trend does not reach zero).");
    return (parts + modelAndObserved(t)).join(" ");
}

QString unusableRecordsSummary(const MarginTrend& t) {
    const QString why = unusableRecordsText(t);
    return why.isEmpty() ? why : (QStringList{why + "."} + modelAndObserved(t)).join(" ");
}

QString identifiedName(int mode, double coverage) {
    return QString("%1 identified, ±%2%").arg(kTrendModeLabel[mode]).arg(100 * coverage, 0, 'g', 3);
}

QString predictedOnsetName(double coverage) {
    return QString("predicted onset, ±%1%").arg(100 * coverage, 0, 'g', 3);
}

QString modelRootName(int mode) {
    return mode == 0 ? QStringLiteral("model, bending-like")
                     : QStringLiteral("model, torsion-like");
}

namespace {

const QColor kModeColour[2] = {paletteColor(0), paletteColor(1)};
const QColor kPredictedColour = paletteColor(3);
const QColor kObservedColour = paletteColor(2);

// The model's first instability and the observed onset as named vertical lines.
void addOnsetMarkers(PlotSpec& spec, const MarginTrend& t) {
    if (t.modelOnsetVelocity)
        spec.markers.push_back({"model's first instability", *t.modelOnsetVelocity, true,
                                LineStyle::Dashed, QColor(0, 0, 0)});
    if (t.observedOnset)
        spec.markers.push_back(
            {"observed onset", *t.observedOnset, true, LineStyle::Dotted, kObservedColour, 2.0});
}

// The identified points of mode k: value(mode) and halfWidth(mode) of each run where it was
// found, each point carrying its run.
template <class Value, class Half>
ExperimentSeries identified(const MarginTrend& t, int k, Value value, Half halfWidth) {
    ExperimentSeries s{identifiedName(k, t.coverage),
                       {},
                       k == 0 ? SymbolShape::Circle : SymbolShape::Square,
                       kModeColour[k]};
    for (const auto& r : t.runs) {
        const auto& m = r.modes[k];
        if (!m.found) continue;
        PlotPoint p{r.run.velocity, value(m), false, r.run.simulated, r.run};
        p.yHalfWidth = halfWidth(m);
        s.points.push_back(p);
    }
    return s;
}

bool identifiedAnywhere(const MarginTrend& t, int k) {
    for (const auto& r : t.runs)
        if (r.modes[k].found) return true;
    return false;
}

// The identified points of both modes: a mode found at no run has no symbols, a badge says so.
void addIdentified(PlotSpec& spec, const MarginTrend& t, bool damping) {
    for (int k = 0; k < 2; ++k) {
        if (!identifiedAnywhere(t, k)) continue;  // modelLine's badge says so
        if (damping)
            spec.experiments.push_back(identified(
                t, k, [](const TrendMode& m) { return m.dampingRatio; },
                [](const TrendMode& m) { return m.dampingHalfWidth; }));
        else
            spec.experiments.push_back(identified(
                t, k, [](const TrendMode& m) { return m.frequencyHz; },
                [](const TrendMode& m) { return m.frequencyHalfWidth; }));
    }
}

// The model's root of mode k against velocity. When the other mode is identified and this one
// is not (the bending-like root heavily damped by the air, ζ ≈ 0.4: no resonance in the
// response), the axes are scaled to the data and this line may leave the canvas: a badge gives
// its range.
PredictionSeries modelLine(PlotSpec& spec, const MarginTrend& t, int k,
                           const std::vector<double>& y, const QString& quantity, int decimals) {
    PredictionSeries s{modelRootName(k), {{}}, LineStyle::Solid, kModeColour[k]};
    for (size_t i = 0; i < t.model.velocity.size() && i < y.size(); ++i)
        s.parts[0].push_back({t.model.velocity[i], y[i]});
    s.holdsAxes = identifiedAnywhere(t, k) || !identifiedAnywhere(t, 1 - k);
    if (identifiedAnywhere(t, k) || t.runs.empty()) return s;
    QString badge = QString("%1 not identified").arg(kTrendModeLabel[k]);
    if (!s.holdsAxes && !y.empty()) {
        const auto [lo, hi] = std::minmax_element(y.begin(), y.end());
        badge += QString("; model %1 %2–%3%4")  // the line may leave the canvas
                     .arg(quantity)
                     .arg(*lo, 0, 'f', decimals)
                     .arg(*hi, 0, 'f', decimals)
                     .arg(quantity == "f" ? " Hz" : "");
    }
    spec.badges << badge;
    return s;
}

// The fitted ζ(q) of the damping trend that predicts the onset, from the lowest run to the
// onset's upper bound (or the onset), dash-dotted.
void addFittedDamping(PlotSpec& spec, const MarginTrend& t) {
    if (t.predicted != 1 && t.predicted != 2) return;
    const TrendOnset* o = t.predictedOnset();
    if (!o || o->coefficients.empty() || t.runs.empty()) return;
    double u0 = t.runs.front().run.velocity;
    for (const auto& r : t.runs) u0 = std::min(u0, r.run.velocity);
    const double u1 = std::isfinite(o->upperVelocity) ? o->upperVelocity : o->velocity;
    PredictionSeries s{QString("ζ(q) fit of %1").arg(kTrendModeLabel[t.predicted - 1]),
                       {{}},
                       LineStyle::DashDot,
                       kModeColour[t.predicted - 1],
                       1.2};
    constexpr int n = 60;
    for (int i = 0; i <= n; ++i) {
        const double u = u0 + (u1 - u0) * i / n, q = 0.5 * t.airDensity * u * u;
        double z = 0, qj = 1;
        for (double c : o->coefficients) z += c * qj, qj *= q;
        s.parts[0].push_back({u, z});
    }
    spec.predictions.push_back(s);
}

PlotSpec trendBase(const MarginTrend& t, const QString& what, const QStringList& badges) {
    PlotSpec spec;
    spec.title = what;  // short: the series is the view's tab and the report's section
    spec.x = PlotAxis("Velocity", "m/s");
    spec.badges = badges;
    if (t.runs.empty())
        spec.emptyText = "No run of the series was identified (see the runs left out).";
    return spec;
}

}  // namespace

PlotSpec dampingTrendPlot(const MarginTrend& t, const QStringList& badges) {
    PlotSpec spec = trendBase(t, "Damping trend", badges);
    spec.y = PlotAxis("Damping ratio ζ");
    addIdentified(spec, t, true);
    for (int k = 0; k < 2; ++k)
        spec.predictions.push_back(modelLine(spec, t, k, t.model.dampingRatio[k], "ζ", 2));
    addFittedDamping(spec, t);
    spec.markers.push_back({QString(), 0.0, false, LineStyle::Solid, QColor(90, 90, 90), 1.0});
    addOnsetMarkers(spec, t);
    if (const TrendOnset* o = t.predictedOnset(); o && o->found)
        spec.intervals.push_back({predictedOnsetName(t.coverage), o->velocity, 0.0,
                                  o->lowerVelocity, o->upperVelocity, SymbolShape::Diamond,
                                  kPredictedColour});
    return spec;
}

PlotSpec frequencyTrendPlot(const MarginTrend& t, const QStringList& badges) {
    PlotSpec spec = trendBase(t, "Frequency trend", badges);
    spec.y = PlotAxis("Frequency", "Hz");
    addIdentified(spec, t, false);
    for (int k = 0; k < 2; ++k)
        spec.predictions.push_back(modelLine(spec, t, k, t.model.frequencyHz[k], "f", 1));
    addOnsetMarkers(spec, t);
    return spec;
}

}  // namespace flutter::ui
