// plot_xy: PNGs read back and checked pixel by pixel: size, colours where the data puts
// them, gaps at NaN, dashed reference slopes, determinism, and the errors.
#include "viz/plot_xy.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>

#include "testing.hpp"
#include "viz/display.hpp"
#include "viz/png_io.hpp"

namespace surfsph::viz {
namespace {

using Rgb = std::array<unsigned char, 3>;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool near(const unsigned char* p, const Rgb& c, int tol) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(int(p[k]) - int(c[k])) > tol) return false;
  return true;
}

bool is_white(const unsigned char* p) { return p[0] > 250 && p[1] > 250 && p[2] > 250; }

// Pixels for which `pred` holds, in the columns [c0, c1) (all by default).
struct Hits {
  long count = 0;
  double mean_row = 0, mean_col = 0;
  int min_row = 1 << 30, max_row = -1, min_col = 1 << 30, max_col = -1;
};

Hits find(const Image& im, const std::function<bool(const unsigned char*)>& pred, int c0 = 0, int c1 = -1) {
  if (c1 < 0) c1 = im.width;
  Hits h;
  for (int r = 0; r < im.height; ++r)
    for (int c = std::max(c0, 0); c < std::min(c1, im.width); ++c)
      if (pred(im.pixel(c, r))) {
        ++h.count;
        h.mean_row += r;
        h.mean_col += c;
        h.min_row = std::min(h.min_row, r), h.max_row = std::max(h.max_row, r);
        h.min_col = std::min(h.min_col, c), h.max_col = std::max(h.max_col, c);
      }
  if (h.count) h.mean_row /= h.count, h.mean_col /= h.count;
  return h;
}

auto colour(const Rgb& c, int tol = 40) {
  return [c, tol](const unsigned char* p) { return near(p, c, tol); };
}

Curve line(std::vector<double> x, std::vector<double> y, Rgb rgb, double width = 2.0, std::string label = "") {
  Curve c;
  c.label = std::move(label);
  c.x = std::move(x);
  c.y = std::move(y);
  c.rgb = rgb;
  c.width = width;
  return c;
}

Curve sampled(double x0, double x1, int n, const std::function<double(double)>& f, Rgb rgb, double width = 2.0) {
  std::vector<double> x, y;
  for (int i = 0; i < n; ++i) {
    x.push_back(x0 + (x1 - x0) * i / (n - 1));
    y.push_back(f(x.back()));
  }
  return line(std::move(x), std::move(y), rgb, width);
}

Image plot(const std::filesystem::path& png, const PlotSpec& spec) {
  plot_xy(png, spec);
  return read_png(png);
}

std::string bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

PlotSpec one_line(double width = 4.0) {
  PlotSpec spec;
  spec.title = "sine";
  spec.x_label = "t (s)";
  spec.y_label = "eta (m)";
  spec.curves.push_back(sampled(0, 10, 400, [](double t) { return std::sin(t); }, palette(0), width));
  return spec;
}

TEST(Plot, ImageHasTheSizeAsked) {
  const auto dir = testing::scratch_dir("plot_size");
  PlotSpec spec = one_line();
  const Image im = plot(dir / "default.png", spec);
  EXPECT_EQ(im.width, 1000);
  EXPECT_EQ(im.height, 600);
  spec.width = 640;
  spec.height = 480;
  const Image small = plot(dir / "small.png", spec);
  EXPECT_EQ(small.width, 640);
  EXPECT_EQ(small.height, 480);
  EXPECT_FALSE(std::filesystem::exists(dir / "small.png.tmp"));
}

TEST(Plot, LineIsDrawnOnWhite) {
  const auto dir = testing::scratch_dir("plot_blank");
  const Image im = plot(dir / "p.png", one_line());
  const long total = long(im.width) * im.height;
  const Hits ink = find(im, [](const unsigned char* p) { return !is_white(p); });
  const Hits curve = find(im, colour(palette(0)));
  const double ink_fraction = double(ink.count) / total;
  std::printf("non-white %.2f %%, curve-coloured %ld px\n", 100 * ink_fraction, curve.count);
  EXPECT_GT(ink_fraction, 0.005);
  EXPECT_LT(ink_fraction, 0.5);
  EXPECT_GT(total - ink.count, total / 2);  // the background is white
  EXPECT_GT(curve.count, 2000);             // a 4 px line across most of 1000 px, up and down
  // the sine spans most of the width
  EXPECT_GT(curve.max_col - curve.min_col, im.width / 2);
}

