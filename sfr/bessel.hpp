#pragma once
// Exponentially scaled modified Bessel function I1e(x) = exp(-x) I1(x), x >= 0. The Couette smoothing
// kernel needs it at x = r r'/sw^2 of order 1e3, where I1 itself overflows.
namespace sfr {

double bessel_i1e(double x);

}  // namespace sfr
