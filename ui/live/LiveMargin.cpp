#include "ui/live/LiveMargin.h"

#include "core/common/Error.h"
#include "db/Database.h"
#include "ui/analysis/ModelOptions.h"

#include <cmath>

namespace flutter::ui {

double marginToOnset(double onsetVelocity, double speed) {
    if (!(onsetVelocity > 0) || !std::isfinite(onsetVelocity))
        throw InputError("onset velocity [m/s]", InputError::str(onsetVelocity),
                         "must be positive and finite");
    if (!(speed >= 0) || !std::isfinite(speed))
        throw InputError("tunnel speed [m/s]", InputError::str(speed),
                         "must be finite and not negative");
    return (onsetVelocity - speed) / onsetVelocity;
}

MarginBand marginBand(double margin) {
    if (margin >= kCautionMargin) return MarginBand::Normal;
    if (margin >= kWarningMargin) return MarginBand::Caution;
    return MarginBand::Warning;
}

QString toText(MarginBand b) {
    switch (b) {
    case MarginBand::Normal: return "normal";
    case MarginBand::Caution: return "CAUTION";
    default: return "WARNING";
    }
}

namespace {

int identifiedRuns(const db::SeriesMargin& m, const char* label) {
    int n = 0;
    for (const auto& r : m.runs)
        if (const auto* x = r.identification.mode(label); x && x->dampingSE > 0) ++n;
    return n;
}

// Why SeriesMargin::predicted() is null: too few identified runs, or no zero crossing.
std::string whyNoPrediction(const db::SeriesMargin& m) {
    const int b = identifiedRuns(m, "1B"), t = identifiedRuns(m, "1T");
    if (b < 3 && t < 3)
        return "fewer than three identified runs (1T identified in " + std::to_string(t) +
               ", 1B in " + std::to_string(b) + " of " + std::to_string(m.runs.size()) +
               " analysed runs below flutter; " + std::to_string(m.skipped.size()) + " left out)";
    std::string why = "no zero crossing of the trends";
    if (m.margin) why += "; flutter margin F: " + m.margin->fromMargin.status.reason;
    for (const auto& d : m.fromDamping)
        if (d) why += "; " + d->quantity + ": " + d->status.reason;
    return why;
}

}  // namespace

SeriesOnset summarizeSeriesOnset(const db::SeriesMargin& m) {
    SeriesOnset s;
    s.seriesId = m.seriesId;
    s.seriesName = m.seriesName;
    if (const auto* p = m.predicted())
        s.predicted = *p;
    else
        s.noPrediction = whyNoPrediction(m);
    if (m.modelOnset) s.modelOnset = m.modelOnset->velocity;
    s.observedOnset = m.observedOnset;
    s.analysedRuns = int(m.runs.size());
    s.skippedRuns = int(m.skipped.size());
    return s;
}

SeriesOnset analyzeSeriesOnset(const std::string& databasePath, std::int64_t seriesId) {
    SeriesOnset s;
    s.seriesId = seriesId;
    try {
        db::OpenOptions o;
        o.readOnly = true;  // never written: the GUI thread's connection records the run
        db::Database d(databasePath, o);
        auto& c = d.connection();
        const auto config = loadPredictionOptions(c, seriesId).config();
        s = summarizeSeriesOnset(db::analyzeSeriesMargin(c, seriesId, config));
    } catch (const std::exception& e) {
        s.error = e.what();
    }
    return s;
}

namespace {

QString speedText(double v) { return QString("%1 m/s").arg(v, 0, 'f', 2); }

QString bandWords(MarginBand b) {
    switch (b) {
    case MarginBand::Normal: return "normal (at least 20 %)";
    case MarginBand::Caution: return "CAUTION: within 20 % of the predicted onset";
    default: return "WARNING: within 10 % of the predicted onset";
    }
}

}  // namespace

MarginReading marginReading(const SeriesOnset& s, double speed) {
    MarginReading out;
    QString t = QString("Flutter margin (series %1):\n").arg(QString::fromStdString(s.seriesName));
    if (!s.error.empty()) {
        out.text = t + "no extrapolation: " + QString::fromStdString(s.error);
        return out;
    }
    if (!s.predicted) {
        out.text = t + "no extrapolation yet: " + QString::fromStdString(s.noPrediction);
    } else {
        const auto& p = *s.predicted;
        const double m = marginToOnset(p.velocity, speed);
        out.band = marginBand(m);
        t += QString("predicted onset %1 (%2), interval %3 to %4\n")
                 .arg(speedText(p.velocity), QString::fromStdString(p.quantity),
                      speedText(p.lowerVelocity),
                      std::isfinite(p.upperVelocity) ? speedText(p.upperVelocity) : "open above");
        t += QString("margin at %1: %2 % — %3")
                 .arg(speedText(speed))
                 .arg(100 * m, 0, 'f', 1)
                 .arg(m < 0 ? "WARNING: beyond the predicted onset" : bandWords(*out.band));
        if (p.lowerVelocity > 0)
            t += QString("\nmargin to the interval's lower end: %1 %")
                     .arg(100 * marginToOnset(p.lowerVelocity, speed), 0, 'f', 1);
        out.text = t;
    }
    if (s.modelOnset) out.text += "\nmodel's first instability: " + speedText(*s.modelOnset);
    if (s.observedOnset) out.text += "\nobserved onset: " + speedText(*s.observedOnset);
    return out;
}

}  // namespace flutter::ui
