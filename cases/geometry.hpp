#pragma once
// Particle set-up of a case: fluid blocks on a dx lattice in hydrostatic balance, and the
// tank (side walls and a piecewise-linear bed) as boundary particles.
#include <string>
#include <vector>

#include "cases/case_config.hpp"
#include "grid/cell_list.hpp"
#include "sph/particles.hpp"

namespace surfsph::cases {

struct Scene {
  sph::Particles particles;
  grid::Box box;               // beyond it a particle is lost
  std::size_t fluid = 0, walls = 0;
};

Scene build_scene(const CaseConfig& c);

// The fluid blocks whose height or length is not a whole number of spacings: their lattice
// stops short of the block's edge (a still-water level lower than the block's top, a gap at
// a wall the water then runs into). One message per side, naming the block.
std::vector<std::string> lattice_warnings(const CaseConfig& c);
// Dynamic and mDBC walls fewer layers thick than the kernel's support reaches from the
// fluid's first row: the wall under-supports the fluid next to it (`check` and `run` warn).
std::vector<std::string> wall_warnings(const CaseConfig& c);

// Fluid particles that are outside the tank (beyond a wall or under the bed).
std::size_t count_outside_tank(const sph::Particles& P, const Geometry& g);

}  // namespace surfsph::cases
