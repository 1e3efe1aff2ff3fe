#pragma once
// `surfsph plot`: PNG line plots (viz/plot_xy.hpp) of a run's gauge series, or of any CSV
// table surfsph writes (exported gauges, diagnostics, wave statistics along the flume,
// spectra with -5/3 and -3 reference slopes, profiles).
#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace surfsph::app {

struct TablePlotRequest {
  std::filesystem::path csv;
  std::string x;                   // column for the x axis
  std::vector<std::string> y;      // columns to draw against it
  bool log_x = false, log_y = false;
  std::vector<double> slopes;      // reference power laws (e.g. -5/3, -3) through the first curve
  bool swap_axes = false;          // draw x vertically (vertical profiles: u(z))
  std::string title, x_label, y_label;
  std::filesystem::path out;       // "" : the CSV's name with .png
  std::array<int, 2> size{1000, 600};
};
std::filesystem::path plot_table(const TablePlotRequest& r);

struct GaugePlotRequest {
  std::filesystem::path run;
  std::vector<std::string> gauges;  // "" : all
  std::string quantity = "eta";     // eta (kernel level, and top particle dashed) | U
  std::filesystem::path out;        // "" : RUN/images/gauges_<quantity>.png
  std::array<int, 2> size{1200, 600};
};
std::filesystem::path plot_gauges(const GaugePlotRequest& r);

}  // namespace surfsph::app
