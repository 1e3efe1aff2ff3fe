// Issue 8: the case-file reader against random mutations of the shipped cases. Every input
// must load (and build its particles) or be rejected with a message naming the key or line;
// through the program: exit 0 or 2, no output folder left by a rejection, no hang. The
// large run is `surfsph-bench fuzz` (10 000 inputs); here a fixed-seed sample, and the
// inputs that once were defects.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "bench/case_fuzz.hpp"
#include "cases/case_config.hpp"
#include "testing.hpp"

using namespace surfsph;

namespace {

using Base = bench::BaseCase;

std::vector<Base> shipped_cases() { return bench::read_base_cases(bench::case_files_in(surfsph::testing::source_path("cases"))); }

constexpr std::uint64_t kSeed = 8;  // the number; any fixed seed will do

}  // namespace

TEST(Fuzz, ShippedCasesAreAccepted) {
  const auto dir = surfsph::testing::scratch_dir("fuzz_shipped");
  const std::vector<Base> bases = shipped_cases();
  ASSERT_GE(bases.size(), 3u);
  for (const Base& b : bases) {
    const bench::FuzzOutcome r = bench::check_case_text(b.text, dir / (b.name + ".toml"));
    EXPECT_EQ(r.kind, bench::FuzzOutcome::accepted) << b.name << ": " << r.message;
    EXPECT_TRUE(r.built) << b.name;
  }
}

TEST(Fuzz, MutatorIsDeterministic) {
  const std::string text = shipped_cases().front().text;
  std::set<std::string> distinct;
  for (std::uint64_t i = 0; i < 20; ++i) {
    std::mt19937_64 a = bench::input_rng(kSeed, i), b = bench::input_rng(kSeed, i);
    const std::string m = bench::mutate(text, a);
    EXPECT_EQ(m, bench::mutate(text, b)) << "input " << i;
    EXPECT_NE(m, text) << "input " << i;
    distinct.insert(m);
  }
  EXPECT_GE(distinct.size(), 18u);
}

TEST(Fuzz, EveryMutationLoadsOrIsRejectedNamingItsKeyOrLine) {
  const auto file = surfsph::testing::scratch_dir("fuzz_inputs") / "input.toml";
  const std::vector<Base> bases = shipped_cases();
  const long n = 400;
  long accepted = 0, built = 0, rejected = 0;
  std::string defects;
  for (long i = 0; i < n; ++i) {
    const Base& b = bases[static_cast<std::size_t>(i) % bases.size()];
    std::mt19937_64 rng = bench::input_rng(kSeed, static_cast<std::uint64_t>(i));
    const bench::FuzzOutcome r = bench::check_case_text(bench::mutate(b.text, rng), file);
    if (r.kind == bench::FuzzOutcome::defect) {
      defects += "input " + std::to_string(i) + " (" + b.name + "; surfsph-bench fuzz --seed " + std::to_string(kSeed) + " --show " +
                 std::to_string(i) + "): " + r.message + "\n";
      continue;
    }
    if (r.kind == bench::FuzzOutcome::accepted) {
      ++accepted;
      built += r.built;
      continue;
    }
    ++rejected;
    // the file first, then where in it: a key, a line, or toml11's quote of the line
    EXPECT_EQ(r.message.rfind(file.string() + ": ", 0), 0u) << r.message;
    EXPECT_TRUE(bench::names_key_or_line(r.message)) << r.message;
  }
  EXPECT_TRUE(defects.empty()) << defects;
  // the mutator reaches both sides: many rejections, and accepted cases that were built
  EXPECT_GT(rejected, n / 3);
  EXPECT_GT(accepted, n / 20);
  EXPECT_GT(built, n / 20);
}

TEST(Fuzz, ProgramExitsZeroOrTwoAndLeavesNoFolderBehind) {
  const auto dir = surfsph::testing::scratch_dir("fuzz_cli");
  const std::vector<Base> bases = shipped_cases();
  const double t_end = 0.0005;  // a few steps
  int ran = 0, rejected = 0;
  for (std::uint64_t i = 0; i < 10; ++i) {
    const Base& b = bases[i % bases.size()];
    std::mt19937_64 rng = bench::input_rng(kSeed ^ 0xC11, i);
    const bench::CliOutcome r = bench::check_case_cli(SURFSPH_BINARY, bench::mutate(bench::quick_variant(b.text, t_end), rng), dir,
                                                      t_end, 60);
    EXPECT_FALSE(r.defect) << "input " << i << " (" << b.name << "): " << r.why << "\n" << r.output;
    (r.exit_code == 0 ? ran : rejected) += 1;
  }
  EXPECT_GT(rejected, 0);
  // the unmutated quick variant runs: the checks above saw real runs' folders too
  const bench::CliOutcome r = bench::check_case_cli(SURFSPH_BINARY, bench::quick_variant(bases.front().text, t_end), dir, t_end, 60);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(r.defect) << r.why;
}

