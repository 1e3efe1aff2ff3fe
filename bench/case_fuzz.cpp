#include "bench/case_fuzz.hpp"

#include <cxxabi.h>
#include <sys/wait.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <typeinfo>
#include <vector>

#include "app/case_run.hpp"
#include "cases/case_config.hpp"
#include "cases/geometry.hpp"
#include "coupling/coupler.hpp"

namespace surfsph::bench {

namespace {

using Lines = std::vector<std::string>;

std::size_t pick(std::mt19937_64& rng, std::size_t n) { return n ? std::uniform_int_distribution<std::size_t>(0, n - 1)(rng) : 0; }

template <class T, std::size_t N>
const T& pick_of(std::mt19937_64& rng, const std::array<T, N>& a) {
  return a[pick(rng, N)];
}

Lines split(const std::string& s) {
  Lines out;
  std::size_t start = 0;
  while (true) {
    const auto nl = s.find('\n', start);
    out.push_back(s.substr(start, nl == std::string::npos ? std::string::npos : nl - start));
    if (nl == std::string::npos) return out;
    start = nl + 1;
  }
}

std::string join(const Lines& l) {
  std::string s;
  for (std::size_t i = 0; i < l.size(); ++i) s += (i ? "\n" : "") + l[i];
  return s;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

bool is_header(const std::string& line) { return trim(line).rfind('[', 0) == 0; }
bool is_key_line(const std::string& line) {
  const std::string t = trim(line);
  return !t.empty() && t[0] != '#' && t[0] != '[' && t.find('=') != std::string::npos;
}

// Indices of the lines for which `pred` holds.
template <class Pred>
std::vector<std::size_t> lines_where(const Lines& l, Pred pred) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < l.size(); ++i)
    if (pred(l[i])) out.push_back(i);
  return out;
}

bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-' || c == '+'; }

// [begin, end) of every number literal: starts at a digit (or a sign or point before one)
// that does not continue a name such as G1.
std::vector<std::pair<std::size_t, std::size_t>> number_tokens(const std::string& s) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const bool digit = std::isdigit(static_cast<unsigned char>(s[i]));
    const bool lead = (s[i] == '-' || s[i] == '+' || s[i] == '.') && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1]));
    if (!(digit || lead) || (i > 0 && ident_char(s[i - 1]))) continue;
    std::size_t j = i + 1;
    while (j < s.size() && ident_char(s[j])) ++j;
    out.push_back({i, j});
    i = j;
  }
  return out;
}

// The closing bracket matching the opening one at `open` (strings skipped), or npos.
std::size_t matching_bracket(const std::string& s, std::size_t open) {
  const char o = s[open], c = o == '[' ? ']' : '}';
  int depth = 0;
  char quote = 0;
  for (std::size_t i = open; i < s.size(); ++i) {
    if (quote) {
      if (s[i] == quote) quote = 0;
      continue;
    }
    if (s[i] == '"' || s[i] == '\'') quote = s[i];
    else if (s[i] == o) ++depth;
    else if (s[i] == c && --depth == 0) return i;
  }
  return std::string::npos;
}

std::string format_number(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  std::string s = b;
  if (s == "inf" || s == "-inf" || s == "nan" || s == "-nan") return s == "-nan" ? "nan" : s;
  return s;
}

// `text` with table.key set to `value` (a multi-line array replaced whole); the key is added
// to its table, or the table at the end, where missing.
std::string set_key(const std::string& text, const std::string& table, const std::string& key, const std::string& value) {
  const std::string head = "[" + table + "]";
  std::size_t h = text.rfind(head, 0) == 0 ? 0 : text.find("\n" + head);
  if (h == std::string::npos) return text + "\n" + head + "\n" + key + " = " + value + "\n";
  h = text.find('\n', h + 1);
  if (h == std::string::npos) return text + "\n" + key + " = " + value + "\n";
  const std::size_t next = std::min(text.find("\n[", h), text.size());
  const std::size_t k = text.find("\n" + key + " = ", h);
  if (k == std::string::npos || k >= next) return text.substr(0, h + 1) + key + " = " + value + "\n" + text.substr(h + 1);
  const std::size_t v = k + key.size() + 4;
  std::size_t end = text.find('\n', v);
  if (v < text.size() && (text[v] == '[' || text[v] == '{')) end = matching_bracket(text, v) + 1;
  if (end == std::string::npos || end == 0) end = text.size();
  return text.substr(0, v) + value + text.substr(end);
}

