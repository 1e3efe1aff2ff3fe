#pragma once
// 2-D line plots as PNG, drawn by VTK's charts (vtkChartXY) off-screen: gauge time series,
// quantities along the flume, spectra on log-log axes with reference slopes, vertical
// profiles. Needs an X display (display.hpp): run under `xvfb-run -a`.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace surfsph::viz {

struct Curve {
  std::string label;              // legend entry ("" : none)
  std::vector<double> x, y;       // NaN in either breaks the line (a gap)
  std::array<unsigned char, 3> rgb{0, 0, 0};
  bool dashed = false;            // reference lines
  bool points = false;            // markers instead of a line
  double width = 2.0;             // pixels
};

struct PlotSpec {
  std::string title, x_label, y_label;  // labels carry their units: "t (s)"
  bool log_x = false, log_y = false;
  std::vector<Curve> curves;
  int width = 1000, height = 600;       // pixels
  std::optional<std::array<double, 2>> x_range, y_range;  // default: from the data
  bool legend = true;
};

// Writes `png` (through a temporary file and a rename). Throws NoDisplay without a display,
// std::invalid_argument for an empty plot, a curve whose x and y differ in length, or
// non-positive values on a log axis (named in the message).
void plot_xy(const std::filesystem::path& png, const PlotSpec& spec);

// A reference power law y = y0 (x / x0)^slope over [x_min, x_max], dashed grey: the -5/3
// and -3 lines of a spectrum.
Curve slope_line(double slope, double x0, double y0, double x_min, double x_max, const std::string& label);

// A fixed palette for curve i (distinguishable, colour-blind safe: Okabe & Ito 2008).
std::array<unsigned char, 3> palette(std::size_t i);

}  // namespace surfsph::viz
