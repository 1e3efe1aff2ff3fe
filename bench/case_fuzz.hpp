#pragma once
// bench/case_fuzz: random mutations of case files and the verdict on each (issue 8). A case
// file, however broken, must either load (and then build its particles) or be rejected
// with a cases::CaseError that names the key or the line at fault; anything else (another
// exception type, a message naming neither, a non-finite particle) is a defect. Shared by
// `surfsph-bench fuzz` and tests/test_fuzz.cpp.
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>

namespace surfsph::bench {

// 1-3 random mutations of `toml_text`: numbers replaced by extremes (0, -1, +-1e308, 1e-300,
// nan, +-inf, huge integers, ...) or scaled, values replaced by other types, lines deleted,
// duplicated or swapped, keys misspelt, table headers changed, the text truncated, garbage
// inserted, arrays emptied or resized, unknown keys added. Deterministic in `rng`.
std::string mutate(const std::string& toml_text, std::mt19937_64& rng);

// The case files to mutate: every *.toml of `folder` (sorted) or the given files, by stem and text.
struct BaseCase {
  std::string name, text;
};
std::vector<BaseCase> read_base_cases(const std::vector<std::filesystem::path>& files);
std::vector<std::filesystem::path> case_files_in(const std::filesystem::path& folder);

// The generator of input `index` of a run with `seed`: every input is reproducible on its own.
std::mt19937_64 input_rng(std::uint64_t seed, std::uint64_t index);

// The case with every time and interval key made tiny (t_end, the output and sampling
// intervals) and no settling, so that an accepted mutation of it runs in moments.
std::string quick_variant(const std::string& toml_text, double t_end);

// Whether a rejection message points the user somewhere: it names a key (key '...'), a
// line (line N), or quotes the offending line the way toml11's syntax errors do (" N | ").
bool names_key_or_line(const std::string& message);

struct FuzzOutcome {
  enum Kind { accepted, rejected, defect } kind = accepted;
  std::string message;         // the rejection or the defect
  bool built = false;          // accepted and its particles built (small enough)
  std::size_t particles = 0;   // built: fluid + walls
};

// Writes `text` to `scratch_file`, loads it and, when accepted and at most `max_build`
// particles (an upper bound from the case's sizes), builds its scene and checks it.
FuzzOutcome check_case_text(const std::string& text, const std::filesystem::path& scratch_file, double max_build = 3e5);

// One input through the real program: `surfsph run FILE --out DIR --set time.t_end=T
// --set time.settle=0 -j1` under `timeout`. A defect is an exit code other than 0 or 2, a
// run past the timeout (a hang), an output folder left behind by a rejection, a run
// without summary.json, or a rejection whose message names no key or line. An input that
// loads but would cost more than `max_cost` particle-steps is a long run, not a hang: it
// goes through `surfsph check` instead, which must exit 0.
struct CliOutcome {
  int exit_code = -1;  // 124: timed out
  bool checked_only = false;
  bool defect = false;
  std::string why;     // the defect
  std::string output;  // stdout and stderr, last part
  double wall_s = 0;
};
CliOutcome check_case_cli(const std::string& binary, const std::string& text, const std::filesystem::path& scratch_dir,
                          double t_end, int timeout_s = 60, double max_cost = 5e6);

}  // namespace surfsph::bench
