#include "db/SeriesMargin.h"

#include "core/aeroelastic/AeroelasticModel.h"
#include "core/aeroelastic/UgFlutter.h"
#include "core/common/Error.h"
#include "db/Acquisition.h"
#include "db/MaterialRepository.h"
#include "db/RunIdentificationRepository.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenRepository.h"
#include "db/TimeHistoryRepository.h"

#include <algorithm>
#include <cmath>

namespace flutter::db {

void SeriesMarginOptions::validate() const {
    if (!(coverage > 0 && coverage < 1))
        throw InputError("coverage", InputError::str(coverage), "must lie in (0, 1)");
    if (!(maxDampingRatio > 0 && maxDampingRatio < 1))
        throw InputError("maximum damping ratio", InputError::str(maxDampingRatio),
                         "must lie in (0, 1)");
    margin.validate();
}

const correlation::OnsetPrediction* SeriesMargin::predicted() const {
    if (margin && margin->fromMargin.status.code != SolverReason::NoSolution)
        return &margin->fromMargin;
    const correlation::OnsetPrediction* best = nullptr;
    for (const auto& d : fromDamping)
        if (d && d->status.code != SolverReason::NoSolution &&
            (!best || d->velocity < best->velocity))
            best = &*d;
    return best;
}

// Bands from the model's two roots at the run's speed: split at their geometric mean, from half
// the lower to 1.5 times the higher frequency.
signal::ModalIdentificationOptions
identificationOptions(const std::vector<aeroelastic::LinearisedMode>& model,
                      const SeriesMarginOptions& o) {
    const double fb = model.at(0).frequencyHz, ft = model.at(1).frequencyHz;
    const double lo = std::min(fb, ft), hi = std::max(fb, ft), split = std::sqrt(lo * hi);
    signal::ModalIdentificationOptions io;
    io.channels = {"bending", "torsion"};
    io.minFrequencyHz = 0.5 * lo;
    io.maxFrequencyHz = 1.5 * hi;
    io.maxDampingRatio = o.maxDampingRatio;
    io.coverage = o.coverage;
    const bool bendingLower = fb <= ft;
    io.modes = {
        {"1B", bendingLower ? io.minFrequencyHz : split, bendingLower ? split : io.maxFrequencyHz},
        {"1T", bendingLower ? split : io.minFrequencyHz, bendingLower ? io.maxFrequencyHz : split}};
    return io;
}

namespace {

// The run's identification: its stored one when made with these settings, else identified now
// (and stored when asked).
void identifyRun(Connection& c, RunMargin& m, const SeriesMarginOptions& o) {
    const auto io = identificationOptions(m.model, o);
    RunIdentificationRepository repo(c);
    if (o.useStored)
        if (const auto s = repo.forRun(m.runId);
            s && s->coverage == io.coverage && s->maxDampingRatio == io.maxDampingRatio) {
            m.identification = lab::toModalIdentification(*s);
            m.fromStore = true;
            return;
        }
    m.identification = signal::identifyOutputOnly(loadRunHistory(c, m.runId), io);
    if (o.store) repo.store(lab::toRunIdentification(m.runId, m.identification, io));
}

correlation::ModeEstimate estimate(const signal::IdentifiedMode& m) {
    correlation::ModeEstimate e;
    e.frequencyHz = m.frequencyHz;
    e.dampingRatio = m.dampingRatio;
    e.frequencySE = m.frequencySE;
    e.dampingSE = m.dampingSE;
    return e;
}

void extrapolate(SeriesMargin& out, const SeriesMarginOptions& o) {
    std::vector<correlation::MarginPoint> both;
    for (const auto& r : out.runs) {
        const auto* b = r.identification.mode("1B");
        const auto* t = r.identification.mode("1T");
        if (!b || !t || b->dampingSE <= 0 || t->dampingSE <= 0) continue;
        correlation::MarginPoint p;
        p.dynamicPressurePa = r.dynamicPressurePa;
        p.mode1 = estimate(*b);
        p.mode2 = estimate(*t);
        both.push_back(p);
    }
    if (both.size() >= 3) out.margin = correlation::analyzeFlutterMargin(both, o.margin);
    for (int k = 0; k < 2; ++k) {
        std::vector<double> q, z, se;
        for (const auto& r : out.runs)
            if (const auto* m = r.identification.mode(k ? "1T" : "1B"); m && m->dampingSE > 0) {
                q.push_back(r.dynamicPressurePa);
                z.push_back(m->dampingRatio);
                se.push_back(m->dampingSE);
            }
        if (q.size() < 3) continue;
        const auto fit = correlation::fitTrend(q, z, se, o.margin.dampingDegree);
        auto p = correlation::extrapolateToZero(fit, q.front(), o.margin.searchFactor * q.back(),
                                                o.coverage, o.margin.airDensity);
        p.quantity = std::string("damping of ") + (k ? "1T" : "1B");
        out.fromDamping[k] = p;
    }
}

}  // namespace

SeriesMargin analyzeSeriesMargin(Connection& c, std::int64_t seriesId,
                                 const aeroelastic::AeroelasticConfig& config,
                                 const SeriesMarginOptions& o) {
    o.validate();
    const auto series = SeriesRepository(c).find(seriesId);
    if (!series) throw InputError("series id", std::to_string(seriesId), "is not in the database");
    if (series->kind != lab::SeriesKind::ConstantRootAngle)
        throw InputError("series '" + series->name + "'", toString(series->kind),
                         "the damping trend needs a constant-root-angle series");
    const auto spec = SpecimenRepository(c).find(series->specimenCode);
    if (!spec) throw InputError("specimen", series->specimenCode, "must be stored");
    const aeroelastic::AeroelasticModel model(*spec, MaterialRepository(c).library(), config);
    SeriesMargin out;
    out.seriesId = seriesId;
    out.seriesName = series->name;
    out.specimenCode = series->specimenCode;
    const auto runs = RunRepository(c).forSeries(seriesId);
    std::vector<lab::WindTunnelRun> below;
    for (const auto& r : runs) {
        const std::string name = "run " + std::to_string(r.sequence);
        if (r.flutterObserved && !out.observedOnset) out.observedOnset = r.velocity;
        if (r.status != lab::RunStatus::Complete)
            out.skipped.push_back(name + ": " + toString(r.status));
        else if (r.flutterObserved)
            out.skipped.push_back(name + ": flutter observed");
        else if (out.observedOnset)
            out.skipped.push_back(name + ": above the observed onset");
        else if (TimeHistoryRepository(c).channels(r.id).empty())
            out.skipped.push_back(name + ": no stored time history");
        else
            below.push_back(r);
    }
    if (!runs.empty()) out.rootAngleRad = runs.front().rootAngle;
    std::sort(below.begin(), below.end(),
              [](const auto& a, const auto& b) { return a.velocity < b.velocity; });
    std::vector<double> velocities;
    for (const auto& r : below)
        if (velocities.empty() || r.velocity > velocities.back()) velocities.push_back(r.velocity);
    const auto lm = aeroelastic::linearisedModes(model, out.rootAngleRad, velocities);
    for (const auto& r : below) {
        const auto at = std::find(velocities.begin(), velocities.end(), r.velocity);
        const size_t k = size_t(at - velocities.begin());
        if (k >= lm.points.size()) {
            out.skipped.push_back("run " + std::to_string(r.sequence) +
                                  ": the model's modes there: " + lm.status.reason);
            continue;
        }
        RunMargin m;
        m.runId = r.id;
        m.sequence = r.sequence;
        m.velocity = r.velocity;
        m.dynamicPressurePa = 0.5 * o.margin.airDensity * r.velocity * r.velocity;
        m.model = lm.points[k].modes;
        identifyRun(c, m, o);
        out.runs.push_back(std::move(m));
    }
    extrapolate(out, o);
    const auto fi =
        aeroelastic::firstInstability(model, out.rootAngleRad, aeroelastic::analyzeUg(model));
    if (fi.first())
        out.modelOnset = *fi.first();
    else
        out.modelNote = fi.status.reason;
    return out;
}

}  // namespace flutter::db
