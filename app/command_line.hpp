#pragma once
// The exit-code contract shared by surfsph and surfsph-bench: 0 done, 2 bad input (command
// line, case file), 1 a failure while running. Messages go to stderr.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "cases/case_config.hpp"

namespace surfsph::app {

template <class Body>
int run_command_line(CLI::App& cli, int argc, char** argv, Body&& body) {
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : 2;
  }
  try {
    return body();
  } catch (const cases::CaseError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}

}  // namespace surfsph::app
