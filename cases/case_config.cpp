#include "cases/case_config.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <toml.hpp>

#include "sph/piston_wavemaker.hpp"

namespace surfsph::cases {

namespace {

std::string describe(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// One TOML table of the case file. Every key read is remembered, so finish() can reject
// the ones nobody asked for (typos must not pass silently).
class Section {
 public:
  Section(const toml::value* v, std::string path, std::string file) : v_(v), path_(std::move(path)), file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& reason) const {
    std::string where = file_ + ": ";
    const std::string full = key.empty() ? path_ : (path_.empty() ? key : path_ + "." + key);
    if (const toml::value* e = find(key)) {
      const auto loc = e->location();
      if (loc.file_name().rfind("--set", 0) == 0) where += "(" + loc.file_name() + ") ";  // from the command line
      else if (loc.line() > 0) where += "line " + std::to_string(loc.line()) + ": ";
    }
    throw CaseError(where + "key '" + full + "': " + reason);
  }

  bool has(const std::string& key) const { return find(key) != nullptr; }

  double number(const std::string& key, std::optional<double> def = std::nullopt) {
    const toml::value* e = take(key);
    if (!e) {
      if (!def) fail(key, "missing (a number is required)");
      return *def;
    }
    if (e->is_floating()) return e->as_floating();
    if (e->is_integer()) return static_cast<double>(e->as_integer());
    fail(key, "must be a number, not " + type_name(*e));
  }
  double positive(const std::string& key, std::optional<double> def = std::nullopt) {
    const double v = number(key, def);
    if (!(v > 0) || !std::isfinite(v)) fail(key, "must be > 0 (got " + describe(v) + ")");
    return v;
  }
  double in_range(const std::string& key, double lo, double hi, std::optional<double> def, bool open_hi = false) {
    const double v = number(key, def);
    if (!(v >= lo) || !(open_hi ? v < hi : v <= hi))
      fail(key, "must be in [" + describe(lo) + ", " + describe(hi) + (open_hi ? ")" : "]") + " (got " + describe(v) + ")");
    return v;
  }
  long integer(const std::string& key, long lo, long hi, long def) {
    const toml::value* e = take(key);
    if (!e) return def;
    if (!e->is_integer()) fail(key, "must be an integer, not " + type_name(*e));
    const long v = static_cast<long>(e->as_integer());
    if (v < lo || v > hi) fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] (got " + std::to_string(v) + ")");
    return v;
  }
  bool boolean(const std::string& key, bool def) {
    const toml::value* e = take(key);
    if (!e) return def;
    if (!e->is_boolean()) fail(key, "must be true or false, not " + type_name(*e));
    return e->as_boolean();
  }
  std::string string(const std::string& key, const std::string& def) {
    const toml::value* e = take(key);
    if (!e) return def;
    if (!e->is_string()) fail(key, "must be a string, not " + type_name(*e));
    return e->as_string().str;
  }
  std::string choice(const std::string& key, const std::vector<std::string>& allowed, const std::string& def) {
    const std::string v = string(key, def);
    if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
      fail(key, "must be one of " + list + " (got \"" + v + "\")");
    }
    return v;
  }
  std::vector<double> numbers(const std::string& key, std::size_t count) {
    const toml::value* e = take(key);
    if (!e) fail(key, "missing (an array of " + std::to_string(count) + " numbers is required)");
    return numbers_of(*e, key, count);
  }
  std::vector<double> numbers_of(const toml::value& e, const std::string& key, std::size_t count) const {
    if (!e.is_array()) fail(key, "must be an array of numbers, not " + type_name(e));
    std::vector<double> out;
    for (const auto& x : e.as_array()) {
      if (x.is_floating()) out.push_back(x.as_floating());
      else if (x.is_integer()) out.push_back(static_cast<double>(x.as_integer()));
      else fail(key, "must hold numbers only");
    }
    if (count && out.size() != count) fail(key, "must hold exactly " + std::to_string(count) + " numbers (got " + std::to_string(out.size()) + ")");
    return out;
  }
  const toml::value* raw(const std::string& key) { return take(key); }
  std::vector<std::string> strings(const std::string& key, const std::vector<std::string>& def) {
    const toml::value* e = take(key);
    if (!e) return def;
    if (!e->is_array()) fail(key, "must be an array of strings, not " + type_name(*e));
    std::vector<std::string> out;
    for (const auto& x : e->as_array()) {
      if (!x.is_string()) fail(key, "must hold strings only");
      out.push_back(x.as_string().str);
    }
    return out;
  }
  // A sub-table (empty if absent).
  Section table(const std::string& key) {
    const toml::value* e = take(key);
    if (e && !e->is_table()) fail(key, "must be a table, not " + type_name(*e));
    return Section(e, path_.empty() ? key : path_ + "." + key, file_);
  }
  // An array of tables ([[key]]).
  std::vector<Section> tables(const std::string& key) {
    const toml::value* e = take(key);
    std::vector<Section> out;
    if (!e) return out;
    if (!e->is_array()) fail(key, "must be an array of tables ([[" + key + "]])");
    int i = 0;
    for (const auto& x : e->as_array()) {
      const std::string p = (path_.empty() ? key : path_ + "." + key) + "[" + std::to_string(i++) + "]";
      if (!x.is_table()) Section(nullptr, p, file_).fail("", "must be a table");
      out.emplace_back(&x, p, file_);
    }
    return out;
  }
  void finish() const {
    if (!v_) return;
    for (const auto& [k, val] : v_->as_table())
      if (!used_.count(k)) fail(k, "unknown key");
  }
  const std::string& path() const { return path_; }

