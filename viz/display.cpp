#include "viz/display.hpp"

#include <X11/Xlib.h>

#include <chrono>
#include <cstdlib>
#include <thread>

namespace surfsph::viz {

namespace {
Display* open_display() {
  const char* name = std::getenv("DISPLAY");
  if (!name || !*name) return nullptr;
  Display* d = nullptr;
  for (int wait_ms = 10; !(d = XOpenDisplay(name)) && wait_ms <= 640; wait_ms *= 2)
    std::this_thread::sleep_for(std::chrono::milliseconds(wait_ms));
  return d;
}
}  // namespace

DisplayConnection::DisplayConnection(const std::string& what) {
  display_ = open_display();
  if (display_) return;
  const char* name = std::getenv("DISPLAY");
  throw NoDisplay(what + " needs an X display, and " +
                  (name && *name ? "DISPLAY=" + std::string(name) + " cannot be opened" : std::string("DISPLAY is not set")) +
                  ": run it under Xvfb, e.g. `xvfb-run -a surfsph ...` (Debian packages xvfb and xauth)");
}

DisplayConnection::~DisplayConnection() {
  if (display_) XCloseDisplay(static_cast<Display*>(display_));
}

bool has_display() {
  Display* d = open_display();
  if (d) XCloseDisplay(d);
  return d != nullptr;
}

void require_display(const std::string& what) { DisplayConnection check(what); }

}  // namespace surfsph::viz
