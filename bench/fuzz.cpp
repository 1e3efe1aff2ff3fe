// `surfsph-bench fuzz`: the case-file reader against random mutations of the shipped cases
// (issue 8). Every input must either load (and build its particles) or be rejected naming
// the key or line at fault; a few go through the real program, which must exit 0 or 2,
// leave no output folder behind when it rejects, and never hang. Input I of seed S is
// reproducible alone: `--seed S --show I` prints it (`--show-cli I` for the program's).
// Scratch files go to the temporary folder and are removed at the end.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "bench/bench.hpp"
#include "bench/case_fuzz.hpp"

namespace surfsph::bench {

namespace {

using Base = BaseCase;

std::vector<Base> load_bases(const std::vector<std::string>& files) {
  std::vector<std::filesystem::path> paths;
  if (files.empty()) paths = case_files_in(find_file("cases"));
  else
    for (const auto& f : files) paths.push_back(find_file(f));
  if (paths.empty()) throw cases::CaseError("fuzz: no case files to mutate");
  return read_base_cases(paths);
}

// The first `n` lines of a message, indented under its defect's line.
std::string first_lines(const std::string& s, int n) {
  std::string out;
  std::istringstream in(s);
  std::string line;
  for (int i = 0; i < n && std::getline(in, line); ++i) out += "      " + line + "\n";
  return out;
}

// The last `n` lines of a program's output (where its error message is).
std::string tail_lines(const std::string& s, int n) {
  std::size_t at = s.size();
  if (at > 0 && s[at - 1] == '\n') --at;
  for (int i = 0; i < n && at != std::string::npos && at > 0; ++i) at = s.rfind('\n', at - 1);
  return at == std::string::npos || at == 0 ? s : s.substr(at + 1);
}

// The CLI inputs draw from their own streams, so --count does not change them.
constexpr std::uint64_t kCliStream = 0xC11C11C11ULL;

}  // namespace

int fuzz(const FuzzOptions& o) {
  const std::vector<Base> bases = load_bases(o.cases);
  const auto scratch = std::filesystem::temp_directory_path() / ("surfsph_fuzz_" + std::to_string(::getpid()));
  std::filesystem::create_directories(scratch);
  struct Cleanup {
    std::filesystem::path dir;
    ~Cleanup() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  } cleanup{scratch};
  const std::filesystem::path input = scratch / "input.toml";

  if (o.show >= 0 || o.show_cli >= 0) {  // one input, its text and verdict
    const bool cli = o.show_cli >= 0;
    const long i = cli ? o.show_cli : o.show;
    const Base& b = bases[static_cast<std::size_t>(i) % bases.size()];
    std::mt19937_64 rng = input_rng(cli ? o.seed ^ kCliStream : o.seed, static_cast<std::uint64_t>(i));
    const std::string text = mutate(cli ? quick_variant(b.text, o.cli_t_end) : b.text, rng);
    std::printf("# input %ld of seed %llu (%s, a mutation of %s):\n%s\n# ---\n", i, static_cast<unsigned long long>(o.seed),
                cli ? "through the program" : "in-process", b.name.c_str(), text.c_str());
    std::fflush(stdout);  // the text first, even if what follows hangs
    if (cli) {
      const CliOutcome r = check_case_cli(SURFSPH_BINARY, text, scratch, o.cli_t_end);
      std::printf("# exit %d in %.2f s%s%s%s\n%s\n", r.exit_code, r.wall_s, r.checked_only ? " (a long run: `surfsph check` only)" : "",
                  r.defect ? ": DEFECT: " : "", r.why.c_str(), r.output.c_str());
    } else {
      const FuzzOutcome r = check_case_text(text, input);
      const char* kinds[] = {"accepted", "rejected", "DEFECT"};
      std::printf("# %s%s: %s\n", kinds[r.kind], r.built ? " (built)" : "", r.message.c_str());
    }
    return 0;
  }

  print_header("fuzz");
  std::printf("# %ld in-process mutations of %zu cases (seed %llu), then %d through %s\n", o.count, bases.size(),
              static_cast<unsigned long long>(o.seed), o.cli, SURFSPH_BINARY);
  struct Tally {
    long inputs = 0, accepted = 0, built = 0, rejected = 0, defects = 0;
    double slowest_ms = 0;
    long slowest = -1;
  };
  std::vector<Tally> tally(bases.size());
  struct Defect {
    long index;
    std::string message;
  };
  std::vector<Defect> defects;
  std::map<std::string, long> reasons;  // rejections by their reason's head, for the summary
  const auto t_start = std::chrono::steady_clock::now();
  for (long i = 0; i < o.count; ++i) {
    const std::size_t ci = static_cast<std::size_t>(i) % bases.size();
    std::mt19937_64 rng = input_rng(o.seed, static_cast<std::uint64_t>(i));
    const std::string text = mutate(bases[ci].text, rng);
    const auto t0 = std::chrono::steady_clock::now();
    const FuzzOutcome r = check_case_text(text, input);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    Tally& t = tally[ci];
    ++t.inputs;
    if (ms > t.slowest_ms) { t.slowest_ms = ms; t.slowest = i; }
    switch (r.kind) {
      case FuzzOutcome::accepted: ++t.accepted; t.built += r.built; break;
      case FuzzOutcome::rejected: ++t.rejected; break;
      case FuzzOutcome::defect: ++t.defects; defects.push_back({i, r.message}); break;
    }
    if (r.kind == FuzzOutcome::rejected) {
      // "FILE: line N: key 'k': reason" -> "key 'k': reason" up to a number or quote in the reason
      std::string head = r.message.substr(r.message.find(": ") + 2);
      if (head.rfind("line ", 0) == 0) head = head.substr(head.find(": ") + 2);
      if (const auto k = head.find("key '"); k != std::string::npos) head = head.substr(k);
      else head = head.substr(0, head.find('\n'));
      const std::size_t after_key = head.rfind("key '", 0) == 0 ? head.find("': ") + 3 : 0;
      ++reasons[head.substr(0, std::min(head.find_first_of("0123456789(\"", after_key), after_key + 40))];
    }
    if ((i + 1) % 1000 == 0)
      std::fprintf(stderr, "[fuzz] %ld/%ld inputs, %zu defects, %.0f s\n", i + 1, o.count, defects.size(),
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count());
  }
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();

  std::printf("%-20s %8s %9s %7s %9s %8s %11s %9s\n", "case", "inputs", "accepted", "built", "rejected", "defects", "slowest_ms",
              "(input)");
  Tally sum;
  for (std::size_t c = 0; c < bases.size(); ++c) {
    const Tally& t = tally[c];
    std::printf("%-20s %8ld %9ld %7ld %9ld %8ld %11.1f %9ld\n", bases[c].name.c_str(), t.inputs, t.accepted, t.built, t.rejected,
                t.defects, t.slowest_ms, t.slowest);
    sum.inputs += t.inputs; sum.accepted += t.accepted; sum.built += t.built; sum.rejected += t.rejected; sum.defects += t.defects;
    if (t.slowest_ms > sum.slowest_ms) { sum.slowest_ms = t.slowest_ms; sum.slowest = t.slowest; }
  }
  std::printf("%-20s %8ld %9ld %7ld %9ld %8ld %11.1f %9ld\n", "all", sum.inputs, sum.accepted, sum.built, sum.rejected, sum.defects,
              sum.slowest_ms, sum.slowest);
  std::printf("# %.1f s in all, %.2f ms per input; built: accepted and small enough to set up (<= 3e5 particles)\n", total_s,
              o.count ? 1e3 * total_s / double(o.count) : 0.0);
  std::vector<std::pair<long, std::string>> top;
  for (const auto& [k, n] : reasons) top.push_back({n, k});
  std::sort(top.rbegin(), top.rend());
  std::printf("# most frequent rejections:");
  for (std::size_t i = 0; i < std::min<std::size_t>(8, top.size()); ++i) std::printf("%s %ld x \"%s\"", i ? ";" : "", top[i].first, top[i].second.c_str());
  std::printf("\n");
  for (const Defect& d : defects)
    std::printf("  defect: input %ld (%s; reproduce: --seed %llu --show %ld)\n%s", d.index,
                bases[static_cast<std::size_t>(d.index) % bases.size()].name.c_str(), static_cast<unsigned long long>(o.seed), d.index,
                first_lines(d.message, 4).c_str());

  // through the program: exit codes, folders, hangs
  long cli_defects = 0;
  if (o.cli > 0) {
    struct CliTally {
      long runs = 0, ok = 0, rejected = 0, checked = 0, defects = 0;
      double slowest_s = 0;
      long slowest = -1;
    };
    std::vector<CliTally> ct(bases.size());
    std::vector<std::string> quick;
    for (const Base& b : bases) quick.push_back(quick_variant(b.text, o.cli_t_end));
    std::string listing;
    for (long i = 0; i < o.cli; ++i) {
      const std::size_t ci = static_cast<std::size_t>(i) % bases.size();
      std::mt19937_64 rng = input_rng(o.seed ^ kCliStream, static_cast<std::uint64_t>(i));
      const CliOutcome r = check_case_cli(SURFSPH_BINARY, mutate(quick[ci], rng), scratch, o.cli_t_end);
      CliTally& t = ct[ci];
      ++t.runs;
      if (r.wall_s > t.slowest_s) { t.slowest_s = r.wall_s; t.slowest = i; }
      if (r.defect) {
        ++t.defects;
        ++cli_defects;
        listing += "  defect: program input " + std::to_string(i) + " (" + bases[ci].name + "; reproduce: --seed " +
                   std::to_string(o.seed) + " --show-cli " + std::to_string(i) + "): " + r.why + "\n" + first_lines(tail_lines(r.output, 4), 4);
      } else if (r.checked_only) {
        ++t.checked;
      } else if (r.exit_code == 0) {
        ++t.ok;
      } else {
        ++t.rejected;
      }
    }
    std::printf("# through the program: surfsph run MUTATED --out DIR --set time.t_end=%g --set time.settle=0 -j1 (timeout 60 s),\n"
                "# mutations of the cases with every interval made t_end/2\n",
                o.cli_t_end);
    std::printf("%-20s %8s %8s %9s %11s %8s %10s %9s\n", "case", "inputs", "exit_0", "exit_2", "check_only", "defects", "slowest_s",
                "(input)");
    for (std::size_t c = 0; c < bases.size(); ++c)
      std::printf("%-20s %8ld %8ld %9ld %11ld %8ld %10.2f %9ld\n", bases[c].name.c_str(), ct[c].runs, ct[c].ok, ct[c].rejected, ct[c].checked,
                  ct[c].defects, ct[c].slowest_s, ct[c].slowest);
    std::printf("# check_only: accepted, but over 5e6 particle-steps (a long run, not a hang): `surfsph check` only, exit 0 expected\n");
    std::printf("%s", listing.c_str());
  }
  std::printf("# target (issue 8): every input runs or is rejected naming its key or line; no crash, hang or half-written "
              "folder: %s\n",
              sum.defects == 0 && cli_defects == 0 ? "PASS" : "FAIL");
  return 0;
}

}  // namespace surfsph::bench
