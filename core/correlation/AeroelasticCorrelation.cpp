#include "core/correlation/AeroelasticCorrelation.h"

#include "core/common/Units.h"
#include "core/io/NumberText.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace flutter::correlation {

namespace {

bool usable(const lab::WindTunnelRun& r) { return r.status == lab::RunStatus::Complete; }

std::string degText(double rad) { return numtext::fixed(units::radToDeg(rad), 2); }

}  // namespace

std::vector<FlutterComparison> measuredFlutterOnsets(const std::vector<lab::WindTunnelRun>& runs,
                                                     double tol) {
    std::vector<FlutterComparison> rows;
    std::vector<const lab::WindTunnelRun*> sorted;
    for (const auto& r : runs)
        if (usable(r)) sorted.push_back(&r);
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](auto* a, auto* b) { return a->rootAngle < b->rootAngle; });
    for (const auto* r : sorted) {
        if (rows.empty() || std::abs(r->rootAngle - rows.back().rootAngle) > tol) {
            FlutterComparison c;
            c.rootAngle = r->rootAngle;
            rows.push_back(c);
        }
        auto& c = rows.back();
        if (r->flutterObserved) {
            if (!c.measuredVelocity || r->velocity < *c.measuredVelocity) {
                c.measuredVelocity = r->velocity;
                c.measuredFrequency = r->frequency;
                c.measuredRun = r->sequence;
                c.measuredSimulated = r->simulated;
            }
        } else {
            c.highestSteadyVelocity = std::max(c.highestSteadyVelocity, r->velocity);
        }
    }
    return rows;
}

MeasuredDivergence measuredDivergence(const std::vector<lab::WindTunnelRun>& runs) {
    MeasuredDivergence d;
    for (const auto& r : runs)
        if (r.status != lab::RunStatus::Running && r.divergenceObserved &&
            (!d.velocity || r.velocity < *d.velocity))
            d.velocity = r.velocity, d.run = r.sequence, d.simulated = r.simulated;
    if (d.velocity)
        for (const auto& r : runs)
            if (r.status != lab::RunStatus::Running && !r.divergenceObserved &&
                r.velocity < *d.velocity)
                d.lastSteadyVelocity = std::max(d.lastSteadyVelocity, r.velocity);
    return d;
}

std::vector<double> defaultLcoTwistAmplitudes() {
    std::vector<double> amps;
    for (int i = 1; i <= 32; ++i) amps.push_back(units::degToRad(0.25 * i));
    return amps;
}

std::optional<LcoAmplitudes> lcoAtVelocity(const std::vector<aeroelastic::LcoPoint>& cycles,
                                           double u) {
    for (size_t i = 0; i + 1 < cycles.size(); ++i) {
        const auto& a = cycles[i];
        const auto& b = cycles[i + 1];
        if (!a.status.converged || !b.status.converged || a.farBranch || b.farBranch) continue;
        const double ua = a.state.velocity, ub = b.state.velocity;
        if ((u - ua) * (u - ub) > 0 || ua == ub) continue;
        const double t = (u - ua) / (ub - ua);
        return LcoAmplitudes{a.tipTwist.amplitude() +
                                 t * (b.tipTwist.amplitude() - a.tipTwist.amplitude()),
                             a.tipDeflection.amplitude() +
                                 t * (b.tipDeflection.amplitude() - a.tipDeflection.amplitude()),
                             a.frequencyHz + t * (b.frequencyHz - a.frequencyHz)};
    }
    return std::nullopt;
}

