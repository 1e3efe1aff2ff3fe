#pragma once
// The WCSPH force evaluation for one compile-time combination of terms.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "sph/artificial_viscosity_monaghan1992.hpp"
#include "sph/continuity.hpp"
#include "sph/neighbour_list.hpp"
#include "sph/pressure_gradient.hpp"
#include "sph/scheme.hpp"
#include "sph/shifting_sun2017.hpp"
#include "sph/vorticity_bonet_lok1999.hpp"
#include "sph/wall_containment.hpp"

namespace surfsph::sph {

template <class Kernel, class Viscosity, class Diffusion, class Xsph, class Wall>
class WcsphScheme final : public Scheme {
 public:
  WcsphScheme(const SolverConfig& cfg, Kernel k, Viscosity v, Diffusion d, Xsph x, Wall wall, std::string desc)
      : kernel_(k), visc_(v), diff_(d), xsph_(x), wall_(wall), eos_(cfg.rho0, cfg.c0, cfg.gamma),
        h_(cfg.h), dx_(cfg.dx), eta2_(0.01 * cfg.h * cfg.h), r2_max_(k.support() * k.support()), g_(cfg.g), desc_(std::move(desc)) {}

  double support() const override { return kernel_.support(); }
  bool wall_density_evolves() const override { return Wall::wall_density_evolves; }
  bool walls_store_energy() const override { return has_wall_potential; }
  // Each particle's share in parallel, summed in particle order: the total does not depend
  // on the thread count (an OpenMP reduction's would).
  double wall_energy(const Particles& P, const grid::CellList& cells) const override {
    double e = 0.0;
    if constexpr (has_wall_potential) {
      const int n = static_cast<int>(P.size());
      const double radius = kernel_.support();
      std::vector<double> e_p(n, 0.0);
#pragma omp parallel for schedule(static)
      for (int a = 0; a < n; ++a) {
        if (P.kind[a] != Kind::fluid) continue;
        double phi = 0.0;
        cells.for_each_neighbour(P.x[a], P.z[a], radius, P.x, P.z, a, [&](int b, double rx, double rz, double) {
          if (P.kind[b] == Kind::wall) phi += wall_.potential(rx, rz, P.nx[b], P.nz[b]);
        });
        e_p[a] = P.m[a] * phi;
      }
      for (double v : e_p) e += v;
    }
    return e;
  }
  const char* description() const override { return desc_.c_str(); }

  const std::vector<double>* eddy_viscosity() const override {
    if constexpr (has_stress) return &nu_t_;
    return nullptr;
  }

  // The particles must be in `cells`' order (cells.in_order()), and none may have moved
  // more than half of reach_radius() - support() since the list was built: each
  // particle's candidates are then its build-time cell's rows, contiguous index ranges.
  void evaluate(const Particles& P, const grid::CellList& cells, Rates& R) override {
    const int n = static_cast<int>(P.size());
    if (!cells.in_order() || cells.reach_radius() < kernel_.support())
      throw std::logic_error("WcsphScheme::evaluate: the particles are not in the cell list's order, or its cells are too small");
    derive(P);
    R.resize(n);
    ParticleView V = view(P);
    if constexpr (needs_density_gradient) {
      remove_column(P);
      V.rho_star = rho_star_.data();
      R.grho_x.resize(n); R.grho_z.resize(n);
      // the gradient of the previous evaluation (lagged by one, as the stress; its sums ride in
      // the pair loop); a first evaluation, a restart without it or a rollback gets it from a
      // pass of its own over this state
      if (P.grho_x.size() != P.size() || P.grho_z.size() != P.size()) {
        density_gradient(P, cells);
        V.grho_x = grho_x_.data(); V.grho_z = grho_z_.data();
      } else {
        V.grho_x = P.grho_x.data(); V.grho_z = P.grho_z.data();
      }
    }
    std::vector<double> boot_xx, boot_xz, boot_zz;  // SPS: a first evaluation's stress (else empty)
    if constexpr (has_stress) {
      R.tau_xx.resize(n); R.tau_xz.resize(n); R.tau_zz.resize(n); nu_t_.resize(n);
      // the stress of the previous evaluation (lagged by one, as in DualSPHysics); a first
      // evaluation, a restart without it or a rollback gets it from a pass over this state
      // (the gradient does not depend on the stress): the same loop, so the same bits
      if (P.tau_xx.size() != P.size()) {
        boot_xx.assign(n, 0.0); boot_xz.assign(n, 0.0); boot_zz.assign(n, 0.0);
        V.tau_xx = boot_xx.data(); V.tau_xz = boot_xz.data(); V.tau_zz = boot_zz.data();
        pair_pass(P, cells, V, R);
        boot_xx.swap(R.tau_xx); boot_xz.swap(R.tau_xz); boot_zz.swap(R.tau_zz);
        V.tau_xx = boot_xx.data(); V.tau_xz = boot_xz.data(); V.tau_zz = boot_zz.data();  // swapped buffers
      } else {
        V.tau_xx = P.tau_xx.data(); V.tau_xz = P.tau_xz.data(); V.tau_zz = P.tau_zz.data();
      }
    }
    pair_pass(P, cells, V, R);
  }

