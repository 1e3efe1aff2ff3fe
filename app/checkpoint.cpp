#include "app/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <system_error>

#include "grid/series_file.hpp"

namespace surfsph::app {

namespace {

constexpr const char* kFormat = "surfsph checkpoint 1";

// Integers are stored as doubles: every count here stays far below 2^53, where they are exact.
template <class T>
std::vector<double> as_doubles(const std::vector<T>& v) {
  return std::vector<double>(v.begin(), v.end());
}

// The row layout of /run/diagnostics and /run/start.
constexpr std::size_t kDiagnosticsColumns = 9;
void put(const sph::Diagnostics& d, std::vector<double>& out) {
  const double v[] = {d.mass, d.kinetic, d.potential, d.internal, d.px, d.pz, d.u_max, double(d.fluid), double(d.lost)};
  for (double x : v) out.push_back(x);
}
sph::Diagnostics get_diagnostics(const double* v) {
  sph::Diagnostics d;
  d.mass = v[0]; d.kinetic = v[1]; d.potential = v[2]; d.internal = v[3]; d.px = v[4]; d.pz = v[5]; d.u_max = v[6];
  d.fluid = static_cast<std::size_t>(v[7]);
  d.lost = static_cast<std::size_t>(v[8]);
  return d;
}
constexpr std::size_t kRowColumns = 3 + kDiagnosticsColumns + 2;

void sync_file(const std::filesystem::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY);
  if (fd < 0 || ::fsync(fd) != 0) {
    const int err = errno;
    if (fd >= 0) ::close(fd);
    throw CheckpointError("cannot sync " + file.string() + ": " + std::generic_category().message(err));
  }
  ::close(fd);
}

}  // namespace

