#include "app/export_gauges.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "grid/series_file.hpp"
#include "viz/pvd_collection.hpp"

namespace surfsph::app {

namespace {
std::string csv_number(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}
std::string column_name(const std::string& field, const std::string& units, double z) {
  std::string u = units;
  for (char& c : u)
    if (c == '/') c = '_';
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s_%s@z=%.4f", field.c_str(), u.c_str(), z);
  return buf;
}
}  // namespace

std::vector<std::filesystem::path> export_gauges_csv(const std::filesystem::path& run_dir, std::filesystem::path out_dir) {
  const auto file = run_dir / "gauges.h5";
  if (!std::filesystem::exists(file)) throw std::runtime_error(run_dir.string() + ": no gauges.h5 (does the case have [gauges] points?)");
  const grid::SeriesReader r(file);
  if (out_dir.empty()) out_dir = run_dir / "gauges_csv";
  std::filesystem::create_directories(out_dir);
  const std::vector<double> t = r.read("t").values;
  std::vector<std::filesystem::path> written;
  for (const std::string& name : r.members("gauges")) {
    const std::string g = "gauges/" + name;
    const std::vector<double> z = r.read(g + "/z").values;
    // one value per sample (Q is absent from files written before it existed)
    const std::pair<const char*, const char*> scalars[] = {
        {"eta_top", "eta_top_m"}, {"eta_kernel", "eta_kernel_m"}, {"U", "U_m_per_s"}, {"Q", "Q_m2_per_s"}};
    std::vector<std::string> header{"t_s"};
    std::vector<grid::SeriesData> cols;
    for (const auto& [series, column] : scalars)
      if (r.has(g + "/" + series)) {
        header.push_back(column);
        cols.push_back(r.read(g + "/" + series));
      }
    std::vector<grid::SeriesData> fields;
    std::vector<std::string> field_names;
    for (const std::string& m : r.members(g)) {
      if (m == "z" || m == "state" || std::any_of(std::begin(scalars), std::end(scalars), [&](const auto& sc) { return m == sc.first; })) continue;
      fields.push_back(r.read(g + "/" + m));
      field_names.push_back(m);
    }
    // a row exists only once every series of the gauge has it (a killed run may be ragged)
    std::size_t rows = t.size();
    for (const auto& c : cols) rows = std::min(rows, c.values.size());
    for (const auto& f : fields) rows = std::min(rows, f.values.size() / std::max<std::size_t>(1, z.size()));
    std::ostringstream s;
    for (std::size_t i = 0; i < header.size(); ++i) s << (i ? "," : "") << header[i];
    for (std::size_t f = 0; f < fields.size(); ++f)
      for (double zk : z) s << "," << column_name(field_names[f], fields[f].units, zk);
    s << "\n";
    for (std::size_t row = 0; row < rows; ++row) {
      s << csv_number(t[row]);
      for (const auto& c : cols) s << "," << csv_number(c.values[row]);
      for (const auto& f : fields)
        for (std::size_t k = 0; k < z.size(); ++k) s << "," << csv_number(f.values[row * z.size() + k]);
      s << "\n";
    }
    const auto out = out_dir / (name + ".csv");
    viz::write_atomically(out, s.str());
    written.push_back(out);
  }
  return written;
}

}  // namespace surfsph::app