  void prepare_walls(Particles& P, const grid::CellList& cells) override {
    if constexpr (Wall::walls_from_ghosts) {
      const int n = static_cast<int>(P.size());
      fluid_.resize(n);
#pragma omp parallel for schedule(static)
      for (int a = 0; a < n; ++a) fluid_[a] = P.kind[a] == Kind::fluid ? 1.0 : 0.0;
      wall_.set_wall_densities(P, fluid_.data(), cells, kernel_);
    }
  }

  int keep_fluid_out_of_walls(Particles& P, const grid::CellList& cells) override {
    int moved = 0;
    if constexpr (Wall::walls_from_ghosts) {
      if (!cells.in_order()) throw std::logic_error("WcsphScheme::keep_fluid_out_of_walls: the particles are not in the cell list's order");
      const int indexed = static_cast<int>(cells.indexed());
      // a fluid particle that had no wall particle within the support at the last evaluation
      // skips the search: to reach a wall surface since, it would have had to cross more
      // than the support in one step (before any evaluation: every one searches). The flag is
      // the last evaluation's, in this order: keep_fluid_out_of_walls runs after a step's evaluation
      const bool known = near_wall_.size() == P.size();
      const double r2_max = r2_max_;
#pragma omp parallel for schedule(static) reduction(+ : moved)
      for (int a = 0; a < indexed; ++a) {
        if (P.kind[a] != Kind::fluid || (known && !near_wall_[a])) continue;
        const int c = cells.cell_at(a);
        int nearest = -1;
        double best = r2_max;
        const grid::CellList::Rows rows = cells.rows_of(c);
        for (int k = 0; k < rows.count; ++k)
          for (int b = rows.first[k]; b < rows.last[k]; ++b) {
            if (P.kind[b] != Kind::wall) continue;
            const double rx = P.x[a] - P.x[b], rz = P.z[a] - P.z[b], r2 = rx * rx + rz * rz;
            if (r2 < best) { best = r2; nearest = b; }
          }
        if (nearest < 0) continue;
        const int b = nearest;
        moved += WallContainment::apply(P.x[a], P.z[a], P.u[a], P.w[a], P.x[b], P.z[b], P.nx[b], P.nz[b], P.u[b], P.w[b]);
      }
    }
    return moved;
  }

  int rest_isolated_fluid(Particles& P) override {
    int rested = 0;
    if constexpr (Wall::walls_from_ghosts) {
      if (isolated_.size() != P.size()) return 0;  // no evaluation yet: after one, every step has its flags
      const int n = static_cast<int>(P.size());
      const double rho0 = eos_.rho0;
#pragma omp parallel for schedule(static) reduction(+ : rested)
      for (int a = 0; a < n; ++a)
        if (isolated_[a] && P.kind[a] == Kind::fluid) { P.rho[a] = rho0; ++rested; }
    }
    return rested;
  }