void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c, const std::function<void()>& midway) {
  const std::filesystem::path tmp = file.string() + ".tmp";
  try {
    grid::SeriesFile f(tmp);
    f.set_attribute("/", "format", kFormat);
    f.set_attribute("/", "case_toml", c.case_toml);
    f.set_attribute("/", "time_s", c.time);
    f.set_attribute("/", "last_dt_s", c.last_dt);
    f.set_attribute("/", "steps", double(c.steps));
    const sph::Particles& P = c.particles;
    const std::size_t n = P.size();
    auto arr = [&](const char* name, const std::vector<double>& v, const char* units) { f.add_array(std::string("particles/") + name, {v.size()}, v, units); };
    arr("x", P.x, "m"); arr("z", P.z, "m"); arr("u", P.u, "m/s"); arr("w", P.w, "m/s");
    arr("rho", P.rho, "kg/m^3"); arr("m", P.m, "kg/m");
    if (midway) midway();
    arr("nx", P.nx, "1 or m"); arr("nz", P.nz, "1 or m");  // a unit normal (repulsive walls) or a ghost offset
    std::vector<double> kind(n);
    for (std::size_t a = 0; a < n; ++a) kind[a] = double(static_cast<int>(P.kind[a]));
    arr("kind", kind, "0 fluid, 1 wall, 2 lost");
    arr("id", as_doubles(P.id), "1");
    arr("moving", as_doubles(P.moving), "1 paddle, 0 fixed");
    arr("rest_x", P.rest_x, "m");
    // the lagged fields (SPS stress, density gradient), so that a restart continues bit for bit
    const auto lag = sph::lagged(P);
    for (std::size_t k = 0; k < lag.size(); ++k)
      if (lag[k]->size() == n) arr(sph::lagged_fields[k].name, *lag[k], sph::lagged_fields[k].units);
    // what the integrator carries between steps (sph/integrator.hpp), and the step it allows
    for (std::size_t k = 0; k < P.carried.size(); ++k) arr(("carried_" + std::to_string(k)).c_str(), P.carried[k], "integrator's");
    f.set_attribute("/", "carried_dt_s", P.carried_dt);

    const RunProgress& r = c.progress;
    const std::pair<const char*, double> counters[] = {
        {"output_index", r.output_index}, {"vti_index", r.vti_index}, {"gauge_samples", double(r.gauge_samples)},
        {"grid_samples", double(r.grid_samples)}, {"settle_steps", double(r.settle_steps)}, {"lost_rows", double(r.lost_rows)},
        {"outside_max", double(r.outside_max)}, {"wall_s", r.wall_s}, {"coupling_wall_s", r.coupling_wall_s},
        {"output_wall_s", r.output_wall_s}, {"segments", r.segments}, {"phase_samples", double(r.phase_samples)}};
    for (const auto& [name, v] : counters) f.set_attribute("run", name, v);
    f.add_array("run/particle_pvd_t", {r.particle_pvd_t.size()}, r.particle_pvd_t, "s");
    f.add_array("run/grid_pvd_t", {r.grid_pvd_t.size()}, r.grid_pvd_t, "s");
    std::vector<double> front;
    for (std::size_t i = 0; i < r.front.size(); ++i) front.insert(front.end(), {r.front.t[i], r.front.y[i]});
    f.add_array("run/front", {r.front.size(), 2}, front, "s, m");
    f.add_array("run/probe_rows", {r.probe_rows.size()}, r.probe_rows, "t (s), p (Pa) of each probe, row after row");
    f.add_array("run/breaking_rows", {r.breaking_rows.size()}, r.breaking_rows, "breaking.csv rows, one after the other (NaN: an empty cell)");
    std::vector<double> rows;
    for (const DiagnosticsRow& d : r.diagnostics) {
      rows.insert(rows.end(), {d.t, d.dt, double(d.steps)});
      put(d.d, rows);
      rows.insert(rows.end(), {d.p_bed, double(d.outside_tank)});
    }
    f.add_array("run/diagnostics", {r.diagnostics.size(), kRowColumns}, rows, "t, dt, steps, diagnostics, p_bed, outside_tank");
    std::vector<double> start;
    put(r.start, start);
    f.add_array("run/start", {start.size()}, start, "diagnostics at t = 0");
    if (!c.paddle_state.empty()) f.add_array("paddle/state", {c.paddle_state.size()}, c.paddle_state, "sph::Paddle::state_values");
    f.add_array("run/phase_sums", {r.phase_sums.size()}, r.phase_sums, "phase bins x nodes x (n, u, w, uu, ww, uw, omega)");
    f.close();
    sync_file(tmp);
  } catch (const grid::SeriesFileError& e) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw CheckpointError(std::string("cannot write the checkpoint: ") + e.what());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) throw CheckpointError("cannot rename " + tmp.string() + " to " + file.string() + ": " + ec.message());
  sync_file(file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path());  // the rename itself
}

