#include "analysis/waves.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace surfsph::analysis {

namespace {

constexpr double nan = waves_detail::nan;

void check_series(const std::vector<double>& t, const std::vector<double>& eta, const char* what) {
  if (t.size() != eta.size())
    throw std::invalid_argument(std::string(what) + ": t has " + std::to_string(t.size()) + " samples, eta " +
                                std::to_string(eta.size()));
  for (std::size_t i = 1; i < t.size(); ++i)
    if (!(t[i] > t[i - 1]))
      throw std::invalid_argument(std::string(what) + ": t is not increasing at sample " + std::to_string(i) + " (t = " +
                                  std::to_string(t[i]) + " s)");
}

void check_options(const WaveOptions& o) {
  if (o.smoothing < 1 || o.smoothing % 2 == 0)
    throw std::invalid_argument("wave statistics: smoothing must be an odd number of samples >= 1, not " + std::to_string(o.smoothing));
  if (!(o.hysteresis >= 0) || !std::isfinite(o.hysteresis))
    throw std::invalid_argument("wave statistics: hysteresis must be >= 0");
}

std::size_t first_at_or_after(const std::vector<double>& t, double t_start) {
  return static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), t_start) - t.begin());
}

// Central differences of the smoothed series on its own times (NaN where a neighbour is dry).
std::vector<double> rise_rates(const std::vector<double>& ts, const std::vector<double>& es) {
  std::vector<double> d(es.size(), nan);
  for (std::size_t i = 1; i + 1 < es.size(); ++i)
    if (std::isfinite(es[i - 1]) && std::isfinite(es[i + 1])) d[i] = (es[i + 1] - es[i - 1]) / (ts[i + 1] - ts[i - 1]);
  return d;
}

}  // namespace

void running_mean(const std::vector<double>& t, const std::vector<double>& eta, int samples, std::vector<double>& t_out,
                  std::vector<double>& eta_out) {
  if (samples < 1 || samples % 2 == 0) throw std::invalid_argument("running_mean: samples must be odd and >= 1");
  const std::size_t n = eta.size();
  const std::size_t half = static_cast<std::size_t>(samples / 2);
  std::vector<double> to(n), eo(n);
  for (std::size_t i = 0; i < n; ++i) {
    // a window shrunk symmetrically at the ends of the series
    const std::size_t k = std::min({half, i, n - 1 - i});
    double st = 0, se = 0;
    for (std::size_t j = i - k; j <= i + k; ++j) st += t[j], se += eta[j];
    const double m = 2.0 * k + 1;
    to[i] = st / m;
    eo[i] = se / m;  // NaN if any sample is
  }
  t_out = std::move(to);
  eta_out = std::move(eo);
}

WaveStats zero_upcrossing(const std::vector<double>& t, const std::vector<double>& eta, double t_start, const WaveOptions& options) {
  check_series(t, eta, "zero_upcrossing");
  check_options(options);
  WaveStats s;
  s.options = options;
  std::vector<double> ts, es;
  running_mean(t, eta, options.smoothing, ts, es);
  const std::size_t n = t.size(), i0 = first_at_or_after(t, t_start);
  s.samples = n - i0;

  // level, spread and envelopes of the window's wet samples
  double sum = 0, lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = i0; i < n; ++i)
    if (std::isfinite(es[i])) {
      ++s.wet_samples;
      sum += es[i];
      lo = std::min(lo, es[i]);
      hi = std::max(hi, es[i]);
    }
  if (s.wet_samples == 0) return s;
  const double mean = sum / s.wet_samples;
  double ss = 0;
  for (std::size_t i = i0; i < n; ++i)
    if (std::isfinite(es[i])) ss += (es[i] - mean) * (es[i] - mean);
  s.setup = mean;
  s.eta_rms = std::sqrt(ss / s.wet_samples);
  s.crest = hi;
  s.trough = lo;
  const double delta = options.hysteresis * s.eta_rms;

  // crossings of eta - mean with hysteresis; a dry sample breaks the chain
  enum class State { unknown, low, high } state = State::unknown;
  bool pending = false, have_last = false, chain_has_wave = false;
  double pending_t = 0, last_t = 0;
  std::size_t pending_i = 0, last_i = 0;
  auto emit = [&](double tb, std::size_t ib, double te, std::size_t ie) {
    Wave w;
    w.t_begin = tb, w.t_end = te, w.i_begin = ib, w.i_end = ie;
    w.i_crest = w.i_trough = ib;
    for (std::size_t j = ib; j < ie; ++j) {
      if (es[j] > es[w.i_crest]) w.i_crest = j;
      if (es[j] < es[w.i_trough]) w.i_trough = j;
    }
    w.crest = es[w.i_crest];
    w.trough = es[w.i_trough];
    w.height = w.crest - w.trough;
    w.t_crest = ts[w.i_crest];
    w.t_trough = ts[w.i_trough];
    w.follows_previous = chain_has_wave;
    s.wave.push_back(w);
    chain_has_wave = true;
  };
  for (std::size_t i = i0; i < n; ++i) {
    if (!std::isfinite(es[i])) {
      state = State::unknown;
      pending = have_last = chain_has_wave = false;
      continue;
    }
    const double y = es[i] - mean;
    switch (state) {
      case State::unknown:
        if (y < -delta) state = State::low;
        break;
      case State::low:
        if (i > i0 && std::isfinite(es[i - 1])) {
          const double yp = es[i - 1] - mean;
          if (yp < 0 && y >= 0) {
            pending = true;
            pending_t = ts[i - 1] + (ts[i] - ts[i - 1]) * (-yp) / (y - yp);
            pending_i = i;
          }
        }
        // (a later up-crossing, after a dip back below the mean, replaces the pending one)
        if (y > delta && pending) {
          if (have_last) emit(last_t, last_i, pending_t, pending_i);
          have_last = true;
          last_t = pending_t;
          last_i = pending_i;
          pending = false;
          state = State::high;
        }
        break;
      case State::high:
        if (y < -delta) state = State::low;
        break;
    }
  }

  s.waves = s.wave.size();
  if (s.waves == 0) return s;
  double hs = 0, h2 = 0, ps = 0, cs = 0, trs = 0, hmax = -INFINITY;
  for (const Wave& w : s.wave) {
    hs += w.height;
    h2 += w.height * w.height;
    ps += w.period();
    cs += w.crest;
    trs += w.trough;
    hmax = std::max(hmax, w.height);
  }
  const double m = static_cast<double>(s.waves);
  s.H_mean = hs / m;
  s.H_rms = std::sqrt(h2 / m);
  s.H_max = hmax;
  s.T_mean = ps / m;
  s.crest_mean = cs / m;
  s.trough_mean = trs / m;
  if (s.waves > 1) {
    double v = 0;
    for (const Wave& w : s.wave) v += (w.height - s.H_mean) * (w.height - s.H_mean);
    s.H_std = std::sqrt(v / (m - 1));
  }
  return s;
}