const std::array<const char*, 16> kExtremes{"0", "-1", "1e308", "-1e308", "1e-300", "nan", "inf", "-inf", "123456789012",
                                           "0.5", "99999999999999999999999", "-0.0", "1e-9", "2", "1000", "9223372036854775807"};
const std::array<double, 7> kScales{10, 0.1, -1, 100, 0.01, 1.5, 0.5};
const std::array<const char*, 17> kOtherTypes{
    "\"text\"", "\"\"", "true", "false", "[1, 2]", "[]", "{a = 1}", "{}", "1979-05-27", "07:32:00", "[[1, 2], [3, 4]]",
    "[\"u\", \"w\"]", "0x7f", "{x = [0.0, 1.0], z = [0.0, 0.1]}", "[{name = \"G\", x = 0.5}]", "'''multi\nline'''", "[1, \"a\"]"};
const std::array<const char*, 22> kGarbage{"[", "]", "{", "}", "\"", "'", "\"\"\"", "'''", "=", "#", "\n", "\n[", "\n[[", ",",
                                          "\\", "\t", "\r", "\xEF\xBB\xBF", "\xff\xfe", "", "\x01", "\xc3"};  // "": a NUL byte
const std::array<const char*, 18> kExtraLines{
    "unknown_key = 1", "dx = 0.005", "interval = 0.01", "points = []", "fields = [\"u\"]", "x = [0.0, 1.0]",
    "name = \"x\"", "[extra]\nk = 1", "[grid]", "[gauges]\npoints = [{name = \"G\", x = 1e308}]",
    "[wavemaker]\nperiod = 2.0\nheight = 0.05", "[[gauges.points]]\nname = \"Q\"\nx = 0.2", "[guard]\nmax_particles = 1e12",
    "[checkpoint]\ninterval_steps = 1", "[[geometry.fluid]]\nx = [0.0, 0.1]\nz = [0.0, 0.05]", "[grid]\nspacing = 1e-300",
    "[output]\nparticles = false", "[time]\nfixed_dt = 1e-300"};

// Keys of every table ("table.key"), the optional ones too: a mutation adds one to its own
// table with an odd value, which reaches range checks no shipped case spells out.
const std::array<const char*, 77> kKnownKeys{
    "case.name", "geometry.tank_length", "geometry.tank_height", "geometry.bed", "guard.max_lost_fraction", "guard.dt_floor",
    "guard.max_particles", "fluid.rho0", "fluid.nu", "fluid.gamma", "fluid.gravity", "fluid.c0", "fluid.c0_coefficient",
    "fluid.c0_depth", "sph.kernel", "sph.dx", "sph.dx_over_h", "sph.viscosity", "sph.sps_cs", "sph.sps_ci", "sph.alpha",
    "sph.density", "sph.delta", "sph.shepard_period", "sph.xsph_epsilon", "boundary.type", "boundary.layers", "boundary.keep_fluid_out", "boundary.isolated_at_rest",
    "boundary.repulsive_spacing", "time.t_end", "time.cfl", "time.output_interval", "time.fixed_dt", "time.settle",
    "time.settle_damping_time", "output.particles", "output.fields", "output.front_interval", "output.diagnostics_interval",
    "checkpoint.interval_steps", "checkpoint.interval_minutes", "wavemaker.period", "wavemaker.height", "wavemaker.stroke",
    "wavemaker.depth", "wavemaker.second_order", "wavemaker.ramp_periods", "wavemaker.spectrum", "wavemaker.hm0", "wavemaker.tp",
    "wavemaker.gamma", "wavemaker.seed", "wavemaker.components", "wavemaker.f_min", "wavemaker.f_max", "wavemaker.absorption", "wavemaker.absorption_gauge",
    "wavemaker.absorption_filter_time", "wavemaker.absorption_drift_time", "wavemaker.absorption_max_offset", "wavemaker.absorption_interval",
    "coupling.complete_kernel_sum", "coupling.interior",
    "grid.x", "grid.z", "grid.spacing", "grid.interval", "grid.vti_interval", "gauges.interval", "gauges.z_top", "gauges.fields",
    "turbulence.grid", "turbulence.period", "turbulence.bins", "turbulence.start", "turbulence.transverse_factor"};
