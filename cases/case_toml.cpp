// The case reader: the file's shape before parsing, --set overrides, the intervals against
// t_end, and the differences between two cases (a restart's check).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <sstream>
#include <toml.hpp>

#include "cases/case_reader.hpp"

namespace surfsph::cases {

namespace detail {
// toml11 parses nesting by recursion, dotted keys in worse than quadratic time and each
// line in time quadratic in its length: 1e5 nested brackets overflow the stack (a crash), a
// key of 3000 dotted parts or a 300 kB line takes seconds and longer ones hang. No case
// needs more than a few of either, so a case file's shape is checked first; returns "" or
// "line N: why".
std::string toml_shape_problem(const std::string& text) {
  constexpr std::size_t max_depth = 32, max_line = 4096;
  constexpr int max_key_parts = 32;
  for (std::size_t begin = 0, n = 1; begin < text.size(); ++n) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    if (end - begin > max_line)
      return "line " + std::to_string(n) + ": not a valid case file: " + std::to_string(end - begin) +
             " characters long (at most 4096: break long arrays over several lines)";
    begin = end + 1;
  }
  std::vector<char> open;  // '[' arrays and '{' inline tables
  long line = 1;
  char prev = '\n';        // the last significant character (a string counts as '"')
  bool in_key = false, in_header = false;
  int key_parts = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (ch == '\n') {
      ++line;
      prev = '\n';
      in_header = in_key = false;
      continue;
    }
    if (ch == ' ' || ch == '\t' || ch == '\r') continue;
    if (ch == '#') {  // a comment, to the end of the line
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
      continue;
    }
    const bool line_start = prev == '\n' && open.empty();
    if (line_start && ch == '[') {  // a table header: its dots count, its brackets do not nest
      in_header = true;
      key_parts = 1;
      while (i + 1 < text.size() && text[i + 1] == '[') ++i;
      prev = '[';
      continue;
    }
    if (line_start || (!open.empty() && open.back() == '{' && (prev == '{' || prev == ','))) {
      in_key = true;  // a key begins: at the top level, or in an inline table
      key_parts = 1;
    }
    if (ch == '"' || ch == '\'') {  // a string (or a quoted key), skipped
      const std::string close(text.compare(i, 3, std::string(3, ch)) == 0 ? 3 : 1, ch);
      std::size_t j = i + close.size();
      while (j < text.size() && text.compare(j, close.size(), close) != 0) {
        if (ch == '"' && text[j] == '\\') {  // an escape (basic strings only)
          if (++j < text.size() && text[j] == '\n') ++line;
        } else if (text[j] == '\n' && close.size() == 1) break;  // unterminated: toml11 says so
        else if (text[j] == '\n') ++line;
        ++j;
      }
      i = std::min(j + close.size(), text.size()) - 1;
      prev = '"';
      continue;
    }
    prev = ch;
    if (in_header || in_key) {
      if (ch == '.' && ++key_parts > max_key_parts) return "line " + std::to_string(line) + ": not a valid case file: a dotted key of more than 32 parts";
      if (ch == ']') in_header = false;
      if (ch == '=') in_key = false;
      continue;
    }
    if (ch == '[' || ch == '{') {
      open.push_back(ch);
      if (open.size() > max_depth) return "line " + std::to_string(line) + ": not a valid case file: arrays or inline tables nested more than 32 deep";
    } else if ((ch == ']' || ch == '}') && !open.empty()) {
      open.pop_back();
    }
  }
  return "";
}
}  // namespace detail

namespace detail {
// Applies "table.key=value" (value in TOML syntax) to the parsed file, creating tables.
void apply_override(toml::value& root, const std::string& fname, const std::string& o) {
  const auto eq = o.find('=');
  const std::string path = eq == std::string::npos ? "" : o.substr(0, eq);
  if (path.empty() || path.find_first_of(" []\"") != std::string::npos)
    throw CaseError(fname + ": --set '" + o + "': must be table.key=value (e.g. time.t_end=1.2)");
  toml::value v;
  if (const std::string why = toml_shape_problem("v = " + o.substr(eq + 1)); !why.empty())
    throw CaseError(fname + ": --set '" + o.substr(0, std::min<std::size_t>(o.size(), 80)) + "': " + why.substr(why.find(": ") + 2));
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
    if (!at->is_table()) {  // the file's value in the way: where it is, and what it is
      const auto loc = at->location();
      std::ostringstream type;
      type << at->type();
      throw CaseError(fname + ": " + (loc.line() > 0 ? "line " + std::to_string(loc.line()) + ": " : "") + "key '" +
                      path.substr(0, start - 1) + "': must be a table for --set '" + o + "', not " + type.str());
    }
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
}  // namespace detail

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

namespace detail {
// Every interval that may not exceed t_end, checked together before the tables are read:
// shortening t_end (--set time.t_end=0.01) would otherwise be refused once per interval, one
// at a time. One such interval is left to the table's own check (and its message).
void check_intervals_within_t_end(const toml::value& root, const std::string& fname) {
  auto number_at = [&](const char* table, const char* key) -> const toml::value* {
    if (!root.is_table() || !root.as_table().count(table)) return nullptr;
    const toml::value& t = root.as_table().at(table);
    if (!t.is_table() || !t.as_table().count(key)) return nullptr;
    const toml::value& v = t.as_table().at(key);
    return v.is_floating() || v.is_integer() ? &v : nullptr;
  };
  auto value_of = [](const toml::value& v) { return v.is_floating() ? v.as_floating() : static_cast<double>(v.as_integer()); };
  auto where = [](const toml::value& v) -> std::string {
    const auto loc = v.location();
    if (loc.file_name().rfind("--set", 0) == 0) return loc.file_name();
    return loc.line() > 0 ? "line " + std::to_string(loc.line()) : "";
  };
  const toml::value* end = number_at("time", "t_end");
  if (!end) return;
  const double t_end = value_of(*end);
  if (!(t_end > 0) || !std::isfinite(t_end)) return;
  static const std::pair<const char*, const char*> keys[] = {
      {"time", "output_interval"}, {"output", "front_interval"}, {"output", "diagnostics_interval"}, {"grid", "interval"},
      {"grid", "vti_interval"},    {"gauges", "interval"},      {"probes", "interval"},            {"breaking", "interval"}};
  std::vector<std::string> longer, sets;
  for (const auto& [table, key] : keys) {
    const toml::value* v = number_at(table, key);
    if (!v || !(value_of(*v) > t_end)) continue;
    const std::string name = std::string(table) + "." + key, at = where(*v);
    longer.push_back("key '" + name + "' = " + describe(value_of(*v)) + (at.empty() ? "" : " (" + at + ")"));
    sets.push_back("--set " + name + "=" + describe(t_end));
  }
  if (longer.size() < 2) return;
  std::string list, fix;
  for (std::size_t i = 0; i < longer.size(); ++i) {
    list += (i == 0 ? "" : i + 1 == longer.size() ? " and " : ", ") + longer[i];
    fix += (i == 0 ? "" : " ") + sets[i];
  }
  const std::string at = where(*end);
  throw CaseError(fname + ": " + std::to_string(longer.size()) + " intervals are longer than key 'time.t_end' = " + describe(t_end) +
                  " s" + (at.empty() ? "" : " (" + at + ")") + ": " + list + "; each must not exceed t_end (shorten them, e.g. " +
                  fix + ", or lengthen t_end)");
}
}  // namespace detail

}  // namespace surfsph::cases
