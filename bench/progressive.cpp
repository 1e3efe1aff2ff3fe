// `surfsph-bench progressive`: a small progressive wave along a long flat flume
// (cases/progressive_flume.toml): how much its height falls per wavelength, against the
// analytic viscous rate, per variant of `dissipation` and resolution. The spatial twin of
// the standing wave's loss per period.
//
// Measured per run (progressive_decay):
//  - at each gauge, the mean zero up-crossing H (eta_kernel) over the waves between the
//    arrival of the steady train and that of the wave reflected at the far wall, both at the
//    linear group velocity: t from x / c_g + (ramp + 2) T to (2 L − x) / c_g − T;
//  - κ from the least-squares fit ln H = ln H0 − κ x over the gauges, and the loss per
//    wavelength 1 − e^(−κ λ);
//  - the analytic rates for comparison, a temporal amplitude rate γ turned spatial by c_g:
//    the interior's γ = 2νk² (free-slip walls) and a no-slip bed's Stokes layer
//    γ = √(νω/2) k / sinh 2kd (Mei 1989, § 8.2), loss per wavelength 1 − e^(−γ λ / c_g).
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "analysis/waves.hpp"
#include "app/waves_command.hpp"
#include "bench/bench.hpp"
#include "grid/series_file.hpp"
#include "sph/piston_wavemaker.hpp"

namespace surfsph::bench {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}

ProgressiveDecay progressive_decay(const std::filesystem::path& gauges_h5, const cases::CaseConfig& c) {
  ProgressiveDecay d;
  const double T = c.wavemaker.period, depth = c.still_water_level - c.geometry.bed_z(0.0), g = c.solver.g;
  const double k = sph::wavenumber(T, depth, g), omega = 2 * std::numbers::pi / T;
  d.wavelength = 2 * std::numbers::pi / k;
  d.c_g = sph::group_velocity(T, depth, g);
  // the standing wave's temporal rates at this k, made spatial by c_g
  cases::StandingWave w;
  w.k = k, w.omega = omega, w.d = depth;
  d.loss_viscous = 1 - std::exp(-w.decay_interior(c.solver.nu) * d.wavelength / d.c_g);
  d.loss_bed = 1 - std::exp(-w.decay_bed(c.solver.nu) * d.wavelength / d.c_g);

  const grid::SeriesReader h5(gauges_h5);
  const std::vector<double> t_all = h5.read("t").values;
  const double length = c.geometry.tank_length;
  for (const std::string& name : h5.members("gauges")) {
    const std::string grp = "gauges/" + name;
    const double x = h5.attribute_number(grp, "x_m");
    const double to_x = app::travel_time(c, T, x);
    const double t0 = to_x + (c.wavemaker.ramp_periods + 2) * T, t1 = 2 * app::travel_time(c, T, length) - to_x - T;
    std::vector<double> eta = h5.read(grp + "/eta_kernel").values, t;
    std::size_t n = std::min(t_all.size(), eta.size());
    while (n > 0 && t_all[n - 1] > t1) --n;
    t.assign(t_all.begin(), t_all.begin() + long(n));
    eta.resize(n);
    for (double& e : eta) e -= c.still_water_level;
    ProgressiveDecay::Gauge gd{name, x, nan, 0};
    if (n > 0 && t.back() > t0 + 2 * T) {
      const analysis::WaveStats s = analysis::zero_upcrossing(t, eta, t0);
      gd.H = s.H_mean;
      gd.waves = int(s.waves);
    }
    d.gauges.push_back(gd);
  }
  std::sort(d.gauges.begin(), d.gauges.end(), [](const auto& a, const auto& b) { return a.x < b.x; });
  // ln H = a - kappa x, over the gauges with at least two whole waves
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int m = 0;
  for (const auto& gd : d.gauges)
    if (gd.waves >= 2 && gd.H > 0) {
      sx += gd.x, sy += std::log(gd.H), sxx += gd.x * gd.x, sxy += gd.x * std::log(gd.H);
      ++m;
    }
  d.gauges_used = m;
  if (m >= 3) {
    const double kappa = -(m * sxy - sx * sy) / (m * sxx - sx * sx);
    d.kappa = kappa;
    d.H0 = std::exp((sy + kappa * sx) / m);
    d.loss_per_wavelength = 1 - std::exp(-kappa * d.wavelength);
    double ss = 0;
    for (const auto& gd : d.gauges)
      if (gd.waves >= 2 && gd.H > 0) ss += std::pow(std::log(gd.H) - (std::log(d.H0) - kappa * gd.x), 2);
    d.fit_rms = std::sqrt(ss / m);
  }
  return d;
}