// Inputs the fuzzer found to be defects (or that make the same holes bigger), fixed in
// cases/case_config.cpp: each was accepted with NaN particles, no particle or a zero step,
// threw something other than CaseError, or ran (nearly) forever.
struct Regression {
  std::string name;
  std::string file;  // a shipped case...
  std::string from;  // ...with this text...
  std::string to;    // ...replaced by this
  std::string key;   // the key the rejection must name
  friend void PrintTo(const Regression& r, std::ostream* os) { *os << r.name; }
};

std::string read_case(const std::string& file) {
  std::ifstream in(surfsph::testing::source_path("cases/" + file));
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string replaced(const Regression& g) {
  std::string text = read_case(g.file);
  const auto at = text.find(g.from);
  EXPECT_NE(at, std::string::npos) << g.from;
  return at == std::string::npos ? text : text.replace(at, g.from.size(), g.to);
}

// Lists that long must be broken over lines (at most 4096 characters a line): one item a
// line. A flat bed of n points from x = 0 to 1, and n gauges.
std::string flat_bed(std::size_t n) {
  std::string s = "bed = [\n";
  char item[64];
  for (std::size_t i = 0; i < n; ++i) {
    std::snprintf(item, sizeof item, "[%.9g, 0.0]%s\n", double(i) / double(n - 1), i + 1 < n ? "," : "");
    s += item;
  }
  return s + "]";
}
std::string gauge_list(std::size_t n) {
  std::string s = "points = [\n";
  char item[64];
  for (std::size_t i = 0; i < n; ++i) {
    std::snprintf(item, sizeof item, "{name = \"P%zu\", x = 0.5}%s\n", i, i + 1 < n ? "," : "");
    s += item;
  }
  return s + "]";
}

class FuzzRegression : public ::testing::TestWithParam<Regression> {};

TEST_P(FuzzRegression, RejectedNamingTheKey) {
  const Regression& g = GetParam();
  const bench::FuzzOutcome r = bench::check_case_text(replaced(g), surfsph::testing::scratch_dir("fuzz_reg_" + g.name) / "case.toml");
  ASSERT_EQ(r.kind, bench::FuzzOutcome::rejected) << r.message;
  EXPECT_NE(r.message.find("key '" + g.key + "'"), std::string::npos) << r.message;
}

INSTANTIATE_TEST_SUITE_P(
    Defects, FuzzRegression,
    ::testing::Values(
        // accepted, but no particle / NaN particles / a zero time step
        Regression{"block_thinner_than_dx", "still_tank.toml", "x = [0.0, 1.0]", "x = [0.0, 1e-9]", "geometry.fluid[0].x"},
        Regression{"rho0_huge", "still_tank.toml", "rho0 = 1000.0", "rho0 = 1e308", "fluid.rho0"},
        Regression{"c0_depth_huge", "dambreak_lobovsky.toml", "c0_depth = 0.3", "c0_depth = 1e308", "fluid.c0_depth"},
        Regression{"bed_nan", "still_tank.toml", "tank_height = 0.5", "tank_height = 0.5\nbed = [[0.0, 0.0], [1.0, nan]]", "geometry.bed"},
        // std::invalid_argument from sph::wavenumber, not a CaseError
        Regression{"wavemaker_without_gravity", "sf05.toml", "c0_coefficient = 10.0", "c0 = 20.0\ngravity = 0", "wavemaker.period"},
        // NaN transfer function and paddle reach; a paddle moving metres
        Regression{"wavemaker_depth_huge", "sf05.toml", "period = 2.42", "period = 2.42\ndepth = 1e308", "wavemaker.depth"},
        Regression{"madsen_for_long_waves", "sf05.toml", "period = 2.42\nheight = 0.105\nsecond_order = \"auto\"",
                   "period = 20.0\nheight = 0.105\nsecond_order = true", "wavemaker.second_order"},
        // the default output folder runs/<name> would be the current folder
        Regression{"name_dot_dot", "still_tank.toml", "name = \"still_tank\"", "name = \"..\"", "case.name"},
        Regression{"name_control_character", "still_tank.toml", "name = \"still_tank\"", "name = \"still\\ttank\"", "case.name"},
        // runs that would never end, or write a file or row at every step
        Regression{"t_end_huge", "still_tank.toml", "t_end = 5.0", "t_end = 1e308", "time.t_end"},
        Regression{"fixed_dt_tiny", "still_tank.toml", "cfl = 0.2", "cfl = 0.2\nfixed_dt = 1e-9", "time.fixed_dt"},
        Regression{"output_interval_tiny", "still_tank.toml", "output_interval = 0.5", "output_interval = 1e-300", "time.output_interval"},
        Regression{"vti_interval_tiny", "still_tank.toml", "vti_interval = 0.5", "vti_interval = 1e-300", "grid.vti_interval"},
        Regression{"gauge_interval_tiny", "still_tank.toml", "interval = 0.01", "interval = 1e-300", "gauges.interval"},
        Regression{"front_interval_tiny", "dambreak_lobovsky.toml", "front_interval = 0.001", "front_interval = 1e-300",
                   "output.front_interval"},
        // set-up cost beyond the particle guard: overlapping blocks, long lists
        Regression{"overlapping_blocks", "still_tank.toml", "[fluid]",
                   "[[geometry.fluid]]\nx = [0.0, 1.0]\nz = [0.0, 0.34]\n[[geometry.fluid]]\nx = [0.0, 1.0]\nz = [0.0, 0.34]\n"
                   "[guard]\nmax_particles = 10000\n[fluid]",
                   "geometry.fluid"},
        Regression{"bed_of_10001_points", "still_tank.toml", "tank_height = 0.5",
                   "tank_height = 0.5\n" + flat_bed(10001),
                   "geometry.bed"},
        Regression{"1001_gauges", "still_tank.toml",
                   "points = [{name = \"G_wall\", x = 0.05}, {name = \"G_quarter\", x = 0.25}, {name = \"G_mid\", x = 0.5},\n"
                   "          {name = \"G_three_quarters\", x = 0.75}]",
                   gauge_list(1001),
                   "gauges.points"}),
    [](const auto& info) { return info.param.name; });

// What toml11 cannot take (a stack overflow, hours of parsing) is refused before it sees
// it, naming the line; and every syntax error names its line up front.
TEST(Fuzz, PathologicalShapesAreRejectedNamingTheLine) {
  const std::string base = read_case("still_tank.toml");
  auto repeat = [](const std::string& s, std::size_t n) {
    std::string out;
    for (std::size_t i = 0; i < n; ++i) out += s;
    return out;
  };
  const std::vector<std::pair<std::string, std::string>> shapes{
      {"nested 1e5 deep (a stack overflow)", "x = " + repeat("[", 100000) + repeat("]", 100000)},
      {"inline tables 5e4 deep", "x = " + repeat("{a = ", 50000) + "1" + repeat("}", 50000)},
      {"a dotted key of 1e5 parts (hangs)", "a" + repeat(".a", 100000) + " = 1"},
      {"a table header of 1e5 parts", "[a" + repeat(".a", 100000) + "]"},
      {"a quoted dotted key", "x = {" + repeat("\"a\".", 5000) + "b = 1}"},
      {"a 300 kB line (quadratic in toml11)", "x = [" + repeat("0.01, ", 50000) + "0.0]"},
      {"a syntax error", "[time"},
  };
  const auto file = surfsph::testing::scratch_dir("fuzz_shapes") / "case.toml";
  for (const auto& [what, text] : shapes) {
    const auto t0 = std::chrono::steady_clock::now();
    const bench::FuzzOutcome r = bench::check_case_text(base + "\n" + text + "\n", file);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.kind, bench::FuzzOutcome::rejected) << what << ": " << r.message.substr(0, 300);
    EXPECT_EQ(r.message.rfind(file.string() + ": line 64: ", 0), 0u) << what << ": " << r.message.substr(0, 300);
    EXPECT_LT(s, 5.0) << what;
  }
  // a file past 1 MiB (a case is a few kB): the line where it passes the limit
  const bench::FuzzOutcome r = bench::check_case_text(base + repeat("# padding\n", 200000), file);
  EXPECT_EQ(r.kind, bench::FuzzOutcome::rejected) << r.message;
  EXPECT_NE(r.message.find(": line 10"), std::string::npos) << r.message;  // 62 + (1 MiB - 2 kB) / 10 bytes a line
  EXPECT_NE(r.message.find("passes 1 MiB"), std::string::npos) << r.message;
}

// A --set into a table the file broke (a [[time]] header) is a case error naming that key
// and its line, not a bare message about the option.
TEST(Fuzz, SetIntoABrokenTableNamesTheKeyAndLine) {
  Regression g{"", "still_tank.toml", "[time]", "[[time]]", ""};
  const auto file = surfsph::testing::write_case("fuzz_set_broken", replaced(g));
  try {
    cases::load_case(file, {"time.t_end=0.001"});
    FAIL() << "accepted";
  } catch (const cases::CaseError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("key 'time'"), std::string::npos) << m;
    EXPECT_NE(m.find(": line "), std::string::npos) << m;
    EXPECT_NE(m.find("--set 'time.t_end=0.001'"), std::string::npos) << m;
  }
}
