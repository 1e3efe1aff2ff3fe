// `surfsph-bench dissipation`: how much a small standing wave loses per period, against the
// analytic viscous rate, for each boundary treatment and each dissipative or regularising
// term, at several resolutions (cases/standing_wave.toml, cases/standing_wave.hpp). A
// criterion for the flume's scheme that knows nothing of its break point.
//
// Measured per run (standing_wave_decay):
//  - the amplitude decay rate γ = −½ d ln K_max/dt from the kinetic energy at its maxima (two
//    per period, where the surface is flat and the wave's energy is all kinetic; at t = 0 it
//    is the linear wave's ρ g a² L / 4), and the loss per period 1 − e^(−γT);
//  - the period, from the times of those maxima;
//  - the drift of the total energy over the run, in units of the wave's: where nothing
//    injects energy it can only fall (docs/validation/dissipation.md: what the walls do);
//  - the velocity noise at the end: the rms over the fluid of u − C U(x), (U, W) the linear
//    mode's velocity shape and C its least-squares amplitude, over a ω with a = a(0) e^(−γt).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "bench/bench.hpp"

namespace surfsph::bench {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}

StandingWaveDecay standing_wave_decay(const app::RunResult& r, const sph::Particles& P, const cases::StandingWave& w, double rho0,
                                      double g, double length) {
  StandingWaveDecay s;
  const std::vector<app::DiagnosticsRow>& rows = r.diagnostics;
  if (rows.size() < 3) return s;
  const double rest = rows.front().d.potential + rows.front().d.internal;
  s.energy_linear = rho0 * g * w.a * w.a * length / 4.0;
  s.energy_start = rows.front().d.total() - rest;
  s.energy_end = rows.back().d.total() - rest;
  s.total_drift = s.energy_start > 0 ? (rows.back().d.total() - rows.front().d.total()) / s.energy_start : nan;
  const double T_lin = w.period();
  s.period_linear = T_lin;
  // kinetic-energy maxima (two per period, where the surface is flat and the wave's energy
  // is all kinetic): parabolic through each local maximum and its neighbours, kept at least
  // a quarter period apart (noise makes small local maxima)
  // a maximum must also lie above the mean kinetic energy: the wiggles near the minima do not
  double k_mean = 0;
  for (const app::DiagnosticsRow& row : rows) k_mean += row.d.kinetic / double(rows.size());
  std::vector<double> t_peak, k_peak;
  for (std::size_t i = 1; i + 1 < rows.size(); ++i) {
    const double k0 = rows[i - 1].d.kinetic, k1 = rows[i].d.kinetic, k2 = rows[i + 1].d.kinetic;
    if (!(k1 > k0 && k1 >= k2 && k1 > k_mean)) continue;
    const double h = 0.5 * (rows[i + 1].t - rows[i - 1].t), den = k0 - 2 * k1 + k2;
    const double off = den != 0 ? 0.5 * (k0 - k2) / den : 0.0;  // in units of h, within [-1/2, 1/2]
    const double t = rows[i].t + off * h, k = k1 - 0.25 * (k0 - k2) * off;
    if (!t_peak.empty() && t - t_peak.back() < 0.25 * T_lin) {
      if (k > k_peak.back()) t_peak.back() = t, k_peak.back() = k;
      continue;
    }
    t_peak.push_back(t);
    k_peak.push_back(k);
  }
  // the start is a maximum by construction (unless the first one found is it)
  if (t_peak.empty() || t_peak.front() - rows.front().t > 0.25 * T_lin) {
    t_peak.insert(t_peak.begin(), rows.front().t);
    k_peak.insert(k_peak.begin(), rows.front().d.kinetic);
  }
  if (t_peak.size() >= 3) {
    s.period = 2.0 * (t_peak.back() - t_peak.front()) / double(t_peak.size() - 1);
    // amplitude ~ sqrt(KE at its maxima): gamma = -1/2 d ln KE_max / dt, least squares
    double st = 0, sy = 0, stt = 0, sty = 0;
    const double n = double(t_peak.size());
    for (std::size_t i = 0; i < t_peak.size(); ++i) {
      const double y = std::log(k_peak[i]);
      st += t_peak[i]; sy += y; stt += t_peak[i] * t_peak[i]; sty += t_peak[i] * y;
    }
    s.gamma = -0.5 * (n * sty - st * sy) / (n * stt - st * st);
  }
  s.loss_per_period = 1.0 - std::exp(-s.gamma * T_lin);
  // velocity noise against the mode's shape: the residual of the least-squares fit C from
  // three sums, Σ m |u − C U|² = Σ m |u|² − C Σ m u·U
  double uU = 0, UU = 0, uu = 0, mass = 0;
  for (std::size_t a = 0; a < P.size(); ++a) {
    if (P.kind[a] != sph::Kind::fluid) continue;
    double U, W;
    w.velocity(P.x[a], P.z[a], 0.0, U, W);
    uU += P.m[a] * (P.u[a] * U + P.w[a] * W);
    UU += P.m[a] * (U * U + W * W);
    uu += P.m[a] * (P.u[a] * P.u[a] + P.w[a] * P.w[a]);
    mass += P.m[a];
  }
  const double C = UU > 0 ? uU / UU : 0.0, res = std::max(0.0, uu - C * uU);
  // the amplitude at the end from the start's and the measured decay (the total energy also
  // holds what the walls pump in: dE_tot)
  const double t_end = rows.back().t;
  const double a_end = std::isfinite(s.gamma) ? std::sqrt(s.energy_start * 4.0 / (rho0 * g * length)) * std::exp(-s.gamma * t_end) : nan;
  s.noise = mass > 0 ? std::sqrt(res / mass) / (a_end * w.omega) : nan;
  return s;
}