TEST(Plot, ColoursSitWhereTheDataIs) {
  const auto dir = testing::scratch_dir("plot_colours");
  PlotSpec spec;
  spec.curves.push_back(sampled(0, 1, 50, [](double x) { return x; }, palette(0), 3));        // y in [0, 1]
  spec.curves.push_back(sampled(0, 1, 50, [](double x) { return 2 + x; }, palette(1), 3));    // y in [2, 3]
  spec.y_range = std::array<double, 2>{0, 3};
  const Image im = plot(dir / "p.png", spec);
  const Hits a = find(im, colour(palette(0))), b = find(im, colour(palette(1)));
  std::printf("A rows %d..%d (mean %.0f), B rows %d..%d (mean %.0f)\n", a.min_row, a.max_row, a.mean_row, b.min_row, b.max_row,
              b.mean_row);
  ASSERT_GT(a.count, 300);
  ASSERT_GT(b.count, 300);
  EXPECT_GT(a.mean_row, b.mean_row + 0.4 * im.height);  // rows go down: A (small y) lower in the image
  EXPECT_LT(b.max_row, a.min_row);                      // the bands do not overlap
  // both rise from left to right: their lowest rows (largest row numbers) are at the left
  const Hits a_left = find(im, colour(palette(0)), 0, int(a.mean_col)), a_right = find(im, colour(palette(0)), int(a.mean_col));
  EXPECT_GT(a_left.mean_row, a_right.mean_row);
}

TEST(Plot, LogLogSpectrumWithReferenceSlopes) {
  const auto dir = testing::scratch_dir("plot_spectrum");
  PlotSpec spec;
  spec.title = "spectrum";
  spec.x_label = "f (Hz)";
  spec.y_label = "S (m^2/Hz)";
  spec.log_x = spec.log_y = true;
  Curve s;
  s.label = "gauge 3";
  s.rgb = palette(0);
  for (int i = 0; i < 200; ++i) {
    const double f = 0.05 * std::pow(400.0, i / 199.0);  // 0.05 .. 20 Hz
    s.x.push_back(f);
    s.y.push_back(1e-2 * std::pow(f, -5.0 / 3.0) * (1 + 0.2 * std::sin(7 * f)));
  }
  spec.curves.push_back(s);
  const Image bare = plot(dir / "bare.png", spec);
  spec.curves.push_back(slope_line(-5.0 / 3.0, 1.0, 3e-2, 0.1, 10, "-5/3"));
  spec.curves.push_back(slope_line(-3.0, 1.0, 3e-3, 0.5, 10, "-3"));
  const Image refs = plot(dir / "refs.png", spec);
  ASSERT_TRUE(std::filesystem::exists(dir / "refs.png"));
  // the dashed grey lines: grey pixels beyond those of the text (antialiased text is grey too)
  const auto grey = [](const unsigned char* p) {
    return std::abs(int(p[0]) - 110) < 20 && p[0] == p[1] && p[1] == p[2];
  };
  const long grey_bare = find(bare, grey).count, grey_refs = find(refs, grey).count;
  std::printf("grey pixels: %ld without the slopes, %ld with\n", grey_bare, grey_refs);
  EXPECT_GT(grey_refs, grey_bare + 500);
  EXPECT_GT(find(refs, colour(palette(0))).count, 500);

  PlotSpec bad = spec;
  bad.curves[0].y[10] = 0;
  try {
    plot_xy(dir / "bad.png", bad);
    ADD_FAILURE() << "a zero on a log axis was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gauge 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("y axis"), std::string::npos) << e.what();
  }
  bad = spec;
  bad.curves[0].x[3] = -1;
  EXPECT_THROW(plot_xy(dir / "bad.png", bad), std::invalid_argument);
  bad = spec;
  bad.curves[0].y[3] = kNaN;  // a gap, fine on a log axis
  EXPECT_NO_THROW(plot_xy(dir / "gap.png", bad));
  bad = spec;
  bad.x_range = std::array<double, 2>{0, 10};
  EXPECT_THROW(plot_xy(dir / "bad.png", bad), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.png"));
}

TEST(Plot, FixedRangeOnALogAxisIsInDataUnits) {
  const auto dir = testing::scratch_dir("plot_log_range");
  PlotSpec spec;
  spec.log_x = spec.log_y = true;
  spec.x_range = std::array<double, 2>{0.1, 100};
  spec.y_range = std::array<double, 2>{0.1, 10};
  spec.curves.push_back(line({0.1, 100}, {0.5, 0.5}, palette(0), 3));  // the whole x range
  spec.curves.push_back(line({1, 10}, {2, 2}, palette(1), 3));        // its middle third in log x
  const Image im = plot(dir / "p.png", spec);
  const Hits all = find(im, colour(palette(0))), mid = find(im, colour(palette(1)));
  ASSERT_GT(all.count, 500);
  ASSERT_GT(mid.count, 200);
  const double span = all.max_col - all.min_col;
  const double from = (mid.min_col - all.min_col) / span, to = (mid.max_col - all.min_col) / span;
  std::printf("x in [1, 10] drawn over %.3f..%.3f of [0.1, 100]\n", from, to);
  EXPECT_NEAR(from, 1.0 / 3, 0.01);
  EXPECT_NEAR(to, 2.0 / 3, 0.01);
  EXPECT_LT(mid.mean_row, all.mean_row);  // y = 2 above y = 0.5
}

TEST(Plot, BadSpecsAreRejected) {
  const auto dir = testing::scratch_dir("plot_bad");
  EXPECT_THROW(plot_xy(dir / "p.png", PlotSpec{}), std::invalid_argument);
  PlotSpec empty;
  empty.curves.resize(2);
  EXPECT_THROW(plot_xy(dir / "p.png", empty), std::invalid_argument);
  PlotSpec mismatch = one_line();
  mismatch.curves.push_back(line({1, 2, 3}, {1, 2}, palette(1), 2, "short"));
  try {
    plot_xy(dir / "p.png", mismatch);
    ADD_FAILURE() << "x and y of different lengths were accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("short"), std::string::npos) << e.what();
  }
  PlotSpec backwards = one_line();
  backwards.y_range = std::array<double, 2>{1, -1};
  EXPECT_THROW(plot_xy(dir / "p.png", backwards), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir / "p.png"));
  // a folder that does not exist: the error names the file
  try {
    plot_xy(dir / "missing" / "p.png", one_line());
    ADD_FAILURE() << "writing into a missing folder succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing/p.png"), std::string::npos) << e.what();
  }
}

