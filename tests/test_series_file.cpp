// HDF5 series files: rows written come back exactly (float32 to float precision), the
// files read in h5py and h5dump, a writer killed by SIGKILL at any moment leaves a
// readable file with every row up to its last flush, and failures throw with the path.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include "grid/series_file.hpp"
#include "testing.hpp"

using surfsph::grid::SeriesData;
using surfsph::grid::SeriesFile;
using surfsph::grid::SeriesFileError;
using surfsph::grid::SeriesReader;
using surfsph::grid::Storage;

namespace {

// Deterministic row values: the reader must find exactly these.
double time_of(std::size_t r) { return 0.01 * static_cast<double>(r); }
double gauge_of(std::size_t r, std::size_t k) { return std::sin(0.1 * static_cast<double>(r) + static_cast<double>(k)); }
double grid_of(std::size_t r, std::size_t n) { return static_cast<double>(r) + 1e-4 * static_cast<double>(n); }
std::uint8_t wet_of(std::size_t r, std::size_t n) { return static_cast<std::uint8_t>((r * 7 + n) % 251); }

std::vector<double> gauge_row(std::size_t r, std::size_t k_count) {
  std::vector<double> row(k_count);
  for (std::size_t k = 0; k < k_count; ++k) row[k] = gauge_of(r, k);
  return row;
}
std::vector<double> grid_row(std::size_t r, std::size_t nodes) {
  std::vector<double> row(nodes);
  for (std::size_t n = 0; n < nodes; ++n) row[n] = grid_of(r, n);
  return row;
}

bool have_h5py() { return std::system("/usr/bin/python3 -c 'import h5py' > /dev/null 2>&1") == 0; }

// Runs a Python script on `file`; returns its exit code, its output in `log`.
int run_python(const std::filesystem::path& dir, const std::string& script, const std::filesystem::path& file,
               std::string& log) {
  const auto py = dir / "check.py", out = dir / "check.log";
  std::ofstream(py) << script;
  const int status = std::system(("/usr/bin/python3 " + py.string() + " " + file.string() + " > " + out.string() + " 2>&1").c_str());
  std::stringstream s;
  s << std::ifstream(out).rdbuf();
  log = s.str();
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const SeriesFileError& e) {
    return e.what();
  }
  return "(no SeriesFileError thrown)";
}

}  // namespace

// ---------------------------------------------------------------- round trip

