#include "coupling/pressure_probes.hpp"

#include <cmath>

#include "sph/boundary_repulsive_monaghan_kos1999.hpp"
#include "sph/kernels.hpp"

namespace surfsph::coupling {

namespace {

template <class Kernel>
std::vector<double> averages(const std::vector<ProbeSpec>& probes, const sph::Particles& P, const sph::TaitEos& eos,
                             const Kernel& K) {
  const double r2_max = K.support() * K.support();
  std::vector<double> pW(probes.size(), 0.0), W(probes.size(), 0.0);
  for (std::size_t b = 0; b < P.size(); ++b) {
    if (P.kind[b] != sph::Kind::fluid) continue;
    for (std::size_t s = 0; s < probes.size(); ++s) {
      const double dx = P.x[b] - probes[s].x, dz = P.z[b] - probes[s].z, r2 = dx * dx + dz * dz;
      if (r2 >= r2_max) continue;
      const double w = K.W(std::sqrt(r2));
      pW[s] += eos.pressure(P.rho[b]) * w;
      W[s] += w;
    }
  }
  for (std::size_t s = 0; s < probes.size(); ++s) pW[s] = W[s] > 0 ? pW[s] / W[s] : 0.0;
  return pW;
}

template <class Kernel>
std::vector<double> wall_loads(const std::vector<ProbeSpec>& probes, const sph::Particles& P, const sph::TaitEos& eos,
                               const sph::SolverConfig& c, const Kernel& K) {
  const sph::BoundaryRepulsiveMonaghanKos1999 walls = sph::repulsive_walls(c);
  const double reach = K.support();  // 2h: the push's and the average's
  const std::size_t n = probes.size(), none = P.size();
  auto d2 = [&](std::size_t a, std::size_t s) {
    const double dx = P.x[a] - probes[s].x, dz = P.z[a] - probes[s].z;
    return dx * dx + dz * dz;
  };
  // one pass over the particles for all probes: each probe's nearest wall particle, its
  // wall particles within 2h and the fluid within 4h (all that 2h of those can push)
  std::vector<std::size_t> nearest(n, none);
  std::vector<std::vector<std::size_t>> faces(n), fluid(n);
  for (std::size_t a = 0; a < P.size(); ++a) {
    const sph::Kind k = P.kind[a];
    if (k == sph::Kind::lost) continue;
    for (std::size_t s = 0; s < n; ++s) {
      const double r2 = d2(a, s);
      if (k == sph::Kind::wall) {
        if (nearest[s] == none || r2 < d2(nearest[s], s)) nearest[s] = a;
        if (r2 < reach * reach) faces[s].push_back(a);
      } else if (k == sph::Kind::fluid && r2 < 4.0 * reach * reach) {
        fluid[s].push_back(a);
      }
    }
  }
  std::vector<double> out(n, 0.0);
  std::vector<sph::Self> selves;
  for (std::size_t s = 0; s < n; ++s) {
    if (nearest[s] == none) continue;
    const std::size_t b0 = nearest[s];
    selves.clear();  // the fluid's state, once per probe rather than once per wall particle
    for (std::size_t a : fluid[s])
      selves.push_back({static_cast<int>(a), P.x[a], P.z[a], P.u[a], P.w[a], P.rho[a], 0.0, 0.0, eos.sound_speed(P.rho[a]), 1.0 / P.rho[a]});
    double LW = 0, W = 0;
    for (std::size_t b : faces[s]) {
      if (P.nx[b] * P.nx[b0] + P.nz[b] * P.nz[b0] < 0.99) continue;  // another wall's
      double load = 0;
      for (const sph::Self& self : selves)
        load += P.m[self.a] * walls.push(self, self.x - P.x[b], self.z - P.z[b], P.nx[b], P.nz[b], P.u[b], P.w[b]);
      const double w = K.W(std::sqrt(d2(b, s)));
      LW += w * load / c.wall_spacing;
      W += w;
    }
    out[s] = W > 0 ? LW / W : 0.0;
  }
  return out;
}

}  // namespace

std::vector<double> probe_wall_loads(const std::vector<ProbeSpec>& probes, const sph::Particles& P, const sph::TaitEos& eos,
                                     const sph::SolverConfig& c) {
  if (c.kernel == sph::KernelType::cubic) return wall_loads(probes, P, eos, c, sph::CubicSpline(c.h));
  return wall_loads(probes, P, eos, c, sph::Wendland(c.h));
}

std::vector<double> probe_pressures(const std::vector<ProbeSpec>& probes, const sph::Particles& P, const sph::TaitEos& eos,
                                    sph::KernelType kernel, double h) {
  if (kernel == sph::KernelType::cubic) return averages(probes, P, eos, sph::CubicSpline(h));
  return averages(probes, P, eos, sph::Wendland(h));
}

}  // namespace surfsph::coupling