// y = 1 on [0, 10] with NaN for 4 < x < 6; fixed ranges x [0, 10], y [0, 2].
PlotSpec gap_spec(bool with_gap, const std::string& label) {
  PlotSpec spec;
  spec.x_range = std::array<double, 2>{0, 10};
  spec.y_range = std::array<double, 2>{0, 2};
  Curve c = sampled(0, 10, 201, [](double) { return 1.0; }, palette(2), 3);
  c.label = label;
  if (with_gap)
    for (std::size_t k = 0; k < c.x.size(); ++k)
      if (c.x[k] > 4 && c.x[k] < 6) c.y[k] = kNaN;
  spec.curves.push_back(c);
  return spec;
}

TEST(Plot, NaNBreaksTheLine) {
  const auto dir = testing::scratch_dir("plot_gap");
  const Image im = plot(dir / "gap.png", gap_spec(true, ""));
  const auto green = colour(palette(2));
  const Hits all = find(im, green);
  ASSERT_GT(all.count, 500);
  // the line's ends are x = 0 and x = 10: map x to columns from them
  const auto col = [&](double x) { return int(std::lround(all.min_col + (all.max_col - all.min_col) * x / 10)); };
  const long left = find(im, green, col(1.6), col(2.4)).count, middle = find(im, green, col(4.6), col(5.4)).count,
             right = find(im, green, col(7.6), col(8.4)).count;
  std::printf("curve pixels in bands x = 2, 5, 8: %ld, %ld, %ld (line columns %d..%d)\n", left, middle, right, all.min_col,
              all.max_col);
  EXPECT_GT(left, 100);
  EXPECT_GT(right, 100);
  EXPECT_EQ(middle, 0);
  EXPECT_LT(all.max_row - all.min_row, 10);  // one horizontal line, however many pieces
}

TEST(Plot, SplitCurveHasOneLegendEntry) {
  const auto dir = testing::scratch_dir("plot_legend");
  const Image whole = plot(dir / "whole.png", gap_spec(false, "eta"));
  const Image split = plot(dir / "split.png", gap_spec(true, "eta"));
  const Image none = plot(dir / "none.png", gap_spec(false, ""));
  // curve-coloured pixels away from the line's row: the legend's sample of it
  const auto green = colour(palette(2));
  const Hits line = find(none, green);
  const auto off_line = [&](const Image& im) {
    long n = 0;
    for (int r = 0; r < im.height; ++r)
      if (r < line.min_row - 5 || r > line.max_row + 5)
        for (int c = 0; c < im.width; ++c) n += green(im.pixel(c, r));
    return n;
  };
  const long in_none = off_line(none), in_whole = off_line(whole), in_split = off_line(split);
  std::printf("legend sample pixels: none %ld, whole %ld, split %ld\n", in_none, in_whole, in_split);
  EXPECT_EQ(in_none, 0);
  EXPECT_GT(in_whole, 20);
  EXPECT_EQ(in_split, in_whole);
}