const std::array<const char*, 12> kKeyValues{"true", "\"repulsive\"", "\"laminar+sps\"", "\"cubic\"", "\"shepard\"", "[0.0, 1e308]",
                                            "[0.1, 0.2]", "8", "30", "0.001", "1e-7", "\"auto\""};

std::string typo(std::string key, std::mt19937_64& rng) {
  if (key.empty()) return "x";
  const std::size_t i = pick(rng, key.size());
  switch (pick(rng, 6)) {
    case 0: key.erase(i, 1); break;
    case 1: key.insert(i, 1, key[i]); break;
    case 2: if (i + 1 < key.size()) std::swap(key[i], key[i + 1]); else key += "s"; break;
    case 3: key[i] = static_cast<char>(std::toupper(static_cast<unsigned char>(key[i]))); break;
    case 4: key += "s"; break;
    default: key = "sph." + key; break;  // a dotted key: a sub-table of that name
  }
  return key.empty() ? "x" : key;
}

// One mutation, in place. False when it found nothing to act on (the caller tries another).
bool mutate_once(std::string& text, std::mt19937_64& rng) {
  Lines lines = split(text);
  switch (pick(rng, 16)) {
    case 0: case 1: case 2: {  // a number replaced by an extreme
      const auto toks = number_tokens(text);
      if (toks.empty()) return false;
      const auto [a, b] = toks[pick(rng, toks.size())];
      text.replace(a, b - a, pick_of(rng, kExtremes));
      return true;
    }
    case 3: {  // a number scaled: wrong but plausible, so range checks near real values are hit
      const auto toks = number_tokens(text);
      if (toks.empty()) return false;
      const auto [a, b] = toks[pick(rng, toks.size())];
      std::string lit = text.substr(a, b - a);
      std::erase(lit, '_');
      const double v = std::strtod(lit.c_str(), nullptr);
      text.replace(a, b - a, format_number(v * pick_of(rng, kScales)));
      return true;
    }
    case 4: {  // a value replaced by one of another type
      const auto keys = lines_where(lines, is_key_line);
      if (keys.empty()) return false;
      std::string& l = lines[keys[pick(rng, keys.size())]];
      l = l.substr(0, l.find('=') + 1) + " " + pick_of(rng, kOtherTypes);
      break;
    }
    case 5: {  // a line deleted
      if (lines.size() < 2) return false;
      lines.erase(lines.begin() + static_cast<long>(pick(rng, lines.size())));
      break;
    }
    case 6: {  // a line duplicated
      const std::size_t i = pick(rng, lines.size());
      lines.insert(lines.begin() + static_cast<long>(i), lines[i]);
      break;
    }
    case 7: {  // two lines swapped (a key moves to another table)
      if (lines.size() < 2) return false;
      std::swap(lines[pick(rng, lines.size())], lines[pick(rng, lines.size())]);
      break;
    }
    case 8: {  // a key misspelt
      const auto keys = lines_where(lines, is_key_line);
      if (keys.empty()) return false;
      std::string& l = lines[keys[pick(rng, keys.size())]];
      const auto eq = l.find('=');
      l = typo(trim(l.substr(0, eq)), rng) + " " + l.substr(eq);
      break;
    }
    case 9: {  // a table header changed
      const auto heads = lines_where(lines, is_header);
      if (heads.empty()) return false;
      std::string& l = lines[heads[pick(rng, heads.size())]];
      const std::string t = trim(l);
      const bool array = t.rfind("[[", 0) == 0;
      const std::size_t a = array ? 2 : 1, e = t.find(']');
      const std::string name = e == std::string::npos || e < a ? "x" : t.substr(a, e - a);
      const std::array<std::string, 7> variants{array ? "[" + name + "]" : "[[" + name + "]]", "[" + typo(name, rng) + "]",
                                                "[" + name + ".x]", "[" + name, name + "]", "[" + trim(lines[heads[pick(rng, heads.size())]]).substr(1),
                                                "[[" + name + "s]]"};
      l = pick_of(rng, variants);
      break;
    }
    case 10: {  // truncated
      if (text.empty()) return false;
      text.resize(pick(rng, text.size()));
      return true;
    }
    case 11: {  // garbage inserted
      const std::size_t at = pick(rng, text.size() + 1);
      std::string g;
      if (pick(rng, 3) == 0)
        for (std::size_t n = 1 + pick(rng, 8); n > 0; --n) g += static_cast<char>(pick(rng, 256));
      else if (const char* t = pick_of(rng, kGarbage); *t)
        g = t;
      else
        g = std::string(1, '\0');
      text.insert(at, g);
      return true;
    }
    case 12: {  // an array emptied, shortened, lengthened or nested
      std::vector<std::size_t> opens;
      for (std::size_t i = 1; i < text.size(); ++i) {
        if (text[i] != '[') continue;
        std::size_t k = i - 1;  // a value's bracket follows '=', ',' or '[' (a header's follows a newline)
        while (k > 0 && (text[k] == ' ' || text[k] == '\t')) --k;
        const std::size_t nl = text.rfind('\n', i), start = nl == std::string::npos ? 0 : nl + 1;
        if (is_header(text.substr(start, i + 1 - start))) continue;
        if (text[k] == '=' || text[k] == ',' || (text[k] == '[' && k + 1 == i)) opens.push_back(i);
      }
      if (opens.empty()) return false;
      const std::size_t o = opens[pick(rng, opens.size())], c = matching_bracket(text, o);
      if (c == std::string::npos) return false;
      const std::string inner = text.substr(o + 1, c - o - 1);
      std::string repl;
      switch (pick(rng, 5)) {
        case 0: repl = "[]"; break;
        case 1: { const auto comma = inner.rfind(','); repl = "[" + inner.substr(0, comma == std::string::npos ? 0 : comma) + "]"; break; }
        case 2: repl = "[" + inner + ", 0.5]"; break;
        case 3: repl = "[" + inner + ", [1.0, 0.1]]"; break;
        default: repl = "[[" + inner + "]]"; break;
      }
      text.replace(o, c - o + 1, repl);
      return true;
    }
    case 13: {  // a known key added to its own table (or the table with it, at the end)
      const std::string full = pick_of(rng, kKnownKeys);
      const std::string table = full.substr(0, full.find('.')), key = full.substr(full.find('.') + 1);
      std::string value;
      switch (pick(rng, 3)) {
        case 0: value = pick_of(rng, kExtremes); break;
        case 1: value = pick_of(rng, kOtherTypes); break;
        default: value = pick_of(rng, kKeyValues); break;
      }
      const auto heads = lines_where(lines, [&](const std::string& l) { return trim(l) == "[" + table + "]"; });
      if (heads.empty()) {
        lines.push_back("[" + table + "]\n" + key + " = " + value);
        break;
      }
      std::size_t i = heads.front() + 1;  // the key's line if the table has it (a second one is a syntax error)
      while (i < lines.size() && !is_header(lines[i]) && !(is_key_line(lines[i]) && trim(lines[i].substr(0, lines[i].find('='))) == key)) ++i;
      if (i < lines.size() && !is_header(lines[i])) lines[i] = key + " = " + value;
      else lines.insert(lines.begin() + static_cast<long>(heads.front() + 1), key + " = " + value);
      break;
    }
    case 14: {  // a pathological shape: deep nesting, long dotted keys, long lists and strings
      const std::array<std::size_t, 5> sizes{33, 300, 3000, 10001, 100000};
      const std::size_t n = sizes[pick(rng, sizes.size())];
      auto repeat = [](const std::string& s, std::size_t k) {
        std::string out;
        out.reserve(s.size() * k);
        for (std::size_t i = 0; i < k; ++i) out += s;
        return out;
      };
      std::string add;
      switch (pick(rng, 8)) {
        case 0: add = "x = " + repeat("[", n) + repeat("]", n); break;
        case 1: add = "x = " + repeat("{a = ", n) + "1" + repeat("}", n); break;
        case 2: add = "a" + repeat(".a", n) + " = 1"; break;
        case 3: add = "[a" + repeat(".a", n) + "]"; break;
        case 4: {  // many gauges (one a line: a single line that long is refused as such)
          std::string list = "[";
          for (std::size_t i = 0; i < n; ++i) list += (i ? ",\n" : "\n") + ("{name = \"P" + std::to_string(i) + "\", x = 0.01}");
          text = set_key(text, "gauges", "points", list + "]");
          return true;
        }
        case 5: {  // a flat bed of many points from x = 0 to the tank's length
          std::smatch m;
          static const std::regex length(R"(\ntank_length = ([0-9.eE+-]+))");
          const double L = std::regex_search(text, m, length) ? std::strtod(m[1].str().c_str(), nullptr) : 1.0;
          std::string list = "[";
          for (std::size_t i = 0; i <= n; ++i) list += (i ? ",\n[" : "\n[") + format_number(L * double(i) / double(n)) + ", 0.0]";
          text = set_key(text, "geometry", "bed", list + "]");
          return true;
        }
        case 6: add = repeat("[[geometry.fluid]]\nx = [0.0, 1.0]\nz = [0.0, 0.3]\n", std::min<std::size_t>(n, 3000)); break;
        default: add = "[case]\ndescription = \"" + repeat("x", 100 * n) + "\""; break;
      }
      lines.insert(lines.begin() + static_cast<long>(pick(rng, lines.size() + 1)), add);
      break;
    }
    default: {  // a key or table added: unknown, misplaced, or a new table
      const auto heads = lines_where(lines, is_header);
      const std::size_t after = heads.empty() || pick(rng, 4) == 0 ? 0 : heads[pick(rng, heads.size())] + 1;
      lines.insert(lines.begin() + static_cast<long>(std::min(after, lines.size())), pick_of(rng, kExtraLines));
      break;
    }
  }
  text = join(lines);
  return true;
}