 private:
  static std::string type_name(const toml::value& v) {
    std::ostringstream s;
    s << v.type();
    return s.str();
  }
  const toml::value* find(const std::string& key) const {
    if (!v_ || key.empty()) return nullptr;
    const auto& t = v_->as_table();
    const auto it = t.find(key);
    return it == t.end() ? nullptr : &it->second;
  }
  const toml::value* take(const std::string& key) {
    used_.insert(key);
    return find(key);
  }
  const toml::value* v_;
  std::string path_, file_;
  std::set<std::string> used_;
};

}  // namespace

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

// [wavemaker]: a piston paddle as the tank's left wall (sph/piston_wavemaker.hpp).
void read_wavemaker(Section& top, CaseConfig& c) {
  if (!top.has("wavemaker")) return;
  Section s = top.table("wavemaker");
  WavemakerConfig& w = c.wavemaker;
  w.enabled = true;
  s.choice("type", {"piston"}, "piston");
  w.period = s.in_range("period", 0.1, 100.0, std::nullopt);
  const double d_default = c.still_water_level - c.geometry.bed_z(0.0);
  if (!(d_default > 0)) s.fail("depth", "the water at the paddle (x = 0) must be above the bed");
  w.depth = s.positive("depth", d_default);
  const bool has_h = s.has("height"), has_s = s.has("stroke");
  if (has_h == has_s) s.fail(has_h ? "stroke" : "height", "give either height or stroke (the other is derived)");
  const double m1 = sph::piston_transfer(sph::wavenumber(w.period, w.depth, c.solver.g) * w.depth);
  if (has_h) {
    w.height = s.positive("height");
    w.stroke = w.height / m1;
  } else {
    w.stroke = s.positive("stroke");
    w.height = w.stroke * m1;
  }
  if (w.height > 0.8 * w.depth) s.fail(has_h ? "height" : "stroke", "the wave height " + describe(w.height) + " m would break at the paddle (H/d > 0.8)");
  // Madsen's correction is second-order Stokes theory: valid for Ursell numbers
  // H L^2 / d^3 below 8 pi^2 / 3 (about 26). "auto" applies it only there; SF05 (U = 48) is
  // beyond it, and there the correction overshoots (H at G1 +18 % at dx = 10 mm).
  {
    const double k = sph::wavenumber(w.period, w.depth, c.solver.g), L = 2.0 * std::numbers::pi / k;
    w.ursell = w.height * L * L / std::pow(w.depth, 3);
    const toml::value* so = s.raw("second_order");
    if (!so || (so->is_string() && so->as_string().str == "auto")) {
      w.second_order = w.ursell < 8.0 * std::numbers::pi * std::numbers::pi / 3.0;
    } else if (so->is_boolean()) {
      w.second_order = so->as_boolean();
    } else {
      s.fail("second_order", "must be true, false or \"auto\"");
    }
  }
  w.ramp_periods = s.in_range("ramp_periods", 0.0, 100.0, 2.0);
  if (w.stroke > 0.5 * c.geometry.tank_length) s.fail("stroke", "exceeds half the tank length");
  s.finish();
  if (c.solver.g <= 0) s.fail("period", "a wavemaker needs gravity > 0");
  c.geometry.paddle_reach = sph::PistonMotion::make(w.period, w.height, w.depth, c.solver.g, w.second_order, w.ramp_periods).max_excursion();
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
    s.finish();
  }
  {
    Section s = top.table("gauges");
    coupling::GaugesConfig& ga = cc.gauges;
    ga.interval = s.in_range("interval", 0.0, c.t_end, std::min(0.01, c.t_end));
    if (s.has("points") && !(ga.interval > 0)) s.fail("interval", "must be > 0");
    ga.z_top = s.in_range("z_top", g.bed_min(), g.tank_height, g.tank_height);
    ga.fields = field_list(s, "fields", ga.fields, true, c.solver.viscosity == sph::ViscosityType::laminar_sps);
    std::set<std::string> names;
    for (Section& p : s.tables("points")) {
      coupling::GaugeSpec gs;
      gs.name = p.string("name", "");
      if (gs.name.empty() || gs.name.find_first_of("/. ") != std::string::npos)
        p.fail("name", "must be a non-empty name without '/', '.' or spaces");
      if (!names.insert(gs.name).second) p.fail("name", "gauge \"" + gs.name + "\" is given twice");
      gs.x = p.in_range("x", 0.0, g.tank_length, std::nullopt);
      if (ga.z_top <= g.bed_z(gs.x)) p.fail("x", "the gauge's bed lies above gauges.z_top");
      p.finish();
      ga.gauges.push_back(gs);
    }
    s.finish();
  }
}

}  // namespace