TEST(SeriesFile, RoundTripsSeriesArraysAndAttributes) {
  const auto file = surfsph::testing::scratch_dir("series_round_trip") / "run.h5";
  const std::size_t rows = 1500, K = 7, nz = 5, nx = 9;  // 1500 rows cross the 1024-row chunks
  {
    SeriesFile out(file);
    out.set_attribute("", "dt", 0.5);
    out.set_attribute("", "dt", 0.01);  // replaces it
    out.set_attribute("grid", "none", std::vector<double>{});
    out.set_attribute("/", "origin", std::vector<double>{1.5, -2.0, 3.25});
    out.set_attribute("", "case", std::string("dam break, 1:20"));
    out.set_attribute("gauges/G1", "x", 2.5);  // creates the group
    const int t = out.add_series("time", {}, Storage::float64, "s");
    const int u = out.add_series("gauges/G1/u", {K}, Storage::float32, "m/s");
    const int eta = out.add_series("grid/eta", {nz, nx}, Storage::float64, "m");
    const int wet = out.add_series("/grid/wet/", {nz, nx}, Storage::uint8, "1");
    std::vector<double> z(K);
    for (std::size_t k = 0; k < K; ++k) z[k] = -0.1 * static_cast<double>(k);
    out.add_array("gauges/G1/z", {K}, z, "m");
    out.set_attribute("gauges/G1/u", "component", std::string("horizontal"));
    out.start_appending();
    EXPECT_NE(error_of([&] { out.add_series("late", {}, Storage::float64, "s"); }).find("start_appending"),
              std::string::npos);
    EXPECT_NE(error_of([&] { out.set_attribute("", "late", 1.0); }).find("start_appending"), std::string::npos);

    std::vector<std::uint8_t> wet_row(nz * nx);
    for (std::size_t r = 0; r < rows; ++r) {
      const double time = time_of(r);
      out.append(t, &time);
      out.append(u, gauge_row(r, K).data());
      out.append(eta, grid_row(r, nz * nx).data());
      for (std::size_t n = 0; n < nz * nx; ++n) wet_row[n] = wet_of(r, n);
      out.append(wet, wet_row.data());
      if (r % 400 == 0) out.flush();
    }
    EXPECT_EQ(out.rows(t), rows);
    EXPECT_EQ(out.rows(wet), rows);
    EXPECT_EQ(out.file(), file);
    out.close();
    out.close();  // twice is harmless
  }

  const SeriesReader in(file);
  EXPECT_EQ(in.members(""), (std::vector<std::string>{"gauges", "grid", "time"}));
  EXPECT_EQ(in.members("gauges/G1"), (std::vector<std::string>{"u", "z"}));
  EXPECT_EQ(in.members("/grid"), (std::vector<std::string>{"eta", "wet"}));
  EXPECT_TRUE(in.has("grid/wet"));
  EXPECT_TRUE(in.has("/gauges/G1"));
  EXPECT_FALSE(in.has("gauges/G2/u"));
  EXPECT_DOUBLE_EQ(in.attribute_number("", "dt"), 0.01);
  EXPECT_EQ(in.attribute_numbers("/", "origin"), (std::vector<double>{1.5, -2.0, 3.25}));
  EXPECT_EQ(in.attribute_string("", "case"), "dam break, 1:20");
  EXPECT_DOUBLE_EQ(in.attribute_number("gauges/G1", "x"), 2.5);
  EXPECT_TRUE(in.attribute_numbers("grid", "none").empty());
  EXPECT_EQ(in.attribute_string("gauges/G1/u", "component"), "horizontal");
  EXPECT_EQ(in.attribute_string("gauges/G1/u", "units"), "m/s");

  const SeriesData time = in.read("time");
  ASSERT_EQ(time.shape, (std::vector<std::size_t>{rows}));
  EXPECT_EQ(time.units, "s");
  for (std::size_t r = 0; r < rows; ++r) ASSERT_EQ(time.values[r], time_of(r)) << "row " << r;

  const SeriesData u = in.read("gauges/G1/u");
  ASSERT_EQ(u.shape, (std::vector<std::size_t>{rows, K}));
  EXPECT_EQ(u.units, "m/s");
  double worst = 0;
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t k = 0; k < K; ++k) {
      const double want = gauge_of(r, k), got = u.values[r * K + k];
      ASSERT_EQ(got, static_cast<double>(static_cast<float>(want))) << "row " << r << " k " << k;
      worst = std::max(worst, std::abs(got - want));
    }
  EXPECT_LT(worst, 6e-8);  // float32 rounding of values in [-1, 1]
  EXPECT_GT(worst, 0.0);   // really stored as float32

  const SeriesData eta = in.read("grid/eta");
  ASSERT_EQ(eta.shape, (std::vector<std::size_t>{rows, nz, nx}));
  EXPECT_EQ(eta.units, "m");
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t n = 0; n < nz * nx; ++n) ASSERT_EQ(eta.values[r * nz * nx + n], grid_of(r, n));

  const SeriesData wet = in.read("grid/wet");
  ASSERT_EQ(wet.shape, (std::vector<std::size_t>{rows, nz, nx}));
  EXPECT_EQ(wet.units, "1");
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t n = 0; n < nz * nx; ++n) ASSERT_EQ(wet.values[r * nz * nx + n], wet_of(r, n));

  const SeriesData z = in.read("gauges/G1/z");
  EXPECT_EQ(z.shape, (std::vector<std::size_t>{K}));
  EXPECT_EQ(z.units, "m");
  EXPECT_EQ(z.values[3], -0.1 * 3);
}