std::string demangled(const std::type_info& t) {
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> n(abi::__cxa_demangle(t.name(), nullptr, nullptr, &status), std::free);
  return status == 0 && n ? n.get() : t.name();
}

// An upper bound on the particles build_scene() would make: every lattice cell of every
// block, and a band of wall layers along the whole outline. Decides what is cheap to build.
double particle_bound(const cases::CaseConfig& c) {
  const cases::Geometry& g = c.geometry;
  const double dx = c.solver.dx;
  double n = 0;
  for (const auto& b : g.fluid) n += ((b.x1 - b.x0) / dx + 1) * ((b.z1 - b.z0) / dx + 1);
  double outline = g.tank_length + 2 * g.tank_height + g.paddle_reach;
  for (std::size_t i = 1; i < g.bed.size(); ++i) outline += std::hypot(g.bed[i][0] - g.bed[i - 1][0], g.bed[i][1] - g.bed[i - 1][1]);
  const double spacing = sph::wall_layers_like_fluid(c.solver.wall) ? dx : std::min(dx, c.solver.wall_spacing);
  n += (outline / spacing + 8.0 * (g.wall_layers + 2)) * (g.wall_layers + 2);
  return std::isfinite(n) ? n : 1e300;
}

// What a scene that load_case() accepted must satisfy; "" if it does.
std::string scene_problem(const cases::CaseConfig& c, const cases::Scene& s) {
  if (s.fluid == 0) return "accepted, but its blocks hold no fluid particle";
  const sph::Particles& P = s.particles;
  for (std::size_t a = 0; a < P.size(); ++a)
    if (!std::isfinite(P.x[a]) || !std::isfinite(P.z[a]) || !(P.rho[a] > 0) || !std::isfinite(P.rho[a]) || !(P.m[a] > 0) ||
        !std::isfinite(P.m[a]))
      return "accepted, but particle " + std::to_string(a) + " is not finite (x " + format_number(P.x[a]) + ", z " +
             format_number(P.z[a]) + ", rho " + format_number(P.rho[a]) + ", m " + format_number(P.m[a]) + ")";
  for (double v : {s.box.x_min, s.box.x_max, s.box.z_min, s.box.z_max})
    if (!std::isfinite(v)) return "accepted, but the domain box is not finite";
  if (const std::size_t out = cases::count_outside_tank(P, c.geometry))
    return "accepted, but " + std::to_string(out) + " fluid particles start outside the tank";
  const double dt = app::estimate_dt(c);
  if (!(dt > 0) || !std::isfinite(dt)) return "accepted, but its time step at rest is " + format_number(dt);
  return "";
}