// The case file's scheme (the flume's) first, then one change at a time.
const std::vector<DissipationVariant>& dissipation_variants() {
  static const std::vector<DissipationVariant> v = {
      {"flume", "the case file's (the flume's): h = 1.72 dx, mDBC walls (4 layers), laminar + SPS (C_s 0.12), Fourtakas delta 0.1", {}},
      {"leapfrog", "the kick-drift-kick leapfrog (one force evaluation per step)", {"time.integrator=\"leapfrog\""}},
      {"verlet", "the Verlet integrator (one force evaluation per step)", {"time.integrator=\"verlet\""}},
      {"h13_dynamic", "the flume's scheme before issue 23: h = 1.3 dx, dynamic walls (2 layers)",
       {"sph.dx_over_h=0.77", "boundary.type=\"dynamic\"", "boundary.layers=2"}},
      {"no_sps", "laminar viscosity only (no SPS)", {"sph.viscosity=\"laminar\""}},
      {"sps_017", "SPS C_s = 0.17", {"sph.sps_cs=0.17"}},
      {"artificial", "artificial viscosity alpha 0.02 in place of laminar + SPS", {"sph.viscosity=\"artificial\"", "sph.alpha=0.02"}},
      {"artificial_001", "artificial viscosity alpha 0.01", {"sph.viscosity=\"artificial\"", "sph.alpha=0.01"}},
      {"no_diffusion", "no density diffusion", {"sph.density=\"none\""}},
      {"molteni", "Molteni delta 0.1 in place of Fourtakas", {"sph.density=\"molteni2009\""}},
      {"antuono", "delta-SPH diffusion (Antuono et al. 2010, renormalised gradient) delta 0.1 in place of Fourtakas",
       {"sph.density=\"antuono2010\""}},
      {"renormalised_cut", "Fourtakas delta 0.1, renormalised as in delta-SPH where the support is cut", {"sph.renormalise_where_cut=true"}},
      {"xsph", "with XSPH eps 0.5", {"sph.xsph_epsilon=0.5"}},
      {"seed", "the seed paper's: Shepard every 30 steps and XSPH 0.5, no diffusion", {"sph.density=\"shepard\"", "sph.xsph_epsilon=0.5"}},
      {"shifting", "with particle shifting (Sun et al. 2017)", {"sph.shifting=\"sun2017\""}},
      {"dynamic", "dynamic walls (4 layers)", {"boundary.type=\"dynamic\""}},
      {"repulsive", "repulsive walls (Monaghan & Kos R-hat)", {"boundary.type=\"repulsive\""}},
      {"repulsive_pow4", "repulsive walls, resting profile q^-4 - 1", {"boundary.type=\"repulsive\"", "boundary.repulsive_profile=\"inverse_power\""}},
  };
  return v;
}