std::vector<double> harmonic_amplitudes(const std::vector<double>& t, const std::vector<double>& eta, double f, double t_start,
                                        int n_harmonics) {
  check_series(t, eta, "harmonic_amplitudes");
  if (!(f > 0) || !std::isfinite(f)) throw std::invalid_argument("harmonic_amplitudes: the frequency must be > 0");
  if (n_harmonics < 1) throw std::invalid_argument("harmonic_amplitudes: at least one harmonic");
  std::vector<double> out(static_cast<std::size_t>(n_harmonics) + 1, nan);
  std::vector<std::size_t> rows;
  for (std::size_t i = first_at_or_after(t, t_start); i < t.size(); ++i)
    if (std::isfinite(eta[i])) rows.push_back(i);
  const int cols = 2 * n_harmonics + 1;
  if (rows.size() < static_cast<std::size_t>(cols + 1)) return out;
  Eigen::MatrixXd a(static_cast<Eigen::Index>(rows.size()), cols);
  Eigen::VectorXd b(static_cast<Eigen::Index>(rows.size()));
  const double t0 = t[rows.front()], w = 2 * std::numbers::pi * f;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto k = static_cast<Eigen::Index>(r);
    const double tt = t[rows[r]] - t0;
    a(k, 0) = 1;
    for (int h = 1; h <= n_harmonics; ++h) {
      a(k, 2 * h - 1) = std::cos(h * w * tt);
      a(k, 2 * h) = std::sin(h * w * tt);
    }
    b(k) = eta[rows[r]];
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  if (qr.rank() < cols) return out;
  const Eigen::VectorXd x = qr.solve(b);
  out[0] = x(0);
  for (int h = 1; h <= n_harmonics; ++h) out[static_cast<std::size_t>(h)] = std::hypot(x(2 * h - 1), x(2 * h));
  return out;
}

FrontSteepness front_steepness(const std::vector<double>& t, const std::vector<double>& eta, const WaveStats& stats,
                               double still_depth, double g) {
  check_series(t, eta, "front_steepness");
  FrontSteepness f;
  std::vector<double> ts, es;
  running_mean(t, eta, stats.options.smoothing, ts, es);
  const std::vector<double> d = rise_rates(ts, es);
  for (std::size_t k = 0; k < stats.wave.size(); ++k) {
    const Wave& w = stats.wave[k];
    if (w.i_crest >= es.size()) throw std::invalid_argument("front_steepness: the stats are of another series");
    // the front: from the preceding trough to the crest
    std::size_t from = w.i_begin;
    if (w.follows_previous && k > 0) {
      from = stats.wave[k - 1].i_trough;
    } else {
      while (from > 0 && std::isfinite(es[from - 1]) && es[from - 1] < es[from]) --from;  // walk down the front
    }
    double r = -INFINITY;
    for (std::size_t i = from; i <= w.i_crest; ++i)
      if (std::isfinite(d[i])) r = std::max(r, d[i]);
    const double depth = still_depth + w.crest;
    double angle = nan;
    if (std::isfinite(r) && r > 0 && depth > 0) angle = std::atan(r / std::sqrt(g * depth)) * 180 / std::numbers::pi;
    f.rise_rate.push_back(std::isfinite(r) ? r : nan);
    f.angle_deg.push_back(angle);
  }
  std::vector<double> finite;
  for (double a : f.angle_deg)
    if (std::isfinite(a)) finite.push_back(a);
  if (!finite.empty()) {
    std::sort(finite.begin(), finite.end());
    const std::size_t m = finite.size();
    f.median_deg = m % 2 ? finite[m / 2] : 0.5 * (finite[m / 2 - 1] + finite[m / 2]);
  }
  return f;
}

std::optional<std::size_t> breaking_onset(const std::vector<double>& x, const std::vector<double>& median_angle_deg,
                                          double threshold_deg) {
  if (x.size() != median_angle_deg.size()) throw std::invalid_argument("breaking_onset: as many angles as gauges");
  std::optional<std::size_t> first;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (median_angle_deg[i] > threshold_deg && (!first || x[i] < x[*first])) first = i;
  return first;
}

}  // namespace surfsph::analysis
