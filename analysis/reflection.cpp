#include "analysis/reflection.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "analysis/fftw_plan.hpp"

namespace surfsph::analysis {

namespace {

using cplx = std::complex<double>;

void check_gauges(const std::vector<double>& x, std::size_t series, const char* what) {
  if (x.size() < 2) throw std::invalid_argument(std::string(what) + ": needs at least two gauges");
  if (series != x.size())
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(x.size()) + " positions but " + std::to_string(series) + " series");
}

// Z_I, Z_R from the gauges' complex amplitudes B at wavenumber k (reflection.hpp).
std::array<cplx, 2> separate(const std::vector<double>& x, const std::vector<cplx>& B, double k) {
  const cplx i(0, 1);
  if (x.size() == 2) {  // Goda & Suzuki
    const cplx den = 2.0 * i * std::sin(k * (x[1] - x[0]));
    return {(B[0] * std::exp(i * k * x[1]) - B[1] * std::exp(i * k * x[0])) / den,
            (B[1] * std::exp(-i * k * x[0]) - B[0] * std::exp(-i * k * x[1])) / den};
  }
  // Mansard & Funke: the 2 x 2 normal equations
  const double P = double(x.size());
  cplx S = 0, r1 = 0, r2 = 0;
  for (std::size_t p = 0; p < x.size(); ++p) {
    S += std::exp(2.0 * i * k * x[p]);
    r1 += B[p] * std::exp(i * k * x[p]);
    r2 += B[p] * std::exp(-i * k * x[p]);
  }
  const cplx det = P * P - std::norm(S);
  return {(P * r1 - S * r2) / det, (P * r2 - std::conj(S) * r1) / det};
}

const char* method_name(std::size_t gauges) { return gauges == 2 ? "Goda & Suzuki 1976" : "Mansard & Funke 1980"; }

}  // namespace

double reflection_min_conditioning() {
  const double s = std::sin(0.1 * std::numbers::pi);
  return s * s;
}

double reflection_conditioning(const std::vector<double>& x, double k) {
  cplx S = 0;
  for (double xp : x) S += std::exp(cplx(0, 2.0 * k * xp));
  const double P = double(x.size());
  return 1.0 - std::norm(S) / (P * P);
}

RegularReflection reflection_regular(const std::vector<double>& x, const std::vector<double>& t,
                                     const std::vector<std::vector<double>>& eta, double f, double k, double t_start) {
  check_gauges(x, eta.size(), "reflection_regular");
  for (const auto& e : eta)
    if (e.size() != t.size()) throw std::invalid_argument("reflection_regular: a gauge's series differs in length from t");
  if (!(f > 0) || !(k > 0)) throw std::invalid_argument("reflection_regular: f and k must be > 0");
  // the samples where every gauge is wet
  std::vector<std::size_t> rows;
  for (std::size_t n = 0; n < t.size(); ++n) {
    if (!(t[n] >= t_start)) continue;
    bool wet = true;
    for (const auto& e : eta) wet &= std::isfinite(e[n]);
    if (wet) rows.push_back(n);
  }
  constexpr int harmonics = 3, cols = 2 * harmonics + 1;
  if (rows.size() < std::size_t(4 * cols)) throw std::invalid_argument("reflection_regular: too few samples after t_start");
  const double w = 2.0 * std::numbers::pi * f;
  Eigen::MatrixXd A(rows.size(), cols);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double tn = t[rows[r]];
    A(r, 0) = 1.0;
    for (int h = 1; h <= harmonics; ++h) A(r, 2 * h - 1) = std::cos(h * w * tn), A(r, 2 * h) = std::sin(h * w * tn);
  }
  const auto qr = A.colPivHouseholderQr();
  std::vector<cplx> B;
  for (const auto& e : eta) {
    Eigen::VectorXd y(rows.size());
    for (std::size_t r = 0; r < rows.size(); ++r) y(r) = e[rows[r]];
    const Eigen::VectorXd c = qr.solve(y);
    B.emplace_back(c(1), -c(2));  // a cos + b sin = Re[(a - i b) e^{i w t}]
  }
  const auto z = separate(x, B, k);
  RegularReflection out;
  out.k = k;
  out.conditioning = reflection_conditioning(x, k);
  out.H_incident = 2.0 * std::abs(z[0]);
  out.H_reflected = 2.0 * std::abs(z[1]);
  out.Kr = out.H_reflected / out.H_incident;
  out.method = method_name(x.size());
  return out;
}