namespace {
// Applies "table.key=value" (value in TOML syntax) to the parsed file, creating tables.
void apply_override(toml::value& root, const std::string& fname, const std::string& o) {
  const auto eq = o.find('=');
  const std::string path = eq == std::string::npos ? "" : o.substr(0, eq);
  if (path.empty() || path.find_first_of(" []\"") != std::string::npos)
    throw CaseError(fname + ": --set '" + o + "': must be table.key=value (e.g. time.t_end=1.2)");
  toml::value v;
  try {
    std::istringstream snippet("v = " + o.substr(eq + 1));
    v = toml::parse(snippet, "--set " + path).as_table().at("v");
  } catch (const std::exception&) {
    throw CaseError(fname + ": --set '" + o + "': the value is not TOML (strings need quotes: case.name=\"x\")");
  }
  toml::value* at = &root;
  std::size_t start = 0;
  while (true) {
    const auto dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (key.empty()) throw CaseError(fname + ": --set '" + o + "': empty key");
    if (!at->is_table()) throw CaseError(fname + ": --set '" + o + "': '" + path.substr(0, start - 1) + "' is not a table");
    if (dot == std::string::npos) {
      at->as_table()[key] = v;
      return;
    }
    auto& t = at->as_table();
    if (!t.count(key)) t[key] = toml::table{};
    at = &t[key];
    start = dot + 1;
  }
}
}  // namespace