namespace {

// Calls progress(f, what); throws Cancelled when it returns false.
void report(const ProgressCallback& progress, double f, const std::string& what) {
    if (progress && !progress(f, what)) throw Cancelled();
}

// Step 1: the U-g analysis (model.md §8), its divergence and lowest flutter crossing.
void ugStep(const aeroelastic::AeroelasticModel& model, const AeroelasticCorrelationOptions& o,
            AeroelasticCorrelation& res) {
    res.ug = aeroelastic::analyzeUg(model, o.boundary.ug);
    res.predictedDivergence = res.ug.divergenceVelocity;
    if (const auto* f = res.ug.lowestFlutter()) {
        res.ugFlutterVelocity = f->velocity;
        res.ugFlutterFrequency = f->frequencyHz;
    } else {
        res.notConverged.push_back(
            "U-g: no flutter crossing for k in [" + numtext::shortest(o.boundary.ug.kMin) + ", " +
            numtext::shortest(o.boundary.ug.kMax) + "] (" + res.ug.status.reason + ")");
    }
}

// Step 2: the stability boundary at the measured root angles (model.md §11), positive (with 0)
// and negative angles on separate paths from 0; the first instability is matched to the
// measured onsets.
aeroelastic::StabilityBoundaryOptions stabilityOptions(const AeroelasticCorrelationOptions& o) {
    aeroelastic::StabilityBoundaryOptions so;
    so.continued = o.boundary;
    so.instability = o.instability;
    so.instability.newton = o.boundary.newton;
    so.instability.ug = o.boundary.ug;
    so.twistAmplitude = o.boundary.amplitude;
    return so;
}

void matchOnset(const aeroelastic::StabilityBoundaryPoint& p, FlutterComparison& c) {
    const aeroelastic::StabilityBranch* f = p.first();
    if (!f) {
        const auto& st = p.instability.status;
        c.missingReason = st.code == SolverReason::NoSolution
                              ? "no instability of the steady branch: " + st.reason
                              : "not converged: " + st.reason;
        return;
    }
    // The predicted onset is the model's first instability (model.md §11): the onset's own
    // speed and frequency, not those of the small cycle started there, which lie off the onset
    // where a station crosses a stall break (the eigenvalues jump across the axis). So the
    // report's flutter speed is the figure the flutter margin's model onset is
    // (db::analyzeSeriesMargin, the same search). A first branch that is only the continued
    // one (no onset below it) keeps the cycle's speed and frequency.
    const aeroelastic::InstabilityOnset* on =
        f->onset >= 0 ? &p.instability.onsets.at(size_t(f->onset)) : nullptr;
    c.predictedVelocity = on ? on->velocity : f->velocity;
    if (f->kind != aeroelastic::InstabilityKind::Divergence)
        c.predictedFrequency = on ? on->frequencyHz : f->frequencyHz;
    c.predictedKind = aeroelastic::toString(f->kind);
    c.predictedOrigin = f->origin;
    c.farBranch = f->lco && f->lco->farBranch;
}

void boundaryStep(const aeroelastic::AeroelasticModel& model,
                  const AeroelasticCorrelationOptions& o, const ProgressCallback& progress,
                  AeroelasticCorrelation& res) {
    std::vector<double> pos, neg;
    for (const auto& c : res.flutter) (c.rootAngle >= 0 ? pos : neg).push_back(c.rootAngle);
    std::sort(neg.begin(), neg.end(), [](double a, double b) { return a > b; });
    const auto so = stabilityOptions(o);
    int pathIndex = 0;
    for (const auto* angles : {&pos, &neg}) {
        if (angles->empty()) continue;
        const double f0 = 0.1 + 0.3 * pathIndex++;
        report(progress, f0, "stability boundary");
        const auto sb =
            aeroelastic::stabilityBoundary(model, *angles, so, [&](double f, const std::string& m) {
                return !progress || progress(f0 + 0.3 * f, m);
            });
        const std::string side = angles == &pos ? ">= 0" : "< 0";
        if (!sb.status.converged)
            res.notConverged.push_back("stability boundary (root angles " + side +
                                       "): " + sb.status.reason);
        if (so.continuedBranch && !sb.continued.status.converged)
            res.notConverged.push_back("flutter boundary continued from the U-g point (root "
                                       "angles " +
                                       side + "): " + sb.continued.status.reason);
        for (const auto& p : sb.points) {
            for (const auto& b : p.branches)
                res.boundary.push_back({p.rootAngle, b.velocity, b.frequencyHz,
                                        aeroelastic::toString(b.kind), b.origin, b.first});
            for (auto& c : res.flutter)
                if (c.rootAngle == p.rootAngle) matchOnset(p, c);
        }
    }
    std::stable_sort(res.boundary.begin(), res.boundary.end(), [](const auto& a, const auto& b) {
        return a.rootAngle < b.rootAngle || (a.rootAngle == b.rootAngle && a.velocity < b.velocity);
    });
}

// The near-branch converged cycles on the line of constant root angle through one run.
AeroelasticCorrelation::LcoCurve lcoCurveAt(const aeroelastic::AeroelasticModel& model,
                                            double rootAngle, const std::vector<double>& amps,
                                            const AeroelasticCorrelationOptions& o,
                                            AeroelasticCorrelation& res) {
    const auto line =
        aeroelastic::lcoLine(model, aeroelastic::AmplitudeParameter::TipTwist,
                             aeroelastic::LcoLine::ConstantRootAngle, rootAngle, amps, o.boundary);
    AeroelasticCorrelation::LcoCurve curve{rootAngle, {}};
    for (const auto& p : line.points)
        if (p.status.converged && !p.farBranch) curve.points.push_back(p);
    if (!line.status.converged)
        res.notConverged.push_back("LCO line at root angle " + degText(rootAngle) +
                                   " deg: " + line.status.reason);
    return curve;
}

// Step 3: LCO amplitudes of the fluttering runs with a measured tip twist, on lines of constant
// root angle (one line per root angle within the grouping tolerance).
void lcoStep(const aeroelastic::AeroelasticModel& model,
             const std::vector<lab::WindTunnelRun>& runs, const AeroelasticCorrelationOptions& o,
             const ProgressCallback& progress, AeroelasticCorrelation& res) {
    const std::vector<double> amps =
        o.lcoAmplitudes.empty() ? defaultLcoTwistAmplitudes() : o.lcoAmplitudes;
    std::map<double, size_t> curveOf;
    int lcoRuns = 0;
    for (const auto& r : runs)
        if (usable(r) && r.flutterObserved && r.tipTwistAmplitude) ++lcoRuns;
    int done = 0;
    for (const auto& r : runs) {
        if (!usable(r) || !r.flutterObserved || !r.tipTwistAmplitude) continue;
        LcoComparison c;
        c.run = r.sequence;
        c.rootAngle = r.rootAngle;
        c.velocity = r.velocity;
        c.simulated = r.simulated;
        c.measuredTwistAmplitude = r.tipTwistAmplitude;
        c.measuredDeflectionAmplitude = r.tipDeflectionAmplitude;
        c.measuredFrequency = r.frequency;
        size_t idx = res.lcoCurves.size();
        for (const auto& [angle, i] : curveOf)
            if (std::abs(angle - r.rootAngle) <= o.angleTolerance) idx = i;
        if (idx == res.lcoCurves.size()) {
            report(progress, 0.7 + 0.3 * done / std::max(1, lcoRuns),
                   "LCO at root angle " + degText(r.rootAngle) + " deg");
            AeroelasticCorrelation::LcoCurve curve = lcoCurveAt(model, r.rootAngle, amps, o, res);
            curveOf[r.rootAngle] = idx;
            res.lcoCurves.push_back(std::move(curve));
        }
        ++done;
        const auto& curve = res.lcoCurves[idx];
        if (const auto a = lcoAtVelocity(curve.points, r.velocity)) {
            c.predictedTwistAmplitude = a->twist;
            c.predictedDeflectionAmplitude = a->deflection;
            c.predictedFrequency = a->frequencyHz;
        } else {
            c.missingReason = curve.points.empty()
                                  ? "not converged: no LCO computed at this root angle"
                                  : "no predicted cycle at this velocity";
        }
        res.lco.push_back(std::move(c));
    }
}

}  // namespace

AeroelasticCorrelation correlateAeroelastic(const aeroelastic::AeroelasticModel& model,
                                            const std::vector<lab::WindTunnelRun>& runs,
                                            const AeroelasticCorrelationOptions& o,
                                            const ProgressCallback& progress) {
    AeroelasticCorrelation res;
    report(progress, 0, "U-g analysis");
    ugStep(model, o, res);
    res.measuredDivergence = measuredDivergence(runs);
    res.flutter = measuredFlutterOnsets(runs, o.angleTolerance);
    boundaryStep(model, o, progress, res);
    lcoStep(model, runs, o, progress, res);
    report(progress, 1, "done");
    return res;
}

}  // namespace flutter::correlation
