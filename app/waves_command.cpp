#include "app/waves_command.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "analysis/overturn.hpp"
#include "analysis/waves.hpp"
#include "app/checkpoint.hpp"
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

// Mean and sample std (n - 1) of the finite values (NaN: none; the std: fewer than two).
std::pair<double, double> mean_std(const std::vector<double>& v) {
  double s = 0, n = 0;
  for (double x : v)
    if (std::isfinite(x)) s += x, ++n;
  if (n == 0) return {nan, nan};
  const double m = s / n;
  double ss = 0;
  for (double x : v)
    if (std::isfinite(x)) ss += (x - m) * (x - m);
  return {m, n > 1 ? std::sqrt(ss / (n - 1)) : nan};
}

// The plunge from the overturn samples (waves_command.hpp); `gauges` sorted by x.
PlungeReport plunge_report(const cases::CaseConfig& c, const std::vector<analysis::OverturnSample>& samples, double period,
                           double warmup_periods, const std::vector<GaugeWaves>& gauges, const std::filesystem::path& file) {
  PlungeReport p;
  // the warm-up as for a gauge at the window's offshore edge: the waves that reach it after
  p.t_start_s = statistics_start(c, period, warmup_periods, c.breaking.enabled ? c.breaking.window[0] : 0.0);
  try {
    p.episodes = analysis::overturn_episodes(samples, period, p.t_start_s, c.breaking.enabled ? c.breaking.min_pocket : 3);
  } catch (const std::invalid_argument& e) {
    throw cases::CaseError(file.string() + ": " + e.what());
  }
  std::vector<double> xp, xt, xpocket, db;
  for (const analysis::OverturnEpisode& e : p.episodes) {
    xp.push_back(e.x_p);
    xt.push_back(e.x_touchdown);
    xpocket.push_back(e.touchdown_pocket_x);
    db.push_back(c.still_water_level - c.geometry.bed_z(e.x_p));
    p.touchdowns += std::isfinite(e.x_touchdown);
  }
  std::tie(p.x_p_m, p.x_p_std_m) = mean_std(xp);
  std::tie(p.touchdown_x_m, p.touchdown_x_std_m) = mean_std(xt);
  p.touchdown_pocket_x_m = mean_std(xpocket).first;
  std::tie(p.d_b_m, p.d_b_std_m) = mean_std(db);
  p.H_b_m = p.H_b_std_m = nan;
  for (std::size_t i = 0; i < gauges.size(); ++i)
    if (gauges[i].x_m <= p.x_p_m + 1e-9 && std::isfinite(gauges[i].H_m) && (!p.H_b_gauge || gauges[i].H_m > gauges[*p.H_b_gauge].H_m))
      p.H_b_gauge = i;
  if (p.H_b_gauge) p.H_b_m = gauges[*p.H_b_gauge].H_m, p.H_b_std_m = gauges[*p.H_b_gauge].H_std_m;
  p.H_b_over_d_b = p.d_b_m > 0 ? p.H_b_m / p.d_b_m : nan;
  // the two scatters as independent relative errors
  p.H_b_over_d_b_std = p.H_b_over_d_b * std::hypot(p.H_b_std_m / p.H_b_m, p.d_b_std_m / p.d_b_m);
  p.x_p_error_m = std::abs(p.x_p_m - PlungeReference::x_p_m);
  p.H_b_error = p.H_b_m / PlungeReference::H_b_m - 1;
  return p;
}

}  // namespace

