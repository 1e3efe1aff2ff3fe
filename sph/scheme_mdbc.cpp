// make_scheme's 48 instantiations for mdbc walls (sph/scheme_factory.hpp).
#include "sph/scheme_factory.hpp"

namespace surfsph::sph {
template std::unique_ptr<Scheme> make_scheme_with(const SolverConfig&, const BoundaryMdbcEnglish2021&);
}  // namespace surfsph::sph
