#pragma once
// Numbers in the CSV and JSON reports of the analysis commands: NaN (not measurable) is an
// empty CSV cell and a JSON null.
#include <cmath>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

namespace surfsph::app {

inline std::string csv_number(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

inline nlohmann::json json_number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace surfsph::app