TEST(SeriesFile, TwoFilesAtOnceAndMoves) {
  const auto dir = surfsph::testing::scratch_dir("series_two_files");
  SeriesFile a(dir / "a.h5");
  SeriesFile b(dir / "b.h5");
  const int sa = a.add_series("x", {}, Storage::float64, "m");
  const int sb = b.add_series("y", {2}, Storage::float64, "s");
  a.start_appending();
  b.start_appending();
  for (int r = 0; r < 10; ++r) {
    const double v = r, w[2] = {-1.0 * r, 2.0 * r};
    a.append(sa, &v);
    b.append(sb, w);
  }
  SeriesFile moved(std::move(a));  // keeps appending to the same file
  const double v = 10;
  moved.append(sa, &v);
  EXPECT_EQ(moved.rows(sa), 11u);
  b = std::move(moved);  // closes b's file first
  b.append(sa, &v);
  b.close();

  SeriesReader ra(dir / "a.h5"), rb(dir / "b.h5");
  const SeriesData x = ra.read("x");
  ASSERT_EQ(x.shape, (std::vector<std::size_t>{12}));
  EXPECT_EQ(x.values[5], 5.0);
  EXPECT_EQ(x.values[11], 10.0);
  const SeriesData y = rb.read("y");
  ASSERT_EQ(y.shape, (std::vector<std::size_t>{10, 2}));
  EXPECT_EQ(y.values[2 * 9 + 1], 18.0);
  SeriesReader moved_reader(std::move(rb));
  EXPECT_TRUE(moved_reader.has("y"));
}

// ---------------------------------------------------------------- third-party readers

TEST(SeriesFile, ReadsInH5pyAndH5dump) {
  const auto dir = surfsph::testing::scratch_dir("series_h5py");
  const auto file = dir / "run.h5";
  const std::size_t rows = 300, K = 7, nz = 64, nx = 80;  // 5120 nodes: one row per chunk
  {
    SeriesFile out(file);
    out.set_attribute("", "case", std::string("beach"));
    out.set_attribute("grid", "spacing", 0.02);
    const int t = out.add_series("time", {}, Storage::float64, "s");
    const int u = out.add_series("gauges/G1/u", {K}, Storage::float32, "m/s");
    const int eta = out.add_series("grid/eta", {nz, nx}, Storage::float64, "m");
    out.start_appending();
    for (std::size_t r = 0; r < rows; ++r) {
      const double time = time_of(r);
      out.append(t, &time);
      out.append(u, gauge_row(r, K).data());
      out.append(eta, grid_row(r, nz * nx).data());
    }
  }  // the destructor flushes and closes

  if (std::system("command -v h5dump > /dev/null 2>&1") == 0) {
    const auto header = dir / "header.txt";
    ASSERT_EQ(std::system(("h5dump -H " + file.string() + " > " + header.string() + " 2>&1").c_str()), 0);
    std::stringstream s;
    s << std::ifstream(header).rdbuf();
    EXPECT_NE(s.str().find("DATASET \"eta\""), std::string::npos) << s.str();
    EXPECT_NE(s.str().find("( 300, 64, 80 ) / ( H5S_UNLIMITED, 64, 80 )"), std::string::npos) << s.str();
  }

  if (!have_h5py()) GTEST_SKIP() << "/usr/bin/python3 cannot import h5py (install python3-h5py)";
  const std::string script = R"(
import sys, math, h5py, numpy as np
def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)
with h5py.File(sys.argv[1], "r") as f:
    t, u, eta = f["time"], f["gauges/G1/u"], f["grid/eta"]
    assert t.shape == (300,), t.shape
    assert u.shape == (300, 7) and u.dtype == np.float32, (u.shape, u.dtype)
    assert eta.shape == (300, 64, 80) and eta.dtype == np.float64, (eta.shape, eta.dtype)
    assert t.maxshape == (None,) and eta.maxshape == (None, 64, 80)
    assert eta.chunks == (1, 64, 80), eta.chunks
    assert t.chunks[0] >= 256 and u.chunks[0] >= 256, (t.chunks, u.chunks)
    assert eta.compression == "gzip" and eta.compression_opts == 4 and eta.shuffle
    assert text(t.attrs["units"]) == "s" and text(u.attrs["units"]) == "m/s" and text(eta.attrs["units"]) == "m"
    assert text(f.attrs["case"]) == "beach"
    assert float(f["grid"].attrs["spacing"]) == 0.02
    assert np.array_equal(t[:], 0.01 * np.arange(300))
    assert u[123, 4] == np.float32(math.sin(0.1 * 123 + 4)), u[123, 4]
    assert eta[299, 63, 79] == 299 + 1e-4 * (63 * 80 + 79), eta[299, 63, 79]
    assert eta[17, 2, 5] == 17 + 1e-4 * (2 * 80 + 5)