std::string tail(const std::string& s, std::size_t n) { return s.size() <= n ? s : "..." + s.substr(s.size() - n); }

}  // namespace

std::mt19937_64 input_rng(std::uint64_t seed, std::uint64_t index) {
  // splitmix64 of (seed, index): neighbouring inputs get unrelated streams
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ULL + index + 0x632BE59BD9B4E019ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return std::mt19937_64(z ^ (z >> 31));
}

std::string mutate(const std::string& toml_text, std::mt19937_64& rng) {
  std::string text = toml_text;
  const std::size_t n = 1 + pick(rng, 3);
  for (std::size_t done = 0, tries = 0; done < n && tries < 50; ++tries)
    if (mutate_once(text, rng)) ++done;
  return text;
}

std::string quick_variant(const std::string& toml_text, double t_end) {
  static const std::regex interval(R"(^(\s*)(output_interval|front_interval|diagnostics_interval|interval|vti_interval)\s*=.*$)");
  static const std::regex end(R"(^(\s*)t_end\s*=.*$)"), settle(R"(^(\s*)settle\s*=.*$)");
  Lines lines = split(toml_text);
  for (std::string& l : lines) {
    l = std::regex_replace(l, interval, "$1$2 = " + format_number(t_end / 2));
    l = std::regex_replace(l, end, "$1t_end = " + format_number(t_end));
    l = std::regex_replace(l, settle, "$1settle = 0.0");
  }
  return join(lines);
}

