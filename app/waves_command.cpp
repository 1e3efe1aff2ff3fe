#include "app/waves_command.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "analysis/irregular.hpp"
#include "analysis/overturn.hpp"
#include "analysis/reflection.hpp"
#include "analysis/spectrum.hpp"
#include "analysis/waves.hpp"
#include "app/checkpoint.hpp"
#include "app/command.hpp"
#include "app/report_format.hpp"
#include "cases/case_config.hpp"
#include "grid/series_file.hpp"
#include "sph/jonswap_spectrum.hpp"
#include "sph/piston_wavemaker.hpp"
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
  const cases::BreakingReference& ref = c.reference;
  p.x_p_error_m = ref.enabled ? std::abs(p.x_p_m - ref.x_p) : nan;
  p.H_b_error = ref.enabled ? p.H_b_m / ref.H_b - 1 : nan;
  return p;
}

// Welch segment for a record of n samples at fs of a sea with peak period tp: 16 tp, at most
// half the record (three half-overlapping segments), even.
int segment_samples(std::size_t n, double fs, double tp) {
  const double want = std::min(16.0 * tp * fs, 0.5 * double(n));
  return std::max(8, 2 * int(want / 2));
}

// The generated sea's density on the band, 0 outside (sph/jonswap_spectrum.hpp).
double target_density(const cases::WavemakerConfig& w, double scale2, double f) {
  const double f_lo = w.sea.f_min_factor / w.sea.tp, f_hi = w.sea.f_max_factor / w.sea.tp;
  return f < f_lo || f > f_hi ? 0.0 : scale2 * sph::jonswap_density(f, w.sea.hm0, w.sea.tp, w.sea.gamma);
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
  const double g = c.solver.g > 0 ? c.solver.g : 9.81;
  const int n = 400;
  double t = 0;
  for (int i = 0; i < n; ++i) {
    const double xm = (i + 0.5) * x / n, d = c.still_water_level - c.geometry.bed_z(xm);
    if (!(d > 1e-3)) break;
    t += (x / n) / sph::group_velocity(period, d, g);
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

double flat_bed_end(const cases::Geometry& g) {
  if (g.bed.empty()) return g.tank_length;
  const double z0 = g.bed.front()[1];
  double x = g.bed.front()[0];
  for (const auto& p : g.bed) {
    if (std::abs(p[1] - z0) > 1e-9) break;
    x = p[0];
  }
  return x;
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

  const bool irregular = c.wavemaker.enabled && c.wavemaker.spectrum == cases::WaveSpectrum::jonswap;
  const double f_lo = irregular ? c.wavemaker.sea.f_min_factor / period : 0, f_hi = irregular ? c.wavemaker.sea.f_max_factor / period : 0;
  const double dt_gauge = c.coupling.gauges.interval > 0 ? c.coupling.gauges.interval : 0.01;
  const double x_toe = flat_bed_end(c.geometry), d0 = swl - c.geometry.bed_z(0.0);
  const sph::JonswapComponents sea_components = irregular ? sph::jonswap_components(c.wavemaker.sea) : sph::JonswapComponents{};
  std::vector<analysis::WaveStats> stats;
  std::vector<std::vector<double>> crests_t;
  std::vector<std::vector<double>> series_t, series_eta;  // per gauge, for the reflection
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
    gw.a2_over_a1 = harm[1] > 0 && !irregular ? harm[2] / harm[1] : nan;  // no one frequency in a sea
    if (irregular) {
      GaugeIrregular gi;
      gi.Hm0_m = gi.Tp_s = gi.Tm01_s = gi.Tm02_s = gi.Hm0_linear_m = gi.Tp_linear_s = nan;
      gi.H13_m = analysis::significant_height(s);
      const std::vector<double> u = t.empty() || !(t.back() > t0) ? std::vector<double>{}
                                                                  : analysis::resample_uniform(t, eta, t0, t.back(), dt_gauge);
      if (u.size() >= 16) {
        const int seg = segment_samples(u.size(), 1 / dt_gauge, period);
        gi.spectrum = analysis::welch_psd(u, 1 / dt_gauge, seg);
        const analysis::IrregularStats is = analysis::irregular_stats(gi.spectrum, f_lo, f_hi);
        gi.Hm0_m = is.Hm0, gi.Tp_s = is.Tp, gi.Tm01_s = is.Tm01, gi.Tm02_s = is.Tm02;
        // on the flat bed: the generated sea of linear theory at this x over the same window
        // (the same phases, so the same record up to what the flume and the solver do to it)
        if (gw.x_m <= x_toe + 1e-9 && std::abs(gw.d_m - d0) < 1e-6) {
          std::vector<double> lin(u.size(), 0.0);
          for (const sph::WaveComponent& wc : sea_components.components) {
            const double w = 2 * std::numbers::pi * wc.f, k = sph::wavenumber(1 / wc.f, d0, g);
            for (std::size_t j = 0; j < lin.size(); ++j) lin[j] += wc.amplitude * std::cos(w * (t0 + double(j) * dt_gauge) - k * gw.x_m + wc.phase);
          }
          gi.linear = analysis::welch_psd(lin, 1 / dt_gauge, seg);
          const analysis::IrregularStats il = analysis::irregular_stats(gi.linear, f_lo, f_hi);
          gi.Hm0_linear_m = il.Hm0, gi.Tp_linear_s = il.Tp;
        }
      }
      report.irregular.push_back(std::move(gi));
    }
    report.gauges.push_back(gw);
    stats.push_back(s);
    series_t.push_back(t);
    series_eta.push_back(eta);
  }
  // sorted by x (the file lists gauges by name: G10 before G2)
  std::vector<std::size_t> order(report.gauges.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return report.gauges[a].x_m < report.gauges[b].x_m; });
  {
    std::vector<GaugeWaves> gs;
    std::vector<analysis::WaveStats> ss;
    std::vector<GaugeIrregular> gi;
    std::vector<std::vector<double>> st, se;
    for (std::size_t i : order) {
      gs.push_back(report.gauges[i]), ss.push_back(stats[i]);
      st.push_back(std::move(series_t[i])), se.push_back(std::move(series_eta[i]));
      if (irregular) gi.push_back(std::move(report.irregular[i]));
    }
    report.gauges = std::move(gs);
    stats = std::move(ss);
    report.irregular = std::move(gi);
    series_t = std::move(st);
    series_eta = std::move(se);
  }

  // incident and reflected waves at the gauges on the flat bed (waves_command.hpp)
  {
    const double z0 = c.geometry.bed_z(0.0);
    std::vector<std::size_t> use;
    for (std::size_t i = 0; i < report.gauges.size(); ++i) {
      const GaugeWaves& gw = report.gauges[i];
      if (gw.x_m >= 2 * d0 && gw.x_m <= x_toe + 1e-9 && std::abs(swl - gw.d_m - z0) < 1e-6) use.push_back(i);
    }
    if (use.size() >= 2 && d0 > 0) {
      ReflectionReport r;
      r.x_toe_m = x_toe, r.depth_m = d0, r.irregular = irregular;
      for (std::size_t i : use) r.gauges.push_back(report.gauges[i].gauge), r.x_m.push_back(report.gauges[i].x_m);
      // after the reflection off the shoreline has come back past the gauges
      const double to_shore = travel_time(c, period, c.geometry.tank_length);
      r.t_start_s = period * std::ceil((request.warmup_periods * period + 2 * to_shore - travel_time(c, period, r.x_m.front())) / period - 1e-9);
      std::size_t n = series_t[use.front()].size();
      for (std::size_t i : use) n = std::min(n, series_t[i].size());
      const std::vector<double> t = head(series_t[use.front()], n);
      std::vector<std::vector<double>> eta;
      for (std::size_t i : use) eta.push_back(head(series_eta[i], n));
      const double t_last = t.empty() ? nan : t.back();
      try {
        if (!irregular) {
          if (!(t_last - r.t_start_s >= 3 * period - 1e-6)) throw std::invalid_argument("fewer than 3 periods after the reflection's return");
          const double k = sph::wavenumber(period, d0, g);
          const analysis::RegularReflection rr = analysis::reflection_regular(r.x_m, t, eta, 1 / period, k, r.t_start_s);
          r.method = rr.method, r.H_incident_m = rr.H_incident, r.H_reflected_m = rr.H_reflected, r.Kr = rr.Kr;
          r.conditioning = rr.conditioning;
        } else {
          std::vector<std::vector<double>> u;
          for (const auto& e : eta) u.push_back(analysis::resample_uniform(t, e, r.t_start_s, t_last, dt_gauge));
          const double fs = 1 / dt_gauge;
          const int seg = segment_samples(u[0].size(), fs, period);
          if (double(u[0].size()) < 8 * period * fs) throw std::invalid_argument("fewer than 8 peak periods after the reflection's return");
          const analysis::IrregularReflection ir = analysis::reflection_irregular(
              r.x_m, u, fs, seg, f_lo, f_hi, [&](double f) { return sph::wavenumber(1 / f, d0, g); });
          r.method = ir.method, r.H_incident_m = ir.Hm0_incident, r.H_reflected_m = ir.Hm0_reflected, r.Kr = ir.Kr;
          r.f_lo_Hz = f_lo, r.f_hi_Hz = f_hi, r.excluded_Hz = ir.excluded, r.excluded_energy_fraction = ir.excluded_energy_fraction;
          r.incident = ir.incident, r.reflected = ir.reflected;
        }
        report.reflection = std::move(r);
      } catch (const std::invalid_argument& e) {
        report.notes.push_back(std::string("reflection not measured: ") + e.what());
      }
    }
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
    if (report.reflection) {
      const ReflectionReport& r = *report.reflection;
      nlohmann::json ex = nlohmann::json::array();
      for (const auto& e : r.excluded_Hz) ex.push_back({e[0], e[1]});
      j["reflection"] = {{"method", r.method},
                         {"gauges", r.gauges},
                         {"x_m", r.x_m},
                         {"selection", "gauges on the flat bed at the paddle's level, 2 d or more from the paddle, up to the slope's toe"},
                         {"x_toe_m", r.x_toe_m},
                         {"depth_m", r.depth_m},
                         {"t_start_s", r.t_start_s},
                         {"quantity", r.irregular ? "Hm0 = 4 sqrt(m0) over the valid band" : "H at 1/T"},
                         {"H_incident_m", json_number(r.H_incident_m)},
                         {"H_reflected_m", json_number(r.H_reflected_m)},
                         {"Kr", json_number(r.Kr)}};
      if (r.irregular) {
        j["reflection"]["band_Hz"] = {r.f_lo_Hz, r.f_hi_Hz};
        j["reflection"]["excluded_Hz"] = ex;
        j["reflection"]["excluded_rule"] = "conditioning D = 1 - |sum e^{2ikx}|^2/P^2 below sin^2(0.1 pi) (Goda & Suzuki's 0.05 < dx/L < 0.45)";
        j["reflection"]["excluded_energy_fraction"] = r.excluded_energy_fraction;
      } else {
        j["reflection"]["conditioning"] = r.conditioning;
      }
    } else {
      j["reflection"] = nullptr;
    }
    if (irregular) {
      const sph::JonswapSea& sea = c.wavemaker.sea;
      nlohmann::json per = nlohmann::json::array();
      for (std::size_t i = 0; i < report.irregular.size(); ++i) {
        const GaugeIrregular& gi = report.irregular[i];
        per.push_back({{"gauge", report.gauges[i].gauge}, {"x_m", report.gauges[i].x_m}, {"Hm0_m", json_number(gi.Hm0_m)},
                       {"Tp_s", json_number(gi.Tp_s)}, {"Tm01_s", json_number(gi.Tm01_s)}, {"Tm02_s", json_number(gi.Tm02_s)},
                       {"H13_m", json_number(gi.H13_m)}, {"Hm0_linear_m", json_number(gi.Hm0_linear_m)}, {"Tp_linear_s", json_number(gi.Tp_linear_s)},
                       {"segments", gi.spectrum.segments}, {"df_Hz", gi.spectrum.df}});
      }
      j["irregular"] = {{"spectrum", "jonswap"},
                        {"target", {{"Hm0_m", sea.hm0}, {"Tp_s", sea.tp}, {"gamma", sea.gamma}, {"normalisation", "DNV-RP-C205, scaled to Hm0 on the band"}}},
                        {"band_Hz", {f_lo, f_hi}},
                        {"method", "Welch (Hann, 16 Tp segments at most half the record, half overlap) of eta resampled at the gauge interval; "
                                   "Hm0 = 4 sqrt(m0), Tm01 = m0/m1, Tm02 = sqrt(m0/m2) over the band; Tp from the 3-bin smoothed peak; "
                                   "H13 the mean of the highest third of the zero up-crossing waves; *_linear: the same analysis of the linear "
                                   "sea sum a cos(w t - k x + phi) at the gauge (flat bed only), the generated sea over the same window"},
                        {"gauges", per}};
    } else {
      j["irregular"] = nullptr;
    }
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
      const cases::BreakingReference& R = c.reference;
      nlohmann::json experiment = nullptr;
      if (R.enabled)
        experiment = {{"source", R.source}, {"x_p_m", R.x_p}, {"x_p_std_m", R.x_p_std}, {"H_b_m", R.H_b},
                      {"d_b_m", R.d_b > 0 ? nlohmann::json(R.d_b) : nlohmann::json(nullptr)},
                      {"H_b_over_d_b", R.d_b > 0 ? nlohmann::json(R.H_b / R.d_b) : nlohmann::json(nullptr)}};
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
          {"experiment", experiment},
          {"errors", {{"x_p_abs_m", json_number(p.x_p_error_m)}, {"H_b_relative", json_number(p.H_b_error)}}}};
    } else {
      j["plunge"] = nullptr;
    }
    viz::write_atomically(out / "waves.json", j.dump(2) + "\n");
    report.files.push_back(out / "waves.json");
  }

  // a sea's statistics and spectra
  if (irregular) {
    const sph::JonswapComponents jc = sph::jonswap_components(c.wavemaker.sea);
    {
      std::ostringstream s;
      s << "gauge,x_m,d_m,Hm0_m,Tp_s,Tm01_s,Tm02_s,H13_m,Hm0_linear_m,Tp_linear_s\n";
      for (std::size_t i = 0; i < report.gauges.size(); ++i) {
        const GaugeIrregular& gi = report.irregular[i];
        s << report.gauges[i].gauge << ',' << csv_number(report.gauges[i].x_m) << ',' << csv_number(report.gauges[i].d_m);
        for (double v : {gi.Hm0_m, gi.Tp_s, gi.Tm01_s, gi.Tm02_s, gi.H13_m, gi.Hm0_linear_m, gi.Tp_linear_s}) s << ',' << csv_number(v);
        s << '\n';
      }
      viz::write_atomically(out / "irregular.csv", s.str());
      report.files.push_back(out / "irregular.csv");
    }
    // on the first gauge's bins (every gauge has the same record length but for its start)
    std::optional<std::size_t> ref;
    for (std::size_t i = 0; i < report.irregular.size(); ++i)
      if (!report.irregular[i].spectrum.f.empty() && (!ref || report.irregular[i].spectrum.f.size() > report.irregular[*ref].spectrum.f.size())) ref = i;
    std::optional<std::size_t> shown;  // the most offshore G gauge (else the most offshore gauge)
    for (std::size_t i = 0; i < report.gauges.size() && !shown; ++i)
      if (report.gauges[i].gauge.rfind("G", 0) == 0 && !report.irregular[i].spectrum.f.empty()) shown = i;
    if (!shown && ref) shown = ref;
    if (shown) {
      const analysis::Spectrum& base = report.irregular[*shown].spectrum;
      const auto at = [](const analysis::Spectrum& sp, double f) {  // linear interpolation on sp's bins
        if (sp.f.empty() || f > sp.f.back()) return nan;
        const double m = f / sp.df;
        const std::size_t i = std::size_t(m);
        if (i + 1 >= sp.f.size()) return sp.psd.back();
        return sp.psd[i] + (m - double(i)) * (sp.psd[i + 1] - sp.psd[i]);
      };
      std::ostringstream s;
      s << "f_Hz,target_m2_per_Hz";
      for (const auto& gw : report.gauges) s << ',' << gw.gauge;
      s << ',' << report.gauges[*shown].gauge << "_linear";
      if (report.reflection) s << ",incident,reflected";
      s << '\n';
      for (std::size_t m = 0; m < base.f.size(); ++m) {
        const double f = base.f[m];
        s << csv_number(f) << ',' << csv_number(target_density(c.wavemaker, jc.density_scale(), f));
        for (const auto& gi : report.irregular) s << ',' << csv_number(at(gi.spectrum, f));
        s << ',' << csv_number(at(report.irregular[*shown].linear, f));
        if (report.reflection) s << ',' << csv_number(at(report.reflection->incident, f)) << ',' << csv_number(at(report.reflection->reflected, f));
        s << '\n';
      }
      viz::write_atomically(out / "spectra.csv", s.str());
      report.files.push_back(out / "spectra.csv");
      if (viz::has_display()) {
        viz::PlotSpec spec;
        const GaugeIrregular& gi = report.irregular[*shown];
        char title[320];
        std::snprintf(title, sizeof title, "%s at %s: Hm0 = %.4f m, Tp = %.3f s (target %.3f m, %.3f s)", c.name.c_str(),
                      report.gauges[*shown].gauge.c_str(), gi.Hm0_m, gi.Tp_s, c.wavemaker.sea.hm0, c.wavemaker.sea.tp);
        spec.title = title;
        spec.x_label = "f (Hz)";
        spec.y_label = "S (m^2/Hz)";
        const double f_show = std::min(base.f.back(), 2 * f_hi);
        viz::Curve tgt;
        tgt.label = "target: the generated sea (JONSWAP, gamma = " + csv_number(c.wavemaker.sea.gamma) + ", on the band)";
        tgt.rgb = {0, 0, 0};
        tgt.dashed = true;
        for (double f = 0.0; f <= f_show; f += f_show / 800) tgt.x.push_back(f), tgt.y.push_back(target_density(c.wavemaker, jc.density_scale(), f));
        spec.curves.push_back(std::move(tgt));
        const auto add = [&](const std::string& label, const analysis::Spectrum& sp, std::size_t colour) {
          viz::Curve cv;
          cv.label = label;
          cv.rgb = viz::palette(colour);
          for (std::size_t m = 0; m < sp.f.size() && sp.f[m] <= f_show; ++m) cv.x.push_back(sp.f[m]), cv.y.push_back(sp.psd[m]);
          spec.curves.push_back(std::move(cv));
        };
        add(report.gauges[*shown].gauge + " (x = " + csv_number(report.gauges[*shown].x_m) + " m), Welch", gi.spectrum, 0);
        if (!gi.linear.f.empty()) add("linear sea at " + report.gauges[*shown].gauge + ", same window and analysis", gi.linear, 4);
        if (report.reflection) {
          const ReflectionReport& r = *report.reflection;
          std::string names;
          for (const auto& n : r.gauges) names += (names.empty() ? "" : ",") + n;
          add("incident (" + r.method + ", " + names + ")", r.incident, 1);
          add("reflected", r.reflected, 2);
        }
        viz::plot_xy(out / "spectra.png", spec);
        report.files.push_back(out / "spectra.png");
      }
    }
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
    if (report.plunge && c.reference.enabled) hi = std::max(hi, c.reference.H_b);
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
      if (const cases::BreakingReference& R = c.reference; R.enabled) {
        std::snprintf(label, sizeof label, "x_p, experiment (%s): %.2f m", R.source.c_str(), R.x_p);
        vertical(label, R.x_p, viz::palette(7));
        std::snprintf(label, sizeof label, "H_b, experiment: %.3f m", R.H_b);
        point(label, R.x_p, R.H_b, viz::palette(7));
      }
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
    char line[1024];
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
    if (irregular) {
      const sph::JonswapSea& sea = c.wavemaker.sea;
      std::snprintf(line, sizeof line, "JONSWAP sea, target Hm0 = %.4g m, Tp = %.4g s, gamma = %.3g; spectra over %.4g-%.4g Hz (Welch, df = %.3g Hz)\n",
                    sea.hm0, sea.tp, sea.gamma, f_lo, f_hi, report.irregular.empty() ? nan : report.irregular.front().spectrum.df);
      s << line;
      std::snprintf(line, sizeof line, "%-8s %8s %8s %8s %8s %8s %8s %8s %8s %8s\n", "gauge", "x_m", "Hm0_m", "Hm0/tgt", "Tp_s", "Tp/tgt", "Tm01_s",
                    "H1/3_m", "Hm0/lin", "Tp/lin");
      s << line;
      for (std::size_t i = 0; i < report.gauges.size(); ++i) {
        const GaugeIrregular& gi = report.irregular[i];
        std::snprintf(line, sizeof line, "%-8s %8.4f %8.4f %8.3f %8.3f %8.3f %8.3f %8.4f %8.3f %8.3f\n", report.gauges[i].gauge.c_str(),
                      report.gauges[i].x_m, gi.Hm0_m, gi.Hm0_m / sea.hm0, gi.Tp_s, gi.Tp_s / sea.tp, gi.Tm01_s, gi.H13_m, gi.Hm0_m / gi.Hm0_linear_m,
                      gi.Tp_s / gi.Tp_linear_s);
        s << line;
      }
      s << "  (tgt: the target sea; lin: the linear sea at the gauge over the same window, flat bed only)\n";
    }
    if (report.reflection) {
      const ReflectionReport& r = *report.reflection;
      std::string names;
      for (std::size_t i = 0; i < r.gauges.size(); ++i) names += (i ? ", " : "") + r.gauges[i] + " (" + csv_number(r.x_m[i]) + ")";
      std::snprintf(line, sizeof line, "reflection (%s) from %s on the flat bed (toe at x = %.4g m), t >= %.4g s:\n", r.method.c_str(),
                    names.c_str(), r.x_toe_m, r.t_start_s);
      s << line;
      if (r.irregular) {
        std::snprintf(line, sizeof line, "  Hm0,i = %.4f m, Hm0,r = %.4f m, Kr = %.3f over %.4g-%.4g Hz\n", r.H_incident_m, r.H_reflected_m, r.Kr,
                      r.f_lo_Hz, r.f_hi_Hz);
        s << line;
        if (r.excluded_Hz.empty()) {
          s << "  no frequency of the band excluded (the gauges' spacing is not singular there)\n";
        } else {
          std::string ranges;
          for (const auto& e : r.excluded_Hz) ranges += (ranges.empty() ? "" : ", ") + csv_number(e[0]) + "-" + csv_number(e[1]);
          std::snprintf(line, sizeof line, "  excluded where the spacing is singular (D < sin^2 0.1 pi): %s Hz, %.1f %% of the gauges' energy in the band\n",
                        ranges.c_str(), 100 * r.excluded_energy_fraction);
          s << line;
        }
      } else {
        std::snprintf(line, sizeof line, "  H_i = %.4f m, H_r = %.4f m, Kr = %.3f at 1/T (conditioning D = %.2f)\n", r.H_incident_m, r.H_reflected_m,
                      r.Kr, r.conditioning);
        s << line;
      }
    }
    if (report.plunge) {
      const PlungeReport& p = *report.plunge;
      std::snprintf(line, sizeof line, "plunge (breaking.csv): %zu overturning waves from t = %.4g s%s\n", p.episodes.size(), p.t_start_s,
                    p.episodes.empty() ? ": no front face turned past vertical in the window (no x_p, H_b or touchdown)" : "");
      s << line;
    }
    if (report.plunge && !report.plunge->episodes.empty()) {
      const PlungeReport& p = *report.plunge;
      const cases::BreakingReference& R = c.reference;
      const char* gauge = p.H_b_gauge ? report.gauges[*p.H_b_gauge].gauge.c_str() : "no gauge";
      if (R.enabled) {
        std::snprintf(line, sizeof line, "  x_p  = %.3f +- %.3f m   (%s: %.2f +- %.2f m; |error| %.3f m)\n", p.x_p_m, p.x_p_std_m,
                      R.source.c_str(), R.x_p, R.x_p_std, p.x_p_error_m);
        s << line;
        std::snprintf(line, sizeof line, "  H_b  = %.4f +- %.4f m at %s (experiment %.3f m; error %+.1f %%)\n", p.H_b_m, p.H_b_std_m, gauge,
                      R.H_b, 100 * p.H_b_error);
        s << line;
      } else {
        std::snprintf(line, sizeof line, "  x_p  = %.3f +- %.3f m\n  H_b  = %.4f +- %.4f m at %s (no [reference] in the case: no errors)\n",
                      p.x_p_m, p.x_p_std_m, p.H_b_m, p.H_b_std_m, gauge);
        s << line;
      }
      std::snprintf(line, sizeof line, "  d_b  = %.4f +- %.4f m;  H_b/d_b = %.3f +- %.3f", p.d_b_m, p.d_b_std_m, p.H_b_over_d_b, p.H_b_over_d_b_std);
      s << line;
      if (R.enabled && R.d_b > 0) {
        std::snprintf(line, sizeof line, "   (experiment d_b %.3f m, H_b/d_b %.2f)", R.d_b, R.H_b / R.d_b);
        s << line;
      }
      s << "\n";
      std::snprintf(line, sizeof line, "  jet touchdown x = %.3f +- %.3f m (%zu of %zu waves seen landing)\n", p.touchdown_x_m,
                    p.touchdown_x_std_m, p.touchdowns, p.episodes.size());
      s << line;
    }
    report.summary = s.str();
  }
  return report;
}

