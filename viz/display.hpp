#pragma once
// Rendering needs an X display: Debian's VTK 9.1 has no EGL/OSMesa build, so even
// off-screen rendering goes through X (run under `xvfb-run -a` where there is no screen).
// Checked before any render window is made, so a missing display is a clear error, not
// a crash inside VTK.
//
// Xvfb as xvfb-run starts it resets whenever its last client leaves, and refuses the
// connections that arrive meanwhile; VTK aborts the process when its own connection is
// refused. So every image opens the connection here, with retries, holds it for the whole
// render, and hands it to VTK (which then never opens one itself).
#include <stdexcept>
#include <string>

namespace surfsph::viz {

class NoDisplay : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An open connection to $DISPLAY (retrying for about 1.3 s while the server resets).
class DisplayConnection {
 public:
  // Throws NoDisplay, naming `what` and the fix (xvfb-run -a), if there is no display.
  explicit DisplayConnection(const std::string& what);
  ~DisplayConnection();
  DisplayConnection(const DisplayConnection&) = delete;
  DisplayConnection& operator=(const DisplayConnection&) = delete;
  void* get() const { return display_; }  // the X Display*, for vtkRenderWindow::SetDisplayId

 private:
  void* display_ = nullptr;
};

// True if $DISPLAY names an X server that accepts a connection (with the retries above).
bool has_display();
// Throws NoDisplay, naming `what` and the fix, if there is none.
void require_display(const std::string& what);

}  // namespace surfsph::viz
