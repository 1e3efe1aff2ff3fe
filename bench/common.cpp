#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <thread>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "bench/bench.hpp"

namespace surfsph::bench {

namespace {

// Busy and total CPU time (clock ticks, all cores) from /proc/stat; false off Linux.
bool cpu_ticks(double& busy, double& total) {
  std::FILE* f = std::fopen("/proc/stat", "r");
  if (!f) return false;
  unsigned long long v[8] = {};
  const int n = std::fscanf(f, "cpu %llu %llu %llu %llu %llu %llu %llu %llu", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5],
                            &v[6], &v[7]);
  std::fclose(f);
  if (n < 5) return false;
  total = 0;
  for (unsigned long long x : v) total += double(x);
  busy = total - double(v[3]) - double(v[4]);  // idle and iowait
  return true;
}

// Cores kept busy by other processes over a short sample, or -1 where unknown.
double busy_cores() {
  double b0, t0, b1, t1;
  if (!cpu_ticks(b0, t0)) return -1;
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  if (!cpu_ticks(b1, t1) || t1 <= t0) return -1;
  return (b1 - b0) / (t1 - t0) * std::thread::hardware_concurrency();
}

}  // namespace

void print_header(const char* what) {
  const std::time_t now = std::time(nullptr);
  char when[64];
  std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S %Z", std::localtime(&now));
#ifdef _OPENMP
  const int omp_threads = omp_get_max_threads();
#else
  const int omp_threads = 1;  // built without OpenMP: every run is serial
#endif
  // how busy the machine is right now (the load average lags by a minute): other work on
  // a shared machine slows the multi-threaded runs most, as threads wait at every barrier
  // for the one that lost its core
  const double busy = busy_cores();
  const unsigned hw = std::thread::hardware_concurrency();
  if (busy >= 0)
    std::printf("# surfsph-bench %s | %u hardware threads, OpenMP default %d | %.1f cores busy before the runs | %s\n",
                what, hw, omp_threads, busy, when);
  else
    std::printf("# surfsph-bench %s | %u hardware threads, OpenMP default %d | %s\n", what, hw, omp_threads, when);
  if (busy > 0.25)
    std::printf("# warning: other work is running: timings, multi-threaded ones most, will be low\n");
  std::printf("# figures are from one run each on a machine that may be shared: timings are indicative\n");
}

std::filesystem::path find_file(const std::filesystem::path& file) {
  if (std::filesystem::exists(file)) return file;
  const std::filesystem::path in_source = std::filesystem::path(SURFSPH_SOURCE_DIR) / file;
  if (!file.is_absolute() && std::filesystem::exists(in_source)) return in_source;
  throw cases::CaseError("cannot find " + file.string() + " (looked in the current directory and in " +
                         std::string(SURFSPH_SOURCE_DIR) + ")");
}

cases::CaseConfig load_bench_case(const std::filesystem::path& file, double dx, double t_end,
                                  const std::vector<std::string>& sets) {
  cases::CaseConfig c = cases::load_case(find_file(file), sets);
  c.output.particles = false;
  if (dx > 0) {
    c.solver.dx = dx;
    c.solver.h = dx / c.dx_over_h;  // the case's h/dx ratio is kept
  }
  if (t_end > 0) c.t_end = t_end;
  return c;
}

std::optional<cases::CaseConfig> load_variant_case(const std::filesystem::path& file, const char* variant, double dx,
                                                   const std::vector<std::string>& variant_sets,
                                                   const std::vector<std::string>& user_sets) {
  std::vector<std::string> sets = variant_sets;
  sets.insert(sets.end(), user_sets.begin(), user_sets.end());
  try {
    return load_bench_case(file, dx, 0.0, sets);
  } catch (const cases::CaseError& e) {
    std::printf("%-15s %7.4f  refused: %s\n", variant, dx, e.what());
    std::fflush(stdout);
    return std::nullopt;
  }
}

Run run_case(const cases::CaseConfig& c, int threads) {
  app::CaseRun run(c, app::RunOptions{.threads = threads, .tune_threads = false, .progress = false});
  Run r;
  r.result = run.run();
  r.scheme = run.simulation().scheme().description();
  return r;
}

double mean_neighbours(const sph::Particles& P, double radius) {
  grid::Box box{1e300, 1e300, -1e300, -1e300};
  std::vector<std::uint8_t> skip(P.size(), 0);
  std::size_t n = 0;
  for (std::size_t a = 0; a < P.size(); ++a) {
    if (P.kind[a] == sph::Kind::lost) { skip[a] = 1; continue; }
    box = {std::min(box.x_min, P.x[a]), std::min(box.z_min, P.z[a]), std::max(box.x_max, P.x[a]), std::max(box.z_max, P.z[a])};
    ++n;
  }
  if (n == 0) return 0;
  grid::CellList cells(box, radius);
  cells.build(P.x, P.z, skip);
  double pairs = 0;
#pragma omp parallel for reduction(+ : pairs) schedule(static)
  for (std::size_t a = 0; a < P.size(); ++a) {
    if (skip[a]) continue;
    cells.for_each_neighbour(P.x[a], P.z[a], radius, P.x, P.z, int(a), [&](int, double, double, double) { pairs += 1; });
  }
  return pairs / double(n);
}

Column first_column(const cases::CaseConfig& c) {
  if (c.geometry.fluid.empty()) throw cases::CaseError(c.file.string() + ": the case has no fluid block");
  const cases::FluidBlock& b = c.geometry.fluid.front();
  return {b.z1 - b.z0, b.x1};
}

}  // namespace surfsph::bench
