// make_scheme's 48 instantiations for repulsive walls (sph/scheme_factory.hpp).
#include "sph/scheme_factory.hpp"

namespace surfsph::sph {
template std::unique_ptr<Scheme> make_scheme_with(const SolverConfig&, const BoundaryRepulsiveMonaghanKos1999&);
}  // namespace surfsph::sph
