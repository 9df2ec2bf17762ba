#include "core/structure/RitzModes.h"

#include "core/common/Error.h"

#include <cmath>

namespace flutter::structure {
namespace {

struct BeamRoot {
    double eps, alpha;
};

// Newton on cos ε cosh ε + 1 = 0 from the printed root.
BeamRoot refineBeamRoot(double e) {
    for (int it = 0; it < 50; ++it) {
        const double r = std::cos(e) * std::cosh(e) + 1.0;
        const double dr = -std::sin(e) * std::cosh(e) + std::cos(e) * std::sinh(e);
        const double de = r / dr;
        e -= de;
        if (std::abs(de) < 1e-16 * e) break;
    }
    return {e, (std::cosh(e) + std::cos(e)) / (std::sinh(e) + std::sin(e))};
}

const BeamRoot& beamRoot(int n) {
    static const BeamRoot r1 = refineBeamRoot(1.875104), r2 = refineBeamRoot(4.694091);
    return n == 2 ? r2 : r1;
}

// d^d/dξ^d of cosh εξ - cos εξ - α (sinh εξ - sin εξ).
double beamShape(int n, double xi, int d) {
    const BeamRoot& r = beamRoot(n);
    const double x = r.eps * xi, s = std::pow(r.eps, d);
    double ch = std::cosh(x), sh = std::sinh(x);
    if (d % 2) std::swap(ch, sh);
    // derivatives of cos and sin cycle with period 4
    static const int cosSign[4] = {1, -1, -1, 1};  // d^k cos: cos, -sin, -cos, sin
    const int k = d % 4;
    const double dcos = (k % 2 == 0) ? cosSign[k] * std::cos(x) : cosSign[k] * std::sin(x);
    // d^k sin: sin, cos, -sin, -cos
    static const int sinSign[4] = {1, 1, -1, -1};
    const double dsin = (k % 2 == 0) ? sinSign[k] * std::sin(x) : sinSign[k] * std::cos(x);
    return s * (ch - dcos - r.alpha * (sh - dsin));
}

}  // namespace

double RitzModeSet::epsilon(int n) { return beamRoot(n).eps; }
double RitzModeSet::alpha(int n) { return beamRoot(n).alpha; }

RitzModeSet::RitzModeSet(int count, double beta) : count_(count), beta_(beta) {
    if (count < 1 || count > 5)
        throw InputError("modes", std::to_string(count), "must lie in 1..5");
    requirePositive("torsion parameter beta", beta);
    torsion1_ = TorsionMode::solve(beta, 1);
    torsion2_ = TorsionMode::solve(beta, 2);
}

void RitzModeSet::check(int i) const {
    if (i < 0 || i >= count_)
        throw InputError("mode index", std::to_string(i),
                         "must lie in 0.." + std::to_string(count_ - 1));
}

RitzModeSet::Kind RitzModeSet::kind(int i) const {
    check(i);
    return static_cast<Kind>(i);
}

std::string RitzModeSet::name(Kind k) {
    switch (k) {
    case Kind::FirstBending: return "1st bending";
    case Kind::FirstTorsion: return "1st torsion";
    case Kind::SecondBending: return "2nd bending";
    case Kind::SecondTorsion: return "2nd torsion";
    case Kind::Chordwise: return "chordwise bending";
    }
    return "?";
}

double RitzModeSet::phi(int i, double xi, int d) const {
    check(i);
    switch (i) {
    case 0: return beamShape(1, xi, d);
    case 1: return torsion1_.value(xi, d);
    case 2: return beamShape(2, xi, d);
    case 3: return torsion2_.value(xi, d);
    default: return d == 0 ? xi * (1 - xi) : d == 1 ? 1 - 2 * xi : d == 2 ? -2.0 : 0.0;
    }
}

double RitzModeSet::psi(int i, double eta, int d) const {
    check(i);
    if (i == 0 || i == 2) return d == 0 ? 1.0 : 0.0;
    if (i == 1 || i == 3) return d == 0 ? eta : d == 1 ? 1.0 : 0.0;
    return d == 0 ? 4 * eta * eta - 1.0 / 3.0 : d == 1 ? 8 * eta : d == 2 ? 8.0 : 0.0;
}

}  // namespace flutter::structure
