#include "coupling/gauges.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sph/kernels.hpp"

namespace surfsph::coupling {

GaugeColumn make_column(const GaugeSpec& g, double z_bed, double z_top, double dz) {
  GaugeColumn c{g.name, g.x, z_bed, {}};
  c.nodes = grid::GridSpec::covering(g.x, g.x, z_bed, std::max(z_top, z_bed + dz), dz);
  return c;
}

double kernel_sum_level(const grid::NodeFields& column, double level) {
  const grid::GridSpec& g = column.spec;
  for (int k = g.nz - 1; k >= 0; --k) {
    const double s = column.kernel_sum[k];
    if (!is_wet(column.state[k]) || s < level) continue;
    if (k == g.nz - 1) return g.z(k);  // the column is full to its top
    const double s_up = column.kernel_sum[k + 1];
    return g.z(k) + g.spacing * (s - level) / (s - s_up);
  }
  return std::nan("");
}

double depth_averaged(const grid::NodeFields& column, const std::string& field, double z_top) {
  const grid::GridSpec& g = column.spec;
  const Eigen::ArrayXd& f = column.at(field).values;
  if (!std::isfinite(z_top) || z_top <= g.z0) return std::nan("");
  double integral = 0, z_prev = g.z0, f_prev = std::nan("");
  for (int k = 0; k < g.nz && g.z(k) <= z_top; ++k) {
    if (!is_wet(column.state[k])) continue;
    const double zk = g.z(k), fk = f[k];
    // the first wet node's value stands for the layer below it
    integral += std::isfinite(f_prev) ? 0.5 * (f_prev + fk) * (zk - z_prev) : fk * (zk - z_prev);
    z_prev = zk;
    f_prev = fk;
  }
  if (!std::isfinite(f_prev)) return std::nan("");
  integral += f_prev * (z_top - z_prev);
  return integral / (z_top - g.z0);
}

double surface_level_at(const Projector& projector, const ParticleSource& src, double x, double z_bed, double z_top, double dz) {
  grid::NodeFields column;
  column.spec = make_column(GaugeSpec{"", x}, z_bed, z_top, dz).nodes;
  projector.project(src, {}, {}, column);
  return kernel_sum_level(column);
}

namespace {

// Calls f(gauge index, particle index) for every fluid particle within `band` of a gauge's
// x, in one pass over the particles (gauges sorted by x, found by binary search).
template <class F>
void for_fluid_near_gauges(const std::vector<GaugeColumn>& gauges, const sph::Particles& P, double band, F&& f) {
  std::vector<std::size_t> order(gauges.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return gauges[a].x < gauges[b].x; });
  std::vector<double> xs(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) xs[i] = gauges[order[i]].x;
  for (std::size_t a = 0; a < P.size(); ++a) {
    if (P.kind[a] != sph::Kind::fluid) continue;
    auto it = std::lower_bound(xs.begin(), xs.end(), P.x[a] - band);
    for (; it != xs.end() && *it <= P.x[a] + band; ++it) {
      const std::size_t g = order[it - xs.begin()];
      if (std::abs(P.x[a] - gauges[g].x) <= band) f(g, a);
    }
  }
}

}  // namespace

std::vector<double> top_particle_levels(const std::vector<GaugeColumn>& gauges, const sph::Particles& P, double dx) {
  std::vector<double> top(gauges.size(), -std::numeric_limits<double>::infinity());
  for_fluid_near_gauges(gauges, P, dx, [&](std::size_t g, std::size_t a) { top[g] = std::max(top[g], P.z[a]); });
  for (double& t : top) t = std::isfinite(t) ? t + 0.5 * dx : std::nan("");
  return top;
}

std::vector<double> volume_fluxes(const std::vector<GaugeColumn>& gauges, const sph::Particles& P, double h, double rho0) {
  // the solver's cubic spline, renormalised over the line: 2/(3h) in 1-D for 10/(7 pi h^2)
  const sph::CubicSpline kernel(h);
  const double to_1d = 2.0 / (3.0 * h) / kernel.alpha;
  std::vector<double> q(gauges.size(), 0.0);
  for_fluid_near_gauges(gauges, P, kernel.support(), [&](std::size_t g, std::size_t a) {
    q[g] += P.m[a] / rho0 * P.u[a] * to_1d * kernel.W(std::abs(P.x[a] - gauges[g].x));
  });
  return q;
}

}  // namespace surfsph::coupling
