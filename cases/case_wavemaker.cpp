// The case reader: [wavemaker] (regular waves, Madsen's correction, JONSWAP seas, absorption).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <numbers>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <toml.hpp>

#include "cases/case_reader.hpp"
#include "sph/piston_wavemaker.hpp"

namespace surfsph::cases::detail {

// [wavemaker] with spectrum = "jonswap": an irregular sea (sph/jonswap_spectrum.hpp), made
// to first order (sph/piston_wavemaker.hpp).
void read_jonswap(Section& s, CaseConfig& c) {
  WavemakerConfig& w = c.wavemaker;
  w.spectrum = WaveSpectrum::jonswap;
  for (const char* key : {"period", "height", "stroke"})
    if (s.has(key)) s.fail(key, "is a key of regular waves: a JONSWAP sea takes hm0 and tp");
  if (s.has("second_order"))
    s.fail("second_order", "Madsen's correction is for regular waves; a JONSWAP sea is made to first order");
  if (s.has("absorption"))
    s.fail("absorption", "active absorption is built for regular waves (its target surface is the regular wave's): not with spectrum = \"jonswap\"");
  sph::JonswapSea& sea = w.sea;
  sea.tp = s.in_range("tp", 0.1, 100.0, std::nullopt);
  const double d_default = c.still_water_level - c.geometry.bed_z(0.0);
  if (!(d_default > 0)) s.fail("depth", "the water at the paddle (x = 0) must be above the bed");
  w.depth = s.positive("depth", d_default);
  if (w.depth > c.geometry.tank_height) s.fail("depth", "exceeds the tank height " + describe(c.geometry.tank_height) + " m");
  sea.hm0 = s.positive("hm0");
  // the highest waves of a sea are about 1.8 Hm0: above Hm0/d = 0.45 they break at the paddle (H/d > 0.8)
  if (sea.hm0 > 0.45 * w.depth)
    s.fail("hm0", "Hm0 = " + describe(sea.hm0) + " m: the highest waves (about 1.8 Hm0) would break at the paddle (Hm0/d > 0.45)");
  sea.gamma = s.in_range("gamma", 1.0, 20.0, 3.3);
  sea.seed = static_cast<std::uint64_t>(s.integer("seed", 0, std::numeric_limits<long>::max(), 1));
  sea.components = static_cast<int>(s.integer("components", 1, 10000, 200));
  sea.f_min_factor = s.in_range("f_min", 0.05, 1.0, 0.5, true);
  sea.f_max_factor = s.in_range("f_max", 1.0, 10.0, 2.5);
  if (!(sea.f_max_factor > 1.0)) s.fail("f_max", "must be > 1 (a factor of the peak frequency 1/tp)");
  if (!(c.solver.g > 0)) s.fail("tp", "a wavemaker needs gravity > 0 (fluid.gravity)");
  // the transfer function at both ends of the band
  for (const double f : {sea.f_min_factor / sea.tp, sea.f_max_factor / sea.tp}) {
    const double m1 = sph::piston_transfer(sph::wavenumber(1.0 / f, w.depth, c.solver.g) * w.depth);
    if (!(m1 > 0) || !std::isfinite(m1))
      s.fail("tp", "no finite piston transfer function at f = " + describe(f) + " Hz, d = " + describe(w.depth) + " m");
  }
  w.period = sea.tp;
  w.height = sea.hm0;
  w.stroke = 0;
  w.second_order = false;
  {
    const double k = sph::wavenumber(sea.tp, w.depth, c.solver.g), L = 2.0 * std::numbers::pi / k;
    w.ursell = sea.hm0 * L * L / std::pow(w.depth, 3);
  }
  w.ramp_periods = s.in_range("ramp_periods", 0.0, 100.0, 2.0);
  s.finish();
  // the bound on the excursion (the sum of the strokes' amplitudes)
  c.geometry.paddle_reach = paddle_motion(w, c.solver.g).max_excursion();
  if (!(c.geometry.paddle_reach <= 0.5 * c.geometry.tank_length))
    s.fail("hm0", "the paddle could move " + describe(c.geometry.paddle_reach) + " m (the sum of the components' strokes), more than half the tank length");
}

// [wavemaker]: a piston paddle as the tank's left wall (sph/piston_wavemaker.hpp).
void read_wavemaker(Section& top, CaseConfig& c) {
  if (!top.has("wavemaker")) return;
  Section s = top.table("wavemaker");
  WavemakerConfig& w = c.wavemaker;
  w.enabled = true;
  s.choice("type", {"piston"}, "piston");
  if (s.choice("spectrum", {"regular", "jonswap"}, "regular") == "jonswap") return read_jonswap(s, c);
  for (const char* key : {"hm0", "tp", "gamma", "seed", "components", "f_min", "f_max"})
    if (s.has(key)) s.fail(key, "is a key of an irregular sea: only with spectrum = \"jonswap\"");
  w.period = s.in_range("period", 0.1, 100.0, std::nullopt);
  const double d_default = c.still_water_level - c.geometry.bed_z(0.0);
  if (!(d_default > 0)) s.fail("depth", "the water at the paddle (x = 0) must be above the bed");
  w.depth = s.positive("depth", d_default);
  if (w.depth > c.geometry.tank_height) s.fail("depth", "exceeds the tank height " + describe(c.geometry.tank_height) + " m");
  const bool has_h = s.has("height"), has_s = s.has("stroke");
  if (has_h == has_s) s.fail(has_h ? "stroke" : "height", "give either height or stroke (the other is derived)");
  // sph::wavenumber() throws for g = 0: a case error first
  if (!(c.solver.g > 0)) s.fail("period", "a wavemaker needs gravity > 0 (fluid.gravity)");
  const double m1 = sph::piston_transfer(sph::wavenumber(w.period, w.depth, c.solver.g) * w.depth);
  if (!(m1 > 0) || !std::isfinite(m1))
    s.fail("period", "no finite piston transfer function for T = " + describe(w.period) + " s, d = " + describe(w.depth) + " m");
  if (has_h) {
    w.height = s.positive("height");
    w.stroke = w.height / m1;
  } else {
    w.stroke = s.positive("stroke");
    w.height = w.stroke * m1;
  }
  if (w.height > 0.8 * w.depth) s.fail(has_h ? "height" : "stroke", "the wave height " + describe(w.height) + " m would break at the paddle (H/d > 0.8)");
  // Madsen's correction is second-order Stokes theory: valid for Ursell numbers
  // H L^2 / d^3 below 8 pi^2 / 3 (about 26). "auto" applies it only there; SF05 (U = 48) is
  // beyond it, and there the correction overshoots.
  {
    const double k = sph::wavenumber(w.period, w.depth, c.solver.g), L = 2.0 * std::numbers::pi / k;
    w.ursell = w.height * L * L / std::pow(w.depth, 3);
    const toml::value* so = s.raw("second_order");
    if (!so || (so->is_string() && so->as_string().str == "auto")) {
      w.second_order = w.ursell < 8.0 * std::numbers::pi * std::numbers::pi / 3.0;
    } else if (so->is_boolean()) {
      w.second_order = so->as_boolean();
    } else {
      s.fail("second_order", "must be true, false or \"auto\"");
    }
  }
  w.ramp_periods = s.in_range("ramp_periods", 0.0, 100.0, 2.0);
  if (w.stroke > 0.5 * c.geometry.tank_length) s.fail("stroke", "exceeds half the tank length");
  const double target_reach = paddle_motion(w, c.solver.g).max_excursion();
  // Madsen's term grows as 1/sinh^3 kd: forced on for long waves it moves the paddle metres
  if (!(target_reach <= 0.5 * c.geometry.tank_length))
    s.fail("second_order", "the paddle would move " + describe(target_reach) + " m, more than half the tank length (Ursell number " +
                               describe(w.ursell) + ": use \"auto\")");
  w.absorption = s.boolean("absorption", false);
  if (w.absorption) {
    // the gauge's column must hold fluid beyond the paddle's own particles (one dx behind the face)
    w.absorption_gauge = s.in_range("absorption_gauge", 2.0 * c.solver.dx, 0.25 * c.geometry.tank_length, std::max(0.1, 2.0 * c.solver.dx));
    w.absorption_filter_time = s.in_range("absorption_filter_time", 0.0, w.period, w.absorption_gauge / std::sqrt(c.solver.g * w.depth));
    // a drift time below the period would pull against the absorption at the wave's own frequency
    w.absorption_drift_time = s.in_range("absorption_drift_time", w.period, 1e6, 5.0 * w.period);
    // by default as far again as the target goes, within what the tank leaves
    const double room = std::min(0.25 * c.geometry.tank_length, 0.5 * c.geometry.tank_length - target_reach);
    w.absorption_max_offset = s.in_range("absorption_max_offset", 1e-6, 0.25 * c.geometry.tank_length, std::max(std::min(target_reach, room), 1e-6));
    w.absorption_interval = s.in_range("absorption_interval", 1e-6, 0.05 * w.period, std::min(0.01, 0.05 * w.period));
  } else {
    for (const char* k : {"absorption_gauge", "absorption_filter_time", "absorption_drift_time", "absorption_max_offset", "absorption_interval"})
      if (s.has(k)) s.fail(k, "applies only with absorption = true");
  }
  s.finish();
  // the bed behind the paddle reaches as far as the target motion plus the clamped correction
  c.geometry.paddle_reach = target_reach + (w.absorption ? w.absorption_max_offset : 0.0);
  if (w.absorption && !(c.geometry.paddle_reach <= 0.5 * c.geometry.tank_length))
    s.fail("absorption_max_offset", "the paddle could move " + describe(c.geometry.paddle_reach) + " m (the target's " + describe(target_reach) +
                                        " m and this), more than half the tank length");
}

}  // namespace surfsph::cases::detail