print("ok")
)";
  std::string log;
  EXPECT_EQ(run_python(dir, script, file, log), 0) << log;
}

// ---------------------------------------------------------------- crash safety

namespace {

// What the writer child reports, rewritten in place after each step.
struct Progress {
  std::uint64_t ready = 0;         // start_appending() done
  std::uint64_t flushed = 0;       // rows made durable by the last flush()
  std::uint64_t grid_started = 0;  // rows whose grid append began
  std::uint64_t grid_done = 0;     // rows whose grid append returned
};

struct Trial {
  std::size_t nz, nx;  // the grid row
  std::size_t flush_every;
  int kill_after_ms;       // after ready; < 0: kill while a grid row is being appended
  bool read_live = false;  // also read the file half-way, while the writer runs
};

constexpr std::size_t crash_K = 7;

Progress read_progress(const std::filesystem::path& file) {
  Progress p;
  const int fd = ::open(file.c_str(), O_RDONLY);
  if (fd >= 0) {
    if (::pread(fd, &p, sizeof p, 0) != static_cast<ssize_t>(sizeof p)) p = Progress{};
    ::close(fd);
  }
  return p;
}

// The child: appends rows until killed, reporting its progress in `progress_file`.
[[noreturn]] void write_until_killed(const std::filesystem::path& file, const std::filesystem::path& progress_file,
                                     const Trial& trial) {
  try {
    const int fd = ::open(progress_file.c_str(), O_WRONLY);
    Progress p;
    auto report = [&] {
      if (::pwrite(fd, &p, sizeof p, 0) != static_cast<ssize_t>(sizeof p)) std::_Exit(3);
    };
    SeriesFile out(file);
    const int t = out.add_series("time", {}, Storage::float64, "s");
    const int u = out.add_series("gauges/G1/u", {crash_K}, Storage::float32, "m/s");
    const int eta = out.add_series("grid/eta", {trial.nz, trial.nx}, Storage::float64, "m");
    out.start_appending();
    p.ready = 1;
    report();
    for (std::size_t r = 0;; ++r) {
      const double time = time_of(r);
      out.append(t, &time);
      out.append(u, gauge_row(r, crash_K).data());
      const auto grid = grid_row(r, trial.nz * trial.nx);
      p.grid_started = r + 1;
      report();
      out.append(eta, grid.data());
      p.grid_done = r + 1;
      report();
      if ((r + 1) % trial.flush_every == 0) {
        out.flush();
        p.flushed = r + 1;
        report();
      }
    }
  } catch (...) {
  }
  std::_Exit(2);
}

// A SWMR reader opens the file while the writer appends, and sees every flushed row.
void expect_live_read(const std::filesystem::path& file, const std::filesystem::path& progress_file) {
  const Progress before = read_progress(progress_file);
  const SeriesData t = SeriesReader(file).read("time");
  std::printf("  %s: read live with %llu rows flushed: %zu rows\n", file.filename().c_str(),
              static_cast<unsigned long long>(before.flushed), t.shape[0]);
  EXPECT_GT(before.flushed, 0u);
  EXPECT_GE(t.shape[0], before.flushed);
  for (std::size_t r = 0; r < t.shape[0]; ++r) ASSERT_EQ(t.values[r], time_of(r)) << "live time row " << r;
}

struct Killed {
  Progress progress;  // as the child last reported it
  bool by_sigkill = false;
};

Killed run_and_kill(const std::filesystem::path& file, const std::filesystem::path& progress_file, const Trial& trial) {
  const Progress none;
  std::ofstream(progress_file, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(&none), sizeof none);
  const pid_t pid = ::fork();
  if (pid == 0) write_until_killed(file, progress_file, trial);
  using clock = std::chrono::steady_clock;
  const auto give_up = clock::now() + std::chrono::seconds(10);
  while (!read_progress(progress_file).ready && clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  if (trial.kill_after_ms >= 0) {
    const auto half = std::chrono::milliseconds(trial.kill_after_ms / 2);
    std::this_thread::sleep_for(half);
    if (trial.read_live) expect_live_read(file, progress_file);
    std::this_thread::sleep_for(std::chrono::milliseconds(trial.kill_after_ms) - half);
  } else {  // wait for a grid append under way, after a few flushed rows
    for (;;) {
      const Progress p = read_progress(progress_file);
      if ((p.grid_started > p.grid_done && p.flushed >= 3) || clock::now() > give_up) break;
      std::this_thread::sleep_for(std::chrono::microseconds(50));
    }
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return {read_progress(progress_file), WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL};
}

// Every row in the file is the row written, and no flushed row is missing.
void expect_rows_intact(const std::filesystem::path& file, const Trial& trial, const Progress& p) {
  const SeriesReader in(file);
  const SeriesData t = in.read("time"), u = in.read("gauges/G1/u"), eta = in.read("grid/eta");
  std::printf("  %s: killed with %llu rows flushed, grid row %llu %s; file holds %zu / %zu / %zu rows\n",
              file.filename().c_str(), static_cast<unsigned long long>(p.flushed),
              static_cast<unsigned long long>(p.grid_started),
              p.grid_started > p.grid_done ? "mid-append" : "appended", t.shape[0], u.shape[0], eta.shape[0]);
  EXPECT_GE(t.shape[0], p.flushed);
  EXPECT_GE(u.shape[0], p.flushed);
  EXPECT_GE(eta.shape[0], p.flushed);
  EXPECT_LE(eta.shape[0], p.grid_started);
  for (std::size_t r = 0; r < t.shape[0]; ++r) ASSERT_EQ(t.values[r], time_of(r)) << "time row " << r;
  for (std::size_t r = 0; r < u.shape[0]; ++r)
    for (std::size_t k = 0; k < crash_K; ++k)
      ASSERT_EQ(u.values[r * crash_K + k], static_cast<double>(static_cast<float>(gauge_of(r, k)))) << "u row " << r;
  const std::size_t nodes = trial.nz * trial.nx;
  for (std::size_t r = 0; r < eta.shape[0]; ++r)
    for (std::size_t n = 0; n < nodes; n += 97) ASSERT_EQ(eta.values[r * nodes + n], grid_of(r, n)) << "eta row " << r;
}

}  // namespace

TEST(SeriesFile, SigkilledWriterLeavesEveryFlushedRow) {
  const auto dir = surfsph::testing::scratch_dir("series_crash");
  const auto progress_file = dir / "progress.bin";
  const std::vector<Trial> trials = {
      {8, 16, 10, 1}, {8, 16, 7, 15}, {40, 60, 5, 40}, {40, 60, 25, 120, true},  // small and mid grids, chunks of rows
  };
  int trial_no = 0;
  for (const Trial& trial : trials) {
    SCOPED_TRACE("trial " + std::to_string(trial_no));
    const auto file = dir / ("run" + std::to_string(trial_no++) + ".h5");
    const Killed k = run_and_kill(file, progress_file, trial);
    ASSERT_TRUE(k.by_sigkill);
    ASSERT_EQ(k.progress.ready, 1u);
    if (trial.kill_after_ms >= 10) {  // earlier kills may beat the first flush
      EXPECT_GT(k.progress.flushed, 0u);
    }
    expect_rows_intact(file, trial, k.progress);
  }

  // Killed while a 400 x 400 grid row (1.3 MB, one chunk, bigger than HDF5's chunk cache) is
  // being compressed and written; retried if the kill happened to land between appends.
  const Trial big{400, 400, 1, -1};
  Killed k;
  std::filesystem::path file;
  for (int attempt = 0; attempt < 4; ++attempt) {
    file = dir / ("big" + std::to_string(attempt) + ".h5");
    k = run_and_kill(file, progress_file, big);
    ASSERT_TRUE(k.by_sigkill);
    if (k.progress.grid_started > k.progress.grid_done) break;
  }
  ASSERT_GT(k.progress.grid_started, k.progress.grid_done) << "never killed mid-append";
  EXPECT_GE(k.progress.flushed, 3u);
  expect_rows_intact(file, big, k.progress);

  if (!have_h5py()) GTEST_SKIP() << "/usr/bin/python3 cannot import h5py (install python3-h5py)";
  // A file left by a killed SWMR writer opens in h5py with swmr=True.
  const std::string script = R"(
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r", swmr=True) as f:
    t, eta = f["time"], f["grid/eta"]
    assert t.shape[0] >= )" + std::to_string(k.progress.flushed) +
                             R"(, t.shape
    assert np.array_equal(t[:], 0.01 * np.arange(t.shape[0]))
    assert eta.shape[1:] == (400, 400)
    rows = eta.shape[0]
    assert eta[rows - 1, 399, 399] == rows - 1 + 1e-4 * (399 * 400 + 399)
    assert str(eta.attrs["units"]) == "m" or eta.attrs["units"] == b"m"
print("ok")
)";
  std::string log;
  EXPECT_EQ(run_python(dir, script, file, log), 0) << log;
}

