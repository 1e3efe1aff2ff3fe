// 2-D line plots as PNG, drawn with VTK's charts (vtkChartXY), so the project needs no
// second plotting stack: VTK is already there for the ParaView output and the particle
// renders. A plot is rendered off-screen at exactly the size asked for and written through
// a temporary file, so a reader never sees half a PNG.
//
// The window draws through a display connection held for the whole plot (display.hpp).
//
// NaN (or an infinity) breaks a line: each curve is cut into its finite runs, one vtkPlot
// per run, all in the curve's colour and only the first in the legend. (VTK 9.1's
// vtkPlotLine happens to skip non-finite points itself; cutting keeps the gaps and the
// axis ranges independent of that undocumented behaviour.) Output is deterministic (no
// multisampling, nothing time-dependent), so the same plot gives the same bytes.
#include "viz/plot_xy.hpp"

#include <vtkAxis.h>
#include <vtkChart.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <utility>

#include "viz/display.hpp"
#include "viz/offscreen.hpp"

namespace surfsph::viz {
namespace {

// Text sizes (points = pixels at VTK's 72 dpi), readable on the default 1000 x 600 plot.
constexpr int kTitleFont = 20, kAxisTitleFont = 16, kTickFont = 14, kLegendFont = 14;
constexpr unsigned char kGrid = 225;  // light grey grid lines behind the data

std::string curve_name(std::size_t i, const Curve& c) {
  return "curve " + std::to_string(i) + (c.label.empty() ? std::string() : " ('" + c.label + "')");
}

bool is_gap(const Curve& c, std::size_t k) { return !std::isfinite(c.x[k]) || !std::isfinite(c.y[k]); }

void check_log_values(std::size_t i, const Curve& c, const std::vector<double>& v, const char* axis) {
  for (double value : v)
    if (std::isfinite(value) && value <= 0)
      throw std::invalid_argument("plot_xy: " + curve_name(i, c) + " has the non-positive value " + std::to_string(value) +
                                  " on the logarithmic " + axis + " axis");
}

void check_range(const std::optional<std::array<double, 2>>& range, bool log, const char* axis) {
  if (!range) return;
  const auto [lo, hi] = *range;
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi))
    throw std::invalid_argument(std::string("plot_xy: the ") + axis + " range needs finite min < max");
  if (log && lo <= 0) throw std::invalid_argument(std::string("plot_xy: the logarithmic ") + axis + " range must be positive");
}

void validate(const PlotSpec& spec) {
  if (spec.width <= 0 || spec.height <= 0) throw std::invalid_argument("plot_xy: the image size must be positive");
  bool any_point = false;
  for (std::size_t i = 0; i < spec.curves.size(); ++i) {
    const Curve& c = spec.curves[i];
    if (c.x.size() != c.y.size())
      throw std::invalid_argument("plot_xy: " + curve_name(i, c) + " has " + std::to_string(c.x.size()) + " x values but " +
                                  std::to_string(c.y.size()) + " y values");
    if (!std::isfinite(c.width) || c.width <= 0) throw std::invalid_argument("plot_xy: " + curve_name(i, c) + " needs a positive width");
    if (spec.log_x) check_log_values(i, c, c.x, "x");
    if (spec.log_y) check_log_values(i, c, c.y, "y");
    any_point |= !c.x.empty();
  }
  if (!any_point) throw std::invalid_argument("plot_xy: nothing to plot (no curves, or only empty ones)");
  check_range(spec.x_range, spec.log_x, "x");
  check_range(spec.y_range, spec.log_y, "y");
}

// The runs of points [begin, end) with finite x and y: the pieces of line between gaps.
std::vector<std::pair<std::size_t, std::size_t>> finite_runs(const Curve& c) {
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  for (std::size_t k = 0; k < c.x.size();) {
    while (k < c.x.size() && is_gap(c, k)) ++k;
    const std::size_t begin = k;
    while (k < c.x.size() && !is_gap(c, k)) ++k;
    if (k > begin) runs.emplace_back(begin, k);
  }
  return runs;
}

vtkSmartPointer<vtkTable> run_table(const Curve& c, std::size_t begin, std::size_t end) {
  vtkNew<vtkDoubleArray> x, y;
  x->SetName("x");
  y->SetName("y");
  for (std::size_t k = begin; k < end; ++k) {
    x->InsertNextValue(c.x[k]);
    y->InsertNextValue(c.y[k]);
  }
  auto table = vtkSmartPointer<vtkTable>::New();
  table->AddColumn(x);
  table->AddColumn(y);
  return table;
}

void style_plot(vtkPlot* plot, const Curve& c, bool in_legend) {
  plot->SetColor(c.rgb[0], c.rgb[1], c.rgb[2], 255);
  plot->SetWidth(static_cast<float>(c.width));
  plot->GetPen()->SetLineType(c.dashed ? vtkPen::DASH_LINE : vtkPen::SOLID_LINE);
  if (c.points) {
    auto* points = vtkPlotPoints::SafeDownCast(plot);
    points->SetMarkerStyle(vtkPlotPoints::CIRCLE);
    points->SetMarkerSize(static_cast<float>(3 * c.width));
  }
  // an unlabelled plot would otherwise show its y column's name in the legend
  plot->SetLabel(c.label);
  plot->SetLegendVisibility(in_legend && !c.label.empty());
}

