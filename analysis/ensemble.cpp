#include "analysis/ensemble.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace surfsph::analysis {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}

int phase_bin(double t, double t_start, double period, int bins) {
  double f = (t - t_start) / period;
  f -= std::floor(f);
  const int b = static_cast<int>(f * bins);
  return b < 0 ? 0 : (b >= bins ? bins - 1 : b);
}

std::vector<double> block_average(const std::vector<double>& t, const std::vector<double>& y, double t0, double dt_block,
                                  std::size_t n_blocks) {
  if (t.size() != y.size()) throw std::invalid_argument("block_average: t and y differ in length");
  std::vector<double> sum(n_blocks, 0.0);
  std::vector<int> n(n_blocks, 0);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(y[i])) continue;
    const double j = std::floor((t[i] - t0) / dt_block);
    if (j < 0 || j >= double(n_blocks)) continue;
    sum[std::size_t(j)] += y[i];
    ++n[std::size_t(j)];
  }
  for (std::size_t j = 0; j < n_blocks; ++j) sum[j] = n[j] ? sum[j] / n[j] : nan;
  return sum;
}

PhaseMean phase_average(const std::vector<double>& blocks, int bins) {
  PhaseMean p{std::vector<double>(bins, 0.0), std::vector<int>(bins, 0)};
  for (std::size_t j = 0; j < blocks.size(); ++j) {
    if (!std::isfinite(blocks[j])) continue;
    p.mean[j % bins] += blocks[j];
    ++p.count[j % bins];
  }
  for (int k = 0; k < bins; ++k) p.mean[k] = p.count[k] ? p.mean[k] / p.count[k] : nan;
  return p;
}

std::vector<double> fluctuation(const std::vector<double>& blocks, const PhaseMean& ens) {
  const std::size_t bins = ens.mean.size();
  std::vector<double> f(blocks.size());
  for (std::size_t j = 0; j < blocks.size(); ++j) f[j] = blocks[j] - ens.mean[j % bins];
  return f;
}

PointTurbulence point_turbulence(const std::vector<double>& t, const std::vector<double>& u, const std::vector<double>& w,
                                 double period, double t_start, int periods, const EnsembleOptions& opt) {
  if (t.size() != u.size() || t.size() != w.size()) throw std::invalid_argument("point_turbulence: t, u and w differ in length");
  if (!(period > 0) || periods < 1 || opt.blocks_per_period < 2) throw std::invalid_argument("point_turbulence: bad period or counts");
  if (t.empty() || t.back() < t_start + periods * period - period / opt.blocks_per_period)
    throw std::invalid_argument("point_turbulence: the series ends before the last period");
  const int B = opt.blocks_per_period;
  const std::size_t n = std::size_t(B) * std::size_t(periods);
  const double dt = period / B;
  PointTurbulence r;
  r.bins = B;
  r.periods = periods;
  r.period = period;
  r.t_start = t_start;
  std::vector<double> ub = block_average(t, u, t_start, dt, n), wb = block_average(t, w, t_start, dt, n);
  for (std::size_t j = 0; j < n; ++j)
    if (!std::isfinite(ub[j]) || !std::isfinite(wb[j])) ub[j] = wb[j] = nan;  // a block counts for both or neither
  const PhaseMean ue = phase_average(ub, B), we = phase_average(wb, B);
  r.u_fluct = fluctuation(ub, ue);
  r.w_fluct = fluctuation(wb, we);
  r.u_ens = ue.mean;
  r.w_ens = we.mean;
  r.count = ue.count;
  r.uu.assign(B, 0.0); r.ww.assign(B, 0.0); r.uw.assign(B, 0.0);
  for (std::size_t j = 0; j < n; ++j) {
    if (!std::isfinite(r.u_fluct[j])) continue;
    r.uu[j % B] += r.u_fluct[j] * r.u_fluct[j];
    r.ww[j % B] += r.w_fluct[j] * r.w_fluct[j];
    r.uw[j % B] += r.u_fluct[j] * r.w_fluct[j];
  }
  double k_sum = 0, u_sum = 0;
  int k_bins = 0;
  for (int k = 0; k < B; ++k) {
    r.phase.push_back((k + 0.5) / B);
    const int c = r.count[k];
    r.uu[k] = c ? r.uu[k] / c : nan;
    r.ww[k] = c ? r.ww[k] / c : nan;
    r.uw[k] = c ? r.uw[k] / c : nan;
    r.k.push_back(opt.transverse_factor * 0.5 * (r.uu[k] + r.ww[k]));
    r.tau_nx.push_back(opt.rho * r.uu[k]);
    r.tau_nz.push_back(opt.rho * r.ww[k]);
    r.tau_ss.push_back(-opt.rho * r.uw[k]);
    if (c) { k_sum += r.k[k]; u_sum += r.u_ens[k]; ++k_bins; }
  }
  r.k_mean = k_bins ? k_sum / k_bins : nan;
  r.u_mean = k_bins ? u_sum / k_bins : nan;
  double sq = 0;
  for (int k = 0; k < B; ++k)
    if (r.count[k]) sq += (r.u_ens[k] - r.u_mean) * (r.u_ens[k] - r.u_mean);
  r.u_rms = k_bins ? std::sqrt(sq / k_bins) : nan;
  return r;
}

ProfileMean profile_mean(const std::vector<double>& u, std::size_t samples, std::size_t nodes, double dz) {
  if (u.size() != samples * nodes) throw std::invalid_argument("profile_mean: u must hold samples x nodes values");
  ProfileMean p;
  p.u_mean.assign(nodes, 0.0);
  p.u_mean_wet.assign(nodes, 0.0);
  p.wet_fraction.assign(nodes, 0.0);
  for (std::size_t k = 0; k < nodes; ++k) {
    double s = 0;
    std::size_t wet = 0;
    for (std::size_t i = 0; i < samples; ++i) {
      const double v = u[i * nodes + k];
      if (std::isfinite(v)) { s += v; ++wet; }
    }
    p.u_mean[k] = samples ? s / double(samples) : nan;
    p.u_mean_wet[k] = wet ? s / double(wet) : nan;
    p.wet_fraction[k] = samples ? double(wet) / double(samples) : 0.0;
    if (samples) p.flux += p.u_mean[k] * dz;
  }
  return p;
}

double normalised_flux(const std::vector<double>& u_ens, int bins, std::size_t nodes) {
  if (u_ens.size() != std::size_t(bins) * nodes) throw std::invalid_argument("normalised_flux: u_ens must hold bins x nodes values");
  double net = 0, gross = 0;
  for (double v : u_ens)
    if (std::isfinite(v)) { net += v; gross += std::abs(v); }
  return gross > 0 ? std::abs(net) / gross : 0.0;
}

}  // namespace surfsph::analysis