namespace {
void collect_differences(const toml::value* a, const toml::value* b, const std::string& path,
                         const std::vector<std::string>& ignore, std::vector<std::string>& out) {
  for (const std::string& i : ignore)
    if (path == i) return;
  if (a && b && a->is_table() && b->is_table()) {
    std::set<std::string> keys;
    for (const auto& [k, v] : a->as_table()) keys.insert(k);
    for (const auto& [k, v] : b->as_table()) keys.insert(k);
    for (const std::string& k : keys) {
      const auto& ta = a->as_table();
      const auto& tb = b->as_table();
      collect_differences(ta.count(k) ? &ta.at(k) : nullptr, tb.count(k) ? &tb.at(k) : nullptr, path.empty() ? k : path + "." + k,
                          ignore, out);
    }
    return;
  }
  if (!a || !b || !(*a == *b)) out.push_back(path.empty() ? "(the whole case)" : path);
}
}  // namespace

std::vector<std::string> case_differences(const std::string& a, const std::string& b, const std::vector<std::string>& ignore) {
  std::istringstream sa(a), sb(b);
  const toml::value va = toml::parse(sa, "checkpoint"), vb = toml::parse(sb, "case");
  std::vector<std::string> out;
  collect_differences(&va, &vb, "", ignore, out);
  return out;
}

