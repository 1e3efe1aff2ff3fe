#pragma once
// analysis/: what is measured from a run: comparisons with reference data now; wave
// statistics, ensemble averages, turbulence statistics and spectra with later issues.
#include <filesystem>
#include <string>
#include <vector>

namespace surfsph::analysis {

// A sampled curve y(t), t increasing.
struct Series {
  std::vector<double> t, y;
  std::size_t size() const { return t.size(); }
};

// Reads the first two columns of a CSV file ('#' comment lines and one header line allowed).
Series read_csv_series(const std::filesystem::path& file);

// The series in other units: t' = t * t_scale, y' = (y - y_origin) / y_scale
// (e.g. a dam-break front as T = t sqrt(g/H), X = (x - L)/H).
Series rescaled(const Series& s, double t_scale, double y_origin, double y_scale);

// Linear interpolation of s at t (clamped to the ends).
double interpolate(const Series& s, double t);

// RMS of sim(t_k) - ref(t_k) over the reference points with t_k <= t_max that sim covers.
struct Misfit {
  double rms = 0;
  std::size_t points = 0;
};
Misfit rms_misfit(const Series& ref, const Series& sim, double t_max);

}  // namespace surfsph::analysis
