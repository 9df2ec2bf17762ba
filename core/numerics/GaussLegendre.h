#pragma once
#include <vector>

namespace flutter {

// Gauss–Legendre rule with n points on [a, b] (exact for polynomials of degree ≤ 2n - 1).
// Nodes from Newton's method on P_n(x) started at the Tricomi estimate, weights
// 2 / ((1 - x²) P_n'(x)²), scaled to [a, b].
struct GaussRule {
    std::vector<double> x, w;
};
GaussRule gaussLegendre(int n, double a = -1.0, double b = 1.0);

}  // namespace flutter
