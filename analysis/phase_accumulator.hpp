#pragma once
// Online ensemble statistics at every grid node (SPEC §4, "over the whole grid"): while the
// run goes, each grid sample taken at phase bin k of the wave period adds, at every wet
// node, to per-bin sums
//   n, sum u, sum w, sum u^2, sum w^2, sum u w, sum omega,
// so memory stays nodes x bins x 7 numbers whatever the run's length, and nothing needs the
// history on disk. Dry or solid samples (NaN) do not count: each node and bin keeps its own n.
// The statistics are those of ensemble.hpp, from the sums:
//   u_ens = sum u / n,  <u'^2> = sum u^2 / n - u_ens^2,  <u'w'> = sum uw / n - u_ens w_ens, ...
// The sums are plain doubles, so a checkpoint saves them exactly and a continued run keeps
// adding.
#include <cstddef>
#include <vector>

#include "analysis/ensemble.hpp"

namespace surfsph::analysis {

class PhaseAccumulator {
 public:
  static constexpr int kSums = 7;  // n, u, w, uu, ww, uw, omega
  PhaseAccumulator() = default;
  PhaseAccumulator(std::size_t nodes, int bins, double period, double t_start);

  // One grid sample at time t (ignored before t_start): u, w, omega per node, NaN where not wet.
  void add(double t, const double* u, const double* w, const double* omega);

  struct Fields {
    std::vector<double> u_ens, w_ens, omega_ens, k, tau_nx, tau_nz, tau_ss, count;
  };
  // The statistics of phase bin k, or (bin = -1) averaged over the bins of each node that
  // have samples (period means).
  Fields fields(int bin, const EnsembleOptions& opt) const;

  std::size_t nodes() const { return nodes_; }
  int bins() const { return bins_; }
  double period() const { return period_; }
  double t_start() const { return t_start_; }
  std::size_t samples() const { return samples_; }
  // the raw sums, bin-major then node then sum: for checkpoints
  const std::vector<double>& sums() const { return sums_; }
  void restore(std::vector<double> sums, std::size_t samples);

 private:
  std::size_t nodes_ = 0;
  int bins_ = 0;
  double period_ = 0, t_start_ = 0;
  std::size_t samples_ = 0;
  std::vector<double> sums_;
};

}  // namespace surfsph::analysis
