#include "app/waves_command.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "analysis/waves.hpp"
#include "app/report_format.hpp"
#include "cases/case_config.hpp"
#include "sph/piston_wavemaker.hpp"
#include "grid/series_file.hpp"
#include "viz/display.hpp"
#include "viz/plot_xy.hpp"
#include "viz/pvd_collection.hpp"

namespace surfsph::app {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

const char* const kCriterion =
    "front angle theta = atan(max d(eta)/dt on the crest's front / sqrt(g (d + crest))), median over the waves; "
    "breaking onset = the first gauge (in x) whose median theta exceeds 60 deg";


// The first rows of a series that every series of the gauge has (a killed run may be ragged).
std::vector<double> head(std::vector<double> v, std::size_t n) {
  v.resize(std::min(v.size(), n));
  return v;
}

std::vector<double> minus(std::vector<double> v, double level) {
  for (double& x : v) x -= level;
  return v;
}

}  // namespace

// Time for linear waves of this period to travel from the paddle (x = 0) to x at the group
// velocity c_g = (w/k) (1 + 2kd / sinh 2kd) / 2 of the local still depth (0 past the shoreline).
double travel_time(const cases::CaseConfig& c, double period, double x) {
  const double g = c.solver.g > 0 ? c.solver.g : 9.81, w = 2.0 * std::numbers::pi / period;
  const int n = 400;
  double t = 0;
  for (int i = 0; i < n; ++i) {
    const double xm = (i + 0.5) * x / n, d = c.still_water_level - c.geometry.bed_z(xm);
    if (!(d > 1e-3)) break;
    const double k = sph::wavenumber(period, d, g), kd = k * d;
    const double cg = 0.5 * (w / k) * (1.0 + 2.0 * kd / std::sinh(2.0 * kd));
    t += (x / n) / cg;
  }
  return t;
}

std::pair<double, std::string> wave_period(const cases::CaseConfig& c, std::optional<double> given, const std::filesystem::path& case_file) {
  if (given) {
    if (!(*given > 0) || !std::isfinite(*given)) throw cases::CaseError("--period: must be > 0 s");
    return {*given, "--period"};
  }
  if (c.wavemaker.enabled && c.wavemaker.period > 0) return {c.wavemaker.period, "case wavemaker"};
  throw cases::CaseError(case_file.string() + ": the case has no [wavemaker] period; give the wave period with --period");
}

double statistics_start(const cases::CaseConfig& c, double period, double warmup_periods, double x) {
  return period * std::ceil((warmup_periods * period + travel_time(c, period, x)) / period - 1e-9);
}

