#pragma once
// The coupling of one run: its grid and gauges, resolved once from the case, sampled
// from the simulation when their intervals come round, and kept in HDF5 series files
// (gauges.h5, grid.h5). The .vti snapshots are viz/'s (the app writes them).
//
// Only what a case asks for is computed: no grid unless [grid] is given, only the listed
// fields, particle vorticity and pressure only if asked for.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coupling/gauges.hpp"
#include "coupling/projector.hpp"
#include "grid/grid.hpp"
#include "grid/series_file.hpp"
#include "sph/simulation.hpp"

namespace surfsph::coupling {

// Fields a grid or gauge may hold: projected u, w, p (pressure), rho, vorticity_particles
// (the particles' vorticity, SPEC §2, projected), nu_t (the SPS eddy viscosity, projected);
// derived on the grid: speed (|u| of the projected velocity), vorticity (du/dz - dw/dx by
// finite differences), strain_rate (|S|).
const std::vector<std::string>& known_fields();
const char* field_units(const std::string& field);

struct GridConfig {
  bool enabled = false;
  double x_min = 0, x_max = 1, z_min = 0, z_max = 1, spacing = 0.01;
  std::vector<std::string> fields{"u", "w", "p", "vorticity"};
  double interval = 0;      // grid.h5 rows (0: none)
  double vti_interval = 0;  // .vti snapshots (0: none)
};

struct GaugesConfig {
  std::vector<GaugeSpec> gauges;
  double interval = 0.01;
  double z_top = 1;  // columns run from the bed to here
  std::vector<std::string> fields{"u", "w", "p"};
};

struct CouplingConfig {
  double complete_kernel_sum = 0.97;  // see projector.hpp
  Interior interior = Interior::convolution;
  GridConfig grid;
  GaugesConfig gauges;
};

class Coupler {
 public:
  // `bed_z`: the bed height at x; nodes below it (or outside [0, tank_length]) are solid.
  Coupler(const CouplingConfig& cfg, const sph::SolverConfig& solver, std::function<double(double)> bed_z,
          double tank_length);

  bool has_grid() const { return cfg_.grid.enabled; }
  bool has_gauges() const { return !columns_.empty(); }
  const std::vector<GaugeColumn>& columns() const { return columns_; }
  const grid::GridSpec& grid_spec() const { return grid_.spec; }
  const CouplingConfig& config() const { return cfg_; }

  // Projects the grid fields at the simulation's current state.
  const grid::NodeFields& sample_grid(sph::Simulation& sim);
  // Samples every gauge.
  const std::vector<GaugeSample>& sample_gauges(sph::Simulation& sim);

  // Wall time spent in sample_grid / sample_gauges so far (for the cost ratio).
  double wall_s() const { return wall_s_; }

 private:
  void prepare_particle_fields(sph::Simulation& sim, const std::vector<std::string>& wanted);
  std::vector<ParticleField> particle_fields(const std::vector<std::string>& wanted) const;
  void derive(grid::NodeFields& f, const std::vector<std::string>& wanted) const;

  CouplingConfig cfg_;
  double dx_, h_, rho0_;
  Projector projector_;
  std::vector<GaugeColumn> columns_;
  std::vector<std::uint8_t> grid_solid_;
  grid::NodeFields grid_;
  std::vector<GaugeSample> gauges_;
  std::vector<double> p_, omega_;  // particle pressure and vorticity, when asked for
  const std::vector<double>* nu_t_ = nullptr;  // the SPS eddy viscosity, if the scheme has it
  std::vector<double> zeros_;
  const sph::Particles* P_ = nullptr;
  double wall_s_ = 0;
};

// gauges.h5: /t; per gauge /gauges/NAME/{z, eta_top, eta_kernel, U, Q, state, <fields>}
// (rows of the column's nodes), attributes x_m and z_bed_m.
class GaugeRecorder {
 public:
  GaugeRecorder(const std::filesystem::path& file, const Coupler& coupler, const std::string& case_name);
  void record(double t, const std::vector<GaugeSample>& samples);
  void flush() { file_.flush(); }
  void close() { file_.close(); }
  // continuing a run: the first `rows` samples of the earlier file
  void replay(const grid::SeriesReader& old, std::size_t rows) { file_.replay(old, rows); }

 private:
  grid::SeriesFile file_;
  int t_ = -1;
  struct Ids { int eta_top, eta_kernel, U, Q, state; std::vector<int> fields; };
  std::vector<Ids> ids_;
  std::vector<std::string> fields_;
  std::vector<std::uint8_t> state_row_;
};

// grid.h5: /t; /grid/{x, z, state, <fields>} with rows of nz x nx nodes (float32).
class GridRecorder {
 public:
  GridRecorder(const std::filesystem::path& file, const Coupler& coupler, const std::string& case_name);
  void record(double t, const grid::NodeFields& f);
  void flush() { file_.flush(); }
  void close() { file_.close(); }
  // continuing a run: the first `rows` samples of the earlier file
  void replay(const grid::SeriesReader& old, std::size_t rows) { file_.replay(old, rows); }

 private:
  grid::SeriesFile file_;
  int t_ = -1, state_ = -1;
  std::vector<std::pair<std::string, int>> fields_;
  std::vector<std::uint8_t> state_row_;
};

}  // namespace surfsph::coupling
