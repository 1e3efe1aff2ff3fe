// The HDF5 side of the coupling: gauge and grid samples appended row by row to series
// files (grid/series_file.hpp), flushed by the caller.
#include <cmath>

#include "coupling/coupler.hpp"

namespace surfsph::coupling {

namespace {
void describe_run(grid::SeriesFile& f, const Coupler& c, const std::string& case_name) {
  f.set_attribute("/", "case", case_name);
  f.set_attribute("/", "complete_kernel_sum", c.config().complete_kernel_sum);
  f.set_attribute("/", "interior", std::string(c.config().interior == Interior::shepard ? "shepard" : "convolution"));
  f.set_attribute("/", "masking", std::string("state per node: 0 dry, 1 interior (convolution), 2 surface "
                                              "(truncated Shepard), 3 solid; fields are NaN where not wet"));
}
}  // namespace

GaugeRecorder::GaugeRecorder(const std::filesystem::path& file, const Coupler& coupler, const std::string& case_name)
    : file_(file) {
  describe_run(file_, coupler, case_name);
  file_.set_attribute("/", "interval_s", coupler.config().gauges.interval);
  t_ = file_.add_series("t", {}, grid::Storage::float64, "s");
  for (const std::string& f : coupler.config().gauges.fields) fields_.push_back(f);
  for (const GaugeColumn& c : coupler.columns()) {
    const std::string g = "gauges/" + c.name;
    const std::size_t K = c.nodes.nodes();
    std::vector<double> z(K);
    for (int k = 0; k < c.nodes.nz; ++k) z[k] = c.nodes.z(k);
    file_.add_array(g + "/z", {K}, z, "m");
    file_.set_attribute(g, "x_m", c.x);
    file_.set_attribute(g, "z_bed_m", c.z_bed);
    Ids ids{file_.add_series(g + "/eta_top", {}, grid::Storage::float64, "m"),
            file_.add_series(g + "/eta_kernel", {}, grid::Storage::float64, "m"),
            file_.add_series(g + "/U", {}, grid::Storage::float64, "m/s"),
            file_.add_series(g + "/Q", {}, grid::Storage::float64, "m^2/s"),
            file_.add_series(g + "/state", {K}, grid::Storage::uint8, "0 dry, 1 interior, 2 surface, 3 solid"),
            {}};
    for (const std::string& f : fields_) ids.fields.push_back(file_.add_series(g + "/" + f, {K}, grid::Storage::float64, field_units(f)));
    ids_.push_back(std::move(ids));
  }
  file_.start_appending();
}

void GaugeRecorder::record(double t, const std::vector<GaugeSample>& samples) {
  file_.append(t_, &t);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const GaugeSample& s = samples[i];
    const Ids& ids = ids_[i];
    file_.append(ids.eta_top, &s.eta_top);
    file_.append(ids.eta_kernel, &s.eta_kernel);
    file_.append(ids.U, &s.U);
    file_.append(ids.Q, &s.Q);
    state_row_.assign(s.column.state.size(), 0);
    for (std::size_t k = 0; k < state_row_.size(); ++k) state_row_[k] = static_cast<std::uint8_t>(s.column.state[k]);
    file_.append(ids.state, state_row_.data());
    for (std::size_t f = 0; f < fields_.size(); ++f) file_.append(ids.fields[f], s.column.at(fields_[f]).values.data());
  }
}

GridRecorder::GridRecorder(const std::filesystem::path& file, const Coupler& coupler, const std::string& case_name)
    : file_(file) {
  describe_run(file_, coupler, case_name);
  const grid::GridSpec& g = coupler.grid_spec();
  file_.set_attribute("grid", "origin_m", std::vector<double>{g.x0, g.z0});
  file_.set_attribute("grid", "spacing_m", g.spacing);
  file_.set_attribute("grid", "nodes_x_z", std::vector<double>{double(g.nx), double(g.nz)});
  file_.set_attribute("/", "interval_s", coupler.config().grid.interval);
  std::vector<double> x(g.nx), z(g.nz);
  for (int i = 0; i < g.nx; ++i) x[i] = g.x(i);
  for (int k = 0; k < g.nz; ++k) z[k] = g.z(k);
  file_.add_array("grid/x", {x.size()}, x, "m");
  file_.add_array("grid/z", {z.size()}, z, "m");
  t_ = file_.add_series("t", {}, grid::Storage::float64, "s");
  const std::vector<std::size_t> shape{std::size_t(g.nz), std::size_t(g.nx)};
  state_ = file_.add_series("grid/state", shape, grid::Storage::uint8, "0 dry, 1 interior, 2 surface, 3 solid");
  // float32: the analysis needs ~7 digits, and a 100 Hz grid series is the biggest output
  for (const std::string& f : coupler.config().grid.fields)
    fields_.emplace_back(f, file_.add_series("grid/" + f, shape, grid::Storage::float32, field_units(f)));
  file_.start_appending();
}

void GridRecorder::record(double t, const grid::NodeFields& f) {
  file_.append(t_, &t);
  state_row_.resize(f.state.size());
  for (std::size_t n = 0; n < state_row_.size(); ++n) state_row_[n] = static_cast<std::uint8_t>(f.state[n]);
  file_.append(state_, state_row_.data());
  for (const auto& [name, id] : fields_) file_.append(id, f.at(name).values.data());
}

}  // namespace surfsph::coupling
