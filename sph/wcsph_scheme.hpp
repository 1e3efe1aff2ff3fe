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
    R.resize(n);
    ParticleView V = view(P);
    std::vector<double> boot_xx, boot_xz, boot_zz;  // SPS stress of a first evaluation (else empty)
    if constexpr (has_stress) {
      // the stress of the previous evaluation (lagged by one, as in DualSPHysics); a first
      // evaluation, a restart without it or a rollback computes it from this state
      if (P.tau_xx.size() != P.size()) {
        sps_stress(P, cells, boot_xx, boot_xz, boot_zz);
        V.tau_xx = boot_xx.data(); V.tau_xz = boot_xz.data(); V.tau_zz = boot_zz.data();
      } else {
        V.tau_xx = P.tau_xx.data(); V.tau_xz = P.tau_xz.data(); V.tau_zz = P.tau_zz.data();
      }
      R.tau_xx.resize(n); R.tau_xz.resize(n); R.tau_zz.resize(n); nu_t_.resize(n);
    }
    const double radius = kernel_.support();
    double acc2_max = 0.0, dt_cv = std::numeric_limits<double>::infinity();
    // dynamic: wall particles cost far less than fluid ones, and they are unevenly spread
#pragma omp parallel for schedule(dynamic, 256) reduction(max : acc2_max) reduction(min : dt_cv)
    for (int a = 0; a < n; ++a) {
      const Kind ka = P.kind[a];
      if constexpr (has_stress) { R.tau_xx[a] = R.tau_xz[a] = R.tau_zz[a] = nu_t_[a] = 0.0; }
      if (ka == Kind::lost) continue;
      if (ka == Kind::wall && !Wall::wall_density_evolves) continue;
      const Self s{a, P.x[a], P.z[a], P.u[a], P.w[a], P.rho[a], p_[a], prho2_[a], cs_[a], inv_rho_[a]};
      Acc acc;
      VelocityGradient grad;
      cells.for_each_neighbour(s.x, s.z, radius, P.x, P.z, a, [&](int b, double rx, double rz, double r2) {
        const Kind kb = V.kind[b];
        if (ka == Kind::wall && kb != Kind::fluid) return;
        const double r = std::sqrt(r2);
        const Pair q{b, rx, rz, r2, r, kernel_.grad_factor(r), s.u - V.u[b], s.w - V.w[b], 1.0 / (r2 + eta2_)};
        if (ka == Kind::wall) { wall_.wall_side(V, s, q, acc); return; }
        if constexpr (has_stress) grad.add(V.vol[b] * q.F, q);  // for the next evaluation's SPS stress
        acc.mu_max = std::max(acc.mu_max, std::abs(h_ * q.u_dot_r() * q.inv_r2e));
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
        if constexpr (has_stress)
          visc_.sps.stress(grad.ux, grad.uz, grad.wx, grad.wz, R.tau_xx[a], R.tau_xz[a], R.tau_zz[a], nu_t_[a]);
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
    p_.resize(n); prho2_.resize(n); cs_.resize(n); vol_.resize(n); inv_rho_.resize(n);
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) {
      const double rho = P.rho[a];
      const bool has_p = P.kind[a] == Kind::fluid || (P.kind[a] == Kind::wall && Wall::walls_have_pressure);
      p_[a] = has_p ? eos_.pressure(rho) : 0.0;
      prho2_[a] = p_[a] / (rho * rho);
      cs_[a] = eos_.sound_speed(rho);
      inv_rho_[a] = 1.0 / rho;
      vol_[a] = P.m[a] / rho;
    }

  }
  ParticleView view(const Particles& P) const {
    return {P.x.data(), P.z.data(), P.u.data(), P.w.data(), P.rho.data(), P.m.data(), P.nx.data(), P.nz.data(),
            p_.data(), prho2_.data(), cs_.data(), vol_.data(), inv_rho_.data(), P.kind.data()};
  }

  static constexpr bool has_stress = requires { Viscosity::needs_stress; };

  // The velocity gradient of a fluid particle over all its neighbours (u_b - u_a = -u_ab).
  struct VelocityGradient {
    double ux = 0, uz = 0, wx = 0, wz = 0;
    void add(double VF, const Pair& q) {
      ux -= q.ux * VF * q.rx; uz -= q.ux * VF * q.rz;
      wx -= q.uz * VF * q.rx; wz -= q.uz * VF * q.rz;
    }
  };

  // SPS from the current state in a pass of its own: tau/rho of every fluid particle.
  void sps_stress(const Particles& P, const grid::CellList& cells, std::vector<double>& txx, std::vector<double>& txz,
                  std::vector<double>& tzz) {
    const int n = static_cast<int>(P.size());
    txx.assign(n, 0.0); txz.assign(n, 0.0); tzz.assign(n, 0.0); nu_t_.assign(n, 0.0);
    const double radius = kernel_.support();
#pragma omp parallel for schedule(dynamic, 256)
    for (int a = 0; a < n; ++a) {
      if (P.kind[a] != Kind::fluid) continue;
      VelocityGradient grad;
      cells.for_each_neighbour(P.x[a], P.z[a], radius, P.x, P.z, a, [&](int b, double rx, double rz, double r2) {
        const Pair q{b, rx, rz, r2, 0.0, 0.0, P.u[a] - P.u[b], P.w[a] - P.w[b], 0.0};
        grad.add(vol_[b] * kernel_.grad_factor(std::sqrt(r2)), q);
      });
      visc_.sps.stress(grad.ux, grad.uz, grad.wx, grad.wz, txx[a], txz[a], tzz[a], nu_t_[a]);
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
  std::vector<double> vol_, inv_rho_;  // m/rho, 1/rho
  std::vector<double> nu_t_;           // SPS: eddy viscosity (empty without it)
};

}  // namespace surfsph::sph
