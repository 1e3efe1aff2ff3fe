#pragma once
// make_scheme's work for one boundary treatment (scheme.cpp picks the treatment): resolves the
// other run-time choices of SolverConfig into one WcsphScheme instantiation (2 kernels x 3
// viscosities x 3 diffusions x 2 XSPH). Each treatment's 36 instantiations are compiled in
// their own file (scheme_<wall>.cpp), so that a parallel build shares them out.
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <variant>

#include "sph/boundary_dynamic_crespo2007.hpp"
#include "sph/boundary_mdbc_english2021.hpp"
#include "sph/boundary_repulsive_monaghan_kos1999.hpp"
#include "sph/density_diffusion_antuono2010.hpp"
#include "sph/density_diffusion_fourtakas2019.hpp"
#include "sph/density_diffusion_molteni2009.hpp"
#include "sph/kernels.hpp"
#include "sph/laminar_viscosity_lo_shao2002.hpp"
#include "sph/scheme.hpp"
#include "sph/sps_dalrymple_rogers2006.hpp"
#include "sph/wcsph_scheme.hpp"
#include "sph/xsph_monaghan1989.hpp"

namespace surfsph::sph {

namespace detail {
template <class T>
std::string name_of(const T& term) {
  if constexpr (std::is_same_v<T, ArtificialViscosityMonaghan1992>) return "artificial viscosity (Monaghan 1992)";
  else if constexpr (std::is_same_v<T, LaminarViscosityLoShao2002>) return "laminar viscosity (Lo & Shao 2002)";
  else if constexpr (std::is_same_v<T, LaminarSps>) return "laminar viscosity (Lo & Shao 2002) + SPS (Dalrymple & Rogers 2006)";
  else if constexpr (std::is_same_v<T, DensityDiffusionMolteni2009>) return "density diffusion (Molteni & Colagrossi 2009)";
  else if constexpr (std::is_same_v<T, DensityDiffusionFourtakas2019>) return "density diffusion (Fourtakas et al. 2019)";
  else if constexpr (std::is_same_v<T, DensityDiffusionAntuono2010>)
    return std::isfinite(term.det_full)
               ? "density diffusion (Fourtakas et al. 2019), renormalised as in delta-SPH (Antuono et al. 2010) where the support is cut"
               : "density diffusion, delta-SPH (Antuono et al. 2010)";
  else if constexpr (std::is_same_v<T, NoTerm>) return "";
  else if constexpr (std::is_same_v<T, BoundaryDynamicCrespo2007>) return "dynamic boundary particles (Crespo et al. 2007)";
  else if constexpr (std::is_same_v<T, BoundaryRepulsiveMonaghanKos1999>)
    return term.power == 0 ? "repulsive boundary particles (Monaghan & Kos 1999)"
                           : "repulsive boundary particles (Monaghan & Kos 1999, resting profile q^-" + std::to_string(term.power) + " - 1)";
  else if constexpr (std::is_same_v<T, BoundaryMdbcEnglish2021>) return "modified dynamic boundary particles, mDBC (English et al. 2021)";
  else return std::string("XSPH (Monaghan 1989)");
}
}  // namespace detail

template <class Wall>
std::unique_ptr<Scheme> make_scheme_with(const SolverConfig& c, const Wall& wall) {
  const double diff_coef = 2.0 * c.delta * c.h * c.c0;
  using KernelV = std::variant<CubicSpline, Wendland>;
  using ViscV = std::variant<ArtificialViscosityMonaghan1992, LaminarViscosityLoShao2002, LaminarSps>;
  using DiffV = std::variant<NoTerm, DensityDiffusionMolteni2009, DensityDiffusionFourtakas2019, DensityDiffusionAntuono2010>;

  KernelV kernel = c.kernel == KernelType::cubic ? KernelV{CubicSpline(c.h)} : KernelV{Wendland(c.h)};
  ViscV visc = ViscV{ArtificialViscosityMonaghan1992{c.alpha, c.h}};
  if (c.viscosity == ViscosityType::laminar) visc = LaminarViscosityLoShao2002{c.nu};
  if (c.viscosity == ViscosityType::laminar_sps)
    visc = LaminarSps{{c.nu}, {std::pow(c.sps_cs * c.dx, 2), c.sps_ci * c.dx * c.dx}};
  DiffV diff = NoTerm{};
  if (c.density == DensityTreatment::molteni2009) diff = DensityDiffusionMolteni2009{diff_coef};
  if (c.density == DensityTreatment::fourtakas2019)
    diff = DensityDiffusionFourtakas2019{diff_coef, c.rho0, c.gamma * c.g / (c.c0 * c.c0), 1.0 / c.gamma};
  const DensityDiffusionAntuono2010 renormalised{diff_coef, c.rho0, c.gamma * c.g / (c.c0 * c.c0), 1.0 / c.gamma, c.still_level,
                                                 std::numeric_limits<double>::infinity()};
  if (c.density == DensityTreatment::antuono2010) diff = renormalised;
  if (c.density == DensityTreatment::fourtakas2019 && c.renormalise_where_cut) {  // Fourtakas' inside, δ-SPH's where cut
    DensityDiffusionAntuono2010 d = renormalised;
    d.det_full = DensityDiffusionAntuono2010::det_full_where_cut;
    diff = d;
  }
  const bool xsph_on = c.xsph_eps > 0.0;

  return std::visit(
      [&](auto k, auto v, auto d) -> std::unique_ptr<Scheme> {
        using K = decltype(k);
        using detail::name_of;
        std::string desc = std::string(K::name) + " kernel, " + name_of(v);
        if (!name_of(d).empty()) desc += ", " + name_of(d);
        if (c.density == DensityTreatment::shepard) desc += ", Shepard filter every " + std::to_string(c.shepard_period) + " steps";
        desc += ", " + name_of(wall);
        if (c.shifting == ShiftingType::sun2017) {
          char ma[32];
          std::snprintf(ma, sizeof ma, "%g", c.shifting_mach);
          desc += std::string(", particle shifting (Sun et al. 2017, Ma = ") + ma + ")";
        }
        if (xsph_on) {
          desc += ", XSPH eps=" + std::to_string(c.xsph_eps);
          return std::make_unique<WcsphScheme<K, decltype(v), decltype(d), XsphMonaghan1989<K>, Wall>>(
              c, k, v, d, XsphMonaghan1989<K>{c.xsph_eps, k}, wall, desc);
        }
        return std::make_unique<WcsphScheme<K, decltype(v), decltype(d), NoTerm, Wall>>(c, k, v, d, NoTerm{}, wall, desc);
      },
      kernel, visc, diff);
}

// compiled in scheme_dynamic.cpp, scheme_mdbc.cpp and scheme_repulsive.cpp
extern template std::unique_ptr<Scheme> make_scheme_with(const SolverConfig&, const BoundaryDynamicCrespo2007&);
extern template std::unique_ptr<Scheme> make_scheme_with(const SolverConfig&, const BoundaryMdbcEnglish2021&);
extern template std::unique_ptr<Scheme> make_scheme_with(const SolverConfig&, const BoundaryRepulsiveMonaghanKos1999&);

}  // namespace surfsph::sph
