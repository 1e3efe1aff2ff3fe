#pragma once
// Shared helpers of the test suite: case files written to a scratch folder, paths.
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/series.hpp"
#include "cases/case_config.hpp"

namespace surfsph::testing {

// A fresh, empty scratch folder for one test.
std::filesystem::path scratch_dir(const std::string& name);
// Writes `toml` to a file in a scratch folder and returns its path.
std::filesystem::path write_case(const std::string& name, const std::string& toml);
// A project file (relative to the source root).
std::filesystem::path source_path(const std::string& relative);
// The measured data folder shared with the project (../shared/data from the root).
std::filesystem::path shared_data(const std::string& file);
// Runs the surfsph program with `args` (stdout and stderr captured); `prefix` goes before
// the command ("SURFSPH_FAULT=... ", "timeout -s KILL 3 "). The code is the exit status, or
// 128 + the signal that ended it.
struct ProgramResult {
  int code;
  std::string output;
};
ProgramResult run_surfsph(const std::string& args, const std::string& prefix = "");
// Loads a case file from cases/, with `sets` applied as --set applies them (table.key=value).
cases::CaseConfig load_project_case(const std::string& file, const std::vector<std::string>& sets = {});
// A dam-break run's surge front (x_front against t, from a case of the column's shape:
// cases/dambreak_lobovsky.toml) against Lobovsky et al.'s measured one, as X = (x - L)/H
// against T = t sqrt(g/H); `misfit` over the measured points with T <= 2.5.
struct FrontComparison {
  analysis::Series sim, exp;
  analysis::Misfit misfit;
};
FrontComparison lobovsky_front(const cases::CaseConfig& c, const analysis::Series& front);

}  // namespace surfsph::testing
