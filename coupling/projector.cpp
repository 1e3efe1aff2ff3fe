#include "coupling/projector.hpp"

#include <cmath>
#include <stdexcept>

#include "sph/kernels.hpp"

namespace surfsph::coupling {

ParticleSource particle_source(const sph::Particles& P, const grid::CellList& cells) {
  return {P.x, P.z, P.m, P.rho, P.kind, &cells};
}

grid::NodeState classify(const NodeStencil& s, double complete_kernel_sum) {
  if (s.p.empty()) return grid::NodeState::dry;
  return s.kernel_sum >= complete_kernel_sum ? grid::NodeState::interior : grid::NodeState::surface;
}

namespace {

template <class Kernel>
void build_stencil(const Kernel& K, const ParticleSource& src, double xn, double zn, NodeStencil& s) {
  s.clear();
  const double r2_max = K.support() * K.support();
  src.cells->for_each_candidate(xn, zn, [&](int j) {
    if (src.kind[j] != sph::Kind::fluid) return;
    const double rx = xn - src.x[j], rz = zn - src.z[j];
    const double r2 = rx * rx + rz * rz;
    if (r2 >= r2_max) return;
    const double W = K.W(std::sqrt(r2));
    const double VW = src.m[j] / src.rho[j] * W;
    s.p.push_back(j);
    s.W.push_back(W);
    s.VW.push_back(VW);
    s.kernel_sum += VW;
    s.shape_sum += W;
  });
}

template <class Kernel>
void project_with(const Kernel& K, double complete, Interior interior, const ParticleSource& src, const std::vector<std::uint8_t>& solid,
                  const std::vector<ParticleField>& fields, grid::NodeFields& out) {
  const grid::GridSpec& g = out.spec;
  const std::size_t n_nodes = g.nodes();
  out.state.assign(n_nodes, grid::NodeState::dry);
  out.kernel_sum = Eigen::ArrayXd::Zero(static_cast<Eigen::Index>(n_nodes));
  // every field first, then the pointers: add() may grow out.fields and move its members
  for (const ParticleField& f : fields) {
    if (f.values.size() != src.x.size()) throw std::invalid_argument("projector: field '" + f.name + "' has the wrong size");
    out.add(f.name, f.units);
  }
  std::vector<Eigen::ArrayXd*> dst;
  for (const ParticleField& f : fields) {
    grid::NodeField& nf = out.add(f.name, f.units);
    nf.values.setConstant(std::nan(""));
    dst.push_back(&nf.values);
  }
  const double nan = std::nan("");
#pragma omp parallel
  {
    NodeStencil s;  // one per thread, reused node after node: no allocation once warm
#pragma omp for schedule(dynamic, 16)
    for (int k = 0; k < g.nz; ++k)
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t n = g.index(i, k);
        if (!solid.empty() && solid[n]) {
          out.state[n] = grid::NodeState::solid;
          continue;
        }
        build_stencil(K, src, g.x(i), g.z(k), s);
        const grid::NodeState st = classify(s, complete);
        out.state[n] = st;
        out.kernel_sum[n] = s.kernel_sum;
        const double norm = interior == Interior::shepard ? 1.0 / s.kernel_sum : 1.0;
        for (std::size_t f = 0; f < fields.size(); ++f)
          (*dst[f])[n] = st == grid::NodeState::interior ? convolve(s, fields[f].values) * norm
                       : st == grid::NodeState::surface  ? shepard(s, fields[f].values)
                                                         : nan;
      }
  }
}

}  // namespace

Projector::Projector(sph::KernelType kernel, double h, double complete_kernel_sum, Interior interior)
    : kernel_(kernel), h_(h), complete_(complete_kernel_sum), interior_(interior) {
  if (!(complete_kernel_sum > 0 && complete_kernel_sum <= 1.5))
    throw std::invalid_argument("projector: the complete kernel sum threshold must be in (0, 1.5]");
}

void Projector::stencil(const ParticleSource& src, double xn, double zn, NodeStencil& s) const {
  if (kernel_ == sph::KernelType::cubic)
    build_stencil(sph::CubicSpline(h_), src, xn, zn, s);
  else
    build_stencil(sph::Wendland(h_), src, xn, zn, s);
}

void Projector::project(const ParticleSource& src, const std::vector<std::uint8_t>& solid,
                        const std::vector<ParticleField>& fields, grid::NodeFields& out) const {
  if (!src.cells || src.cells->reach_radius() < support() * (1 - 1e-12))
    throw std::invalid_argument("projector: the cell list's cells are smaller than the kernel support");
  if (!solid.empty() && solid.size() != out.spec.nodes()) throw std::invalid_argument("projector: solid mask has the wrong size");
  if (kernel_ == sph::KernelType::cubic)
    project_with(sph::CubicSpline(h_), complete_, interior_, src, solid, fields, out);
  else
    project_with(sph::Wendland(h_), complete_, interior_, src, solid, fields, out);
}

}  // namespace surfsph::coupling