CaseConfig load_case(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  const std::string fname = file.string();
  if (!std::filesystem::exists(file)) throw CaseError(fname + ": no such file");
  toml::value root;
  try {
    root = toml::parse(fname);
  } catch (const std::exception& e) {
    throw CaseError(fname + ": not a valid TOML file:\n" + e.what());
  }
  for (const std::string& o : overrides) apply_override(root, fname, o);
  CaseConfig c;
  c.file = file;
  c.overrides = overrides;
  {
    std::ostringstream text;
    text << root;
    c.effective_toml = text.str();
  }
  Section top(&root, "", fname);

  {
    Section s = top.table("case");
    c.name = s.string("name", file.stem().string());
    c.description = s.string("description", "");
    if (c.name.empty() || c.name.find('/') != std::string::npos) s.fail("name", "must be a non-empty name without '/'");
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
    if (std::abs(g.bed.front()[0]) > 1e-12 || std::abs(g.bed.back()[0] - g.tank_length) > 1e-9)
      geo.fail("bed", "must run from x = 0 to x = tank_length");
    for (std::size_t i = 1; i < g.bed.size(); ++i)
      if (!(g.bed[i][0] > g.bed[i - 1][0])) geo.fail("bed", "x must increase from point to point");
    for (const auto& p : g.bed)
      if (p[1] < -1e-12 || p[1] >= g.tank_height) geo.fail("bed", "z must lie in [0, tank_height)");
  } else {
    g.bed = {{0.0, 0.0}, {g.tank_length, 0.0}};
  }
  for (Section& f : geo.tables("fluid")) {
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
    s.rho0 = fl.positive("rho0", 1000.0);
    s.nu = fl.in_range("nu", 0.0, 1e-2, 1e-6);
    s.gamma = fl.in_range("gamma", 1.0, 10.0, 7.0);
    s.g = fl.in_range("gravity", 0.0, 100.0, 9.81);
    const bool has_c0 = fl.has("c0"), has_coef = fl.has("c0_coefficient");
    if (has_c0 && has_coef) fl.fail("c0", "give either c0 or c0_coefficient, not both");
    double depth = 0;
    for (const auto& b : g.fluid) depth = std::max(depth, b.z1 - std::min(b.z0, g.bed_z(0.5 * (b.x0 + b.x1))));
    depth = fl.positive("c0_depth", depth);
    s.depth = depth;
    if (has_c0) {
      s.c0 = fl.positive("c0");
    } else {
      const double coef = fl.in_range("c0_coefficient", 1.0, 1000.0, 10.0);
      if (s.g <= 0) fl.fail("c0_coefficient", "needs gravity > 0; give c0 instead");
      s.c0 = coef * std::sqrt(s.g * depth);
    }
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
    }
    c.dx_over_h = sp.positive("dx_over_h", 0.77);
    const double h_over_dx = 1.0 / c.dx_over_h;
    if (h_over_dx < 0.5 || h_over_dx > 2.5)
      sp.fail("dx_over_h", "h/dx = " + describe(h_over_dx) + " is outside 0.5-2.5 (dx_over_h must be in [0.4, 2])");
    s.h = s.dx / c.dx_over_h;
    const std::string visc = sp.choice("viscosity", {"artificial", "laminar", "laminar+sps"}, "artificial");
    s.viscosity = visc == "laminar" ? sph::ViscosityType::laminar
                : visc == "laminar+sps" ? sph::ViscosityType::laminar_sps : sph::ViscosityType::artificial;
    s.sps_cs = sp.in_range("sps_cs", 0.0, 0.5, 0.12);
    s.sps_ci = sp.in_range("sps_ci", 0.0, 0.1, 0.0066);
    s.alpha = sp.in_range("alpha", 0.0, 1.0, 0.02);
    const std::string dens = sp.choice("density", {"none", "shepard", "molteni2009", "fourtakas2019"}, "none");
    s.density = dens == "shepard" ? sph::DensityTreatment::shepard
              : dens == "molteni2009" ? sph::DensityTreatment::molteni2009
              : dens == "fourtakas2019" ? sph::DensityTreatment::fourtakas2019 : sph::DensityTreatment::none;
    s.delta = sp.in_range("delta", 0.0, 1.0, 0.1);
    s.shepard_period = static_cast<int>(sp.integer("shepard_period", 1, 100000, 30));
    s.xsph_eps = sp.in_range("xsph_epsilon", 0.0, 1.0, 0.0);
    sp.finish();
  }
  {
    Section b = top.table("boundary");
    s.wall = b.choice("type", {"dynamic", "repulsive"}, "dynamic") == "repulsive" ? sph::WallType::repulsive : sph::WallType::dynamic;
    g.wall_layers = static_cast<int>(b.integer("layers", 1, 8, 2));
    s.wall_spacing = b.positive("repulsive_spacing", 0.5 * s.dx);
    if (s.wall_spacing > s.dx) b.fail("repulsive_spacing", "must not exceed dx, or fluid leaks between wall particles");
    if (s.wall_spacing < 0.1 * s.dx) b.fail("repulsive_spacing", "must be at least dx/10 (it sets the number of wall particles)");
    b.finish();
  }
  {
    Section t = top.table("time");
    c.t_end = t.positive("t_end");
    s.cfl = t.number("cfl", 0.2);
    if (!(s.cfl > 0 && s.cfl < 1)) t.fail("cfl", "must be in (0, 1) (got " + describe(s.cfl) + ")");
    c.output_interval = t.positive("output_interval", c.t_end / 10);
    if (c.output_interval > c.t_end) t.fail("output_interval", "must not exceed t_end");
    s.fixed_dt = t.in_range("fixed_dt", 0.0, 1.0, 0.0);
    c.settle = t.in_range("settle", 0.0, 100.0, 0.0);
    c.settle_damping_time = t.positive("settle_damping_time", 0.01);
    if (s.fixed_dt > 0 && s.fixed_dt > 0.5 * s.h / s.c0)
      t.fail("fixed_dt", "exceeds half the acoustic limit h/c0 = " + describe(s.h / s.c0) + " s: the run would blow up");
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
    o.finish();
  }
  {
    Section k = top.table("checkpoint");
    c.checkpoint.interval_steps = k.integer("interval_steps", 0, 1000000000L, 0);
    c.checkpoint.interval_minutes = k.in_range("interval_minutes", 0.0, 1e6, 10.0);
    k.finish();
  }
  c.still_water_level = g.fluid.front().z1;
  read_wavemaker(top, c);
  read_coupling(top, c);
  top.finish();
  return c;
}

}  // namespace surfsph::cases
