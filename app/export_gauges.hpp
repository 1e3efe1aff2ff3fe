#pragma once
// `surfsph export gauges RUN --csv`: a run's gauges.h5 as plain CSV, one file per gauge
// (t, eta_top, eta_kernel, U, then each field at each node height; empty cells where a
// node is masked). Works on a run still going or killed (the HDF5 file is SWMR).
#include <filesystem>
#include <vector>

namespace surfsph::app {

// Writes DIR/<gauge>.csv for every gauge of RUN/gauges.h5 (DIR defaults to
// RUN/gauges_csv) and returns the files written. Throws std::runtime_error if RUN has no
// gauges.h5.
std::vector<std::filesystem::path> export_gauges_csv(const std::filesystem::path& run_dir, std::filesystem::path out_dir = {});

}  // namespace surfsph::app
