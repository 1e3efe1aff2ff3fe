#include "analysis/table.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace surfsph::analysis {

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream s(line);
  while (std::getline(s, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}
std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}
}  // namespace

const std::vector<double>& Table::column(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return columns[i];
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("no column '" + name + "' (the table has: " + list + ")");
}

Table read_csv_table(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open");
  Table t;
  std::vector<bool> text;  // label columns
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    line = trim(line);
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> cells = split(line);
    if (t.names.empty()) {
      for (const auto& c : cells) t.names.push_back(trim(c));
      t.columns.resize(t.names.size());
      continue;
    }
    if (cells.size() != t.names.size())
      throw std::runtime_error(file.string() + ": line " + std::to_string(lineno) + ": " + std::to_string(cells.size()) +
                               " cells, the header has " + std::to_string(t.names.size()));
    const bool first_row = t.columns.front().empty();
    if (first_row) text.assign(cells.size(), false);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::string c = trim(cells[i]);
      char* end = nullptr;
      const double v = c.empty() ? 0.0 : std::strtod(c.c_str(), &end);
      const bool number = !c.empty() && end != c.c_str() && *end == '\0';
      // a column whose first cell is text (a gauge name) is a label column: NaN throughout
      if (first_row && !c.empty() && !number) text[i] = true;
      if (!number && !c.empty() && !text[i])
        throw std::runtime_error(file.string() + ": line " + std::to_string(lineno) + ": '" + c + "' in column " + t.names[i] + " is not a number");
      t.columns[i].push_back(number && !text[i] ? v : std::nan(""));
    }
  }
  if (t.names.empty()) throw std::runtime_error(file.string() + ": no header row");
  return t;
}

}  // namespace surfsph::analysis
