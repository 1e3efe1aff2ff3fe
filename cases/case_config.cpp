#include "cases/case_config.hpp"
#include "cases/case_keys.hpp"
#include "cases/case_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <numbers>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <toml.hpp>

#include "sph/piston_wavemaker.hpp"

namespace surfsph::cases {

using namespace detail;

const std::vector<std::string>& known_particle_fields() {
  static const std::vector<std::string> f{"velocity", "density", "pressure", "type", "vorticity", "mass", "id"};
  return f;
}

double Geometry::bed_z(double x) const {
  if (bed.empty()) return 0.0;
  if (x <= bed.front()[0]) return bed.front()[1];
  for (std::size_t i = 1; i < bed.size(); ++i)
    if (x <= bed[i][0]) {
      const double t = (x - bed[i - 1][0]) / (bed[i][0] - bed[i - 1][0]);
      return bed[i - 1][1] + t * (bed[i][1] - bed[i - 1][1]);
    }
  return bed.back()[1];
}

double Geometry::bed_min() const {
  double z = bed.empty() ? 0.0 : bed.front()[1];
  for (const auto& p : bed) z = std::min(z, p[1]);
  return z;
}

namespace {
CaseConfig read_case(const std::filesystem::path& file, const std::vector<std::string>& overrides, std::set<std::string>* asked);
}  // namespace

CaseConfig load_case(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  return read_case(file, overrides, nullptr);
}

std::vector<std::string> case_keys_asked(const std::filesystem::path& file) {
  std::set<std::string> asked;
  read_case(file, {}, &asked);
  return {asked.begin(), asked.end()};
}

namespace {
CaseConfig read_case(const std::filesystem::path& file, const std::vector<std::string>& overrides, std::set<std::string>* asked) {
  const std::string fname = file.string();
  if (!std::filesystem::exists(file)) throw CaseError(fname + ": no such file");
  if (std::filesystem::is_directory(file)) throw CaseError(fname + ": a folder, not a case file");
  std::string text;
  {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    text = s.str();
  }
  // a case is a few kB; parsing a MiB of long lines already takes seconds. The line where
  // the file passes the limit is named, as every rejection names a line or key.
  if (constexpr std::size_t max_size = std::size_t(1) << 20; text.size() > max_size)
    throw CaseError(fname + ": line " + std::to_string(1 + std::count(text.begin(), text.begin() + max_size, '\n')) +
                    ": not a valid case file: it passes 1 MiB there (" + std::to_string(text.size() >> 10) + " KiB in all; a case is a few kB)");
  if (const std::string why = toml_shape_problem(text); !why.empty()) throw CaseError(fname + ": " + why);
  toml::value root;
  try {
    std::istringstream in(text);
    root = toml::parse(in, fname);
  } catch (const std::exception& e) {
    // toml11 quotes the offending line (" 12 | text"): its number goes up front, as in
    // every other message
    const std::string what = e.what();
    std::smatch m;
    static const std::regex quoted(R"((?:^|\n) *([0-9]+) \| )");
    const std::string line = std::regex_search(what, m, quoted) ? "line " + m[1].str() + ": " : "";
    throw CaseError(fname + ": " + line + "not a valid TOML file:\n" + what);
  }
  for (const std::string& o : overrides) apply_override(root, fname, o);
  check_intervals_within_t_end(root, fname);
  CaseConfig c;
  c.file = file;
  c.overrides = overrides;
  {
    std::ostringstream text;
    text << root;
    c.effective_toml = text.str();
  }
  Section top(&root, "", fname, asked);

  {
    Section s = top.table("case");
    c.name = s.string("name", file.stem().string());
    c.description = s.string("description", "");
    // the default output folder is runs/<name>: "." or ".." would put the run's files in
    // runs/ or the current folder, control characters in a folder name help nobody
    const bool control = std::any_of(c.name.begin(), c.name.end(), [](char ch) { return static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f; });
    if (c.name.empty() || c.name.find('/') != std::string::npos || c.name == "." || c.name == ".." || control)
      s.fail("name", "must be a non-empty name without '/' or control characters, not \".\" or \"..\"");
    s.finish();
  }

  Geometry& g = c.geometry;
  Section geo = top.table("geometry");
  g.tank_length = geo.positive("tank_length");
  g.tank_height = geo.positive("tank_height");
  if (const toml::value* bed = geo.raw("bed")) {
    if (!bed->is_array()) geo.fail("bed", "must be an array of [x, z] points");
    for (const auto& pt : bed->as_array()) {
      const auto xz = geo.numbers_of(pt, "bed", 2);
      g.bed.push_back({xz[0], xz[1]});
    }
    if (g.bed.size() < 2) geo.fail("bed", "needs at least two points");
    // build_scene() measures every fluid particle's distance to each bed segment
    if (g.bed.size() > 10000) geo.fail("bed", std::to_string(g.bed.size()) + " points (at most 10000)");
    if (std::abs(g.bed.front()[0]) > 1e-12 || std::abs(g.bed.back()[0] - g.tank_length) > 1e-9)
      geo.fail("bed", "must run from x = 0 to x = tank_length");
    for (std::size_t i = 1; i < g.bed.size(); ++i)
      if (!(g.bed[i][0] > g.bed[i - 1][0])) geo.fail("bed", "x must increase from point to point");
    for (const auto& p : g.bed)
      if (!(p[1] >= -1e-12 && p[1] < g.tank_height)) geo.fail("bed", "z must lie in [0, tank_height)");  // NaN too
  } else {
    g.bed = {{0.0, 0.0}, {g.tank_length, 0.0}};
  }
  std::vector<Section> blocks = geo.tables("fluid");  // kept: checked against sph.dx below
  for (Section& f : blocks) {
    const auto x = f.numbers("x", 2), z = f.numbers("z", 2);
    FluidBlock b{x[0], x[1], z[0], z[1]};
    if (!(b.x1 > b.x0)) f.fail("x", "must be [x_min, x_max] with x_max > x_min");
    if (!(b.z1 > b.z0)) f.fail("z", "must be [z_min, z_max] with z_max > z_min");
    if (b.x0 < 0 || b.x1 > g.tank_length + 1e-12) f.fail("x", "fluid outside the domain [0, tank_length]");
    if (b.z0 < 0 || b.z1 > g.tank_height + 1e-12) f.fail("z", "fluid outside the domain [0, tank_height]");
    if (b.z1 <= std::max(g.bed_z(b.x0), g.bed_z(b.x1)) && b.z1 <= g.bed_z(0.5 * (b.x0 + b.x1))) f.fail("z", "fluid block lies below the bed");
    f.finish();
    g.fluid.push_back(b);
  }
  if (g.fluid.empty()) geo.fail("fluid", "at least one [[geometry.fluid]] block is required");
  geo.finish();

  {
    Section gd = top.table("guard");
    c.guard.max_lost_fraction = gd.in_range("max_lost_fraction", 0.0, 1.0, 0.01);
    c.guard.dt_floor = gd.in_range("dt_floor", 1e-12, 0.5, 1e-4);
    c.guard.max_particles = gd.in_range("max_particles", 1.0, 1e12, 2e7);
    gd.finish();
  }
  sph::SolverConfig& s = c.solver;
  {
    Section fl = top.table("fluid");
    // bounded so that the Tait stiffness rho0 c0^2 / gamma and the pressure terms p / rho^2
    // stay finite (rho0 = 1e308 gives NaN particles)
    s.rho0 = fl.in_range("rho0", 0.1, 1e5, 1000.0);
    s.nu = fl.in_range("nu", 0.0, 1e-2, 1e-6);
    s.gamma = fl.in_range("gamma", 1.0, 10.0, 7.0);
    s.g = fl.in_range("gravity", 0.0, 100.0, 9.81);
    const bool has_c0 = fl.has("c0"), has_coef = fl.has("c0_coefficient");
    if (has_c0 && has_coef) fl.fail("c0", "give either c0 or c0_coefficient, not both");
    double depth = 0;
    s.still_level = 0;
    for (const auto& b : g.fluid) {
      depth = std::max(depth, b.z1 - std::min(b.z0, g.bed_z(0.5 * (b.x0 + b.x1))));
      s.still_level = std::max(s.still_level, b.z1);
    }
    depth = fl.positive("c0_depth", depth);
    s.depth = depth;
    if (has_c0) {
      s.c0 = fl.positive("c0");
    } else {
      const double coef = fl.in_range("c0_coefficient", 1.0, 1000.0, 10.0);
      if (s.g <= 0) fl.fail("c0_coefficient", "needs gravity > 0; give c0 instead");
      s.c0 = coef * std::sqrt(s.g * depth);
    }
    // far beyond water's real 1480 m/s: a typo (c0_depth = 1e308 gives c0 = inf and a zero step)
    if (!(s.c0 <= 1e4)) fl.fail(has_c0 ? "c0" : fl.has("c0_depth") ? "c0_depth" : "c0_coefficient", "gives c0 = " + describe(s.c0) + " m/s (at most 1e4)");
    fl.finish();
  }
  {
    Section sp = top.table("sph");
    s.kernel = sp.choice("kernel", {"wendland", "cubic"}, "wendland") == "cubic" ? sph::KernelType::cubic : sph::KernelType::wendland;
    s.dx = sp.positive("dx");
    const double shortest = std::min(g.tank_length, g.tank_height);
    if (s.dx > shortest / 4) sp.fail("dx", "too coarse for the tank (must be below a quarter of its smallest side)");
    {
      // an upper bound on the particle count: the whole tank filled, plus its walls
      const double n = g.tank_length * g.tank_height / (s.dx * s.dx) + 2 * (g.tank_length + 2 * g.tank_height) / s.dx * 8;
      if (n > c.guard.max_particles)
        sp.fail("dx", "up to " + describe(n) + " particles, beyond guard.max_particles = " + describe(c.guard.max_particles) +
                          " (raise it if the size is meant)");
      // overlapping blocks are each walked in full (the first one's particles win)
      double sites = 0;
      for (const auto& b : g.fluid) sites += ((b.x1 - b.x0) / s.dx + 1) * ((b.z1 - b.z0) / s.dx + 1);
      if (sites > c.guard.max_particles)
        geo.fail("fluid", "the blocks span " + describe(sites) + " lattice sites at sph.dx = " + describe(s.dx) +
                              " (overlaps counted), beyond guard.max_particles = " + describe(c.guard.max_particles));
    }
    c.dx_over_h = sp.positive("dx_over_h", 0.77);
    const double h_over_dx = 1.0 / c.dx_over_h;
    if (h_over_dx < 0.5 || h_over_dx > 2.5)
      sp.fail("dx_over_h", "h/dx = " + describe(h_over_dx) + " is outside 0.5-2.5 (dx_over_h must be in [0.4, 2])");
    s.h = s.dx / c.dx_over_h;
    // a block narrower or thinner than dx holds no particle (build_scene's lattice)
    for (std::size_t i = 0; i < g.fluid.size(); ++i) {
      const FluidBlock& b = g.fluid[i];
      if (std::floor((b.x1 - b.x0) / s.dx + 1e-9) < 1) blocks[i].fail("x", "narrower than sph.dx = " + describe(s.dx) + ": the block holds no particle");
      if (std::floor((b.z1 - b.z0) / s.dx + 1e-9) < 1) blocks[i].fail("z", "thinner than sph.dx = " + describe(s.dx) + ": the block holds no particle");
    }
    const std::string visc = sp.choice("viscosity", {"artificial", "laminar", "laminar+sps"}, "artificial");
    s.viscosity = visc == "laminar" ? sph::ViscosityType::laminar
                : visc == "laminar+sps" ? sph::ViscosityType::laminar_sps : sph::ViscosityType::artificial;
    s.sps_cs = sp.in_range("sps_cs", 0.0, 0.5, 0.12);
    s.sps_ci = sp.in_range("sps_ci", 0.0, 0.1, 0.0066);
    s.alpha = sp.in_range("alpha", 0.0, 1.0, 0.02);
    const std::string dens = sp.choice("density", {"none", "shepard", "molteni2009", "fourtakas2019", "antuono2010"}, "none");
    s.density = dens == "shepard" ? sph::DensityTreatment::shepard
              : dens == "molteni2009" ? sph::DensityTreatment::molteni2009
              : dens == "fourtakas2019" ? sph::DensityTreatment::fourtakas2019
              : dens == "antuono2010" ? sph::DensityTreatment::antuono2010 : sph::DensityTreatment::none;
    s.delta = sp.in_range("delta", 0.0, 1.0, 0.1);
    s.renormalise_where_cut = sp.boolean("renormalise_where_cut", false);
    if (s.renormalise_where_cut && s.density != sph::DensityTreatment::fourtakas2019)
      sp.fail("renormalise_where_cut", "applies only with density = \"fourtakas2019\" (\"antuono2010\" renormalises everywhere)");
    s.shepard_period = static_cast<int>(sp.integer("shepard_period", 1, 100000, 30));
    s.xsph_eps = sp.in_range("xsph_epsilon", 0.0, 1.0, 0.0);
    s.shifting = sp.choice("shifting", {"none", "sun2017"}, "none") == "sun2017" ? sph::ShiftingType::sun2017 : sph::ShiftingType::none;
    if (s.shifting == sph::ShiftingType::sun2017) s.shifting_mach = sp.in_range("shifting_mach", 1e-3, 1.0, 0.1);
    else if (sp.has("shifting_mach")) sp.fail("shifting_mach", "applies only with shifting = \"sun2017\"");
    sp.finish();
  }
  {
    Section b = top.table("boundary");
    const std::string wall = b.choice("type", {"dynamic", "mdbc", "repulsive"}, "dynamic");
    s.wall = wall == "repulsive" ? sph::WallType::repulsive : wall == "mdbc" ? sph::WallType::mdbc : sph::WallType::dynamic;
    if (s.wall == sph::WallType::mdbc && (s.density == sph::DensityTreatment::none || s.density == sph::DensityTreatment::shepard))
      b.fail("type", "\"mdbc\" needs density diffusion (sph.density = \"fourtakas2019\", \"antuono2010\" or \"molteni2009\"), as English et al. (2021) "
                     "use it: without it the wall densities, extrapolated from the fluid's, feed its density noise back and still "
                     "water turns unstable within 0.2 s");
    g.wall_layers = static_cast<int>(b.integer("layers", 1, 8, 2));
    s.keep_fluid_out = b.boolean("keep_fluid_out", s.wall == sph::WallType::mdbc);
    if (s.keep_fluid_out && s.wall != sph::WallType::mdbc)
      b.fail("keep_fluid_out", "applies only with type = \"mdbc\" (the walls whose particles know where their surface is)");
    s.isolated_at_rest = b.boolean("isolated_at_rest", s.wall == sph::WallType::mdbc);
    if (s.isolated_at_rest && s.wall != sph::WallType::mdbc)
      b.fail("isolated_at_rest", "applies only with type = \"mdbc\" (dynamic walls push a lone particle back through its own "
                                 "density; repulsive walls do not use it)");
    s.wall_spacing = b.positive("repulsive_spacing", 0.5 * s.dx);
    if (s.wall_spacing > s.dx) b.fail("repulsive_spacing", "must not exceed dx, or fluid leaks between wall particles");
    if (s.wall_spacing < 0.1 * s.dx) b.fail("repulsive_spacing", "must be at least dx/10 (it sets the number of wall particles)");
    const std::string profile = b.choice("repulsive_profile", {"monaghan_kos1999", "inverse_power"}, "monaghan_kos1999");
    if (profile == "inverse_power") {
      s.repulsive_power = static_cast<int>(b.integer("repulsive_power", 2, 8, 4));
    } else if (b.has("repulsive_power")) {
      b.fail("repulsive_power", "applies only with repulsive_profile = \"inverse_power\"");
    }
    b.finish();
  }
  {
    Section t = top.table("time");
    c.t_end = t.positive("t_end");
    s.cfl = t.number("cfl", 0.2);
    if (!(s.cfl > 0 && s.cfl < 1)) t.fail("cfl", "must be in (0, 1) (got " + describe(s.cfl) + ")");
    const std::string integrator = t.choice("integrator", {"symplectic", "leapfrog", "verlet"}, "symplectic");
    s.integrator = integrator == "verlet"     ? sph::IntegratorType::verlet
                   : integrator == "leapfrog" ? sph::IntegratorType::leapfrog
                                              : sph::IntegratorType::symplectic;
    if (s.integrator == sph::IntegratorType::verlet)
      s.verlet_euler_steps = static_cast<int>(t.integer("verlet_euler_steps", 2, 1000, s.verlet_euler_steps));
    else if (t.has("verlet_euler_steps"))
      t.fail("verlet_euler_steps", "applies only with integrator = \"verlet\"");
    c.output_interval = t.positive("output_interval", c.t_end / 10);
    if (c.output_interval > c.t_end) t.fail("output_interval", "must not exceed t_end");
    s.fixed_dt = t.in_range("fixed_dt", 0.0, 1.0, 0.0);
    c.settle = t.in_range("settle", 0.0, 100.0, 0.0);
    c.settle_damping_time = t.positive("settle_damping_time", 0.01);
    if (s.fixed_dt > 0 && s.fixed_dt > 0.5 * s.h / s.c0)
      t.fail("fixed_dt", "exceeds half the acoustic limit h/c0 = " + describe(s.h / s.c0) + " s: the run would blow up");
    {
      // The step at rest as app::estimate_dt() takes it. A fixed step below guard.dt_floor
      // of the adaptive one is what the guard calls a blow-up, and no run that would never
      // end passes (t_end = 1e308, fixed_dt = 1e-300).
      const double dt_g = s.g > 0 ? std::sqrt(s.h / s.g) : 1e30, dt_rest = s.cfl * std::min(dt_g, s.h / s.c0);
      if (s.fixed_dt > 0 && s.fixed_dt < c.guard.dt_floor * dt_rest)
        t.fail("fixed_dt", "below guard.dt_floor = " + describe(c.guard.dt_floor) + " times the adaptive step at rest " + describe(dt_rest) +
                               " s (the guard would call it a blow-up)");
      const double dt = s.fixed_dt > 0 ? s.fixed_dt : dt_rest;
      const double steps = (c.settle + c.t_end) / dt;
      if (!(steps <= 1e9))
        t.fail(s.fixed_dt > 0 ? "fixed_dt" : "t_end", "the run would take " + describe(steps) + " steps of " + describe(dt) + " s (at most 1e9)");
    }
    check_output_count(t, "output_interval", c.output_interval, c.t_end);
    t.finish();
  }
  {
    Section o = top.table("output");
    c.output.particles = o.boolean("particles", true);
    c.output.particle_fields = o.strings("fields", c.output.particle_fields);
    for (const auto& f : c.output.particle_fields)
      if (std::find(known_particle_fields().begin(), known_particle_fields().end(), f) == known_particle_fields().end())
        o.fail("fields", "unknown field \"" + f + "\" (known: velocity, density, pressure, type, vorticity, mass, id)");
    c.output.front_interval = o.in_range("front_interval", 0.0, c.t_end, 0.0);
    c.output.diagnostics_interval = o.in_range("diagnostics_interval", 0.0, c.t_end, c.output_interval);
    if (c.output.diagnostics_interval == 0) c.output.diagnostics_interval = c.output_interval;
    check_output_count(o, "front_interval", c.output.front_interval, c.t_end);
    check_output_count(o, "diagnostics_interval", c.output.diagnostics_interval, c.t_end);
    o.finish();
  }
  {
    // [breaking]: the overturn recorder (analysis/overturn.hpp); `window` turns it on
    const bool given = top.has("breaking");
    Section b = top.table("breaking");
    BreakingConfig& br = c.breaking;
    br.enabled = given;
    const double swl = g.fluid.front().z1;  // the still-water level (set below as c.still_water_level)
    if (given) {
      if (!b.has("window")) b.fail("window", "missing: [x0, x1, z0, z1] (m), the region the recorder watches");
      const auto w = b.numbers("window", 4);
      if (!(w[1] > w[0]) || !(w[3] > w[2])) b.fail("window", "must be [x0, x1, z0, z1] with x1 > x0 and z1 > z0");
      if (w[0] < -1e-12 || w[1] > g.tank_length + 1e-12 || w[2] < -1e-12 || w[3] > g.tank_height + 1e-12)
        b.fail("window", "must lie within the tank [0, " + describe(g.tank_length) + "] x [0, " + describe(g.tank_height) + "]");
      if (!(w[2] < swl && swl < w[3]))
        b.fail("window", "must span the still-water level z = " + describe(swl) + " m (the water body is found from below it)");
      br.window = {w[0], w[1], w[2], w[3]};
    }
    br.interval = b.in_range("interval", 0.0, c.t_end, std::min(0.01, c.t_end));
    if (given && !(br.interval > 0)) b.fail("interval", "must be > 0");
    br.cell = b.positive("cell", 1.5 * s.dx);
    // finer than the particle spacing, still water itself shows empty cells (false pockets)
    if (br.cell < s.dx - 1e-12) b.fail("cell", "must be at least sph.dx = " + describe(s.dx) + " m");
    br.min_gap = static_cast<int>(b.integer("min_gap", 1, 1000, 2));
    br.min_columns = static_cast<int>(b.integer("min_columns", 1, 100000, 2));
    br.min_pocket = static_cast<int>(b.integer("min_pocket", 1, 1000000, 3));
    if (given) {
      const double nx = (br.window[1] - br.window[0]) / br.cell, nz = (br.window[3] - br.window[2]) / br.cell;
      if (nx * nz > 1e7) b.fail("cell", "gives " + describe(std::ceil(nx) * std::ceil(nz)) + " cells in the window (at most 1e7)");
      if (nx < br.min_columns + 1) b.fail("window", "narrower than min_columns + 1 cells of " + describe(br.cell) + " m");
      if (nz < br.min_gap + 2) b.fail("window", "lower than min_gap + 2 cells of " + describe(br.cell) + " m");
      check_output_count(b, "interval", br.interval, c.t_end);
    }
    b.finish();
  }
  {
    // [reference]: the experiment's breaking point, for the reports' errors
    const bool given = top.has("reference");
    Section rf = top.table("reference");
    BreakingReference& r = c.reference;
    r.enabled = given;
    if (given) {
      for (const char* k : {"source", "plunge_x", "breaking_height"})
        if (!rf.has(k)) rf.fail(k, "missing (the table gives the measured breaking point: source, plunge_x, breaking_height)");
      r.source = rf.string("source", "");
      if (r.source.empty()) rf.fail("source", "must name where the figures come from");
      r.x_p = rf.in_range("plunge_x", 0.0, g.tank_length, std::nullopt);
      r.x_p_std = rf.in_range("plunge_x_std", 0.0, g.tank_length, 0.0);
      r.H_b = rf.in_range("breaking_height", 0.0, g.tank_height, std::nullopt, true);
      if (!(r.H_b > 0)) rf.fail("breaking_height", "must be > 0");
      r.d_b = rf.in_range("breaking_depth", 0.0, g.tank_height, 0.0);
    }
    rf.finish();
  }
  {
    Section k = top.table("checkpoint");
    c.checkpoint.interval_steps = k.integer("interval_steps", 0, 1000000000L, 0);
    c.checkpoint.interval_minutes = k.in_range("interval_minutes", 0.0, 1e6, 10.0);
    k.finish();
  }
  c.still_water_level = g.fluid.front().z1;
  {
    Section in = top.table("initial");
    if (in.choice("type", {"rest", "standing_wave"}, "rest") == "standing_wave") {
      InitialConfig& ic = c.initial;
      ic.standing_wave = true;
      for (const auto& p : g.bed)
        if (p[1] != g.bed.front()[1]) in.fail("type", "\"standing_wave\" needs a flat bed (geometry.bed)");
      if (g.fluid.size() != 1 || g.fluid.front().x0 > 0 || g.fluid.front().x1 < g.tank_length)
        in.fail("type", "\"standing_wave\" needs one fluid block over the whole tank length");
      const double depth = g.fluid.front().z1 - g.bed.front()[1];
      ic.mode = static_cast<int>(in.integer("mode", 1, 100, 1));
      if (!in.has("amplitude")) in.fail("amplitude", "missing (the standing wave's amplitude a, m)");
      ic.amplitude = in.in_range("amplitude", 1e-6, 0.5 * depth, std::nullopt);
    } else {
      for (const char* k : {"amplitude", "mode"})
        if (in.has(k)) in.fail(k, "applies only with type = \"standing_wave\"");
    }
    in.finish();
  }
  read_wavemaker(top, c);
  read_coupling(top, c);
  {
    // [turbulence]: the online grid statistics (after [wavemaker] and [grid], which it uses)
    Section tb = top.table("turbulence");
    TurbulenceConfig& tc = c.turbulence;
    tc.grid = tb.boolean("grid", false);
    const double wave_period = c.wavemaker.enabled ? c.wavemaker.period : 0.0;
    tc.period = tb.has("period") || wave_period <= 0 ? tb.in_range("period", 1e-3, 1e4, wave_period > 0 ? wave_period : 1.0) : wave_period;
    tc.bins = static_cast<int>(tb.integer("bins", 4, 1000, 121));
    tc.start = tb.in_range("start", 0.0, 1e9, 2 * tc.period);
    tc.transverse_factor = tb.in_range("transverse_factor", 1.0, 2.0, 1.4);
    if (tc.grid) {
      if (!tb.has("period") && wave_period <= 0) tb.fail("period", "missing: the case has no [wavemaker] to take it from");
      if (!c.coupling.grid.enabled) tb.fail("grid", "needs a [grid] table (the statistics are per grid node)");
      for (const char* f : {"u", "w", "vorticity"})
        if (std::find(c.coupling.grid.fields.begin(), c.coupling.grid.fields.end(), f) == c.coupling.grid.fields.end())
          tb.fail("grid", std::string("needs \"") + f + "\" among [grid] fields");
      const double nodes = double(grid::GridSpec::covering(c.coupling.grid.x_min, c.coupling.grid.x_max, c.coupling.grid.z_min,
                                                           c.coupling.grid.z_max, c.coupling.grid.spacing).nodes());
      if (nodes * tc.bins * 7 * 8 > 8e9)
        tb.fail("bins", "the sums would take " + describe(nodes * tc.bins * 56 / 1e9) + " GB (grid nodes x bins x 56 bytes): use fewer bins or a coarser or smaller [grid]");
    }
    tb.finish();
  }
  top.finish();
  return c;
}
}  // namespace

sph::PistonMotion paddle_motion(const WavemakerConfig& w, double g) {
  if (w.spectrum == WaveSpectrum::jonswap) return sph::PistonMotion::make_jonswap(w.sea, w.depth, g, w.ramp_periods);
  return sph::PistonMotion::make(w.period, w.height, w.depth, g, w.second_order, w.ramp_periods);
}

sph::TargetWave target_wave(const WavemakerConfig& w, double g) {
  return sph::TargetWave::make(w.period, w.height, w.depth, g, w.second_order, w.ramp_periods);
}

}  // namespace surfsph::cases
