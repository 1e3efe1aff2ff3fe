#include "grid/finite_difference.hpp"

#include <cmath>

namespace surfsph::grid {

Eigen::ArrayXd derivative(const GridSpec& g, const std::vector<NodeState>& state, const Eigen::ArrayXd& f, int axis) {
  const double nan = std::nan(""), inv = 1.0 / g.spacing;
  Eigen::ArrayXd d = Eigen::ArrayXd::Constant(f.size(), nan);
  const int n_axis = axis == 0 ? g.nx : g.nz;
  const long stride = axis == 0 ? 1 : g.nx;
#pragma omp parallel for schedule(static)
  for (int k = 0; k < g.nz; ++k)
    for (int i = 0; i < g.nx; ++i) {
      const long n = static_cast<long>(g.index(i, k));
      if (!is_wet(state[n])) continue;
      const int pos = axis == 0 ? i : k;
      // is the node `s` steps away along the axis wet?
      auto wet = [&](int s) { return pos + s >= 0 && pos + s < n_axis && is_wet(state[n + s * stride]); };
      auto at = [&](int s) { return f[n + s * stride]; };
      if (wet(-1) && wet(1))
        d[n] = 0.5 * (at(1) - at(-1)) * inv;
      else if (wet(1))
        d[n] = wet(2) ? (-1.5 * at(0) + 2.0 * at(1) - 0.5 * at(2)) * inv : (at(1) - at(0)) * inv;
      else if (wet(-1))
        d[n] = wet(-2) ? (1.5 * at(0) - 2.0 * at(-1) + 0.5 * at(-2)) * inv : (at(0) - at(-1)) * inv;
    }
  return d;
}

Eigen::ArrayXd vorticity(const GridSpec& g, const std::vector<NodeState>& state, const Eigen::ArrayXd& u,
                         const Eigen::ArrayXd& w) {
  return derivative(g, state, u, 1) - derivative(g, state, w, 0);
}

Eigen::ArrayXd strain_rate(const GridSpec& g, const std::vector<NodeState>& state, const Eigen::ArrayXd& u,
                           const Eigen::ArrayXd& w) {
  const Eigen::ArrayXd ux = derivative(g, state, u, 0), uz = derivative(g, state, u, 1);
  const Eigen::ArrayXd wx = derivative(g, state, w, 0), wz = derivative(g, state, w, 1);
  const Eigen::ArrayXd sxz = 0.5 * (uz + wx);
  return (2.0 * (ux.square() + wz.square() + 2.0 * sxz.square())).sqrt();
}

}  // namespace surfsph::grid
