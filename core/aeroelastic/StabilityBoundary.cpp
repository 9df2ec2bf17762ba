#include "core/aeroelastic/StabilityBoundary.h"

#include "core/aeroelastic/LcoContinuation.h"
#include "core/aeroelastic/LcoOnsetStart.h"
#include "core/common/Error.h"

#include <algorithm>
#include <cmath>

namespace flutter::aeroelastic {

const StabilityBranch* StabilityBoundaryPoint::first() const {
    for (const auto& b : branches)
        if (b.first) return &b;
    return nullptr;
}

void StabilityBoundaryOptions::validate() const {
    instability.validate();
    if (continuedBranch) continued.validate();
    requireFinite("twist_amplitude", twistAmplitude);
    requireFinite("deflection_amplitude", deflectionAmplitude);
    if (twistAmplitude == 0)
        throw InputError("twist_amplitude", "0", "the limit-cycle amplitude must be non-zero");
    if (deflectionAmplitude == 0)
        throw InputError("deflection_amplitude", "0", "the limit-cycle amplitude must be non-zero");
}

void OnsetLcoOptions::validate() const {
    instability.validate();
    for (const auto* amps : {&twistAmplitudes, &deflectionAmplitudes}) {
        if (amps->empty())
            throw InputError("amplitudes", "(empty)", "need at least one amplitude per line");
        for (double a : *amps)
            if (a == 0 || !std::isfinite(a))
                throw InputError("amplitude", InputError::str(a), "must be finite and non-zero");
    }
    newton.validate();
}

InstabilityKind cycleKind(const AeroelasticModel& m, const LcoPoint& p) {
    return torsionShare(m, firstHarmonicPhasor(p.state)) >= 0.5 ? InstabilityKind::TorsionLike
                                                                : InstabilityKind::BendingLike;
}

namespace {
// The relative speed change along a line that decides its criticality (StabilityBoundary.h).
const double kCriticalityThreshold = 1e-4;

SteadyOnset asSteadyOnset(const InstabilityOnset& o) {
    SteadyOnset s;
    s.found = true;
    s.velocity = o.velocity;
    s.frequencyHz = o.frequencyHz;
    s.mode = o.mode;
    return s;
}

AmplitudeParameter parameterFor(InstabilityKind k) {
    return k == InstabilityKind::BendingLike ? AmplitudeParameter::TipDeflection
                                             : AmplitudeParameter::TipTwist;
}

// The branch of one onset: a divergence stands alone; a Hopf onset starts its small HB cycle.
StabilityBranch branchOf(const AeroelasticModel& m, double theta, const InstabilityOnset& on,
                         int index, const UgResult& ug, const StabilityBoundaryOptions& o) {
    StabilityBranch b;
    b.kind = on.kind;
    b.origin = "onset";
    b.onset = index;
    b.velocity = on.velocity;
    b.frequencyHz = on.frequencyHz;
    if (!on.hopf) {
        b.status.converged = true;
        b.status.stop(SolverReason::Converged, "static divergence of the steady branch: no cycle");
        return b;
    }
    const AmplitudeParameter par = parameterFor(on.kind);
    const double amp =
        par == AmplitudeParameter::TipTwist ? o.twistAmplitude : o.deflectionAmplitude;
    const OnsetStart os = lcoFromOnset(m, par, theta, amp, asSteadyOnset(on), ug,
                                       o.instability.newton, on.steady.q, o.continued.hb);
    b.status = os.point.status;
    b.start = os.route;
    if (os.point.status.converged) {
        b.lco = os.point;
        b.velocity = os.point.state.velocity;
        b.frequencyHz = os.point.frequencyHz;
    }
    return b;
}

// The continued branch's point at this root angle joins an onset's branch when it is the same
// cycle (speed within 0.5%, frequency within 2%), else it is a branch of its own.
void addContinued(const AeroelasticModel& m, const FlutterBoundaryPoint& c,
                  std::vector<StabilityBranch>& branches) {
    for (auto& b : branches)
        if (b.lco && std::abs(b.velocity - c.velocity) <= 0.005 * c.velocity &&
            std::abs(b.frequencyHz - c.frequencyHz) <= 0.02 * c.frequencyHz) {
            b.origin = "onset, continued";
            return;
        }
    StabilityBranch b;
    b.kind = cycleKind(m, c.lco);
    b.origin = "continued";
    b.velocity = c.velocity;
    b.frequencyHz = c.frequencyHz;
    b.lco = c.lco;
    b.status = c.lco.status;
    b.start = "flutter boundary continued from the zero-root-angle U-g point";
    branches.push_back(b);
}
}  // namespace

StabilityBoundaryResult stabilityBoundary(const AeroelasticModel& m,
                                          const std::vector<double>& angles,
                                          const StabilityBoundaryOptions& o0,
                                          const ProgressCallback& progress) {
    o0.validate();
    requireRootAngles(angles);
    StabilityBoundaryOptions o = o0;
    o.instability.allOnsets = true;
    StabilityBoundaryResult res;
    FirstInstabilityBoundary fb = firstInstabilityBoundary(m, angles, o.instability);
    res.ug = fb.ug;
    if (o.continuedBranch) res.continued = flutterBoundary(m, angles, o.continued);
    bool all = true;
    for (size_t i = 0; i < angles.size(); ++i) {
        StabilityBoundaryPoint p;
        p.rootAngle = angles[i];
        p.instability = std::move(fb.points[i]);
        const auto& ons = p.instability.onsets;
        for (size_t j = 0; j < ons.size(); ++j)
            p.branches.push_back(branchOf(m, angles[i], ons[j], int(j), res.ug, o));
        for (const auto& c : res.continued.points)
            if (std::abs(c.rootAngle - angles[i]) < 1e-12) addContinued(m, c, p.branches);
        std::stable_sort(p.branches.begin(), p.branches.end(),
                         [](const auto& a, const auto& b) { return a.velocity < b.velocity; });
        if (!p.branches.empty()) p.branches.front().first = true;
        all = all && p.instability.status.converged;
        res.points.push_back(std::move(p));
        if (progress && !progress(double(i + 1) / angles.size(), "stability boundary"))
            throw Cancelled();
    }
    res.status.converged = all;
    res.status.iterations = int(res.points.size());
    const bool none = std::none_of(res.points.begin(), res.points.end(),
                                   [](const auto& p) { return p.instability.first() != nullptr; });
    if (all)
        res.status.stop(SolverReason::Converged, "converged");
    else if (none)
        res.status.stop(SolverReason::NoSolution,
                        "no instability of the steady branch at any root angle (see each point)");
    else
        res.status.stop(SolverReason::Partial,
                        "no first instability at some root angles (see each point)");
    return res;
}

std::vector<OnsetLcoLine> lcoLinesFromOnsets(const AeroelasticModel& m, double theta,
                                             const OnsetLcoOptions& o0,
                                             const ProgressCallback& progress) {
    o0.validate();
    requireRootAngles({theta});
    FirstInstabilityOptions fo = o0.instability;
    fo.allOnsets = true;
    const UgResult ug = analyzeUg(m, fo.ug);
    const FirstInstabilityResult fi = firstInstability(m, theta, ug, fo);
    std::vector<OnsetLcoLine> lines;
    for (const InstabilityOnset& on : fi.onsets) {
        if (!on.hopf) continue;
        OnsetLcoLine l;
        l.onset = on;
        l.parameter = parameterFor(on.kind);
        const auto& amps = l.parameter == AmplitudeParameter::TipTwist ? o0.twistAmplitudes
                                                                       : o0.deflectionAmplitudes;
        const OnsetStart os = lcoFromOnset(m, l.parameter, theta, amps.front(), asSteadyOnset(on),
                                           ug, o0.newton, on.steady.q, o0.hb);
        l.start = os.route;
        l.criticality = "undetermined";
        if (!os.point.status.converged) {
            l.status = os.point.status;
            lines.push_back(std::move(l));
            continue;
        }
        l.points = lcoOverAmplitude(m, l.parameter, LcoLine::ConstantRootAngle, theta, amps,
                                    os.point.state, o0.newton, {}, o0.hb);
        std::vector<const LcoPoint*> ok;
        for (auto& p : l.points) {
            flagFarBranch(p, ug);
            if (p.status.converged) ok.push_back(&p);
        }
        const bool every = ok.size() == l.points.size();
        l.status.converged = every;
        l.status.stop(every ? SolverReason::Converged : SolverReason::Partial,
                      every ? "converged" : "some points did not converge (see each point)");
        for (size_t i = 1; i < ok.size() && !l.supercritical; ++i) {
            const double dU = ok[i]->state.velocity - ok[0]->state.velocity;
            if (std::abs(dU) <= kCriticalityThreshold * ok[0]->state.velocity) continue;
            l.supercritical = dU > 0;
            l.criticality = *l.supercritical ? "supercritical" : "subcritical";
        }
        lines.push_back(std::move(l));
        if (progress && !progress(double(lines.size()) / fi.onsets.size(), "onset LCO lines"))
            throw Cancelled();
    }
    return lines;
}

}  // namespace flutter::aeroelastic