IrregularReflection reflection_irregular(const std::vector<double>& x, const std::vector<std::vector<double>>& eta, double fs,
                                         int segment, double f_lo, double f_hi, const std::function<double(double)>& wavenumber) {
  check_gauges(x, eta.size(), "reflection_irregular");
  const std::size_t len = eta[0].size();
  for (const auto& e : eta)
    if (e.size() != len) throw std::invalid_argument("reflection_irregular: the gauges' series differ in length");
  if (!(fs > 0)) throw std::invalid_argument("reflection_irregular: the sampling frequency must be > 0");
  if (segment < 8 || segment % 2 || std::size_t(segment) > len)
    throw std::invalid_argument("reflection_irregular: segment must be even, >= 8 and at most the series length (" + std::to_string(len) + ")");
  const int n = segment, half = n / 2;
  std::vector<double> window(n);
  double w2 = 0;
  for (int i = 0; i < n; ++i) {
    window[i] = 0.5 * (1 - std::cos(2 * std::numbers::pi * i / n));  // periodic Hann, as welch_psd
    w2 += window[i] * window[i];
  }
  IrregularReflection out;
  out.method = method_name(x.size());
  out.f_lo = f_lo, out.f_hi = f_hi;
  Spectrum* both[2] = {&out.incident, &out.reflected};
  for (Spectrum* s : both) {
    s->df = fs / n;
    s->psd.assign(half + 1, 0.0);
    for (int m = 0; m <= half; ++m) s->f.push_back(m * s->df);
  }
  // per bin: in the band, k, conditioned well enough
  std::vector<double> k(half + 1, 0.0);
  out.valid.assign(half + 1, false);
  bool any = false;
  for (int m = 1; m < half; ++m) {
    const double f = m * fs / n;
    if (f < f_lo || f > f_hi) continue;
    any = true;
    k[m] = wavenumber(f);
    out.valid[m] = reflection_conditioning(x, k[m]) >= reflection_min_conditioning();
  }
  if (!any) throw std::invalid_argument("reflection_irregular: no frequency bin between f_lo and f_hi");
  std::vector<double> gauge_mean(half + 1, 0.0);  // the gauges' mean spectrum, for the excluded share
  std::vector<std::unique_ptr<FftwPlan>> plans;
  for (std::size_t p = 0; p < x.size(); ++p) plans.push_back(std::make_unique<FftwPlan>(n));
  int segments = 0;
  for (std::size_t start = 0; start + n <= len; start += half) {
    for (std::size_t p = 0; p < x.size(); ++p) {
      const std::vector<double>& e = eta[p];
      double mean = 0;
      for (int i = 0; i < n; ++i) mean += std::isfinite(e[start + i]) ? e[start + i] : 0.0;
      mean /= n;
      for (int i = 0; i < n; ++i) plans[p]->in[i] = ((std::isfinite(e[start + i]) ? e[start + i] : 0.0) - mean) * window[i];
      plans[p]->execute();
    }
    std::vector<cplx> B(x.size());
    for (int m = 1; m < half; ++m) {
      if (!(k[m] > 0)) continue;
      for (std::size_t p = 0; p < x.size(); ++p) {
        // FFTW's X_m = sum eta_j e^{-i 2 pi m j / n} = (n/2) B at w = 2 pi m fs / n
        B[p] = cplx(plans[p]->out[m][0], plans[p]->out[m][1]);
        gauge_mean[m] += 2.0 * std::norm(B[p]) / (fs * w2) / double(x.size());
      }
      if (!out.valid[m]) continue;
      const auto z = separate(x, B, k[m]);
      out.incident.psd[m] += 2.0 * std::norm(z[0]) / (fs * w2);
      out.reflected.psd[m] += 2.0 * std::norm(z[1]) / (fs * w2);
    }
    ++segments;
  }
  out.incident.segments = out.reflected.segments = segments;
  double total = 0, excluded = 0;
  for (int m = 0; m <= half; ++m) {
    out.incident.psd[m] /= segments;
    out.reflected.psd[m] /= segments;
    gauge_mean[m] /= segments;
    if (!(k[m] > 0)) continue;
    total += gauge_mean[m];
    if (out.valid[m]) {
      out.m0_incident += out.incident.psd[m] * out.incident.df;
      out.m0_reflected += out.reflected.psd[m] * out.reflected.df;
    } else {
      excluded += gauge_mean[m];
      const double f = m * out.incident.df;
      if (!out.excluded.empty() && m > 1 && !out.valid[m - 1] && k[m - 1] > 0) out.excluded.back()[1] = f;
      else out.excluded.push_back({f, f});
    }
  }
  out.excluded_energy_fraction = total > 0 ? excluded / total : 0.0;
  out.Hm0_incident = 4.0 * std::sqrt(out.m0_incident);
  out.Hm0_reflected = 4.0 * std::sqrt(out.m0_reflected);
  out.Kr = out.m0_incident > 0 ? std::sqrt(out.m0_reflected / out.m0_incident) : std::numeric_limits<double>::quiet_NaN();
  return out;
}

}  // namespace surfsph::analysis
