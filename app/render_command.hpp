#pragma once
// `surfsph render RUN`: PNG images of a run's particle or grid snapshots (viz/render.hpp),
// one, a time range, or every member of a .pvd (numbered, for a sequence).
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace surfsph::app {

struct RenderRequest {
  std::filesystem::path run;
  std::string what = "particles";        // particles | grid
  std::string field;                     // "" : speed (particles), vorticity (grid)
  std::optional<double> t, from, to;     // one time (nearest snapshot), or a range
  bool all = false;                      // every snapshot
  std::optional<std::array<double, 2>> range;
  std::optional<std::array<double, 4>> view;
  std::array<int, 2> size{1600, 700};
  int contours = 10;
  std::filesystem::path pvd;             // "" : RUN/particles.pvd or RUN/grid.pvd
  std::filesystem::path out;             // "" : RUN/images
};

// Renders and returns the PNGs written. Bad requests (no such run, field or time) throw
// cases::CaseError; a missing display throws viz::NoDisplay.
std::vector<std::filesystem::path> render_run(const RenderRequest& r);

}  // namespace surfsph::app
