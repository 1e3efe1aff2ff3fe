#pragma once
// cases/: case files (TOML, SI units) and the set-up of their particles.
//
// load_case() reads and checks every key of a case file: unknown keys, wrong types and
// out-of-range values throw CaseError naming the file, the key and the reason, before
// anything is written. The result is resolved: h, c0 and the solver configuration are
// final numbers.
#include <array>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "coupling/coupler.hpp"
#include "coupling/pressure_probes.hpp"
#include "sph/config.hpp"
#include "sph/paddle_absorption_schaffer2000.hpp"
#include "sph/piston_wavemaker.hpp"

namespace surfsph::cases {

class CaseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct FluidBlock {
  double x0, x1, z0, z1;  // z0 is clipped to the bed
};

struct Geometry {
  double tank_length = 1, tank_height = 1;
  std::vector<std::array<double, 2>> bed;  // polyline (x, z) from x = 0 to x = tank_length
  std::vector<FluidBlock> fluid;
  int wall_layers = 2;                     // dynamic boundaries
  double paddle_reach = 0;                 // how far a wavemaker's paddle retreats behind x = 0, m
  double bed_z(double x) const;            // piecewise-linear bed height
  double bed_min() const;                  // lowest bed point
};

struct OutputConfig {
  bool particles = true;
  std::vector<std::string> particle_fields{"velocity", "density", "pressure", "type"};
  double front_interval = 0;  // > 0: record the surge front (max x of fluid) at this interval
  double diagnostics_interval = 0;  // energies, speeds, bed pressure to diagnostics.csv (0: output_interval)
};

// A piston wavemaker: the tank's left wall moves as X(t) (sph/piston_wavemaker.hpp). Regular
// waves: the case gives the height or the stroke; the other is derived from the transfer
// function. A JONSWAP sea (sph/jonswap_spectrum.hpp): hm0, tp, gamma and the components;
// period and height are then resolved to tp and hm0, so that whatever counts in periods
// (the ramp, warm-ups, the turbulence period) counts in peak periods.
enum class WaveSpectrum { regular, jonswap };
struct WavemakerConfig {
  bool enabled = false;
  WaveSpectrum spectrum = WaveSpectrum::regular;
  double period = 0;        // T, s (jonswap: tp)
  double height = 0;        // target H, m (resolved; jonswap: hm0)
  double stroke = 0;        // first-order stroke S (peak to peak), m (resolved; jonswap: 0)
  double depth = 0;         // still-water depth at the paddle, m
  bool second_order = false; // Madsen (1971) correction against the free second harmonic (resolved from "auto"; jonswap: false)
  double ursell = 0;         // H L^2 / d^3 at the paddle (jonswap: Hm0 Lp^2 / d^3)
  double ramp_periods = 2;  // smooth start over this many periods
  sph::JonswapSea sea;      // with spectrum = jonswap
  // Active absorption (sph/paddle_absorption_schaffer2000.hpp): off unless asked for.
  bool absorption = false;
  double absorption_gauge = 0.1;        // the gauge's distance in front of the paddle's face, m
  double absorption_filter_time = 0;    // tau_f, s (resolved: absorption_gauge / sqrt(g d))
  double absorption_drift_time = 0;     // tau_d, s (resolved: 5 periods)
  double absorption_max_offset = 0;     // D_max, m (resolved: the target motion's largest excursion)
  double absorption_interval = 0.01;    // s between updates of the correction
};

// The paddle's motion for the case's wavemaker: PistonMotion::make or make_jonswap.
sph::PistonMotion paddle_motion(const WavemakerConfig& w, double g);
// The surface that motion makes in front of the paddle, for active absorption (regular waves
// only: the reader refuses absorption with a JONSWAP sea).
sph::TargetWave target_wave(const WavemakerConfig& w, double g);

// [checkpoint]: when a run saves its whole state (checkpoint.h5 in the run folder) so that
// `surfsph run CASE --restart RUN` continues it exactly. A checkpoint is also written when
// the run ends, is interrupted (SIGINT/SIGTERM) or fails.
struct CheckpointConfig {
  long interval_steps = 0;       // every this many steps (0: not by steps)
  double interval_minutes = 10;  // every this many minutes of wall time (0: not by time)
};

// [guard]: what stops a run as failed (after a last good checkpoint).
struct GuardConfig {
  double max_lost_fraction = 0.01;  // fluid particles that left the domain, over all fluid
  double dt_floor = 1e-4;           // a step below this fraction of the resting one is a blow-up
  double max_particles = 2e7;       // refuse cases bigger than this (a mistyped dx)
};

// [turbulence]: ensemble statistics at every grid node, accumulated while the run goes
// (analysis/phase_accumulator.hpp); written at the end as one .vti per phase bin.
struct TurbulenceConfig {
  bool grid = false;               // accumulate (needs [grid] with u, w and vorticity)
  double period = 0;               // s (resolved: the wavemaker's by default)
  double start = 0;                // s (resolved: 2 periods by default)
  int bins = 121;                  // phase bins per period (the grid is sampled every period / bins)
  double transverse_factor = 1.4;  // k = f (<u'^2> + <w'^2>) / 2
};

// [initial]: the fluid's state when the clock starts (after any settling). "rest", or a
// linear standing wave of the tank's mode `mode` (cases/standing_wave.hpp: flat surface,
// the wave's velocity field), which needs a flat bed and one fluid block over the tank.
struct InitialConfig {
  bool standing_wave = false;
  double amplitude = 0;  // a, m
  int mode = 1;          // k = mode π / tank_length
};

// [breaking]: the overturn recorder (analysis/overturn.hpp), on where `window` is given:
// every `interval` the fluid particles in the window are binned on cells of side `cell`
// and the snapshot's overturn, enclosed pocket and crest go to breaking.csv.
struct BreakingConfig {
  bool enabled = false;
  std::array<double, 4> window{0, 0, 0, 0};  // x0, x1, z0, z1, m
  double interval = 0.01;                    // s
  double cell = 0;                           // m (resolved: 1.5 dx by default)
  int min_gap = 2, min_columns = 2, min_pocket = 3;
};

// [reference]: the measured breaking point a run is judged against (`surfsph waves`, `surfsph
// bench`); absent, the reports give the run's own figures without errors.
struct BreakingReference {
  bool enabled = false;
  std::string source;         // where the figures come from
  double x_p = 0, x_p_std = 0;  // plunge point and its scatter, m
  double H_b = 0, d_b = 0;      // breaker height and still depth at x_p, m
};

struct CaseConfig {
  std::filesystem::path file;
  std::string name;
  std::string description;
  Geometry geometry;
  sph::SolverConfig solver;
  double dx_over_h = 0.77;
  double t_end = 1, output_interval = 0.1;
  // Simulated time spent before t = 0 relaxing the lattice start into the discrete
  // equilibrium with damped velocities (0: none). See docs/validation/still_tank.md.
  double settle = 0, settle_damping_time = 0.01;
  OutputConfig output;
  coupling::CouplingConfig coupling;  // grid and gauges
  coupling::ProbesConfig probes;      // [probes]: wall pressure transducers (coupling/pressure_probes.hpp)
  WavemakerConfig wavemaker;
  CheckpointConfig checkpoint;
  GuardConfig guard;
  TurbulenceConfig turbulence;
  BreakingConfig breaking;
  BreakingReference reference;
  InitialConfig initial;
  double still_water_level = 0;        // z of the still free surface (top of the first fluid block)
  std::vector<std::string> overrides;  // --set keys applied over the file
  std::string effective_toml;          // the file with the overrides, as TOML
};

// `overrides` ("table.key=value", value in TOML syntax, as `surfsph run --set` takes them)
// replace or add keys before anything is checked, so they are validated like the file's.
CaseConfig load_case(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

// The keys ("table.key") whose values differ between two case texts (TOML), leaving out
// those under any of `ignore` ("time.t_end", or a whole table: "checkpoint").
std::vector<std::string> case_differences(const std::string& a, const std::string& b, const std::vector<std::string>& ignore);

// The fields a particle output may hold.
const std::vector<std::string>& known_particle_fields();

}  // namespace surfsph::cases
