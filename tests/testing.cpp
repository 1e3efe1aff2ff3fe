#include "testing.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace surfsph::testing {

std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("surfsph_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::filesystem::path write_case(const std::string& name, const std::string& toml) {
  const auto file = scratch_dir(name) / (name + ".toml");
  std::ofstream(file) << toml;
  return file;
}

std::filesystem::path source_path(const std::string& relative) { return std::filesystem::path(SURFSPH_SOURCE_DIR) / relative; }

std::filesystem::path shared_data(const std::string& file) {
  const auto p = std::filesystem::path(SURFSPH_SOURCE_DIR) / ".." / "shared" / "data" / file;
  if (!std::filesystem::exists(p)) throw std::runtime_error("missing shared data " + p.string());
  return p;
}

ProgramResult run_surfsph(const std::string& args, const std::string& prefix) {
  const auto log = std::filesystem::temp_directory_path() / ("surfsph_program_output_" + std::to_string(::getpid()) + ".txt");
  const std::string cmd = prefix + std::string(SURFSPH_BINARY) + " " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream in(log);
  std::stringstream s;
  s << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), s.str()};
}

cases::CaseConfig load_project_case(const std::string& file, const std::vector<std::string>& sets) {
  return cases::load_case(source_path("cases/" + file), sets);
}

FrontComparison lobovsky_front(const cases::CaseConfig& c, const analysis::Series& front) {
  const auto& blk = c.geometry.fluid.front();
  const double H = blk.z1 - blk.z0, L = blk.x1, g = c.solver.g;
  FrontComparison f{analysis::rescaled(front, std::sqrt(g / H), L, H),
                    analysis::read_csv_series(shared_data("lobovsky2014_front_ETSIN_H0.300.csv")), {}};
  f.misfit = analysis::rms_misfit(f.exp, f.sim, 2.5);
  return f;
}

}  // namespace surfsph::testing
