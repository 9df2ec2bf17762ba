#pragma once
// The simulated rig's wind-tunnel response from the aeroelastic time marching
// (core/aeroelastic/TimeMarching.h, model.md §11): the wing starts on its steady deflection
// (solveSteady; from rest when that fails) with an extra tip-twist perturbation, is marched for
// a settling time and then for the record, and the tip deflection and twist are sampled at the
// record's rate (linear interpolation between RK4 steps). Below the flutter boundary the
// perturbation dies away (a steady run); above it the motion grows into the limit cycle.
// Optional inputs for the modal identification (docs/modal-identification.md, "Simulated
// turbulence"), both off by default: a band-limited random gust angle over the settling time and
// the record (TurbulenceGust.h; its seed is offset by the run's velocity in cm/s so that every
// run draws its own gust), and a tap at the tip, an impulse J [N·s] at chord position p (0 =
// leading edge, as a static test's load) at tapTimeS into the record: a jump of the modal
// velocities M⁻¹ J (γ_w + c(½ − p) γ_θ) (the tip's deflection and twist shapes; the air's
// apparent mass, under 1% of the plate's, is left out), after which the record is a free decay.
#include "core/aeroelastic/AeroelasticModel.h"
#include "core/aeroelastic/TimeMarching.h"
#include "core/calibration/SimulatedRig.h"
#include "core/calibration/TurbulenceGust.h"

#include <memory>
#include <optional>

namespace flutter::calibration {

struct AeroelasticResponseOptions {
    double settleS = 1.5;                 // marched before the record starts [s]
    double perturbationTwistRad = 0.035;  // added tip twist at t = 0 [rad] (2 deg)
    aeroelastic::TimeMarchOptions march;  // step rate etc. (its gust is set from `turbulence`)
    std::optional<TurbulenceOptions> turbulence;
    double tapImpulseNs = 0;        // J [N·s]; 0: no tap
    double tapChordPosition = 0.1;  // p in [0, 1] from the leading edge
    double tapTimeS = 0.1;          // into the record [s]
};

ResponseModel aeroelasticResponse(std::shared_ptr<const aeroelastic::AeroelasticModel> model,
                                  const AeroelasticResponseOptions& options = {});

}  // namespace flutter::calibration