// ---------------------------------------------------------------- errors

TEST(SeriesFile, FailuresThrowWithThePath) {
  const auto dir = surfsph::testing::scratch_dir("series_errors");
  std::ofstream(dir / "file.txt") << "not a folder\n";

  const auto under_file = dir / "file.txt" / "x.h5";
  std::string e = error_of([&] { SeriesFile f(under_file); });
  EXPECT_NE(e.find(under_file.string()), std::string::npos) << e;
  EXPECT_NE(e.find("cannot create HDF5 file"), std::string::npos) << e;
  const auto no_folder = dir / "missing" / "x.h5";
  e = error_of([&] { SeriesFile f(no_folder); });
  EXPECT_NE(e.find(no_folder.string()), std::string::npos) << e;

  e = error_of([&] { SeriesReader r(dir / "absent.h5"); });
  EXPECT_NE(e.find((dir / "absent.h5").string()), std::string::npos) << e;
  e = error_of([&] { SeriesReader r(dir / "file.txt"); });
  EXPECT_NE(e.find("cannot open as HDF5"), std::string::npos) << e;

  const auto file = dir / "ok.h5";
  {
    SeriesFile out(file);
    const int s = out.add_series("gauges/G1/u", {3}, Storage::float64, "m/s");
    const double row[3] = {1, 2, 3};
    EXPECT_NE(error_of([&] { out.append(s, row); }).find("start_appending"), std::string::npos);
    EXPECT_NE(error_of([&] { out.add_series("gauges/G1/u", {3}, Storage::float64, "m/s"); }).find("already exists"),
              std::string::npos);
    EXPECT_NE(error_of([&] { out.add_array("a", {2, 2}, {1, 2, 3}, ""); }).find("3 values"), std::string::npos);
    EXPECT_NE(error_of([&] { out.add_series("zero", {0}, Storage::float64, ""); }).find("at least one value"),
              std::string::npos);
    out.start_appending();
    out.append(s, row);
    e = error_of([&] { out.append(s + 1, row); });
    EXPECT_NE(e.find("no series with handle 1"), std::string::npos) << e;
    EXPECT_NE(e.find(file.string()), std::string::npos) << e;
    EXPECT_NE(error_of([&] { out.append(-1, row); }).find("no series"), std::string::npos);
    EXPECT_NE(error_of([&] { (void)out.rows(7); }).find("no series"), std::string::npos);
    out.close();
    EXPECT_NE(error_of([&] { out.append(s, row); }).find("closed"), std::string::npos);
  }

  const SeriesReader in(file);
  e = error_of([&] { (void)in.read("x"); });
  EXPECT_EQ(e, file.string() + ": no dataset 'x'");
  e = error_of([&] { (void)in.read("gauges/G1"); });  // a group, not a dataset
  EXPECT_NE(e.find("no dataset 'gauges/G1'"), std::string::npos) << e;
  e = error_of([&] { (void)in.read("gauges/G2/u"); });
  EXPECT_NE(e.find("no dataset 'gauges/G2/u'"), std::string::npos) << e;
  e = error_of([&] { (void)in.attribute_number("gauges/G1/u", "scale"); });
  EXPECT_NE(e.find("no attribute 'scale'"), std::string::npos) << e;
  e = error_of([&] { (void)in.attribute_number("gauges/G1/u", "units"); });
  EXPECT_NE(e.find("not a number"), std::string::npos) << e;
  e = error_of([&] { (void)in.members("nothing"); });
  EXPECT_NE(e.find("no group 'nothing'"), std::string::npos) << e;
  EXPECT_EQ(in.read("gauges/G1/u").values, (std::vector<double>{1, 2, 3}));
}