std::vector<analysis::OverturnSample> read_breaking_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line)) throw cases::CaseError(file.string() + ": cannot be read, or empty");
  if (line != kBreakingHeader)
    throw cases::CaseError(file.string() + ": line 1: not the header of breaking.csv (" + std::string(kBreakingHeader) + ")");
  std::vector<analysis::OverturnSample> out;
  std::vector<std::string> rows;
  while (std::getline(in, line))
    if (!line.empty()) rows.push_back(line);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    std::vector<double> v;
    std::size_t begin = 0;
    bool bad = false;
    while (true) {
      const std::size_t end = std::min(rows[r].find(',', begin), rows[r].size());
      const std::string cell = rows[r].substr(begin, end - begin);
      if (cell.empty()) {
        v.push_back(nan);
      } else {
        char* stop = nullptr;
        v.push_back(std::strtod(cell.c_str(), &stop));
        bad |= *stop != '\0';
      }
      if (end == rows[r].size()) break;
      begin = end + 1;
    }
    if (v.size() != kBreakingColumns || bad || !std::isfinite(v[0])) {
      if (r + 1 == rows.size()) break;  // a run killed in the middle of its last row
      throw cases::CaseError(file.string() + ": line " + std::to_string(r + 2) + ": not " + std::to_string(kBreakingColumns) +
                             " numbers (or empty cells) with t first");
    }
    analysis::OverturnSample s;
    s.t = v[0];
    s.o.overhung_columns = std::isfinite(v[1]) ? int(v[1]) : 0;
    s.o.toe_x = v[2], s.o.tip_x = v[3], s.o.tip_z = v[4];
    s.o.pocket_cells = std::isfinite(v[5]) ? int(v[5]) : 0;
    s.o.pocket_x = v[6], s.o.crest_x = v[7], s.o.crest_z = v[8];
    out.push_back(s);
  }
  return out;
}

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

  if (const auto breaking_file = run / "breaking.csv"; std::filesystem::exists(breaking_file))
    report.plunge = plunge_report(c, read_breaking_csv(breaking_file), period, request.warmup_periods, report.gauges, breaking_file);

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
    if (report.plunge) {
      const PlungeReport& p = *report.plunge;
      nlohmann::json episodes = nlohmann::json::array(), xps = nlohmann::json::array(), xts = nlohmann::json::array();
      for (const analysis::OverturnEpisode& e : p.episodes) {
        episodes.push_back({{"t_start_s", e.t_start},
                            {"x_p_m", json_number(e.x_p)},
                            {"crest_z_m", json_number(e.crest_z)},
                            {"max_overhung_columns", e.max_overhung_columns},
                            {"t_last_overturned_s", json_number(e.t_last_overturned)},
                            {"t_touchdown_s", json_number(e.t_touchdown)},
                            {"x_touchdown_m", json_number(e.x_touchdown)},
                            {"touchdown_pocket_x_m", json_number(e.touchdown_pocket_x)}});
        xps.push_back(json_number(e.x_p));
        xts.push_back(json_number(e.x_touchdown));
      }
      nlohmann::json params = nullptr;
      if (c.breaking.enabled)
        params = {{"window_m", c.breaking.window}, {"interval_s", c.breaking.interval}, {"cell_m", c.breaking.cell},
                  {"min_gap", c.breaking.min_gap}, {"min_columns", c.breaking.min_columns}, {"min_pocket", c.breaking.min_pocket}};
      using R = PlungeReference;
      j["plunge"] = {
          {"source", "breaking.csv"},
          {"definition", analysis::kOverturnDefinition},
          {"H_b_definition", "the largest mean zero up-crossing H of the gauges at or offshore of mean x_p; d_b = still_water_level - bed_z(x_p)"},
          {"parameters", params},
          {"t_start_s", p.t_start_s},
          {"episodes", p.episodes.size()},
          {"x_p_m", {{"mean", json_number(p.x_p_m)}, {"std", json_number(p.x_p_std_m)}, {"per_episode", xps}}},
          {"touchdown_x_m", {{"mean", json_number(p.touchdown_x_m)}, {"std", json_number(p.touchdown_x_std_m)}, {"per_episode", xts},
                             {"touchdowns", p.touchdowns}, {"pocket_x_mean", json_number(p.touchdown_pocket_x_m)}}},
          {"H_b_m", {{"value", json_number(p.H_b_m)}, {"std", json_number(p.H_b_std_m)},
                     {"gauge", p.H_b_gauge ? nlohmann::json(report.gauges[*p.H_b_gauge].gauge) : nlohmann::json(nullptr)},
                     {"x_m", p.H_b_gauge ? nlohmann::json(report.gauges[*p.H_b_gauge].x_m) : nlohmann::json(nullptr)}}},
          {"d_b_m", {{"mean", json_number(p.d_b_m)}, {"std", json_number(p.d_b_std_m)}}},
          {"H_b_over_d_b", {{"value", json_number(p.H_b_over_d_b)}, {"std", json_number(p.H_b_over_d_b_std)}}},
          {"per_episode", episodes},
          {"experiment", {{"source", R::source}, {"x_p_m", R::x_p_m}, {"x_p_std_m", R::x_p_std_m}, {"H_b_m", R::H_b_m},
                          {"d_b_m", R::d_b_m}, {"H_b_over_d_b", R::H_b_over_d_b}}},
          {"errors", {{"x_p_abs_m", json_number(p.x_p_error_m)}, {"H_b_relative", json_number(p.H_b_error)}}}};
    } else {
      j["plunge"] = nullptr;
    }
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
    if (report.plunge) hi = std::max(hi, PlungeReference::H_b_m);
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
    if (report.plunge) {
      // the experiment's plunge point and breaker height, and the measured ones
      const PlungeReport& p = *report.plunge;
      const auto vertical = [&](const std::string& label, double x, std::array<unsigned char, 3> rgb) {
        viz::Curve v;
        v.label = label;
        v.x = {x, x};
        v.y = {lo, hi};
        v.rgb = rgb;
        v.dashed = true;
        spec.curves.push_back(std::move(v));
      };
      const auto point = [&](const std::string& label, double x, double y, std::array<unsigned char, 3> rgb) {
        viz::Curve v;
        v.label = label;
        v.x = {x - 0.04, x, x + 0.04};  // a short horizontal bar with markers
        v.y = {y, y, y};
        v.rgb = rgb;
        v.points = true;
        spec.curves.push_back(std::move(v));
      };
      char label[128];
      std::snprintf(label, sizeof label, "x_p, experiment (%s): %.2f m", PlungeReference::source, PlungeReference::x_p_m);
      vertical(label, PlungeReference::x_p_m, viz::palette(7));
      std::snprintf(label, sizeof label, "H_b, experiment: %.3f m", PlungeReference::H_b_m);
      point(label, PlungeReference::x_p_m, PlungeReference::H_b_m, viz::palette(7));
      if (std::isfinite(p.x_p_m)) {
        std::snprintf(label, sizeof label, "x_p, this run: %.3f m (%zu waves)", p.x_p_m, p.episodes.size());
        vertical(label, p.x_p_m, viz::palette(5));
        if (std::isfinite(p.H_b_m)) {  // at its gauge
          const GaugeWaves& gb = report.gauges[*p.H_b_gauge];
          std::snprintf(label, sizeof label, "H_b, this run: %.3f m (%s)", p.H_b_m, gb.gauge.c_str());
          point(label, gb.x_m, p.H_b_m, viz::palette(5));
        }
      }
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
    if (report.plunge) {
      const PlungeReport& p = *report.plunge;
      std::snprintf(line, sizeof line, "plunge (breaking.csv): %zu overturning waves from t = %.4g s%s\n", p.episodes.size(), p.t_start_s,
                    p.episodes.empty() ? ": no front face turned past vertical in the window (no x_p, H_b or touchdown)" : "");
      s << line;
    }
    if (report.plunge && !report.plunge->episodes.empty()) {
      const PlungeReport& p = *report.plunge;
      using R = PlungeReference;
      std::snprintf(line, sizeof line, "  x_p  = %.3f +- %.3f m   (experiment %.2f +- %.2f m; |error| %.3f m)\n", p.x_p_m, p.x_p_std_m,
                    R::x_p_m, R::x_p_std_m, p.x_p_error_m);
      s << line;
      std::snprintf(line, sizeof line, "  H_b  = %.4f +- %.4f m at %s (experiment %.3f m; error %+.1f %%)\n", p.H_b_m, p.H_b_std_m,
                    p.H_b_gauge ? report.gauges[*p.H_b_gauge].gauge.c_str() : "no gauge", R::H_b_m, 100 * p.H_b_error);
      s << line;
      std::snprintf(line, sizeof line, "  d_b  = %.4f +- %.4f m   (experiment %.3f m);  H_b/d_b = %.3f +- %.3f (experiment %.1f)\n", p.d_b_m,
                    p.d_b_std_m, R::d_b_m, p.H_b_over_d_b, p.H_b_over_d_b_std, R::H_b_over_d_b);
      s << line;
      std::snprintf(line, sizeof line, "  jet touchdown x = %.3f +- %.3f m (%zu of %zu waves seen landing)\n", p.touchdown_x_m,
                    p.touchdown_x_std_m, p.touchdowns, p.episodes.size());
      s << line;
    }
    report.summary = s.str();
  }
  return report;
}

}  // namespace surfsph::app
