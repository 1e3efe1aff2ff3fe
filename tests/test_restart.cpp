// Long runs that never lose work: checkpoints, exact restart, the blow-up and lost-particle
// guards, and write failures. Every check runs the real program on a small coupled dam
// break (particles, gauges, grid series and .vti files, diagnostics and front logs) and
// compares the run folders file by file and bit by bit.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <thread>

#include "app/checkpoint.hpp"
#include "grid/series_file.hpp"
#include "testing.hpp"

using namespace surfsph;
namespace fs = std::filesystem;

namespace {

const std::string kCase = surfsph::testing::source_path("cases/dambreak_lobovsky.toml").string();
// 20 mm, 0.3 s (about 2 000 steps, ~1.5 s on one core), a checkpoint every 110 steps (not a
// multiple of the re-sorting period, 20), a grid series beside the .vti files, and the online
// phase statistics of the grid over a nominal 0.05 s period (their sums go into checkpoints),
// and laminar + SPS viscosity and Fourtakas' density diffusion renormalised where the support is
// cut, whose stress and density gradient lag one evaluation and so are state a restart needs;
// the overturn recorder over the whole tank (breaking.csv, its rows in the checkpoint)
const std::string kSets =
    " --set sph.dx=0.02 --set sph.viscosity='\"laminar+sps\"'"
    " --set sph.density='\"fourtakas2019\"' --set sph.renormalise_where_cut=true --set time.t_end=0.3 --set checkpoint.interval_steps=110 --set grid.interval=0.01"
    " --set turbulence.grid=true --set turbulence.period=0.05 --set turbulence.bins=10 --set turbulence.start=0.1"
    " --set 'breaking.window=[0.0, 1.61, 0.0, 0.6]' --set breaking.interval=0.005";

using Result = surfsph::testing::ProgramResult;

// The program on one thread, with `env` before it ("SURFSPH_FAULT=... ").
Result run_surfsph(const std::string& args, const std::string& env = "") {
  return surfsph::testing::run_surfsph(args, env + "OMP_NUM_THREADS=1 ");
}

// Starts `surfsph run` in the background, waits for its first checkpoint (a new one, where
// the folder holds one already), then sends `sig` after a further random delay (up to
// `max_delay_s`). Returns the exit status.
int run_and_signal(const fs::path& out, const std::string& extra, int sig, std::mt19937& rng, double max_delay_s) {
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string args = "exec env OMP_NUM_THREADS=1 " + std::string(SURFSPH_BINARY) + " run " + kCase + kSets + extra +
                             " > /dev/null 2>&1";
    execl("/bin/sh", "sh", "-c", args.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const fs::path ck = out / "checkpoint.h5";
  std::error_code ec;
  const auto before = fs::last_write_time(ck, ec);
  const bool had = !ec;
  auto written = [&] {
    std::error_code e;
    const auto t = fs::last_write_time(ck, e);
    return !e && (!had || t != before);
  };
  int status = 0;
  for (int i = 0; i < 3000 && !written(); ++i) {
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(std::uniform_real_distribution<double>(0.0, max_delay_s)(rng)));
  kill(pid, sig);
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string read_text(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every dataset of an HDF5 file, by path.
void collect(const grid::SeriesReader& r, const std::string& group, std::map<std::string, grid::SeriesData>& out) {
  for (const std::string& m : r.members(group)) {
    const std::string p = group == "/" ? m : group + "/" + m;
    bool is_group = false;
    try {
      r.members(p);
      is_group = true;
    } catch (const grid::SeriesFileError&) {
    }
    if (is_group) collect(r, p, out);
    else out[p] = r.read(p);
  }
}

// Two run folders hold the same results: particles at the end, every series, every log,
// every .vtu/.vti, bit for bit (summary.json and case.toml carry wall times and commands).
void expect_identical_runs(const fs::path& a, const fs::path& b) {
  const app::Checkpoint ca = app::read_checkpoint(a / "checkpoint.h5"), cb = app::read_checkpoint(b / "checkpoint.h5");
  EXPECT_EQ(ca.steps, cb.steps);
  EXPECT_EQ(ca.time, cb.time);
  EXPECT_EQ(ca.particles.x, cb.particles.x);
  EXPECT_EQ(ca.particles.z, cb.particles.z);
  EXPECT_EQ(ca.particles.u, cb.particles.u);
  EXPECT_EQ(ca.particles.w, cb.particles.w);
  EXPECT_EQ(ca.particles.rho, cb.particles.rho);
  EXPECT_EQ(ca.particles.id, cb.particles.id);
  EXPECT_EQ(ca.particles.tau_xz.size(), ca.particles.size()) << "the SPS stress is in the checkpoint";
  EXPECT_EQ(ca.particles.tau_xx, cb.particles.tau_xx);
  EXPECT_EQ(ca.particles.tau_xz, cb.particles.tau_xz);
  EXPECT_EQ(ca.particles.tau_zz, cb.particles.tau_zz);
  EXPECT_EQ(ca.particles.grho_x.size(), ca.particles.size()) << "the density gradient is in the checkpoint";
  EXPECT_EQ(ca.particles.grho_x, cb.particles.grho_x);
  EXPECT_EQ(ca.particles.grho_z, cb.particles.grho_z);
  for (const char* h5 : {"gauges.h5", "grid.h5"}) {
    std::map<std::string, grid::SeriesData> da, db;
    collect(grid::SeriesReader(a / h5), "/", da);
    collect(grid::SeriesReader(b / h5), "/", db);
    ASSERT_EQ(da.size(), db.size()) << h5;
    EXPECT_GT(da.size(), 3u) << h5;
    for (const auto& [path, d] : da) {
      ASSERT_TRUE(db.count(path)) << h5 << " " << path;
      EXPECT_EQ(d.shape, db[path].shape) << h5 << " " << path;
      const auto& va = d.values;
      const auto& vb = db[path].values;
      ASSERT_EQ(va.size(), vb.size()) << h5 << " " << path;
      std::size_t differ = 0;
      for (std::size_t i = 0; i < va.size(); ++i) differ += !(va[i] == vb[i] || (std::isnan(va[i]) && std::isnan(vb[i])));
      EXPECT_EQ(differ, 0u) << h5 << " " << path;
    }
  }
  for (const char* f : {"diagnostics.csv", "front.csv", "pressure.csv", "lost.csv", "breaking.csv", "particles.pvd", "grid.pvd", "turbulence.pvd"})
    EXPECT_EQ(read_text(a / f), read_text(b / f)) << f;
  const std::string breaking = read_text(a / "breaking.csv");
  EXPECT_NEAR(double(std::count(breaking.begin(), breaking.end(), '\n')), 61.5, 0.5) << "the header and a row every 5 ms to 0.3 s";
  EXPECT_GT(read_text(a / "pressure.csv").size(), 10000u) << "the case's wall pressure probes";
  for (const char* dir : {"particles", "grid", "turbulence"}) {
    int files = 0;
    for (const auto& e : fs::directory_iterator(a / dir)) {
      EXPECT_EQ(read_text(e.path()), read_text(b / dir / e.path().filename())) << e.path();
      ++files;
    }
    EXPECT_EQ(files, int(std::distance(fs::directory_iterator(b / dir), fs::directory_iterator())));
    EXPECT_GE(files, 11) << dir;  // 13 particle and grid files; 10 phase bins and the mean
  }
}

// The uninterrupted reference, made once per process in one folder: ctest runs this file's
// tests one at a time (RESOURCE_LOCK in tests/CMakeLists.txt), so that two never write it at once.
const fs::path& reference_run() {
  static const fs::path out = [] {
    const fs::path dir = surfsph::testing::scratch_dir("restart_reference") / "run";
    const Result r = run_surfsph("run " + kCase + kSets + " --out " + dir.string());
    EXPECT_EQ(r.code, 0) << r.output;
    return dir;
  }();
  return out;
}

}  // namespace

// SIGKILL at random moments (twice, the second time during the continued run), then a
// restart to the end: bit-identical to the run that was never interrupted.
TEST(Restart, KilledTwiceAndContinuedIsBitIdentical) {
  const fs::path& ref = reference_run();
  std::mt19937 rng(20261212);
  const fs::path out = surfsph::testing::scratch_dir("restart_killed") / "run";
  EXPECT_EQ(run_and_signal(out, " --out " + out.string(), SIGKILL, rng, 0.6), 128 + SIGKILL);
  const double t1 = app::read_checkpoint(out / "checkpoint.h5").time;
  EXPECT_EQ(run_and_signal(out, " --restart " + out.string(), SIGKILL, rng, 0.4), 128 + SIGKILL);
  EXPECT_GT(app::read_checkpoint(out / "checkpoint.h5").time, t1);
  const Result r = run_surfsph("run " + kCase + kSets + " --restart " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("continuing"), std::string::npos) << r.output;
  expect_identical_runs(ref, out);
  nlohmann::json j;
  std::ifstream(out / "summary.json") >> j;
  EXPECT_EQ(j["status"].get<std::string>(), "completed");
  EXPECT_EQ(j["segments"].get<int>(), 3);
}

// A kill in the middle of writing a checkpoint leaves the previous one intact, and the run
// continues from it exactly; so does a kill between writing a particle file and listing it.
TEST(Restart, KillsDuringOutputLoseNothing) {
  const fs::path& ref = reference_run();
  const fs::path out = surfsph::testing::scratch_dir("restart_kill_in_checkpoint") / "run";
  const Result k = run_surfsph("run " + kCase + kSets + " --out " + out.string(), "SURFSPH_FAULT=kill-in-checkpoint:4 ");
  EXPECT_EQ(k.code, 128 + SIGKILL) << k.output;
  EXPECT_TRUE(fs::exists(out / "checkpoint.h5.tmp"));  // the one being written
  EXPECT_EQ(app::read_checkpoint(out / "checkpoint.h5").steps, 330);  // the third, every 110 steps
  const Result r = run_surfsph("run " + kCase + kSets + " --restart " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(fs::exists(out / "checkpoint.h5.tmp"));
  expect_identical_runs(ref, out);

  const fs::path mid = surfsph::testing::scratch_dir("restart_kill_in_output") / "run";
  const Result k2 = run_surfsph("run " + kCase + kSets + " --out " + mid.string(), "SURFSPH_FAULT=kill-in-output:7 ");
  EXPECT_EQ(k2.code, 128 + SIGKILL) << k2.output;
  EXPECT_TRUE(fs::exists(mid / "particles" / "particles_00007.vtu"));
  EXPECT_EQ(read_text(mid / "particles.pvd").find("particles_00007"), std::string::npos);
  ASSERT_EQ(run_surfsph("run " + kCase + kSets + " --restart " + mid.string()).code, 0);
  expect_identical_runs(ref, mid);
}

// SIGINT: a checkpoint, exit 130, and the command that continues; continuing with a later
// t_end extends a shorter run exactly.
TEST(Restart, InterruptedAndExtendedRunsContinueExactly) {
  const fs::path& ref = reference_run();
  std::mt19937 rng(7);
  const fs::path out = surfsph::testing::scratch_dir("restart_sigint") / "run";
  EXPECT_EQ(run_and_signal(out, " --out " + out.string(), SIGINT, rng, 0.5), 130);
  nlohmann::json j;
  std::ifstream(out / "summary.json") >> j;
  EXPECT_EQ(j["status"].get<std::string>(), "interrupted");
  EXPECT_EQ(j["steps"].get<long>(), app::read_checkpoint(out / "checkpoint.h5").steps);  // saved where it stopped
  ASSERT_EQ(run_surfsph("run " + kCase + kSets + " --restart " + out.string()).code, 0);
  expect_identical_runs(ref, out);

  const fs::path shorter = surfsph::testing::scratch_dir("restart_extended") / "run";
  ASSERT_EQ(run_surfsph("run " + kCase + kSets + " --set time.t_end=0.17 --out " + shorter.string()).code, 0);
  const Result again = run_surfsph("run " + kCase + kSets + " --set time.t_end=0.17 --restart " + shorter.string());
  EXPECT_EQ(again.code, 0);  // nothing left to do
  EXPECT_NE(again.output.find("nothing to continue"), std::string::npos) << again.output;
  ASSERT_EQ(run_surfsph("run " + kCase + kSets + " --restart " + shorter.string()).code, 0);
  expect_identical_runs(ref, shorter);
}

// What the one-evaluation integrators carry between steps (the leapfrog's last rates,
// Verlet's step n-1) travels in the checkpoint: a run stopped at 0.17 s and continued to
// 0.3 s is bit-identical to one run straight through.
class RestartIntegrator : public ::testing::TestWithParam<const char*> {};

TEST_P(RestartIntegrator, RunsContinueExactly) {
  const std::string name = GetParam();
  const std::string sets = kSets + " --set time.integrator='\"" + name + "\"'";
  const fs::path ref = surfsph::testing::scratch_dir("restart_" + name + "_reference") / "run";
  ASSERT_EQ(run_surfsph("run " + kCase + sets + " --out " + ref.string()).code, 0);
  const fs::path part = surfsph::testing::scratch_dir("restart_" + name) / "run";
  ASSERT_EQ(run_surfsph("run " + kCase + sets + " --set time.t_end=0.17 --out " + part.string()).code, 0);
  const app::Checkpoint mid = app::read_checkpoint(part / "checkpoint.h5");
  ASSERT_EQ(mid.particles.carried.size(), name == "verlet" ? 3u : 5u);
  EXPECT_EQ(mid.particles.carried[0].size(), mid.particles.size());
  if (name == "leapfrog") {
    EXPECT_GT(mid.particles.carried_dt, 0.0);  // the step its carried rates allow
  }
  ASSERT_EQ(run_surfsph("run " + kCase + sets + " --restart " + part.string()).code, 0);
  expect_identical_runs(ref, part);
  const app::Checkpoint a = app::read_checkpoint(ref / "checkpoint.h5"), b = app::read_checkpoint(part / "checkpoint.h5");
  EXPECT_EQ(a.particles.carried, b.particles.carried);
  EXPECT_EQ(a.particles.carried_dt, b.particles.carried_dt);
  nlohmann::json j;
  std::ifstream(ref / "summary.json") >> j;
  EXPECT_EQ(j["integrator"].get<std::string>(), name);
  EXPECT_EQ(j["force_evaluations_per_step"].get<double>(), 1.0);
}

INSTANTIATE_TEST_SUITE_P(OneEvaluation, RestartIntegrator, ::testing::Values("leapfrog", "verlet"));

// An absorbing paddle (sph/paddle_absorption_schaffer2000.hpp) carries state from update to
// update (the correction offset, its velocity, the filtered error, the gauge's zero): it travels
// in the checkpoint, and a flume run stopped at 0.5 s and continued to 0.9 s is bit-identical
// to one run straight through, paddle, particles, gauges and absorption.csv alike. The flat
// flume at 20 mm with its ramp cut to a fifth of a period, so that the correction has work.
TEST(Restart, AbsorbingPaddleContinuesExactly) {
  const std::string flume = surfsph::testing::source_path("cases/flat_flume_wall.toml").string();
  const std::string sets = " --set time.settle=0.2 --set wavemaker.ramp_periods=0.2 --set time.t_end=0.9 --set gauges.interval=0.02 --set time.output_interval=0.1";
  const fs::path ref = surfsph::testing::scratch_dir("restart_absorption_reference") / "run";
  const Result a = run_surfsph("run " + flume + sets + " --out " + ref.string());
  ASSERT_EQ(a.code, 0) << a.output;
  const fs::path part = surfsph::testing::scratch_dir("restart_absorption") / "run";
  ASSERT_EQ(run_surfsph("run " + flume + sets + " --set time.t_end=0.5 --out " + part.string()).code, 0);
  const app::Checkpoint mid = app::read_checkpoint(part / "checkpoint.h5");
  ASSERT_EQ(mid.paddle_state.size(), 11u + 242u);  // and the last period's errors, one per 0.01 s
  EXPECT_GE(mid.paddle_state[4], 49.0);  // updates, every 0.01 s
  const Result b = run_surfsph("run " + flume + sets + " --restart " + part.string());
  ASSERT_EQ(b.code, 0) << b.output;
  const app::Checkpoint ca = app::read_checkpoint(ref / "checkpoint.h5"), cb = app::read_checkpoint(part / "checkpoint.h5");
  EXPECT_EQ(ca.steps, cb.steps);
  EXPECT_EQ(ca.paddle_state, cb.paddle_state);
  EXPECT_NE(ca.paddle_state[1], 0.0) << "the correction moved the paddle";
  EXPECT_GE(ca.paddle_state[4], 89.0);
  EXPECT_EQ(ca.particles.x, cb.particles.x);
  EXPECT_EQ(ca.particles.z, cb.particles.z);
  EXPECT_EQ(ca.particles.u, cb.particles.u);
  EXPECT_EQ(ca.particles.rho, cb.particles.rho);
  for (const char* f : {"diagnostics.csv", "absorption.csv", "lost.csv"}) EXPECT_EQ(read_text(ref / f), read_text(part / f)) << f;
  const std::string log = read_text(ref / "absorption.csv");
  EXPECT_GE(std::count(log.begin(), log.end(), '\n'), 91) << "the header, the calibration at t = 0 and a row every 0.01 s";
  std::map<std::string, grid::SeriesData> ga, gb;
  collect(grid::SeriesReader(ref / "gauges.h5"), "/", ga);
  collect(grid::SeriesReader(part / "gauges.h5"), "/", gb);
  ASSERT_EQ(ga.size(), gb.size());
  for (const auto& [path, d] : ga) {
    ASSERT_TRUE(gb.count(path)) << path;
    const auto &va = d.values, &vb = gb[path].values;
    ASSERT_EQ(va.size(), vb.size()) << path;
    for (std::size_t i = 0; i < va.size(); ++i) ASSERT_TRUE(va[i] == vb[i] || (std::isnan(va[i]) && std::isnan(vb[i]))) << path << " " << i;
  }
  nlohmann::json j;
  std::ifstream(ref / "summary.json") >> j;
  EXPECT_EQ(j["absorption"]["updates"].get<long>(), long(ca.paddle_state[4]));
}

// A restart that would not continue the same run is bad input, and changes nothing.
TEST(Restart, RefusesAnotherCaseOrAFolderWithoutCheckpoint) {
  const fs::path& ref = reference_run();
  const fs::path out = surfsph::testing::scratch_dir("restart_refused") / "run";
  fs::copy(ref, out, fs::copy_options::recursive);
  const std::string before = read_text(out / "diagnostics.csv");
  const Result changed = run_surfsph("run " + kCase + kSets + " --set sph.alpha=0.05 --set time.t_end=0.4 --restart " + out.string());
  EXPECT_EQ(changed.code, 2);
  EXPECT_NE(changed.output.find("sph.alpha"), std::string::npos) << changed.output;
  EXPECT_EQ(read_text(out / "diagnostics.csv"), before);
  fs::remove(out / "checkpoint.h5");
  const Result none = run_surfsph("run " + kCase + kSets + " --set time.t_end=0.4 --restart " + out.string());
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.output.find("no checkpoint"), std::string::npos) << none.output;
}

// A blow-up (a particle's density set to zero after step 500 turns its neighbours' fields
// non-finite) stops the run with exit 1, naming the field, step, time, particle and its
// last finite position; the checkpoint holds the last good state (step 500, all finite).
TEST(Guard, BlowUpStopsWithWhatWhereWhenAndTheLastGoodState) {
  const fs::path out = surfsph::testing::scratch_dir("guard_blowup") / "run";
  const Result r = run_surfsph("run " + kCase + kSets + " --out " + out.string(), "SURFSPH_FAULT=zero-density:500 ");
  EXPECT_EQ(r.code, 1) << r.output;
  for (const char* what : {"blow-up", "non-finite in step 501", "t = 0.07", "at particle", "last finite at x = "})
    EXPECT_NE(r.output.find(what), std::string::npos) << what << "\n" << r.output;
  const app::Checkpoint c = app::read_checkpoint(out / "checkpoint.h5");
  EXPECT_EQ(c.steps, 500);
  std::size_t bad = 0;
  for (std::size_t a = 0; a < c.particles.size(); ++a)
    bad += !(std::isfinite(c.particles.x[a]) && std::isfinite(c.particles.u[a]) && std::isfinite(c.particles.w[a]) &&
             std::isfinite(c.particles.rho[a]));
  EXPECT_EQ(bad, 0u);
  nlohmann::json j;
  std::ifstream(out / "summary.json") >> j;
  EXPECT_EQ(j["status"].get<std::string>().rfind("failed: blow-up", 0), 0u);
  // the outputs so far are kept: diagnostics at t = 0, 0.025 and 0.05 s, five particle files
  const std::string diag = read_text(out / "diagnostics.csv");
  EXPECT_EQ(std::count(diag.begin(), diag.end(), '\n'), 4) << diag;
  EXPECT_TRUE(fs::exists(out / "particles" / "particles_00002.vtu"));
}

// Particles that leave the domain are counted, listed and reported; beyond
// guard.max_lost_fraction (1 % of 716 fluid particles here) the run stops.
TEST(Guard, LostParticlesAreCountedListedAndBounded) {
  const fs::path few = surfsph::testing::scratch_dir("guard_lost_few") / "run";
  const Result r = run_surfsph("run " + kCase + kSets + " --out " + few.string(), "SURFSPH_FAULT=throw-out:300:3 ");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("left the domain"), std::string::npos) << r.output;
  nlohmann::json j;
  std::ifstream(few / "summary.json") >> j;
  EXPECT_EQ(j["particles_lost"].get<int>(), 3);
  std::ifstream lost(few / "lost.csv");
  std::string line;
  int rows = -1;
  while (std::getline(lost, line)) ++rows;
  EXPECT_EQ(rows, 3);

  const fs::path many = surfsph::testing::scratch_dir("guard_lost_many") / "run";
  const Result m = run_surfsph("run " + kCase + kSets + " --out " + many.string(), "SURFSPH_FAULT=throw-out:300:20 ");
  EXPECT_EQ(m.code, 1) << m.output;
  EXPECT_NE(m.output.find("guard.max_lost_fraction"), std::string::npos) << m.output;
}

// An output that cannot be written mid-run (a full disk: the 4th particle file goes to
// /dev/full) stops the run with the reason and a checkpoint; once there is room the run
// continues from it. An output folder that cannot be made is refused before anything runs.
TEST(Guard, WriteFailuresStopCleanly) {
  const fs::path out = surfsph::testing::scratch_dir("guard_full_disk") / "run";
  fs::create_directories(out / "particles");
  fs::create_symlink("/dev/full", out / "particles" / "particles_00003.vtu.tmp");
  const Result r = run_surfsph("run " + kCase + kSets + " --out " + out.string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("particles_00003.vtu: No space left on device"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::is_symlink(out / "particles" / "particles_00003.vtu"));
  const app::Checkpoint c = app::read_checkpoint(out / "checkpoint.h5");
  EXPECT_EQ(c.progress.output_index, 3);
  const Result again = run_surfsph("run " + kCase + kSets + " --restart " + out.string());
  EXPECT_EQ(again.code, 0) << again.output;
  EXPECT_TRUE(fs::exists(out / "particles" / "particles_00003.vtu"));

  const fs::path file = surfsph::testing::scratch_dir("guard_not_a_folder") / "plain_file";
  std::ofstream(file) << "x";
  const Result bad = run_surfsph("run " + kCase + kSets + " --out " + (file / "run").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("cannot be created"), std::string::npos) << bad.output;
}
