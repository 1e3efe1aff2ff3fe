#pragma once
// 2-D SPH kernels as small value types (SPEC §2). Each offers W(r), grad_factor(r) with
// ∇_a W_ab = r_ab · grad_factor(|r_ab|), and support() = 2h.
#include <cmath>
#include <numbers>

namespace surfsph::sph {

// Cubic spline (Monaghan & Lattanzio 1985), alpha_D = 10 / (7 pi h^2).
struct CubicSpline {
  static constexpr const char* name = "cubic";
  double h, inv_h, alpha;
  explicit CubicSpline(double h_) : h(h_), inv_h(1.0 / h_), alpha(10.0 / (7.0 * std::numbers::pi * h_ * h_)) {}
  double support() const { return 2.0 * h; }
  double W(double r) const {
    const double q = r * inv_h;
    if (q <= 1.0) return alpha * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0) { const double t = 2.0 - q; return alpha * 0.25 * t * t * t; }
    return 0.0;
  }
  // (dW/dr) / r; finite at r = 0 only in the limit, so callers exclude the self pair.
  double grad_factor(double r) const {
    const double q = r * inv_h;
    if (q <= 1.0) return alpha * inv_h * inv_h * (-3.0 + 2.25 * q);
    if (q < 2.0) { const double t = 2.0 - q; return -alpha * 0.75 * t * t * inv_h / r; }
    return 0.0;
  }
};

// Quintic Wendland (Wendland 1995), alpha_D = 7 / (4 pi h^2): (1 - q/2)^4 (1 + 2q).
// dW/dr = -5 alpha q (1 - q/2)^3 / h, so grad_factor needs no division by r.
struct Wendland {
  static constexpr const char* name = "wendland";
  double h, inv_h, alpha;
  explicit Wendland(double h_) : h(h_), inv_h(1.0 / h_), alpha(7.0 / (4.0 * std::numbers::pi * h_ * h_)) {}
  double support() const { return 2.0 * h; }
  double W(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q, t2 = t * t;
    return alpha * t2 * t2 * (1.0 + 2.0 * q);
  }
  double grad_factor(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return -5.0 * alpha * inv_h * inv_h * t * t * t;
  }
};

}  // namespace surfsph::sph
