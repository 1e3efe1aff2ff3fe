#pragma once
// A CSV table with a header row: what surfsph writes (diagnostics, front, exported gauges,
// wave statistics) and what `surfsph plot table` draws. Empty cells read as NaN, and so does
// a label column (one whose first cell is text, such as gauge names).
#include <filesystem>
#include <string>
#include <vector>

namespace surfsph::analysis {

struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  // Throws std::invalid_argument naming the column and listing the ones there are.
  const std::vector<double>& column(const std::string& name) const;
};

// '#' comment lines are skipped; the first other line is the header. Throws
// std::runtime_error naming the file and line for a ragged row or a cell that is not a number.
Table read_csv_table(const std::filesystem::path& file);

}  // namespace surfsph::analysis