Checkpoint read_checkpoint(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) throw CheckpointError(file.string() + ": no such checkpoint");
  try {
    grid::SeriesReader f(file);
    if (f.attribute_string("/", "format") != kFormat)
      throw CheckpointError(file.string() + ": not a surfsph checkpoint (format '" + f.attribute_string("/", "format") + "')");
    Checkpoint c;
    c.case_toml = f.attribute_string("/", "case_toml");
    c.time = f.attribute_number("/", "time_s");
    c.last_dt = f.attribute_number("/", "last_dt_s");
    c.steps = static_cast<std::int64_t>(f.attribute_number("/", "steps"));
    auto arr = [&](const char* name) { return f.read(std::string("particles/") + name).values; };
    sph::Particles& P = c.particles;
    P.x = arr("x"); P.z = arr("z"); P.u = arr("u"); P.w = arr("w"); P.rho = arr("rho"); P.m = arr("m");
    P.nx = arr("nx"); P.nz = arr("nz"); P.rest_x = arr("rest_x");
    const std::size_t n = P.x.size();
    const auto kind = arr("kind"), id = arr("id"), moving = arr("moving");
    for (const std::vector<double>* v : std::initializer_list<const std::vector<double>*>{&P.z, &P.u, &P.w, &P.rho, &P.m, &P.nx, &P.nz, &P.rest_x, &kind, &id, &moving})
      if (v->size() != n) throw CheckpointError(file.string() + ": particle arrays of different lengths (damaged)");
    const auto lag = sph::lagged(P);
    for (std::size_t k = 0; k < lag.size(); ++k) {
      if (!f.has(std::string("particles/") + sph::lagged_fields[k].name)) continue;
      *lag[k] = arr(sph::lagged_fields[k].name);
      if (lag[k]->size() != n) throw CheckpointError(file.string() + ": particle arrays of different lengths (damaged)");
    }
    for (std::size_t k = 0; f.has("particles/carried_" + std::to_string(k)); ++k) {
      P.carried.push_back(arr(("carried_" + std::to_string(k)).c_str()));
      if (P.carried.back().size() != n) throw CheckpointError(file.string() + ": particle arrays of different lengths (damaged)");
    }
    if (!P.carried.empty()) P.carried_dt = f.attribute_number("/", "carried_dt_s");
    for (std::size_t a = 0; a < n; ++a) {
      P.kind.push_back(static_cast<sph::Kind>(static_cast<int>(kind[a])));
      P.id.push_back(static_cast<std::uint32_t>(id[a]));
      P.moving.push_back(static_cast<std::uint8_t>(moving[a]));
    }
    RunProgress& r = c.progress;
    auto counter = [&](const char* name) { return f.attribute_number("run", name); };
    r.output_index = static_cast<int>(counter("output_index"));
    r.vti_index = static_cast<int>(counter("vti_index"));
    r.gauge_samples = static_cast<std::int64_t>(counter("gauge_samples"));
    r.grid_samples = static_cast<std::int64_t>(counter("grid_samples"));
    r.settle_steps = static_cast<std::int64_t>(counter("settle_steps"));
    r.lost_rows = static_cast<std::int64_t>(counter("lost_rows"));
    r.outside_max = static_cast<std::size_t>(counter("outside_max"));
    r.wall_s = counter("wall_s");
    r.coupling_wall_s = counter("coupling_wall_s");
    r.output_wall_s = counter("output_wall_s");
    r.segments = static_cast<int>(counter("segments"));
    if (f.has("run/phase_sums")) {  // absent from checkpoints written before the online grid statistics
      r.phase_samples = static_cast<std::int64_t>(counter("phase_samples"));
      r.phase_sums = f.read("run/phase_sums").values;
    }
    r.particle_pvd_t = f.read("run/particle_pvd_t").values;
    r.grid_pvd_t = f.read("run/grid_pvd_t").values;
    const auto front = f.read("run/front").values;
    for (std::size_t i = 0; i + 1 < front.size(); i += 2) {
      r.front.t.push_back(front[i]);
      r.front.y.push_back(front[i + 1]);
    }
    if (f.has("run/probe_rows")) r.probe_rows = f.read("run/probe_rows").values;  // absent before [probes]
    if (f.has("run/breaking_rows")) r.breaking_rows = f.read("run/breaking_rows").values;  // absent before [breaking]
    const auto rows = f.read("run/diagnostics").values;
    for (std::size_t i = 0; i + kRowColumns <= rows.size(); i += kRowColumns) {
      const double* v = rows.data() + i;
      r.diagnostics.push_back({v[0], v[1], static_cast<std::int64_t>(v[2]), get_diagnostics(v + 3), v[3 + kDiagnosticsColumns],
                               static_cast<std::size_t>(v[4 + kDiagnosticsColumns])});
    }
    const auto start = f.read("run/start").values;
    if (start.size() != kDiagnosticsColumns) throw CheckpointError(file.string() + ": damaged (run/start)");
    r.start = get_diagnostics(start.data());
    if (f.has("paddle/state")) c.paddle_state = f.read("paddle/state").values;  // an absorbing paddle's
    return c;
  } catch (const grid::SeriesFileError& e) {
    throw CheckpointError(std::string("cannot read the checkpoint: ") + e.what());
  }
}

}  // namespace surfsph::app