bool names_key_or_line(const std::string& message) {
  static const std::regex key(R"(key '[^']+')"), line(R"(line [0-9]+)"), quoted(R"((^|\n) *[0-9]+ \| )");
  return std::regex_search(message, key) || std::regex_search(message, line) || std::regex_search(message, quoted);
}

FuzzOutcome check_case_text(const std::string& text, const std::filesystem::path& scratch_file, double max_build) {
  {
    std::ofstream out(scratch_file, std::ios::binary | std::ios::trunc);
    out << text;
  }
  FuzzOutcome r;
  cases::CaseConfig c;
  try {
    c = cases::load_case(scratch_file);
  } catch (const cases::CaseError& e) {
    r.message = e.what();
    r.kind = names_key_or_line(r.message) ? FuzzOutcome::rejected : FuzzOutcome::defect;
    if (r.kind == FuzzOutcome::defect) r.message = "rejected naming no key or line: " + r.message;
    return r;
  } catch (const std::exception& e) {
    r.kind = FuzzOutcome::defect;
    r.message = "load_case threw " + demangled(typeid(e)) + ": " + e.what();
    return r;
  } catch (...) {
    r.kind = FuzzOutcome::defect;
    r.message = "load_case threw a non-std exception";
    return r;
  }
  if (particle_bound(c) > max_build) return r;  // accepted; too big to build here
  try {
    const cases::Scene s = cases::build_scene(c);
    r.built = true;
    r.particles = s.particles.size();
    if (std::string why = scene_problem(c, s); !why.empty()) {
      r.kind = FuzzOutcome::defect;
      r.message = why;
      return r;
    }
    // the projection's set-up too (gauge columns, grid nodes), where its grid is small
    const coupling::CouplingConfig& cc = c.coupling;
    const double nodes = cc.grid.enabled ? ((cc.grid.x_max - cc.grid.x_min) / cc.grid.spacing + 1) *
                                               ((cc.grid.z_max - cc.grid.z_min) / cc.grid.spacing + 1)
                                         : 0;
    if ((cc.grid.enabled || !cc.gauges.gauges.empty()) && nodes < 1e6) {
      const cases::Geometry geo = c.geometry;
      coupling::Coupler coupler(cc, c.solver, [geo](double x) { return geo.bed_z(x); }, geo.tank_length);
    }
  } catch (const std::exception& e) {
    r.kind = FuzzOutcome::defect;
    r.message = "accepted, but setting it up threw " + demangled(typeid(e)) + ": " + e.what();
  }
  return r;
}