TEST(Plot, MarkersAndDashes) {
  const auto dir = testing::scratch_dir("plot_styles");
  PlotSpec spec;
  spec.legend = false;
  Curve solid = sampled(0, 10, 101, [](double) { return 1.0; }, palette(0), 3);
  Curve dashed = sampled(0, 10, 101, [](double) { return 2.0; }, palette(1), 3);
  dashed.dashed = true;
  Curve dots = sampled(0, 10, 11, [](double) { return 3.0; }, palette(3), 3);
  dots.points = true;
  spec.curves = {solid, dashed, dots};
  spec.y_range = std::array<double, 2>{0, 4};
  const Image im = plot(dir / "p.png", spec);
  const Hits s = find(im, colour(palette(0))), d = find(im, colour(palette(1))), m = find(im, colour(palette(3)));
  std::printf("solid %ld px, dashed %ld px, markers %ld px\n", s.count, d.count, m.count);
  EXPECT_GT(s.count, 1000);
  EXPECT_GT(d.count, 200);
  EXPECT_LT(d.count, 0.8 * s.count);  // the dashes leave gaps
  EXPECT_GT(m.count, 11 * 10);        // 11 markers of a few pixels each
  EXPECT_LT(m.count, 0.5 * s.count);  // not joined into a line
}

TEST(Plot, SameSpecSameBytes) {
  const auto dir = testing::scratch_dir("plot_determinism");
  PlotSpec spec = one_line();
  spec.curves.push_back(slope_line(-1, 1, 0.5, 0.5, 9, "ref"));
  plot_xy(dir / "a.png", spec);
  plot_xy(dir / "b.png", spec);
  const std::string a = bytes(dir / "a.png"), b = bytes(dir / "b.png");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << "two renders of one spec differ";
}

TEST(Plot, WithoutADisplayItSaysWhatToDo) {
  const auto dir = testing::scratch_dir("plot_nodisplay");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {  // the child: no display, and no way back into xvfb-run
    unsetenv("DISPLAY");
    setenv("SURFSPH_UNDER_XVFB", "1", 1);
    try {
      plot_xy(dir / "p.png", one_line());
      _exit(2);
    } catch (const NoDisplay& e) {
      _exit(std::string(e.what()).find("xvfb-run") != std::string::npos ? 0 : 3);
    } catch (...) {
      _exit(4);
    }
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "2: plotted anyway, 3: message without xvfb-run, 4: another exception";
  EXPECT_FALSE(std::filesystem::exists(dir / "p.png"));
}

TEST(Plot, SlopeLineAndPalette) {
  const Curve c = slope_line(-5.0 / 3.0, 2.0, 4.0, 0.1, 10.0, "k^-5/3");
  ASSERT_EQ(c.x.size(), 32u);
  ASSERT_EQ(c.y.size(), 32u);
  EXPECT_DOUBLE_EQ(c.x.front(), 0.1);
  EXPECT_DOUBLE_EQ(c.x.back(), 10.0);
  EXPECT_NEAR(c.x[1] / c.x[0], c.x[31] / c.x[30], 1e-12);  // log-spaced
  for (std::size_t i = 0; i < c.x.size(); ++i) EXPECT_NEAR(c.y[i], 4.0 * std::pow(c.x[i] / 2.0, -5.0 / 3.0), 1e-12 * c.y[i]);
  EXPECT_TRUE(c.dashed);
  EXPECT_EQ(c.label, "k^-5/3");
  EXPECT_EQ(c.rgb, (Rgb{110, 110, 110}));
  EXPECT_THROW(slope_line(-3, 1, 1, 0, 1, ""), std::invalid_argument);
  EXPECT_THROW(slope_line(-3, 1, 1, 2, 1, ""), std::invalid_argument);

  EXPECT_EQ(palette(0), (Rgb{0, 114, 178}));
  EXPECT_EQ(palette(1), (Rgb{213, 94, 0}));
  EXPECT_EQ(palette(7), (Rgb{0, 0, 0}));
  EXPECT_EQ(palette(8), palette(0));
  EXPECT_EQ(palette(13), (Rgb{204, 121, 167}));
}

}  // namespace
}  // namespace surfsph::viz
