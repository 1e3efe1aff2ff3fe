#pragma once
// The off-screen window every image is drawn in (render.cpp, plot_xy.cpp): through the held
// display connection, no multisampling (the same input gives the same bytes), read back
// from the back buffer as RGB and written as PNG through a temporary file and a rename.
#include <filesystem>

#include <vtkRenderWindow.h>

#include "viz/display.hpp"

namespace surfsph::viz {

void set_up_offscreen(vtkRenderWindow* window, int width, int height, const DisplayConnection& display);
// Renders and writes `png`; throws std::runtime_error naming the file if it cannot.
void write_window_png(vtkRenderWindow* window, const std::filesystem::path& png);

}  // namespace surfsph::viz
