// main() of the test programs that render (PNG images need an X display, display.hpp).
// Without a display the program runs itself again under `xvfb-run -a`, so `ctest` works on
// a headless machine; listing the tests needs no display.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "viz/display.hpp"

int main(int argc, char** argv) {
  bool listing = false;
  for (int i = 1; i < argc; ++i) listing |= std::strncmp(argv[i], "--gtest_list_tests", 18) == 0;
  if (!listing && !surfsph::viz::has_display() && !std::getenv("SURFSPH_UNDER_XVFB")) {
    setenv("SURFSPH_UNDER_XVFB", "1", 1);
    // -a picks the first free display from -n on; starting from a number drawn from the pid
    // keeps two test programs started at once off the same display (xvfb-run's -a races)
    static std::string first = std::to_string(100 + getpid() % 800);
    // -noreset: the server must not reset between the test's images (display.hpp)
    static std::string server = "-screen 0 1280x1024x24 -noreset";
    std::vector<char*> args{const_cast<char*>("xvfb-run"), const_cast<char*>("-a"), const_cast<char*>("-n"), first.data(),
                            const_cast<char*>("-s"), server.data()};
    for (int i = 0; i < argc; ++i) args.push_back(argv[i]);
    args.push_back(nullptr);
    execvp("xvfb-run", args.data());
    std::fprintf(stderr, "no X display, and xvfb-run could not be started (install xvfb and xauth)\n");
    return 1;
  }
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
