#pragma once
// `surfsph scales CASE.toml`: the turbulence length scales of SPEC §4 at each gauge (Cox et
// al. 1994, Deigaard et al. 1986) and whether the case's dx resolves them.
//   lambda0 = kappa (z - z0) below z_cr, C_lambda d above it, z_cr = C_lambda d / kappa + z0,
//   kappa = 0.4, z0 = the bed; upper limit l = 6 lambda0, lower limit l_EI = lambda0 / 6.
// C_lambda by zone: 0.04 outside the surf zone and at incipient breaking, 0.12 mid surf zone,
// 0.18 inner surf zone. The zones are cut at x_mid and x_inner (SF05, SPEC §1: G13-G19 are the
// plunger-to-bore transition from x = 6.0 m, G20-G24 the inner surf zone from x = 6.5 m).
// The SPS closure acts as LES where dx < lambda0 (the upper value); for each gauge the
// command gives the largest of SPEC's resolutions below lambda0, with the particle count and
// the cost a run at that dx would take.
#include <filesystem>
#include <string>
#include <vector>

namespace surfsph::app {

struct ScalesRequest {
  std::filesystem::path case_file;
  std::vector<std::string> sets;  // --set overrides
  double x_mid = 6.0, x_inner = 6.5;
  double rate = 3.0e6;            // force evaluations per second on 2 cores with SPS + diffusion (README)
};

struct GaugeScales {
  std::string gauge, zone;
  double x_m = 0, d_m = 0, c_lambda = 0;
  double z_cr_above_bed_m = 0, lambda0_m = 0, l_upper_m = 0, l_ei_m = 0;
  bool resolved = false;          // case dx < lambda0
  double dx_needed_m = 0;         // the largest of SPEC's resolutions below lambda0
  double particles = 0, wall_s = 0;  // a run of the case at dx_needed
};

struct ScalesReport {
  double dx = 0;
  std::vector<GaugeScales> gauges;
  std::string summary;
};

ScalesReport scales_command(const ScalesRequest& request);

}  // namespace surfsph::app
