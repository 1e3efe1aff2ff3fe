#pragma once
// Reading PNG images back into memory, so that tests (and checks of rendered output) can
// look at pixels without linking VTK themselves: VTK is a private dependency of surfsph_viz.
#include <cstddef>
#include <filesystem>
#include <vector>

namespace surfsph::viz {

// 8-bit RGB pixels, rows from the top of the image to the bottom (the PNG's own order),
// each row left to right: pixel (col, row) starts at rgb[3 * (row * width + col)].
struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;

  const unsigned char* pixel(int col, int row) const { return &rgb[3 * (static_cast<std::size_t>(row) * width + col)]; }
};

// Reads an 8-bit PNG (grey, grey + alpha, RGB or RGBA; alpha is dropped, grey is repeated
// into the three channels). Throws std::runtime_error naming the file if it cannot be read.
Image read_png(const std::filesystem::path& png);

}  // namespace surfsph::viz
