#pragma once
// JSON of the first instability, its onsets and the branches of flutter started there
// (`analyze flutter-boundary`, `analyze onsets`; docs/cli/aeroelastic.md). Keys are stable.
#include "core/aeroelastic/StabilityBoundary.h"

#include <QJsonObject>

namespace flutter::app {

// One onset of the steady branch: kind, hopf, smooth, velocity_mps, frequency_hz,
// torsion_share, heave_to_twist, eigenvalue_re_per_s, eigenvalue_im_per_s, method, note.
QJsonObject onsetJson(const aeroelastic::InstabilityOnset& o);
// One branch at a root angle: kind, origin, first, velocity_mps, frequency_hz, k,
// mean_tip_twist_rad, start, converged, reason, reason_code.
QJsonObject branchJson(const aeroelastic::StabilityBranch& b);
// One root angle of the boundary: root_angle_deg; velocity_mps, frequency_hz, kind and origin
// of the first branch (null without one); the point's own converged/reason/reason_code (of the
// first-instability search); onsets; branches.
QJsonObject boundaryPointJson(const aeroelastic::StabilityBoundaryPoint& p);

}  // namespace flutter::app
