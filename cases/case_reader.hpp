#pragma once
// The case reader's parts (cases/case_config.cpp reads the file; case_wavemaker.cpp,
// case_coupling.cpp and case_toml.cpp read their tables and check the file's shape): not
// part of the library's interface.
#include <cmath>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>
#include <toml.hpp>

#include "cases/case_config.hpp"

namespace surfsph::cases::detail {


inline std::string describe(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// One TOML table of the case file. Every key read is remembered, so finish() can reject
// the ones nobody asked for (typos must not pass silently).
class Section {
 public:
  // `asked`, where given, collects the full path of every key the reader asks for (present
  // or not): the documentation test compares it with docs/cases.md.
  Section(const toml::value* v, std::string path, std::string file, std::set<std::string>* asked = nullptr)
      : v_(v), path_(std::move(path)), file_(std::move(file)), asked_(asked) {}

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
    return Section(e, path_.empty() ? key : path_ + "." + key, file_, asked_);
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
      out.emplace_back(&x, p, file_, asked_);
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
    if (asked_) asked_->insert(path_.empty() ? key : path_ + "." + key);
    return find(key);
  }
  const toml::value* v_;
  std::string path_, file_;
  std::set<std::string> used_;
  std::set<std::string>* asked_;
};


// At most a million outputs of each kind up to t_end: a mistyped interval (1e-300) would
// write a file or a row at every step.
inline void check_output_count(const Section& s, const std::string& key, double interval, double t_end) {
  if (interval > 0 && t_end / interval > 1e6)
    s.fail(key, "gives " + describe(std::floor(t_end / interval)) + " outputs up to t_end (at most 1e6)");
}

// [wavemaker] (case_wavemaker.cpp); [coupling], [grid], [gauges], [probes] (case_coupling.cpp).
void read_wavemaker(Section& top, CaseConfig& c);
void read_coupling(Section& top, CaseConfig& c);

// case_toml.cpp: "" or "line N: why" for a file whose nesting, dotted keys or lines would
// make the TOML parser crash or hang; a --set "table.key=value" applied to the parsed file;
// every interval longer than t_end refused in one message.
std::string toml_shape_problem(const std::string& text);
void apply_override(toml::value& root, const std::string& fname, const std::string& o);
void check_intervals_within_t_end(const toml::value& root, const std::string& fname);

}  // namespace surfsph::cases::detail