CliOutcome check_case_cli(const std::string& binary, const std::string& text, const std::filesystem::path& scratch_dir,
                          double t_end, int timeout_s, double max_cost) {
  namespace fs = std::filesystem;
  const fs::path file = scratch_dir / "case.toml", out = scratch_dir / "run", log = scratch_dir / "log.txt";
  fs::remove_all(out);
  {
    std::ofstream f(file, std::ios::binary | std::ios::trunc);
    f << text;
  }
  const std::vector<std::string> sets{"time.t_end=" + format_number(t_end), "time.settle=0"};
  // An accepted mutation may be a long run rather than a hang (dx ten times finer, a tiny
  // fixed step): past `max_cost` particle-steps the program only checks it, which must pass.
  bool long_run = false;
  try {
    const cases::CaseConfig c = cases::load_case(file, sets);
    long_run = particle_bound(c) * std::ceil((c.settle + c.t_end) / app::estimate_dt(c)) > max_cost;
  } catch (const std::exception&) {
    // rejected: the program has to say so itself
  }
  const std::string cmd = "timeout " + std::to_string(timeout_s) + " " + binary + (long_run ? " check '" : " run '") + file.string() +
                          (long_run ? "'" : "' --out '" + out.string() + "' -j1") + " --set " + sets[0] + " --set " + sets[1] + " > '" +
                          log.string() + "' 2>&1";
  const auto t0 = std::chrono::steady_clock::now();
  const int status = std::system(cmd.c_str());
  CliOutcome r;
  r.checked_only = long_run;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  {
    std::ifstream in(log, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    r.output = tail(s.str(), 2000);
  }
  auto defect = [&](const std::string& why) {
    r.defect = true;
    r.why = why;
  };
  if (r.exit_code == 124) defect("still running after " + std::to_string(timeout_s) + " s (a hang?)");
  else if (r.exit_code != 0 && r.exit_code != 2) defect("exit code " + std::to_string(r.exit_code) + " (0 or 2 expected)");
  else if (r.exit_code == 2 && fs::exists(out)) defect("rejected (exit 2), but the output folder was left behind");
  else if (r.exit_code == 2 && !names_key_or_line(r.output)) defect("rejected (exit 2) naming no key or line");
  else if (long_run && r.exit_code != 0) defect("accepted in-process, but `surfsph check` exits " + std::to_string(r.exit_code));
  else if (!long_run && r.exit_code == 0 && !fs::exists(out / "summary.json")) defect("exit 0, but no summary.json in the output folder");
  fs::remove_all(out);
  return r;
}

std::vector<BaseCase> read_base_cases(const std::vector<std::filesystem::path>& files) {
  std::vector<BaseCase> out;
  for (const auto& p : files) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    out.push_back({p.stem().string(), s.str()});
  }
  return out;
}

std::vector<std::filesystem::path> case_files_in(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> paths;
  for (const auto& e : std::filesystem::directory_iterator(folder))
    if (e.path().extension() == ".toml") paths.push_back(e.path());
  std::sort(paths.begin(), paths.end());
  return paths;
}

}  // namespace surfsph::bench
