// `surfsph waves`: the PNG of the statistics along the flume (needs a display; main() in
// render_main.cpp re-runs this program under xvfb-run where there is none).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "app/waves_command.hpp"
#include "grid/series_file.hpp"
#include "testing.hpp"
#include "viz/display.hpp"
#include "viz/plot_xy.hpp"
#include "viz/png_io.hpp"

namespace {

using namespace surfsph;

const std::string kCase = R"(
[case]
name = "synthetic flume"
[geometry]
tank_length = 6.0
tank_height = 0.6
[[geometry.fluid]]
x = [0.0, 6.0]
z = [0.0, 0.34]
[sph]
dx = 0.02
[time]
t_end = 20.0
)";

// Four gauges along x with heights 60, 80, 100, 70 mm (period 2 s, 100 Hz for 20 s); the
// third, in 0.1 m of water, has a 0.03 s front (steeper than 60 deg: breaking).
void write_run(const std::filesystem::path& dir) {
  std::ofstream(dir / "case.toml") << kCase;
  grid::SeriesFile f(dir / "gauges.h5");
  const int t_id = f.add_series("t", {}, grid::Storage::float64, "s");
  const std::vector<double> xs{1, 2, 3, 4}, hs{0.06, 0.08, 0.10, 0.07};
  std::vector<int> ids;
  for (std::size_t g = 0; g < xs.size(); ++g) {
    const std::string p = "gauges/G" + std::to_string(g + 1);
    ids.push_back(f.add_series(p + "/eta_kernel", {}, grid::Storage::float64, "m"));
    ids.push_back(f.add_series(p + "/eta_top", {}, grid::Storage::float64, "m"));
    f.set_attribute(p, "x_m", xs[g]);
    f.set_attribute(p, "z_bed_m", g == 2 ? 0.24 : 0.0);
  }
  f.start_appending();
  for (int i = 0; i < 2000; ++i) {
    const double t = 0.01 * i;
    f.append(t_id, &t);
    for (std::size_t g = 0; g < xs.size(); ++g) {
      const double phase = std::fmod(t, 2.0) / 2.0;
      double eta = 0.5 * hs[g] * std::sin(2 * std::numbers::pi * phase) + 0.002 * g;
      if (g == 2) eta = phase < 0.015 ? -0.05 + 0.1 * phase / 0.015 : 0.05 - 0.1 * (phase - 0.015) / 0.985;
      const double eta_z = 0.34 + eta;
      f.append(ids[2 * g], &eta_z);
      f.append(ids[2 * g + 1], &eta_z);
    }
  }
  f.close();
}

bool near(const unsigned char* p, const std::array<unsigned char, 3>& c, int tol) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(int(p[k]) - int(c[k])) > tol) return false;
  return true;
}

long count(const viz::Image& im, const std::array<unsigned char, 3>& c, int* min_col = nullptr, int* max_col = nullptr) {
  long n = 0;
  for (int r = 0; r < im.height; ++r)
    for (int col = 0; col < im.width; ++col)
      if (near(im.pixel(col, r), c, 40)) {
        ++n;
        if (min_col) *min_col = std::min(*min_col, col);
        if (max_col) *max_col = std::max(*max_col, col);
      }
  return n;
}

TEST(WavesPng, PlotOfTheEnvelopesAlongTheFlume) {
  ASSERT_TRUE(viz::has_display());
  const auto dir = surfsph::testing::scratch_dir("waves_png");
  write_run(dir);
  app::WavesRequest req;
  req.run = dir;
  req.period = 2.0;
  const app::WavesReport rep = app::waves_command(req);
  std::printf("%s", rep.summary.c_str());
  EXPECT_TRUE(rep.notes.empty());
  const auto png = dir / "waves" / "waves.png";
  ASSERT_EQ(rep.files.size(), 3u);
  EXPECT_EQ(rep.files[2], png);
  ASSERT_TRUE(rep.breaking.has_value());
  EXPECT_EQ(rep.gauges[*rep.breaking].gauge, "G3");
  const viz::Image im = viz::read_png(png);
  EXPECT_EQ(im.width, 1000);
  EXPECT_EQ(im.height, 600);
  int h_min = 1 << 30, h_max = -1;
  const long h = count(im, viz::palette(0), &h_min, &h_max);  // the H curve
  const long setup = count(im, viz::palette(1)), crest = count(im, viz::palette(2)), trough = count(im, viz::palette(3));
  std::printf("pixels: H %ld (columns %d..%d), set-up %ld, crest %ld, trough %ld\n", h, h_min, h_max, setup, crest, trough);
  EXPECT_GT(h, 500);
  EXPECT_GT(h_max - h_min, im.width / 2);  // x = 1 .. 4 spans the plot
  EXPECT_GT(setup, 500);
  EXPECT_GT(crest, 500);
  EXPECT_GT(trough, 500);
  EXPECT_FALSE(std::filesystem::exists(dir / "waves" / "waves.png.tmp"));
}

}  // namespace
