#include "analysis/phase_accumulator.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace surfsph::analysis {

PhaseAccumulator::PhaseAccumulator(std::size_t nodes, int bins, double period, double t_start)
    : nodes_(nodes), bins_(bins), period_(period), t_start_(t_start), sums_(nodes * std::size_t(bins) * kSums, 0.0) {
  if (bins < 1 || !(period > 0)) throw std::invalid_argument("PhaseAccumulator: bins must be >= 1 and the period > 0");
}

void PhaseAccumulator::add(double t, const double* u, const double* w, const double* omega) {
  if (t < t_start_ - 1e-12) return;
  const int k = phase_bin(t, t_start_, period_, bins_);
  double* s = sums_.data() + std::size_t(k) * nodes_ * kSums;
  for (std::size_t n = 0; n < nodes_; ++n, s += kSums) {
    const double un = u[n], wn = w[n], on = omega ? omega[n] : 0.0;
    if (!std::isfinite(un) || !std::isfinite(wn) || !std::isfinite(on)) continue;
    s[0] += 1;
    s[1] += un;
    s[2] += wn;
    s[3] += un * un;
    s[4] += wn * wn;
    s[5] += un * wn;
    s[6] += on;
  }
  ++samples_;
}

PhaseAccumulator::Fields PhaseAccumulator::fields(int bin, const EnsembleOptions& opt) const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Fields f;
  for (auto* v : {&f.u_ens, &f.w_ens, &f.omega_ens, &f.k, &f.tau_nx, &f.tau_nz, &f.tau_ss, &f.count}) v->assign(nodes_, 0.0);
  const int first = bin < 0 ? 0 : bin, last = bin < 0 ? bins_ - 1 : bin;
  std::vector<double> used(nodes_, 0.0);
  for (int k = first; k <= last; ++k) {
    const double* s = sums_.data() + std::size_t(k) * nodes_ * kSums;
    for (std::size_t n = 0; n < nodes_; ++n, s += kSums) {
      const double c = s[0];
      if (c <= 0) continue;
      const double u = s[1] / c, w = s[2] / c;
      // variances from sums; clamp the rounding below zero of a constant signal
      const double uu = std::max(0.0, s[3] / c - u * u), ww = std::max(0.0, s[4] / c - w * w), uw = s[5] / c - u * w;
      f.u_ens[n] += u;
      f.w_ens[n] += w;
      f.omega_ens[n] += s[6] / c;
      f.k[n] += opt.transverse_factor * 0.5 * (uu + ww);
      f.tau_nx[n] += opt.rho * uu;
      f.tau_nz[n] += opt.rho * ww;
      f.tau_ss[n] += -opt.rho * uw;
      f.count[n] += c;
      used[n] += 1;
    }
  }
  for (std::size_t n = 0; n < nodes_; ++n) {
    const double u = used[n];
    for (auto* v : {&f.u_ens, &f.w_ens, &f.omega_ens, &f.k, &f.tau_nx, &f.tau_nz, &f.tau_ss}) (*v)[n] = u > 0 ? (*v)[n] / u : nan;
  }
  return f;
}

void PhaseAccumulator::restore(std::vector<double> sums, std::size_t samples) {
  if (sums.size() != sums_.size()) throw std::invalid_argument("PhaseAccumulator: the saved sums do not match this grid and bin count");
  sums_ = std::move(sums);
  samples_ = samples;
}

}  // namespace surfsph::analysis
