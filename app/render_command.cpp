#include "app/render_command.hpp"

#include <cmath>
#include <cstdio>

#include "cases/case_config.hpp"
#include "viz/render.hpp"

namespace surfsph::app {

namespace {
// The bed and side walls of the run's case (RUN/case.toml), as one polyline.
std::vector<std::array<double, 2>> tank_outline(const std::filesystem::path& run) {
  const auto file = run / "case.toml";
  if (!std::filesystem::exists(file)) return {};
  try {
    const cases::CaseConfig c = cases::load_case(file);
    const cases::Geometry& g = c.geometry;
    std::vector<std::array<double, 2>> line{{0.0, g.tank_height}};
    for (const auto& p : g.bed) line.push_back(p);
    line.push_back({g.tank_length, g.tank_height});
    return line;
  } catch (const cases::CaseError& e) {
    std::fprintf(stderr, "[surfsph] warning: %s: the bed is not drawn\n", e.what());
    return {};
  }
}
}  // namespace

std::vector<std::filesystem::path> render_run(const RenderRequest& r) {
  if (r.what != "particles" && r.what != "grid") throw cases::CaseError("--what: must be particles or grid (got " + r.what + ")");
  if (!std::filesystem::is_directory(r.run)) throw cases::CaseError(r.run.string() + ": no such run folder");
  const std::filesystem::path pvd = r.pvd.empty() ? r.run / (r.what + ".pvd") : r.pvd;
  if (!std::filesystem::exists(pvd))
    throw cases::CaseError(pvd.string() + ": no such file (does the case write " + r.what + " snapshots?)");
  const auto members = viz::read_pvd(pvd);
  if (members.empty()) throw cases::CaseError(pvd.string() + ": holds no snapshots yet");
  std::vector<std::size_t> pick;
  if (r.all) {
    for (std::size_t i = 0; i < members.size(); ++i) pick.push_back(i);
  } else if (r.from || r.to) {
    const double lo = r.from.value_or(-INFINITY), hi = r.to.value_or(INFINITY);
    for (std::size_t i = 0; i < members.size(); ++i)
      if (members[i].first >= lo - 1e-9 && members[i].first <= hi + 1e-9) pick.push_back(i);
    if (pick.empty()) throw cases::CaseError("--from/--to: no snapshot in that time range");
  } else if (r.t) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < members.size(); ++i)
      if (std::abs(members[i].first - *r.t) < std::abs(members[best].first - *r.t)) best = i;
    pick.push_back(best);
  } else {
    pick.push_back(members.size() - 1);  // the latest
  }
  viz::ImageOptions opt;
  opt.field = r.field;
  opt.range = r.range;
  opt.view = r.view;
  opt.width = r.size[0];
  opt.height = r.size[1];
  opt.contours = r.contours;
  opt.bed = tank_outline(r.run);
  const std::filesystem::path out = r.out.empty() ? r.run / "images" : r.out;
  std::filesystem::create_directories(out);
  const std::string field = !r.field.empty() ? r.field : r.what == "grid" ? "vorticity" : "speed";
  std::vector<std::filesystem::path> written;
  for (std::size_t n = 0; n < pick.size(); ++n) {
    char name[128];
    std::snprintf(name, sizeof name, "%s_%s_%04zu.png", r.what.c_str(), field.c_str(), pick.size() > 1 ? n : pick[n]);
    const auto png = out / name;
    const auto& m = members[pick[n]];
    try {
      if (r.what == "grid") viz::render_grid(m.second, png, opt);
      else viz::render_particles(m.second, png, opt);
    } catch (const std::invalid_argument& e) {
      throw cases::CaseError(e.what());
    }
    written.push_back(png);
    std::printf("%s\n", png.c_str());
    std::fflush(stdout);
  }
  return written;
}

}  // namespace surfsph::app