WavesReport waves_command(const WavesRequest& request) {
  const std::filesystem::path& run = request.run;
  const auto h5_file = run / "gauges.h5", case_file = run / "case.toml";
  if (!std::filesystem::exists(h5_file)) throw cases::CaseError(run.string() + ": no gauges.h5 (does the case have [gauges] points?)");
  if (!std::filesystem::exists(case_file)) throw cases::CaseError(run.string() + ": no case.toml (is it a run folder?)");
  if (!(request.warmup_periods >= 0) || !std::isfinite(request.warmup_periods))
    throw cases::CaseError("--warmup: must be a number of periods >= 0");
  const cases::CaseConfig c = cases::load_case(case_file);

  WavesReport report;
  const auto [period, period_source] = wave_period(c, request.period, case_file);
  const double t_start = request.warmup_periods * period, swl = c.still_water_level, g = c.solver.g > 0 ? c.solver.g : 9.81;
  report.period_s = period;
  report.t_start_s = t_start;

  const grid::SeriesReader h5(h5_file);
  const std::vector<double> t_all = h5.read("t").values;
  const std::vector<std::string> names = h5.has("gauges") ? h5.members("gauges") : std::vector<std::string>{};
  if (names.empty()) throw cases::CaseError(h5_file.string() + ": no gauges in the file");
  const double t_end = t_all.empty() ? nan : t_all.back();
  if (!(t_end > t_start))
    throw cases::CaseError(h5_file.string() + ": the series ends at t = " + csv_number(t_end) + " s, before the warm-up of " +
                           csv_number(request.warmup_periods) + " periods (" + csv_number(t_start) + " s) is over");

  std::vector<analysis::WaveStats> stats;
  std::vector<std::vector<double>> crests_t;
  for (const std::string& name : names) {
    const std::string grp = "gauges/" + name;
    std::vector<double> kernel = h5.read(grp + "/eta_kernel").values, top = h5.read(grp + "/eta_top").values;
    const std::size_t n = std::min({t_all.size(), kernel.size(), top.size()});
    const std::vector<double> t = head(t_all, n), eta = minus(head(std::move(kernel), n), swl),
                              eta_top = minus(head(std::move(top), n), swl);
    GaugeWaves gw;
    gw.gauge = name;
    gw.x_m = h5.attribute_number(grp, "x_m");
    gw.d_m = swl - h5.attribute_number(grp, "z_bed_m");
    analysis::WaveStats s, s_top;
    analysis::FrontSteepness front;
    std::vector<double> harm;
    // the warm-up counts from the paddle: add the time the ramped wave train's front takes to
    // reach this gauge at the linear group velocity over the bed (the first full waves
    // arrive no earlier),
    // rounded up to whole periods, so the mean (set-up) and rms cover whole waves
    const double t0 = statistics_start(c, period, request.warmup_periods, gw.x_m);
    gw.t_start_s = t0;
    try {
      s = analysis::zero_upcrossing(t, eta, t0);
      s_top = analysis::zero_upcrossing(t, eta_top, t0);
      // the front angle from the unsmoothed kernel-sum level: it is smooth already, and a
      // running mean would take a third off the steepest rise rates at 100 Hz
      front = analysis::front_steepness(t, eta, analysis::zero_upcrossing(t, eta, t0, {1, 0.2}), gw.d_m, g);
      harm = analysis::harmonic_amplitudes(t, eta, 1 / period, t0, 3);
    } catch (const std::invalid_argument& e) {  // a series the analysis cannot take (t not increasing)
      throw cases::CaseError(h5_file.string() + ": gauge " + name + ": " + e.what());
    }
    gw.waves = s.waves;
    gw.H_m = s.H_mean;
    gw.H_std_m = s.H_std;
    gw.H_top_m = s_top.H_mean;
    gw.setup_m = s.setup;
    gw.crest_m = s.crest;
    gw.trough_m = s.trough;
    gw.eta_rms_m = s.eta_rms;
    gw.H_over_d = gw.d_m > 0 ? s.H_mean / gw.d_m : nan;
    gw.T_m_s = s.T_mean;
    gw.front_angle_deg = front.median_deg;
    gw.a2_over_a1 = harm[1] > 0 ? harm[2] / harm[1] : nan;
    report.gauges.push_back(gw);
    stats.push_back(s);
  }
  // sorted by x (the file lists gauges by name: G10 before G2)
  std::vector<std::size_t> order(report.gauges.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return report.gauges[a].x_m < report.gauges[b].x_m; });
  {
    std::vector<GaugeWaves> gs;
    std::vector<analysis::WaveStats> ss;
    for (std::size_t i : order) gs.push_back(report.gauges[i]), ss.push_back(stats[i]);
    report.gauges = std::move(gs);
    stats = std::move(ss);
  }
  std::vector<double> xs, angles;
  for (const auto& gw : report.gauges) xs.push_back(gw.x_m), angles.push_back(gw.front_angle_deg);
  report.breaking = analysis::breaking_onset(xs, angles);
  std::optional<std::size_t> highest;
  for (std::size_t i = 0; i < report.gauges.size(); ++i)
    if (std::isfinite(report.gauges[i].H_m) && (!highest || report.gauges[i].H_m > report.gauges[*highest].H_m)) highest = i;

  const std::filesystem::path out = request.out.empty() ? run / "waves" : request.out;
  std::filesystem::create_directories(out);

  // waves.csv
  {
    std::ostringstream s;
    s << "gauge,x_m,d_m,waves,H_m,H_std_m,H_top_m,setup_m,crest_m,trough_m,eta_rms_m,H_over_d,T_m_s,front_angle_deg,a2_over_a1\n";
    for (const auto& gw : report.gauges) {
      s << gw.gauge << ',' << csv_number(gw.x_m) << ',' << csv_number(gw.d_m) << ',' << gw.waves;
      for (double v : {gw.H_m, gw.H_std_m, gw.H_top_m, gw.setup_m, gw.crest_m, gw.trough_m, gw.eta_rms_m, gw.H_over_d, gw.T_m_s,
                       gw.front_angle_deg, gw.a2_over_a1})
        s << ',' << csv_number(v);
      s << '\n';
    }
    viz::write_atomically(out / "waves.csv", s.str());
    report.files.push_back(out / "waves.csv");
  }

  // waves.json
  {
    nlohmann::json j;
    j["case"] = c.name;
    j["run"] = std::filesystem::absolute(run).lexically_normal().string();
    j["series"] = "eta_kernel - still_water_level (H_top_m: eta_top)";
    j["period_s"] = period;
    j["period_source"] = period_source;
    j["warmup_periods"] = request.warmup_periods;
    j["t_start_s"] = t_start;
    j["t_end_s"] = t_end;
    j["still_water_level_m"] = swl;
    j["target_height_m"] = c.wavemaker.enabled ? json_number(c.wavemaker.height) : nlohmann::json(nullptr);
    const analysis::WaveOptions o;
    j["method"] = {{"zero_upcrossing", "mean-level up-crossings with hysteresis; waves with dry samples dropped"},
                   {"smoothing_samples", o.smoothing},
                   {"hysteresis_std", o.hysteresis},
                   {"harmonics", "least squares a0 + sum_{n=1..3} a_n cos(2 pi n t/T) + b_n sin(2 pi n t/T)"}};
    nlohmann::json gauges = nlohmann::json::array();
    for (std::size_t i = 0; i < report.gauges.size(); ++i) {
      const GaugeWaves& gw = report.gauges[i];
      const analysis::WaveStats& s = stats[i];
      gauges.push_back({{"gauge", gw.gauge},
                        {"x_m", gw.x_m},
                        {"t_start_s", gw.t_start_s},
                        {"d_m", gw.d_m},
                        {"waves", gw.waves},
                        {"H_m", json_number(gw.H_m)},
                        {"H_std_m", json_number(gw.H_std_m)},
                        {"H_scatter", json_number(s.H_scatter())},
                        {"H_rms_m", json_number(s.H_rms)},
                        {"H_max_m", json_number(s.H_max)},
                        {"H_top_m", json_number(gw.H_top_m)},
                        {"setup_m", json_number(gw.setup_m)},
                        {"crest_m", json_number(gw.crest_m)},
                        {"trough_m", json_number(gw.trough_m)},
                        {"crest_mean_m", json_number(s.crest_mean)},
                        {"trough_mean_m", json_number(s.trough_mean)},
                        {"eta_rms_m", json_number(gw.eta_rms_m)},
                        {"H_over_d", json_number(gw.H_over_d)},
                        {"T_m_s", json_number(gw.T_m_s)},
                        {"front_angle_deg", json_number(gw.front_angle_deg)},
                        {"a2_over_a1", json_number(gw.a2_over_a1)},
                        {"wet_fraction", s.samples ? json_number(double(s.wet_samples) / double(s.samples)) : nlohmann::json(nullptr)}});
    }
    j["gauges"] = gauges;
    if (report.breaking) {
      const GaugeWaves& b = report.gauges[*report.breaking];
      j["breaking"] = {{"criterion", kCriterion},
                       {"gauge", b.gauge},
                       {"x_m", b.x_m},
                       {"H_b_m", json_number(b.H_m)},
                       {"front_angle_deg", json_number(b.front_angle_deg)}};
    } else {
      j["breaking"] = nullptr;
    }
    j["breaking_criterion"] = kCriterion;
    if (highest)
      j["highest"] = {{"gauge", report.gauges[*highest].gauge}, {"x_m", report.gauges[*highest].x_m}, {"H_m", report.gauges[*highest].H_m}};
    else
      j["highest"] = nullptr;
    viz::write_atomically(out / "waves.json", j.dump(2) + "\n");
    report.files.push_back(out / "waves.json");
  }

  // waves.png
  if (viz::has_display()) {
    viz::PlotSpec spec;
    spec.title = c.name + ": wave height, set-up and envelopes along the flume (t >= " + csv_number(t_start) + " s)";
    spec.x_label = "x (m)";
    spec.y_label = "m";
    const auto curve = [&](const std::string& label, std::size_t colour, auto field) {
      viz::Curve cv;
      cv.label = label;
      cv.rgb = viz::palette(colour);
      cv.points = report.gauges.size() == 1;
      for (const auto& gw : report.gauges) cv.x.push_back(gw.x_m), cv.y.push_back(field(gw));
      spec.curves.push_back(std::move(cv));
    };
    curve("H (zero up-crossing)", 0, [](const GaugeWaves& gw) { return gw.H_m; });
    curve("set-up", 1, [](const GaugeWaves& gw) { return gw.setup_m; });
    curve("crest (max eta)", 2, [](const GaugeWaves& gw) { return gw.crest_m; });
    curve("trough (min eta)", 3, [](const GaugeWaves& gw) { return gw.trough_m; });
    double lo = 0, hi = 0;
    for (const auto& cv : spec.curves)
      for (double y : cv.y)
        if (std::isfinite(y)) lo = std::min(lo, y), hi = std::max(hi, y);
    if (hi > lo) spec.y_range = std::array<double, 2>{lo - 0.05 * (hi - lo), hi + 0.3 * (hi - lo)};  // room for the legend
    if (report.breaking) {
      const double xb = report.gauges[*report.breaking].x_m;
      viz::Curve b;
      b.label = "breaking onset (" + report.gauges[*report.breaking].gauge + ")";
      b.x = {xb, xb};
      b.y = {lo, hi};
      b.rgb = {110, 110, 110};
      b.dashed = true;
      spec.curves.push_back(std::move(b));
    }
    viz::plot_xy(out / "waves.png", spec);
    report.files.push_back(out / "waves.png");
  } else {
    report.notes.push_back("no display: waves.png skipped (run under `xvfb-run -a` to get it)");
  }

  // the summary table
  {
    std::ostringstream s;
    char line[256];
    std::snprintf(line, sizeof line, "%s: T = %.4g s (%s), statistics from t = %.4g s (%.3g periods of warm-up) plus each gauge's travel time, in whole periods\n", c.name.c_str(),
                  period, period_source.c_str(), t_start, request.warmup_periods);
    s << line;
    std::snprintf(line, sizeof line, "%-8s %8s %7s %5s %8s %7s %8s %8s %8s %6s %6s\n", "gauge", "x_m", "d_m", "waves", "H_m",
                  "H_std/H", "setup_m", "crest_m", "trough_m", "angle", "a2/a1");
    s << line;
    for (std::size_t i = 0; i < report.gauges.size(); ++i) {
      const GaugeWaves& gw = report.gauges[i];
      std::snprintf(line, sizeof line, "%-8s %8.4f %7.4f %5zu %8.4f %7.3f %8.4f %8.4f %8.4f %6.1f %6.3f%s\n", gw.gauge.c_str(), gw.x_m,
                    gw.d_m, gw.waves, gw.H_m, gw.H_std_m / gw.H_m, gw.setup_m, gw.crest_m, gw.trough_m, gw.front_angle_deg,
                    gw.a2_over_a1, report.breaking == i ? "  <- breaking onset" : "");
      s << line;
    }
    if (!report.breaking) s << "no gauge has a median front angle above 60 deg (no breaking onset)\n";
    report.summary = s.str();
  }
  return report;
}

}  // namespace surfsph::app
