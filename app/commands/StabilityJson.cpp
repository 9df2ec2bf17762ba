#include "app/commands/StabilityJson.h"

#include "app/CliOptions.h"
#include "core/common/Units.h"

#include <QJsonArray>

namespace flutter::app {

using namespace aeroelastic;

namespace {
QJsonValue numberOrNull(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); }
QString text(const std::string& s) { return QString::fromStdString(s); }
}  // namespace

QJsonObject onsetJson(const InstabilityOnset& o) {
    return QJsonObject{{"kind", text(toString(o.kind))},
                       {"hopf", o.hopf},
                       {"smooth", o.smooth},
                       {"velocity_mps", o.velocity},
                       {"frequency_hz", o.frequencyHz},
                       {"torsion_share", o.torsionShare},
                       {"heave_to_twist", numberOrNull(o.heaveToTwist)},
                       {"eigenvalue_re_per_s", o.eigenvalue.real()},
                       {"eigenvalue_im_per_s", o.eigenvalue.imag()},
                       {"method", o.method == EigenvalueMethod::Dense ? "dense" : "tracked"},
                       {"note", text(o.note)}};
}

QJsonObject branchJson(const StabilityBranch& b) {
    // velocity_mps / frequency_hz: the small cycle's, else the onset's (divergence, no cycle);
    // cycle_*: the small cycle's only (null without one).
    QJsonObject j{{"kind", text(toString(b.kind))},
                  {"origin", text(b.origin)},
                  {"first", b.first},
                  {"onset", b.onset >= 0 ? QJsonValue(b.onset) : QJsonValue()},
                  {"velocity_mps", b.velocity},
                  {"frequency_hz", b.frequencyHz},
                  {"cycle_velocity_mps", b.lco ? QJsonValue(b.lco->state.velocity) : QJsonValue()},
                  {"cycle_frequency_hz", b.lco ? QJsonValue(b.lco->frequencyHz) : QJsonValue()},
                  {"k", b.lco ? QJsonValue(b.lco->state.k) : QJsonValue()},
                  {"mean_tip_twist_rad", b.lco ? QJsonValue(b.lco->tipTwist.mean) : QJsonValue()},
                  {"start", text(b.start)},
                  {"converged", b.status.converged},
                  {"reason", text(b.status.reason)},
                  {"reason_code", reasonCode(b.status)}};
    return j;
}

QJsonObject boundaryPointJson(const StabilityBoundaryPoint& p) {
    QJsonArray onsets, branches;
    for (const auto& o : p.instability.onsets) onsets.append(onsetJson(o));
    for (const auto& b : p.branches) branches.append(branchJson(b));
    // The stability boundary at this root angle is the first instability (model.md §11): the
    // lowest onset's speed and frequency, never a limit cycle's (those are the branches').
    const InstabilityOnset* i = p.instability.first();
    const StabilityBranch* f = p.first();
    return QJsonObject{{"root_angle_deg", units::radToDeg(p.rootAngle)},
                       {"velocity_mps", i ? QJsonValue(i->velocity) : QJsonValue()},
                       {"frequency_hz", i ? QJsonValue(i->frequencyHz) : QJsonValue()},
                       {"kind", i ? QJsonValue(text(toString(i->kind))) : QJsonValue()},
                       {"origin", f ? QJsonValue(text(f->origin)) : QJsonValue()},
                       {"swept_to_mps", p.instability.sweptTo},
                       {"converged", p.instability.status.converged},
                       {"reason", text(p.instability.status.reason)},
                       {"reason_code", reasonCode(p.instability.status)},
                       {"onsets", onsets},
                       {"branches", branches}};
}

}  // namespace flutter::app
