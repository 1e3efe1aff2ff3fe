// The case reader: [coupling], [grid], [gauges] and [probes].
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

#include "cases/case_reader.hpp"

namespace surfsph::cases::detail {

namespace {


// A [lo, hi] pair, defaulting to `def`, within [min, max].
std::array<double, 2> range_key(Section& s, const std::string& key, std::array<double, 2> def, double min, double max) {
  if (!s.has(key)) return def;
  const auto v = s.numbers(key, 2);
  if (!(v[1] > v[0])) s.fail(key, "must be [min, max] with max > min");
  if (v[0] < min - 1e-12 || v[1] > max + 1e-12)
    s.fail(key, "must lie within [" + describe(min) + ", " + describe(max) + "] (the tank)");
  return {v[0], v[1]};
}

std::vector<std::string> field_list(Section& s, const std::string& key, const std::vector<std::string>& def,
                                    bool gauge, bool c_viscosity_sps) {
  const std::vector<std::string> v = s.strings(key, def);
  const auto& known = coupling::known_fields();
  for (const std::string& f : v) {
    if (std::find(known.begin(), known.end(), f) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      s.fail(key, "unknown field \"" + f + "\" (known: " + list + ")");
    }
    if (f == "nu_t" && c_viscosity_sps == false)
      s.fail(key, "\"nu_t\" is the SPS eddy viscosity: it needs sph.viscosity = \"laminar+sps\"");
    if (gauge && (f == "vorticity" || f == "strain_rate"))
      s.fail(key, "\"" + f + "\" needs neighbours across x and is a grid field; gauges take vorticity_particles");
  }
  if (v.empty()) s.fail(key, "must name at least one field");
  return v;
}

}  // namespace

// The sampling interval of a list of points ([gauges], [probes]): [min(def, t_end)], > 0
// when the table has points, at most 1e6 samples up to t_end.
double sampling_interval(Section& s, double def, double t_end) {
  const double interval = s.in_range("interval", 0.0, t_end, std::min(def, t_end));
  if (s.has("points") && !(interval > 0)) s.fail("interval", "must be > 0");
  if (s.has("points")) check_output_count(s, "interval", interval, t_end);
  return interval;
}

// The list's `points` tables, at most `max` of them.
std::vector<Section> point_tables(Section& s, std::size_t max, const char* what) {
  std::vector<Section> points = s.tables("points");
  if (points.size() > max) s.fail("points", std::to_string(points.size()) + " " + what + " (at most " + std::to_string(max) + ")");
  return points;
}

// A point's name: non-empty, none of `forbidden` (it names series, files or columns), not
// given twice in the list (`names`).
std::string point_name(Section& p, std::set<std::string>& names, const char* what, const char* forbidden, const char* said) {
  const std::string name = p.string("name", "");
  if (name.empty() || name.find_first_of(forbidden) != std::string::npos)
    p.fail("name", std::string("must be a non-empty name without ") + said);
  if (!names.insert(name).second) p.fail("name", std::string(what) + " \"" + name + "\" is given twice");
  return name;
}

// [coupling], [grid] and [gauges]: the Eulerian outputs (coupling/coupler.hpp).
void read_coupling(Section& top, CaseConfig& c) {
  const Geometry& g = c.geometry;
  coupling::CouplingConfig& cc = c.coupling;
  {
    Section s = top.table("coupling");
    cc.complete_kernel_sum = s.in_range("complete_kernel_sum", 0.5, 1.0, 0.97);
    cc.interior = s.choice("interior", {"convolution", "shepard"}, "convolution") == "shepard" ? coupling::Interior::shepard
                                                                                           : coupling::Interior::convolution;
    s.finish();
  }
  if (top.has("grid")) {
    Section s = top.table("grid");
    coupling::GridConfig& gr = cc.grid;
    gr.enabled = true;
    const auto x = range_key(s, "x", {0.0, g.tank_length}, 0.0, g.tank_length);
    const auto z = range_key(s, "z", {g.bed_min(), g.tank_height}, g.bed_min(), g.tank_height);
    gr.x_min = x[0]; gr.x_max = x[1]; gr.z_min = z[0]; gr.z_max = z[1];
    gr.spacing = s.positive("spacing", c.solver.dx);
    if (gr.spacing < 0.1 * c.solver.dx) s.fail("spacing", "must be at least dx/10 (finer nodes see no more detail)");
    const double nodes = ((x[1] - x[0]) / gr.spacing + 1) * ((z[1] - z[0]) / gr.spacing + 1);
    if (nodes > 5e7) s.fail("spacing", "gives " + describe(nodes) + " nodes (at most 5e7)");
    gr.fields = field_list(s, "fields", gr.fields, false, c.solver.viscosity == sph::ViscosityType::laminar_sps);
    gr.interval = s.in_range("interval", 0.0, c.t_end, 0.0);
    gr.vti_interval = s.in_range("vti_interval", 0.0, c.t_end, c.output_interval);
    if (gr.interval == 0 && gr.vti_interval == 0) s.fail("interval", "grid.interval and grid.vti_interval are both 0: the grid would never be written");
    check_output_count(s, "interval", gr.interval, c.t_end);
    check_output_count(s, "vti_interval", gr.vti_interval, c.t_end);
    s.finish();
  }
  {
    Section s = top.table("gauges");
    coupling::GaugesConfig& ga = cc.gauges;
    ga.interval = sampling_interval(s, 0.01, c.t_end);
    ga.z_top = s.in_range("z_top", g.bed_min(), g.tank_height, g.tank_height);
    ga.fields = field_list(s, "fields", ga.fields, true, c.solver.viscosity == sph::ViscosityType::laminar_sps);
    std::set<std::string> names;
    // every gauge is a column sampled (and a set of series written) at every interval: a
    // few thousand take seconds a sample; a list this long is a mistake
    for (Section& p : point_tables(s, 1000, "gauges")) {
      coupling::GaugeSpec gs;
      gs.name = point_name(p, names, "gauge", "/. ", "'/', '.' or spaces");
      gs.x = p.in_range("x", 0.0, g.tank_length, std::nullopt);
      if (ga.z_top <= g.bed_z(gs.x)) p.fail("x", "the gauge's bed lies above gauges.z_top");
      p.finish();
      ga.gauges.push_back(gs);
    }
    s.finish();
  }
  {
    // [probes]: pressure transducers, sampled every `interval` (coupling/pressure_probes.hpp)
    Section s = top.table("probes");
    coupling::ProbesConfig& pr = c.probes;
    pr.interval = sampling_interval(s, 5e-5, c.t_end);
    std::set<std::string> names;
    // every probe is a column of pressure.csv, written every interval
    for (Section& p : point_tables(s, 100, "probes")) {
      coupling::ProbeSpec ps;
      ps.name = point_name(p, names, "probe", "/., \"", "'/', '.', ',', '\"' or spaces");
      ps.x = p.in_range("x", 0.0, g.tank_length, std::nullopt);
      ps.z = p.in_range("z", g.bed_min(), g.tank_height, std::nullopt);
      if (ps.z < g.bed_z(ps.x) - 1e-9) p.fail("z", "the probe lies below the bed (z_bed = " + describe(g.bed_z(ps.x)) + " m at its x)");
      p.finish();
      pr.probes.push_back(ps);
    }
    s.finish();
  }
}

}  // namespace surfsph::cases::detail