  void shepard_filter(Particles& P, const grid::CellList& cells) override {
    const int n = static_cast<int>(P.size());
    filtered_.resize(n);
    const double radius = kernel_.support(), w0 = kernel_.W(0.0);
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) {
      filtered_[a] = P.rho[a];
      if (P.kind[a] != Kind::fluid) continue;
      double num = P.m[a] * w0, den = P.m[a] / P.rho[a] * w0;
      cells.for_each_neighbour(P.x[a], P.z[a], radius, P.x, P.z, a, [&](int b, double, double, double r2) {
        const Kind kb = P.kind[b];
        if (kb == Kind::wall && !Wall::walls_in_shepard) return;
        const double W = kernel_.W(std::sqrt(r2));
        num += P.m[b] * W;
        den += P.m[b] / P.rho[b] * W;
      });
      filtered_[a] = num / den;
    }
    P.rho.swap(filtered_);
  }

  // Every shift from the same positions first, then the moves: the result does not depend on
  // the particle order or the thread count.
  void shift_particles(Particles& P, const grid::CellList& cells, double coefficient) override {
    const int n = static_cast<int>(P.size());
    shift_x_.assign(n, 0.0);
    shift_z_.assign(n, 0.0);
    const double radius = kernel_.support();
    const ShiftingSun2017 shifting{coefficient, 1.0 / kernel_.W(dx_)};
    // every fluid particle's sums and λ first: the second loop asks whether a neighbour is on the surface
    shift_sums_.assign(n, ShiftingSun2017::Sums{});
    shift_lambda_.assign(n, 1.0);
    shift_near_wall_.assign(n, 0);
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) {
      if (P.kind[a] != Kind::fluid) continue;
      ShiftingSun2017::Sums& sums = shift_sums_[a];
      cells.for_each_neighbour(P.x[a], P.z[a], radius, P.x, P.z, a, [&](int b, double rx, double rz, double r2) {
        const Kind kb = P.kind[b];
        if (kb == Kind::wall) shift_near_wall_[a] = 1;
        if (kb == Kind::lost || (kb == Kind::wall && !Wall::walls_in_shepard)) return;  // walls without volume
        const double r = std::sqrt(r2);
        sums.add(P.m[b] / P.rho[b], kernel_.W(r), kernel_.grad_factor(r), rx, rz, shifting.inv_w_dx);
      });
      shift_lambda_[a] = ShiftingSun2017::lambda(sums);
    }
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) {
      if (P.kind[a] != Kind::fluid || shift_near_wall_[a]) continue;  // next to a wall: not shifted
      bool near_surface = false;
      cells.for_each_neighbour(P.x[a], P.z[a], radius, P.x, P.z, a, [&](int b, double, double, double) {
        near_surface = near_surface || (P.kind[b] == Kind::fluid && ShiftingSun2017::surface(shift_lambda_[b]));
      });
      shifting.shift(shift_sums_[a], shift_lambda_[a], near_surface, shift_x_[a], shift_z_[a]);
    }
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) {
      P.x[a] += shift_x_[a];
      P.z[a] += shift_z_[a];
    }
  }

  void vorticity(const Particles& P, const grid::CellList& cells, std::vector<double>& omega) override {
    const int n = static_cast<int>(P.size());
    omega.assign(n, 0.0);
    const double radius = kernel_.support();
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) {
      if (P.kind[a] != Kind::fluid) continue;
      VorticityBonetLok1999 o;
      cells.for_each_neighbour(P.x[a], P.z[a], radius, P.x, P.z, a, [&](int b, double rx, double rz, double r2) {
        if (P.kind[b] != Kind::fluid) return;
        o.add(P.m[b] / P.rho[b], kernel_.grad_factor(std::sqrt(r2)), rx, rz, P.u[b] - P.u[a], P.w[b] - P.w[a]);
      });
      omega[a] = o.omega();
    }
  }

 private:
  // Every particle's rates from one loop over its candidate rows (R sized by the caller).
  // Fluid particles gather their neighbours into a list (fluid_rates) and sum their terms over
  // it in SIMD (fluid_sums); dynamic wall particles sum their continuity in SIMD (wall_rates).
  void pair_pass(const Particles& P, const grid::CellList& cells, const ParticleView& V, Rates& R) {
    const int n = static_cast<int>(P.size());
    const int indexed = static_cast<int>(cells.indexed());
    double acc2_max = 0.0, dt_cv = std::numeric_limits<double>::infinity();
    if constexpr (Wall::walls_from_ghosts) { near_wall_.assign(n, 0); isolated_.assign(n, 0); }
    // static: each thread takes the contiguous half of the (cell-sorted) particles that the
    // integrator's static loops gave it, so it mostly reads lines its own core wrote. Dynamic
    // chunks balance the cheaper wall particles better but have each core read half its
    // particles from the other's cache, which costs more than they save.
#pragma omp parallel for schedule(static) reduction(max : acc2_max) reduction(min : dt_cv)
    for (int a = 0; a < n; ++a) {
      const Kind ka = P.kind[a];
      if constexpr (has_stress) { R.tau_xx[a] = R.tau_xz[a] = R.tau_zz[a] = nu_t_[a] = 0.0; }
      if constexpr (needs_density_gradient) { R.grho_x[a] = R.grho_z[a] = 0.0; }
      if (ka == Kind::lost || a >= indexed || (ka == Kind::wall && !Wall::wall_density_evolves)) {
        R.ax[a] = R.az[a] = R.drho[a] = R.xu[a] = R.xw[a] = 0.0;  // no rates (R is not zero-filled)
        continue;
      }
      const Self s{a, P.x[a], P.z[a], P.u[a], P.w[a], P.rho[a], p_[a], prho2_[a], cs_[a], inv_rho_[a]};
      Acc acc;
      Gradients grad;
      if (ka == Kind::wall) wall_rates(V, s, cells, n, acc);
      else fluid_rates(V, s, cells, acc, grad);
      R.drho[a] = acc.drho;
      if constexpr (Wall::walls_from_ghosts) {
        near_wall_[a] = acc.walls > 0;
        isolated_[a] = ka == Kind::fluid && acc.fluids == 0;
      }
      if (ka == Kind::fluid) {
        R.ax[a] = acc.ax;
        R.az[a] = acc.az - g_;
        R.xu[a] = acc.xu;
        R.xw[a] = acc.xw;
        acc2_max = std::max(acc2_max, R.ax[a] * R.ax[a] + R.az[a] * R.az[a]);
        dt_cv = std::min(dt_cv, h_ / (s.cs + acc.mu_max));
        if constexpr (has_stress)
          visc_.sps.stress(grad.ux, grad.uz, grad.wx, grad.wz, R.tau_xx[a], R.tau_xz[a], R.tau_zz[a], nu_t_[a]);
        if constexpr (needs_density_gradient) diff_.gradient(grad.rho, R.grho_x[a], R.grho_z[a]);
      } else {
        R.ax[a] = R.az[a] = R.xu[a] = R.xw[a] = 0.0;  // a wall: continuity only
      }
    }
    R.acc_max = std::sqrt(acc2_max);
    R.dt_cv_min = dt_cv;
  }

  // What a fluid particle's pair loop sums for the next evaluation: the velocity gradient over
  // all its neighbours, sum_b V_b (u_b - u_a) grad_a W (SPS), and the renormalised density
  // gradient's sums over its fluid neighbours (δ-SPH diffusion).
  struct Gradients {
    double ux = 0, uz = 0, wx = 0, wz = 0;
    DensityGradientSums rho;
  };

  // SIMD width of the pair loops (doubles in one AVX2 or AVX-512 register). Neighbour lists are padded
  // to whole blocks of it; wall particles' loops run over each row of candidates rounded up
  // to whole blocks (the extra lanes are real particles, a row at the end of the arrays
  // starts early, and count for nothing), so that no scalar remainder loop runs.
  static constexpr int lanes = simd_lanes;
  // 64-bit indices everywhere in a SIMD loop (lists, Pair::b): lanes as wide as the doubles.
  // With any 32-bit index GCC runs the loop 8 wide (two registers per double): a list of 4 mod 8
  // then goes to its scalar remainder loop, and the wall masks widen.
  using Index = ListIndex;
  struct Span {
    Index start, end;  // the loop's range: [first, last) rounded up to whole blocks, within [0, n)
  };
  static Span padded(Index first, Index last, Index n) {
    const Index count = std::min((last - first + lanes - 1) / lanes * lanes, n);
    const Index start = std::min(first, n - count);
    return {start, start + count};
  }

  // The sums of one fluid particle over a list of neighbours.
  struct FluidSums {
    double ax = 0, az = 0, drho = 0, xu = 0, xw = 0, mu = 0, gux = 0, guz = 0, gwx = 0, gwz = 0, walls = 0, fluids = 0;
    DensityGradientSums rho;
  };

  // Fluid particle a against the neighbours nb[0, m) (m a multiple of `lanes`; entries equal
  // to a are padding and count for nothing), in one SIMD loop that gathers their fields.
  // Fluid-only terms are weighted by the neighbour's 0/1 `fluid`, not branched on. The sums
  // are in a fixed order (the vector reduction), so results do not depend on the thread count.
  FluidSums fluid_sums(const ParticleView& view, const Self& self, const Index* nb, int m) const {
    // local copies: loads through `this`, `view` or `self` inside the loop stop its vectorisation
    const Self s = self;
    const ParticleView V = view;
    const double eta2 = eta2_, h = h_;
    const Kernel kernel = kernel_;
    const Viscosity visc = visc_;
    const Diffusion diff = diff_;
    const Xsph xsph = xsph_;
    const Index a = s.a;
    double ax = 0, az = 0, drho = 0, xu = 0, xw = 0, mu = 0, gux = 0, guz = 0, gwx = 0, gwz = 0, walls = 0, fluids = 0;
    double mxx = 0, mxz = 0, mzz = 0, gx = 0, gz = 0;
    const double rho_star_a = needs_density_gradient ? V.rho_star[a] : 0.0;
#pragma omp simd reduction(+ : ax, az, drho, xu, xw, gux, guz, gwx, gwz, walls, fluids, mxx, mxz, mzz, gx, gz) reduction(max : mu)
    for (int j = 0; j < m; ++j) {
      const Index b = nb[j];
      const double rx = s.x - V.x[b], rz = s.z - V.z[b], r2 = rx * rx + rz * rz;
      const double live = b != a ? 1.0 : 0.0;  // a factor: a conditional load would stop the gathers
      const double r = std::sqrt(r2), F = kernel.grad_factor(r);
      const Pair q{b, rx, rz, r2, r, live * F, s.u - V.u[b], s.w - V.w[b], 1.0 / (r2 + eta2)};
      Acc all, fluid_only;  // terms of every neighbour (dynamic walls included); of fluid ones only
      Continuity{}(V, s, q, all);
      PressureGradient{}(V, s, q, all);
      visc(V, s, q, all);
      if constexpr (Diffusion::active) diff(V, s, q, fluid_only);
      if constexpr (Xsph::active) xsph(V, s, q, fluid_only);
      const double fl = live * V.fluid[b];
      if constexpr (Wall::walls_from_ghosts) {  // what keep_fluid_out_of_walls and rest_isolated_fluid read
        walls += live - fl;  // a neighbour that is not fluid: a wall particle (lost ones are not in the rows)
        fluids += fl;
      }
      if constexpr (Wall::walls_as_fluid) {
        ax += all.ax + fl * fluid_only.ax; az += all.az + fl * fluid_only.az; drho += all.drho + fl * fluid_only.drho;
      } else {
        ax += fl * (all.ax + fluid_only.ax); az += fl * (all.az + fluid_only.az); drho += fl * (all.drho + fluid_only.drho);
      }
      xu += fl * fluid_only.xu; xw += fl * fluid_only.xw;
      mu = std::max(mu, live * std::abs(h * q.u_dot_r() * q.inv_r2e));
      if constexpr (has_stress) {  // grad u over every neighbour, for the next evaluation's SPS stress
        const double VF = V.vol[b] * q.F;
        gux -= q.ux * VF * rx; guz -= q.ux * VF * rz; gwx -= q.uz * VF * rx; gwz -= q.uz * VF * rz;
      }
      if constexpr (needs_density_gradient)  // over fluid neighbours, for the next evaluation's diffusion
        Diffusion::add(fl * V.vol[b] * q.F, rx, rz, V.rho_star[b] - rho_star_a, mxx, mxz, mzz, gx, gz);
    }
    return {ax, az, drho, xu, xw, mu, gux, guz, gwx, gwz, walls, fluids, {mxx, mxz, mzz, gx, gz}};
  }

  // Fluid particle a: its neighbours within the support, gathered from its rows into a short
  // list (append_in_support), then their terms in SIMD over the list (fluid_sums).
  void fluid_rates(const ParticleView& V, const Self& s, const grid::CellList& cells, Acc& acc,
                   Gradients& grad) const {
    auto take = [&](const Index* nb, int m) {
      const FluidSums f = fluid_sums(V, s, nb, m);
      acc.ax += f.ax; acc.az += f.az; acc.drho += f.drho; acc.xu += f.xu; acc.xw += f.xw;
      acc.mu_max = std::max(acc.mu_max, f.mu);
      acc.walls += f.walls;
      acc.fluids += f.fluids;
      grad.ux += f.gux; grad.uz += f.guz; grad.wx += f.gwx; grad.wz += f.gwz;
      if constexpr (needs_density_gradient) grad.rho += f.rho;
    };
    if constexpr (Wall::walls_as_fluid) {
      for_each_batch(V, cells, s.a, take);
    } else {
      constexpr int capacity = 128;
      Index nb[capacity];
      int m = 0;
      auto flush = [&] {
        while (m % lanes) nb[m++] = s.a;  // padding
        take(nb, m);
        m = 0;
      };
      const double r2_max = r2_max_, x = s.x, z = s.z;
      const grid::CellList::Rows rows = cells.rows_of(cells.cell_at(s.a));
      for (int k = 0; k < rows.count; ++k)
        for (int b = rows.first[k]; b < rows.last[k]; ++b) {
          const double rx = x - V.x[b], rz = z - V.z[b];
          if (rx * rx + rz * rz >= r2_max || b == s.a) continue;
          if (V.kind[b] == Kind::wall) {  // repulsive walls: their own force, scalar (few pairs);
            const double r2 = rx * rx + rz * rz, r = std::sqrt(r2);  // the list adds only grad u and mu
            const Pair q{b, rx, rz, r2, r, kernel_.grad_factor(r), s.u - V.u[b], s.w - V.w[b], 1.0 / (r2 + eta2_)};
            wall_.fluid_side(V, s, q, acc, visc_);
          }
          nb[m++] = b;
          if (m == capacity) flush();
        }
      flush();
    }
  }

  // Particle a's neighbours within the support (a itself left out), gathered from its rows in
  // SIMD (append_in_support) a chunk at a time into lists padded with a to whole blocks of
  // `lanes`; take(nb, m) sums each list (several when they are long, one possibly empty).
  template <class Take>
  void for_each_batch(const ParticleView& V, const grid::CellList& cells, Index a, Take&& take) const {
    constexpr int capacity = 128, chunk = 32;  // capacity a multiple of lanes
    Index nb[capacity];
    int m = 0;
    auto flush = [&] {
      while (m % lanes) nb[m++] = a;  // padding
      take(static_cast<const Index*>(nb), m);
      m = 0;
    };
    const double r2_max = r2_max_, x = V.x[a], z = V.z[a];
    const grid::CellList::Rows rows = cells.rows_of(cells.cell_at(a));
    for (int k = 0; k < rows.count; ++k)
      for (Index lo = rows.first[k]; lo < rows.last[k]; lo += chunk) {
        const Index hi = std::min<Index>(lo + chunk, rows.last[k]);
        if (m + chunk + lanes > capacity) flush();  // room for a whole chunk and its last store (append_overrun)
        m = append_in_support(V.x, V.z, x, z, r2_max, a, lo, hi, nb, m);
      }
    flush();
  }

  // Wall particle a (dynamic walls): its continuity with fluid neighbours, in SIMD over each row
  // of candidates (padded as `lanes` says); a lane outside the support, the row or a itself gets F = 0.
  void wall_rates(const ParticleView& view, const Self& self, const grid::CellList& cells, int n, Acc& acc) const {
    const Self s = self;
    const ParticleView V = view;
    const double r2_max = r2_max_;
    const Kernel kernel = kernel_;
    const Wall wall = wall_;
    const grid::CellList::Rows rows = cells.rows_of(cells.cell_at(s.a));
    for (int k = 0; k < rows.count; ++k) {
      const Index first = rows.first[k], last = rows.last[k], a = s.a;
      const Span span = padded(first, last, n);
      double drho = 0;
#pragma omp simd reduction(+ : drho)
      for (Index b = span.start; b < span.end; ++b) {
        const double rx = s.x - V.x[b], rz = s.z - V.z[b], r2 = rx * rx + rz * rz;
        const bool in = (r2 < r2_max) & (b >= first) & (b < last) & (b != a);
        const double r = std::sqrt(r2), F = kernel.grad_factor(r);
        const Pair q{b, rx, rz, r2, r, in ? F : 0.0, s.u - V.u[b], s.w - V.w[b], 0.0};
        Acc d;
        wall.wall_side(V, s, q, d);
        drho += V.fluid[b] * d.drho;
      }
      acc.drho += drho;
    }
  }

  // δ-SPH diffusion: rho* = rho - rho^H(z), once per particle.
  void remove_column(const Particles& P) {
    const int n = static_cast<int>(P.size());
    rho_star_.resize(n);
    const Diffusion diff = diff_;
    const double* __restrict rho = P.rho.data();
    const double* __restrict z = P.z.data();
    double* __restrict out = rho_star_.data();
    if (eos_.gamma != 7.0) {
#pragma omp parallel for schedule(static)
      for (int a = 0; a < n; ++a) out[a] = rho[a] - diff.column(z[a]);
      return;
    }
#pragma omp parallel for simd schedule(static)
    for (int a = 0; a < n; ++a) out[a] = rho[a] - diff.column7(diff.column_base(z[a]));
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a)  // far above the still level (a splash), std::pow
      if (!Diffusion::column7_holds(diff.column_base(z[a]))) out[a] = rho[a] - diff.column(z[a]);
  }
  // δ-SPH diffusion without a lagged gradient: every fluid particle's renormalised gradient of
  // rho* (remove_column first) over its fluid neighbours, in a pass before the pair loop.
  void density_gradient(const Particles& P, const grid::CellList& cells) {
    const int n = static_cast<int>(P.size());
    const int indexed = static_cast<int>(cells.indexed());
    grho_x_.assign(n, 0.0);
    grho_z_.assign(n, 0.0);
    ParticleView V = view(P);
    V.rho_star = rho_star_.data();
#pragma omp parallel for schedule(static)
    for (int a = 0; a < indexed; ++a) {
      if (P.kind[a] != Kind::fluid) continue;
      DensityGradientSums sums;
      for_each_batch(V, cells, a, [&](const Index* nb, int m) { gradient_sums(V, a, nb, m, sums); });
      diff_.gradient(sums, grho_x_[a], grho_z_[a]);
    }
  }
  template <class Sums>
  void gradient_sums(const ParticleView& view, Index a, const Index* nb, int m, Sums& out) const {
    const ParticleView V = view;
    const Kernel kernel = kernel_;
    const double xa = V.x[a], za = V.z[a], rho_a = V.rho_star[a];
    double mxx = 0, mxz = 0, mzz = 0, gx = 0, gz = 0;
#pragma omp simd reduction(+ : mxx, mxz, mzz, gx, gz)
    for (int j = 0; j < m; ++j) {
      const Index b = nb[j];
      const double rx = xa - V.x[b], rz = za - V.z[b], r = std::sqrt(rx * rx + rz * rz);
      const double w = b != a ? V.fluid[b] : 0.0;  // fluid neighbours only; padding counts for nothing
      Diffusion::add(w * V.vol[b] * kernel.grad_factor(r), rx, rz, V.rho_star[b] - rho_a, mxx, mxz, mzz, gx, gz);
    }
    out += {mxx, mxz, mzz, gx, gz};
  }

  // Pressure, P/rho^2 and sound speed once per particle, not once per pair.
  void derive(const Particles& P) {
    const int n = static_cast<int>(P.size());
    p_.resize(n); prho2_.resize(n); cs_.resize(n); vol_.resize(n); inv_rho_.resize(n); fluid_.resize(n);
    if (eos_.gamma == 7.0) derive_with<true>(P);
    else derive_with<false>(P);
  }
  // In SIMD over restrict pointers where the EOS allows (gamma = 7: no call to std::pow): as a
  // scalar loop its four divisions are a noticeable part of a step. The particle kinds, one byte
  // each, stop GCC from vectorising the double arithmetic, so they get a second loop.
  template <bool gamma7>
  void derive_with(const Particles& P) {
    const int n = static_cast<int>(P.size());
    const TaitEos eos = eos_;
    const double* __restrict rho_p = P.rho.data();
    const double* __restrict m_p = P.m.data();
    const Kind* __restrict kind_p = P.kind.data();
    double* __restrict p = p_.data();
    double* __restrict prho2 = prho2_.data();
    double* __restrict cs = cs_.data();
    double* __restrict inv_rho = inv_rho_.data();
    double* __restrict vol = vol_.data();
    double* __restrict fluid = fluid_.data();
#pragma omp parallel
    {
#pragma omp for simd schedule(static)
      for (int a = 0; a < n; ++a) {
        const double rho = rho_p[a];
        double pa, ca;
        if constexpr (gamma7) { pa = eos.pressure7(rho); ca = eos.sound_speed7(rho); }
        else { pa = eos.pressure(rho); ca = eos.sound_speed(rho); }
        p[a] = pa;
        prho2[a] = pa / (rho * rho);
        cs[a] = ca;
        inv_rho[a] = 1.0 / rho;
        vol[a] = m_p[a] / rho;
      }
#pragma omp for schedule(static)
      for (int a = 0; a < n; ++a) {
        const Kind k = kind_p[a];
        fluid[a] = k == Kind::fluid ? 1.0 : 0.0;
        if (!(k == Kind::fluid || (k == Kind::wall && Wall::walls_have_pressure))) p[a] = prho2[a] = 0.0;
      }
    }
  }

  ParticleView view(const Particles& P) const {
    return {P.x.data(), P.z.data(), P.u.data(), P.w.data(), P.rho.data(), P.m.data(), P.nx.data(), P.nz.data(),
            p_.data(), prho2_.data(), cs_.data(), vol_.data(), inv_rho_.data(), fluid_.data(), P.kind.data()};
  }

  static constexpr bool has_stress = requires { Viscosity::needs_stress; };
  static constexpr bool needs_density_gradient = requires { Diffusion::needs_density_gradient; };
  static constexpr bool has_wall_potential = requires(const Wall& w) { w.potential(0.0, 0.0, 0.0, 0.0); };


  Kernel kernel_;
  Viscosity visc_;
  Diffusion diff_;
  Xsph xsph_;
  Wall wall_;
  TaitEos eos_;
  double h_, dx_, eta2_, r2_max_, g_;
  std::string desc_;
  std::vector<double> p_, prho2_, cs_, filtered_, shift_x_, shift_z_, shift_lambda_;
  std::vector<ShiftingSun2017::Sums> shift_sums_;
  std::vector<std::uint8_t> shift_near_wall_;  // a wall particle in the support
  std::vector<double> vol_, inv_rho_;  // m/rho, 1/rho
  std::vector<double> fluid_;          // 1 fluid, 0 otherwise
  std::vector<double> nu_t_;           // SPS: eddy viscosity (empty without it)
  std::vector<double> grho_x_, grho_z_, rho_star_;  // δ-SPH diffusion: a boot pass's gradient of rho - rho^H(z), and rho - rho^H(z)
  std::vector<std::uint8_t> near_wall_;  // a wall particle within the support at the last evaluation (mDBC)
  std::vector<std::uint8_t> isolated_;   // a fluid particle with no fluid neighbour at the last evaluation (mDBC)
};

}  // namespace surfsph::sph
