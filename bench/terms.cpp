// `surfsph-bench terms`: the cost of the optional pair terms. The scheme factory compiles
// one pair loop per combination of terms, so a case that asks for fewer terms should run
// faster; this measures by how much on the dam break.
#include <algorithm>
#include <cstdio>
#include <functional>

#include "bench/bench.hpp"

namespace surfsph::bench {

namespace {

struct Variant {
  const char* label;
  std::function<void(sph::SolverConfig&)> apply;  // on top of the case as loaded
};

// (a) the case as it is (artificial viscosity, no density diffusion, no XSPH), then one
// term added at a time, then the laminar viscosity with both extras, then the flume's scheme
// (laminar + SPS + Fourtakas).
std::vector<Variant> variants() {
  using sph::DensityTreatment;
  using sph::ViscosityType;
  return {
      {"(a) case as is", [](sph::SolverConfig&) {}},
      {"(b) + fourtakas2019", [](sph::SolverConfig& s) { s.density = DensityTreatment::fourtakas2019; }},
      {"(c) + fourtakas2019 + XSPH 0.5",
       [](sph::SolverConfig& s) {
         s.density = DensityTreatment::fourtakas2019;
         s.xsph_eps = 0.5;
       }},
      {"(d) laminar + fourtakas2019 + XSPH 0.5",
       [](sph::SolverConfig& s) {
         s.viscosity = ViscosityType::laminar;
         s.density = DensityTreatment::fourtakas2019;
         s.xsph_eps = 0.5;
       }},
      {"(e) laminar+sps + fourtakas2019",
       [](sph::SolverConfig& s) {
         s.viscosity = ViscosityType::laminar_sps;
         s.density = DensityTreatment::fourtakas2019;
       }},
  };
}

struct Best {
  double rate = 0;  // force evaluations per second, the best of the repeats
  std::size_t particles = 0;
  std::int64_t steps = 0;
  std::string scheme;
};

}  // namespace

int terms(const TermsOptions& o) {
  print_header("terms");
  const cases::CaseConfig base = load_bench_case(o.case_file, o.dx, o.t_end);
  std::printf("# case %s, dx %.4g m, t_end %.4g s, %d threads; each variant run twice, interleaved "
              "(a b c d a b c d), best of the two\n",
              base.name.c_str(), base.solver.dx, base.t_end, o.threads);
  const std::vector<Variant> vs = variants();
  std::vector<Best> best(vs.size());
  // interleaved repeats: a slow patch on the shared machine hits one repeat of every
  // variant rather than both repeats of one
  constexpr int repeats = 2;
  for (int rep = 0; rep < repeats; ++rep) {
    for (std::size_t k = 0; k < vs.size(); ++k) {
      cases::CaseConfig c = base;
      vs[k].apply(c.solver);
      std::fprintf(stderr, "[bench] run %zu/%zu: %s\n", rep * vs.size() + k + 1, repeats * vs.size(), vs[k].label);
      const Run run = run_case(c, o.threads);
      Best& b = best[k];
      b.rate = std::max(b.rate, run.result.force_evaluations_per_s());
      b.particles = run.result.particles;
      b.steps = run.result.steps;
      b.scheme = run.scheme;
    }
  }
  std::printf("%-40s %9s %7s %10s %8s  %s\n", "variant", "particles", "steps", "fev_per_s", "vs_(a)",
              "scheme (solver's description)");
  for (std::size_t k = 0; k < vs.size(); ++k)
    std::printf("%-40s %9zu %7lld %10.3e %8.3f  %s\n", vs[k].label, best[k].particles,
                static_cast<long long>(best[k].steps), best[k].rate, best[0].rate > 0 ? best[k].rate / best[0].rate : 0.0,
                best[k].scheme.c_str());
  return 0;
}

}  // namespace surfsph::bench
