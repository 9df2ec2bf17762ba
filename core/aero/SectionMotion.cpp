#include "core/aero/SectionMotion.h"

#include "core/common/Error.h"

namespace flutter::aero {

SectionMotion pitchMotion(double theta0, double amp, double eta) {
    requireFinite("theta0", theta0);
    requireFinite("theta_amplitude", amp);
    if (!(eta >= -0.5 && eta <= 0.5))
        throw InputError("pivot_eta", InputError::str(eta),
                         "must lie on the chord, in [-0.5, 0.5]");
    SectionMotion m;
    m.theta0 = theta0;
    m.thetaS = amp;
    const double f = 0.5 - 2.0 * eta;
    m.h0 = f * theta0;
    m.hS = f * amp;
    return m;
}

SectionMotion plungeMotion(double h0, double amp, double theta0) {
    requireFinite("h0", h0);
    requireFinite("h_amplitude", amp);
    SectionMotion m;
    m.theta0 = theta0;
    m.h0 = h0;
    m.hS = amp;
    return m;
}

}  // namespace flutter::aero
