#pragma once
// Student's t distribution, for the confidence and prediction intervals of the calibration
// fits. Implemented from the regularised incomplete beta function (continued fraction,
// modified Lentz), since the standard library has none:
//   for t >= 0:  F(t; nu) = 1 - 0.5 I_{nu/(nu+t^2)}(nu/2, 1/2),   F(-t) = 1 - F(t).
namespace flutter::stats {

// Regularised incomplete beta I_x(a, b), a, b > 0, x in [0, 1].
double incompleteBeta(double a, double b, double x);

// Cumulative distribution of Student's t with nu > 0 degrees of freedom.
double studentTCdf(double t, double nu);

// Quantile: the t with F(t; nu) = p, p in (0, 1) (e.g. p = 0.975 for a two-sided 95% interval).
// Bracketing + bisection/secant to |F - p| < 1e-14. Throws InputError on bad p or nu.
double studentTQuantile(double p, double nu);

}  // namespace flutter::stats
