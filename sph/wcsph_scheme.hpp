#pragma once
// The WCSPH force evaluation for one compile-time combination of terms.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "sph/artificial_viscosity_monaghan1992.hpp"
#include "sph/continuity.hpp"
#include "sph/pressure_gradient.hpp"
#include "sph/scheme.hpp"
#include "sph/vorticity_bonet_lok1999.hpp"

namespace surfsph::sph {

template <class Kernel, class Viscosity, class Diffusion, class Xsph, class Wall>
class WcsphScheme final : public Scheme {
 public:
  WcsphScheme(const SolverConfig& cfg, Kernel k, Viscosity v, Diffusion d, Xsph x, Wall wall, std::string desc)
      : kernel_(k), visc_(v), diff_(d), xsph_(x), wall_(wall), eos_(cfg.rho0, cfg.c0, cfg.gamma),
        h_(cfg.h), eta2_(0.01 * cfg.h * cfg.h), g_(cfg.g), desc_(std::move(desc)) {}

  double support() const override { return kernel_.support(); }
  const char* description() const override { return desc_.c_str(); }

  const std::vector<double>* eddy_viscosity() const override {
    if constexpr (has_stress) return &nu_t_;
    return nullptr;
  }

  void evaluate(const Particles& P, const grid::CellList& cells, Rates& R) override {
    const int n = static_cast<int>(P.size());
    derive(P);
    if constexpr (has_stress) sps_stress(P, cells);
    R.resize(n);
    const ParticleView V = view(P);
    const double radius = kernel_.support();
    double acc2_max = 0.0, dt_cv = std::numeric_limits<double>::infinity();
#pragma omp parallel for schedule(static) reduction(max : acc2_max) reduction(min : dt_cv)
    for (int a = 0; a < n; ++a) {
      const Kind ka = P.kind[a];
      if (ka == Kind::lost) continue;
      if (ka == Kind::wall && !Wall::wall_density_evolves) continue;
      const Self s{a, P.x[a], P.z[a], P.u[a], P.w[a], P.rho[a], p_[a], prho2_[a], cs_[a]};
      Acc acc;
      cells.for_each_neighbour(s.x, s.z, radius, P.x, P.z, a, [&](int b, double rx, double rz, double r2) {
        const Kind kb = V.kind[b];
        if (ka == Kind::wall && kb != Kind::fluid) return;
        const double r = std::sqrt(r2);
        const Pair q{b, rx, rz, r2, r, kernel_.grad_factor(r), s.u - V.u[b], s.w - V.w[b]};
        if (ka == Kind::wall) { wall_.wall_side(V, s, q, acc); return; }
        acc.mu_max = std::max(acc.mu_max, std::abs(h_ * q.u_dot_r() / (r2 + eta2_)));
        if (kb == Kind::fluid) {
          Continuity{}(V, s, q, acc);
          PressureGradient{}(V, s, q, acc);
          visc_(V, s, q, acc);
          if constexpr (Diffusion::active) diff_(V, s, q, acc);
          if constexpr (Xsph::active) xsph_(V, s, q, acc);
        } else {
          wall_.fluid_side(V, s, q, acc, visc_);
        }
      });
      R.drho[a] = acc.drho;
      if (ka == Kind::fluid) {
        R.ax[a] = acc.ax;
        R.az[a] = acc.az - g_;
        R.xu[a] = acc.xu;
        R.xw[a] = acc.xw;
        acc2_max = std::max(acc2_max, R.ax[a] * R.ax[a] + R.az[a] * R.az[a]);
        dt_cv = std::min(dt_cv, h_ / (s.cs + acc.mu_max));
      }
    }
    R.acc_max = std::sqrt(acc2_max);
    R.dt_cv_min = dt_cv;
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
  // Pressure, P/rho^2 and sound speed once per particle, not once per pair.
  void derive(const Particles& P) {
    const int n = static_cast<int>(P.size());
    p_.resize(n); prho2_.resize(n); cs_.resize(n);
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) {
      const double rho = P.rho[a];
      const bool has_p = P.kind[a] == Kind::fluid || (P.kind[a] == Kind::wall && Wall::walls_have_pressure);
      p_[a] = has_p ? eos_.pressure(rho) : 0.0;
      prho2_[a] = p_[a] / (rho * rho);
      cs_[a] = eos_.sound_speed(rho);
    }
  }
  ParticleView view(const Particles& P) const {
    return {P.x.data(), P.z.data(), P.u.data(), P.w.data(), P.rho.data(), P.m.data(), P.nx.data(), P.nz.data(),
            p_.data(), prho2_.data(), cs_.data(), P.kind.data(), txx_.data(), txz_.data(), tzz_.data()};
  }

  static constexpr bool has_stress = requires { Viscosity::needs_stress; };

  // SPS: the velocity gradient of every fluid particle over all its neighbours, then tau/rho.
  void sps_stress(const Particles& P, const grid::CellList& cells) {
    const int n = static_cast<int>(P.size());
    txx_.assign(n, 0.0); txz_.assign(n, 0.0); tzz_.assign(n, 0.0); nu_t_.assign(n, 0.0);
    const double radius = kernel_.support();
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) {
      if (P.kind[a] != Kind::fluid) continue;
      double ux = 0, uz = 0, wx = 0, wz = 0;
      cells.for_each_neighbour(P.x[a], P.z[a], radius, P.x, P.z, a, [&](int b, double rx, double rz, double r2) {
        const double VF = P.m[b] / P.rho[b] * kernel_.grad_factor(std::sqrt(r2));
        const double du = P.u[b] - P.u[a], dw = P.w[b] - P.w[a];
        ux += du * VF * rx; uz += du * VF * rz;
        wx += dw * VF * rx; wz += dw * VF * rz;
      });
      visc_.sps.stress(ux, uz, wx, wz, txx_[a], txz_[a], tzz_[a], nu_t_[a]);
    }
  }

  Kernel kernel_;
  Viscosity visc_;
  Diffusion diff_;
  Xsph xsph_;
  Wall wall_;
  TaitEos eos_;
  double h_, eta2_, g_;
  std::string desc_;
  std::vector<double> p_, prho2_, cs_, filtered_;
  std::vector<double> txx_, txz_, tzz_, nu_t_;  // SPS (empty without it)
};

}  // namespace surfsph::sph