int progressive(const ProgressiveOptions& o) {
  print_header("progressive");
  const std::vector<const DissipationVariant*> chosen = choose_variants(o.variants);
  std::printf("# case %s; each variant is the case file's scheme with the --set keys shown\n", o.case_file.c_str());
  for (const DissipationVariant* v : chosen) {
    std::printf("# %-15s %s", v->name, v->what);
    for (const std::string& k : v->sets) std::printf("  [--set %s]", k.c_str());
    std::printf("\n");
  }
  const std::filesystem::path scratch = std::filesystem::temp_directory_path() / ("surfsph_progressive_" + std::to_string(::getpid()));
  std::printf("%-15s %7s %6s %7s %8s %11s %10s %10s %8s %7s %8s %9s\n", "variant", "dx_m", "d/dx", "fluid", "H0/H", "loss/lambda",
              "visc/lam", "bed_bl/lam", "fit_rms", "gauges", "wall_s", "steps");
  for (const DissipationVariant* v : chosen)
    for (double dx : o.dx) {
      std::optional<cases::CaseConfig> loaded = load_variant_case(o.case_file, v->name, dx, v->sets, o.sets);
      if (!loaded) continue;
      cases::CaseConfig& c = *loaded;
      if (!c.wavemaker.enabled || c.coupling.gauges.gauges.size() < 3)
        throw cases::CaseError(o.case_file + ": needs a [wavemaker] and at least three [gauges] points along the flat bed");
      c.coupling.grid.enabled = false;
      const std::filesystem::path dir = scratch / (std::string(v->name) + "_" + std::to_string(dx));
      std::filesystem::create_directories(dir);
      app::CaseRun run(c, app::RunOptions{.out_dir = dir, .threads = o.threads, .tune_threads = false, .progress = false});
      const app::RunResult r = run.run();
      if (!r.completed()) {
        std::printf("%-15s %7.4f  run %s\n", v->name, dx, r.status.c_str());
        continue;
      }
      const ProgressiveDecay p = progressive_decay(dir / "gauges.h5", c);
      std::printf("%-15s %7.4f %6.1f %7zu %8.4f %11.4f %10.2e %10.2e %8.4f %7d %8.1f %9lld\n", v->name, dx,
                  (c.still_water_level - c.geometry.bed_z(0.0)) / dx, r.fluid, p.H0 / c.wavemaker.height, p.loss_per_wavelength,
                  p.loss_viscous, p.loss_bed, p.fit_rms, p.gauges_used, r.wall_s, static_cast<long long>(r.steps));
      if (o.verbose)
        for (const auto& gd : p.gauges) std::printf("#   %-6s x = %6.3f m  H = %.5f m over %d waves\n", gd.name.c_str(), gd.x, gd.H, gd.waves);
      std::fflush(stdout);
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  std::error_code ec;
  std::filesystem::remove_all(scratch, ec);
  std::printf("# H0/H: the fit's height at x = 0 over the target; loss/lambda: height lost per wavelength (fit of ln H over the "
              "gauges); visc/lam: the analytic loss at nu (interior, free-slip walls); bed_bl/lam: a no-slip bed's Stokes layer; "
              "fit_rms: rms of ln H about the fit\n");
  return 0;
}

}  // namespace surfsph::bench
