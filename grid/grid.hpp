#pragma once
// The background Cartesian grid: a uniform lattice of nodes in the x-z plane and the
// fields that live on it. The coupling layer fills the fields from the particles; the
// finite-difference operators (finite_difference.hpp) and the analysis layer read them.
//
// Node (i, k) sits at (x0 + i*spacing, z0 + k*spacing) and is stored at n = k*nx + i
// (x fastest), the order of VTK ImageData, so fields go to .vti and HDF5 without copying.
#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace surfsph::grid {

struct GridSpec {
  double x0 = 0, z0 = 0, spacing = 1;
  int nx = 1, nz = 1;
  std::size_t nodes() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(nz); }
  double x(int i) const { return x0 + i * spacing; }
  double z(int k) const { return z0 + k * spacing; }
  std::size_t index(int i, int k) const { return static_cast<std::size_t>(k) * nx + i; }
  // The grid of spacing `spacing` whose nodes cover [x_min, x_max] x [z_min, z_max]
  // (the last node may overshoot by less than one spacing).
  static GridSpec covering(double x_min, double x_max, double z_min, double z_max, double spacing) {
    GridSpec g;
    g.x0 = x_min;
    g.z0 = z_min;
    g.spacing = spacing;
    g.nx = static_cast<int>(std::ceil((x_max - x_min) / spacing - 1e-9)) + 1;
    g.nz = static_cast<int>(std::ceil((z_max - z_min) / spacing - 1e-9)) + 1;
    return g;
  }
};

// What a node holds. Only interior and surface nodes carry values; the others are masked
// (their field values are NaN, never a silent zero).
enum class NodeState : std::uint8_t {
  dry = 0,       // no fluid particle within the kernel support
  interior = 1,  // kernel sum complete: convolution (SPEC §3)
  surface = 2,   // kernel sum truncated (free surface, spray): truncated Shepard average
  solid = 3,     // inside the bed or outside the tank
};
inline bool is_wet(NodeState s) { return s == NodeState::interior || s == NodeState::surface; }

struct NodeField {
  std::string name, units;
  Eigen::ArrayXd values;  // one per node, NaN where the node is not wet
};

// The fields of one grid (or one gauge column) at one time.
struct NodeFields {
  GridSpec spec;
  std::vector<NodeState> state;  // one per node
  Eigen::ArrayXd kernel_sum;     // sum_p (m_p / rho_p) W(r_np): 1 in full water, 0 when dry

  NodeField& add(const std::string& name, const std::string& units) {
    for (NodeField& f : fields)
      if (f.name == name) return f;
    fields.push_back({name, units, Eigen::ArrayXd::Constant(static_cast<Eigen::Index>(spec.nodes()), std::nan(""))});
    return fields.back();
  }
  const NodeField* find(const std::string& name) const {
    for (const NodeField& f : fields)
      if (f.name == name) return &f;
    return nullptr;
  }
  const NodeField& at(const std::string& name) const {
    if (const NodeField* f = find(name)) return *f;
    throw std::out_of_range("grid field '" + name + "' was not computed");
  }
  std::vector<NodeField> fields;
};

}  // namespace surfsph::grid