std::vector<const DissipationVariant*> choose_variants(const std::vector<std::string>& names) {
  for (const std::string& name : names)
    if (std::none_of(dissipation_variants().begin(), dissipation_variants().end(), [&](const auto& v) { return name == v.name; })) {
      std::string list;
      for (const DissipationVariant& v : dissipation_variants()) list += (list.empty() ? "" : ", ") + std::string(v.name);
      throw cases::CaseError("--variants: unknown variant \"" + name + "\" (known: " + list + ")");
    }
  std::vector<const DissipationVariant*> chosen;
  for (const DissipationVariant& v : dissipation_variants())
    if (names.empty() || std::find(names.begin(), names.end(), v.name) != names.end()) chosen.push_back(&v);
  return chosen;
}

int dissipation(const DissipationOptions& o) {
  print_header("dissipation");
  const std::vector<const DissipationVariant*> chosen = choose_variants(o.variants);
  std::printf("# case %s, %.3g periods; each variant is the case file's scheme with the --set keys shown\n", o.case_file.c_str(), o.periods);
  for (const DissipationVariant* v : chosen) {
    std::printf("# %-15s %s", v->name, v->what);
    for (const std::string& k : v->sets) std::printf("  [--set %s]", k.c_str());
    std::printf("\n");
  }
  std::printf("%-15s %7s %6s %7s %10s %10s %9s %9s %8s %9s %8s %8s %9s\n", "variant", "dx_m", "d/dx", "fluid", "loss/T", "visc/T",
              "bed_bl/T", "T/T_lin-1", "E0/E_lin", "dE_tot/E0", "noise", "wall_s", "steps");
  for (const DissipationVariant* v : chosen)
    for (double dx : o.dx) {
      std::optional<cases::CaseConfig> loaded = load_variant_case(o.case_file, v->name, dx, v->sets, o.sets);
      if (!loaded) continue;
      cases::CaseConfig& c = *loaded;
      c.output.particles = false;
      c.coupling.gauges.gauges.clear();
      c.coupling.grid.enabled = false;
      const cases::StandingWave w = cases::standing_wave(c);
      c.t_end = o.periods * w.period();
      c.output.diagnostics_interval = w.period() / 80.0;
      app::CaseRun run(c, app::RunOptions{.threads = o.threads, .tune_threads = false, .progress = false});
      const app::RunResult r = run.run();
      if (!r.completed()) {
        std::printf("%-15s %7.4f  run %s\n", v->name, dx, r.status.c_str());
        continue;
      }
      const double depth = w.d;
      const StandingWaveDecay s = standing_wave_decay(r, run.simulation().particles(), w, c.solver.rho0, c.solver.g, c.geometry.tank_length);
      const double T = w.period();
      std::printf("%-15s %7.4f %6.1f %7zu %10.3e %10.3e %9.3e %9.4f %8.4f %9.4f %8.4f %8.1f %9lld\n", v->name, dx, depth / dx, r.fluid,
                  s.loss_per_period, 1 - std::exp(-w.decay_interior(c.solver.nu) * T), 1 - std::exp(-w.decay_bed(c.solver.nu) * T),
                  s.period / T - 1, s.energy_start / s.energy_linear, s.total_drift, s.noise, r.wall_s, static_cast<long long>(r.steps));
      std::fflush(stdout);
    }
  std::printf("# loss/T: amplitude lost per period (from the wave energy's decay); visc/T: the analytic loss at nu (interior, "
              "free-slip walls); bed_bl/T: a no-slip bed's Stokes layer; noise: rms velocity off the mode's shape over a omega at the end\n");
  return 0;
}

}  // namespace surfsph::bench