void add_curve(vtkChartXY* chart, const Curve& c) {
  bool first = true;
  for (const auto& [begin, end] : finite_runs(c)) {
    vtkPlot* plot = chart->AddPlot(c.points ? vtkChart::POINTS : vtkChart::LINE);
    plot->SetInputData(run_table(c, begin, end), "x", "y");
    style_plot(plot, c, first);
    first = false;
  }
}

void style_text(vtkTextProperty* text, int size, bool bold) {
  text->SetFontSize(size);
  text->SetColor(0, 0, 0);
  text->SetBold(bold);
}

void style_axis(vtkAxis* axis, const std::string& title, bool log, const std::optional<std::array<double, 2>>& range) {
  axis->SetTitle(title);
  style_text(axis->GetTitleProperties(), kAxisTitleFont, false);
  style_text(axis->GetLabelProperties(), kTickFont, false);
  axis->GetPen()->SetColor(0, 0, 0, 255);
  axis->GetGridPen()->SetColor(kGrid, kGrid, kGrid, 255);
  axis->SetLogScale(log);
  if (range) {
    axis->SetBehavior(vtkAxis::FIXED);
    axis->SetUnscaledRange((*range)[0], (*range)[1]);  // in data units, log axis or not
  }
}

void build_chart(vtkChartXY* chart, const PlotSpec& spec) {
  chart->SetTitle(spec.title);
  style_text(chart->GetTitleProperties(), kTitleFont, true);
  style_axis(chart->GetAxis(vtkAxis::BOTTOM), spec.x_label, spec.log_x, spec.x_range);
  style_axis(chart->GetAxis(vtkAxis::LEFT), spec.y_label, spec.log_y, spec.y_range);
  bool labelled = false;
  for (const Curve& c : spec.curves) {
    add_curve(chart, c);
    labelled |= !c.label.empty();
  }
  chart->SetShowLegend(spec.legend && labelled);
  chart->GetLegend()->SetLabelSize(kLegendFont);
  chart->GetLegend()->GetLabelProperties()->SetColor(0, 0, 0);
}

// Draws `chart` off-screen at width x height through `display` and writes it to `png`. A
// bare window, renderer and context actor: what vtkContextView wraps, less its interactor,
// which an image does not need (and which warns without VTK::InteractionStyle linked).
void render_png(vtkChartXY* chart, int width, int height, const DisplayConnection& display, const std::filesystem::path& png) {
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkContextActor> actor;
  actor->GetScene()->SetRenderer(renderer);
  actor->GetScene()->AddItem(chart);
  renderer->AddActor(actor);
  vtkNew<vtkRenderWindow> window;
  set_up_offscreen(window, width, height, display);
  window->AddRenderer(renderer);
  write_window_png(window, png);
}

}  // namespace

void plot_xy(const std::filesystem::path& png, const PlotSpec& spec) {
  const DisplayConnection x("plotting");  // held until the window is gone (display.hpp)
  validate(spec);
  vtkNew<vtkChartXY> chart;
  build_chart(chart, spec);
  render_png(chart, spec.width, spec.height, x, png);
}

Curve slope_line(double slope, double x0, double y0, double x_min, double x_max, const std::string& label) {
  if (!std::isfinite(slope) || !std::isfinite(x0) || !std::isfinite(y0) || !(x0 > 0))
    throw std::invalid_argument("slope_line: needs a finite slope and y0 and a positive x0");
  if (!std::isfinite(x_min) || !std::isfinite(x_max) || !(x_min > 0) || !(x_max > x_min))
    throw std::invalid_argument("slope_line: needs 0 < x_min < x_max");
  constexpr int n = 32;  // log-spaced samples: straight on log-log axes, smooth on linear ones
  Curve c;
  c.label = label;
  c.rgb = {110, 110, 110};
  c.dashed = true;
  c.width = 1.5;
  for (int i = 0; i < n; ++i) {
    const double x = i == n - 1 ? x_max : x_min * std::pow(x_max / x_min, static_cast<double>(i) / (n - 1));
    c.x.push_back(x);
    c.y.push_back(y0 * std::pow(x / x0, slope));
  }
  return c;
}

std::array<unsigned char, 3> palette(std::size_t i) {
  static constexpr std::array<std::array<unsigned char, 3>, 8> okabe_ito{{
      {0, 114, 178},    // blue
      {213, 94, 0},     // vermillion
      {0, 158, 115},    // bluish green
      {230, 159, 0},    // orange
      {86, 180, 233},   // sky blue
      {204, 121, 167},  // reddish purple
      {240, 228, 66},   // yellow
      {0, 0, 0},        // black
  }};
  return okabe_ito[i % okabe_ito.size()];
}

}  // namespace surfsph::viz
