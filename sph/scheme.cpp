// make_scheme: picks the boundary treatment; the rest of SolverConfig's run-time choices are
// resolved into one WcsphScheme instantiation by make_scheme_with (sph/scheme_factory.hpp).
#include <stdexcept>

#include "sph/scheme_factory.hpp"

namespace surfsph::sph {

std::unique_ptr<Scheme> make_scheme(const SolverConfig& c) {
  if (!(c.h > 0)) throw std::invalid_argument("make_scheme: h must be positive");
  switch (c.wall) {
    case WallType::repulsive:
      return make_scheme_with(c, repulsive_walls(c));
    case WallType::mdbc:
      return make_scheme_with(c, BoundaryMdbcEnglish2021{c.rho0});
    case WallType::dynamic:
      break;
  }
  return make_scheme_with(c, BoundaryDynamicCrespo2007{});
}

}  // namespace surfsph::sph