// `surfsph waves RUN ...`
Command add_waves_command(CLI::App& cli) {
  struct Options {
    WavesRequest wr;
    std::string run, out;
    double period = NAN;
  };
  auto o = std::make_shared<Options>();
  CLI::App* wav = cli.add_subcommand("waves", "Wave statistics at the gauges (zero up-crossing H, set-up, envelopes, breaking): CSV, JSON, PNG");
  wav->add_option("run", o->run, "Run folder (gauges.h5, case.toml)")->required()->check(CLI::ExistingDirectory);
  wav->add_option("--warmup", o->wr.warmup_periods, "Periods left out at the start (plus each gauge's travel time)")->check(CLI::NonNegativeNumber)->capture_default_str();
  wav->add_option("--period", o->period, "Wave period, s (default: the case's wavemaker)");
  wav->add_option("--out,-o", o->out, "Folder (default: RUN/waves)");
  return {wav, [o] {
            WavesRequest wr = o->wr;
            wr.run = o->run;
            wr.out = o->out;
            if (!std::isnan(o->period)) wr.period = o->period;
            const WavesReport rep = waves_command(wr);
            std::printf("%s", rep.summary.c_str());
            for (const auto& n : rep.notes) std::fprintf(stderr, "[surfsph] %s\n", n.c_str());
            for (const auto& f : rep.files) std::printf("%s\n", f.c_str());
            return 0;
          }};
}

}  // namespace surfsph::app
