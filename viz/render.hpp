#pragma once
// Off-screen PNG images of a run: particles coloured by a field (the plunging-breaker
// picture), and grid fields as colour maps with contours. Both read the files a run wrote
// (.vtu, .vti), so anything ParaView can show, these can too. Needs an X display
// (display.hpp): run under `xvfb-run -a`.
//
// Colour maps: sequential fields use viridis; signed ones (velocity components, vorticity,
// shear stress, or any field whose data has both signs) a cool-warm diverging map centred
// on zero, with a symmetric range. The default range comes from the data (the 99.5th
// percentile of |value|, so a few spray particles do not wash out the picture), or is
// fixed by the user. The same input gives the same bytes: no multisampling, fixed sizes.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace surfsph::viz {

enum class ColourMap { viridis, cool_warm };
// The map's colour at t in [0, 1] (clamped).
std::array<unsigned char, 3> colour_at(ColourMap map, double t);
// Is a field with this name (and data range) shown with a diverging map?
bool is_signed_field(const std::string& name, double min, double max);

struct ImageOptions {
  std::string field;                                  // "" : speed (particles), vorticity (grid)
  std::optional<std::array<double, 2>> range;         // colour range; default from the data
  int width = 1600, height = 700;                     // pixels
  std::optional<std::array<double, 4>> view;          // x0, x1, z0, z1 (m); default: the data's extent
  std::vector<std::array<double, 2>> bed;             // polyline (x, z) to draw, m ("" : none)
  std::string title;                                  // "" : "<what>, <field> (<units>), t = ... s"
  int contours = 10;                                  // grid: contour lines (0: none)
};

// Where things ended up in the image (pixel rows from the top), for checks and overlays.
struct ImageLayout {
  int width = 0, height = 0;
  double x0 = 0, x1 = 0, z0 = 0, z1 = 0;  // world box shown
  int px0 = 0, px1 = 0, py0 = 0, py1 = 0; // its pixel box (columns px0..px1, rows py0..py1)
  int bar_x0 = 0, bar_x1 = 0, bar_y0 = 0, bar_y1 = 0;  // the colour bar's coloured strip
  ColourMap map = ColourMap::viridis;
  double range_min = 0, range_max = 1;
  std::string field, units;
  double time = 0;
  // pixel (column, row) of a world point
  std::array<int, 2> pixel(double x, double z) const;
};

// A particle snapshot (.vtu as written by write_particles_vtu). Field "speed" is |velocity|;
// any other point array is shown as stored (a vector array by its magnitude). Wall
// particles are drawn grey, the bed line dark grey.
ImageLayout render_particles(const std::filesystem::path& vtu, const std::filesystem::path& png, const ImageOptions& opt);

// A grid snapshot (.vti as written by write_grid_vti): the field on the cells whose four
// nodes are wet (dry and solid nodes stay transparent), contour lines, the bed line.
ImageLayout render_grid(const std::filesystem::path& vti, const std::filesystem::path& png, const ImageOptions& opt);

// The members of a .pvd collection: (time, file) in the order listed. Throws
// std::runtime_error naming the file if it cannot be parsed.
std::vector<std::pair<double, std::filesystem::path>> read_pvd(const std::filesystem::path& pvd);

}  // namespace surfsph::viz
