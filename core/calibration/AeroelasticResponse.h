#pragma once
// The simulated rig's wind-tunnel response from the aeroelastic time marching
// (core/aeroelastic/TimeMarching.h, model.md §11): the wing starts on its steady deflection
// (solveSteady; from rest when that fails) with an extra tip-twist perturbation, is marched for
// a settling time and then for the record, and the tip deflection and twist are sampled at the
// record's rate (linear interpolation between RK4 steps). Below the flutter boundary the
// perturbation dies away (a steady run); above it the motion grows into the limit cycle.
#include "core/aeroelastic/AeroelasticModel.h"
#include "core/aeroelastic/TimeMarching.h"
#include "core/calibration/SimulatedRig.h"

#include <memory>

namespace flutter::calibration {

struct AeroelasticResponseOptions {
    double settleS = 1.5;                 // marched before the record starts [s]
    double perturbationTwistRad = 0.035;  // added tip twist at t = 0 [rad] (2 deg)
    aeroelastic::TimeMarchOptions march;  // step rate etc.
};

ResponseModel aeroelasticResponse(std::shared_ptr<const aeroelastic::AeroelasticModel> model,
                                  const AeroelasticResponseOptions& options = {});

}  // namespace flutter::calibration
