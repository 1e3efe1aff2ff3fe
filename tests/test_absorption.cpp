// Active absorption at the piston paddle (sph/paddle_absorption_schaffer2000.hpp): the
// correction's sign and size for a known measured-minus-target surface, the low-pass filter,
// the drift correction, the clamp, the target surface, the checkpointed state, the case keys.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cases/case_config.hpp"
#include "sph/paddle_absorption_schaffer2000.hpp"
#include "testing.hpp"

using namespace surfsph;

namespace {
const double g = 9.81, T = 2.42, d = 0.34, H = 0.105;
sph::PistonMotion sf05_target() { return sph::PistonMotion::make(T, H, d, g, false, 2.0); }
sph::AbsorptionParams params(double filter, double drift, double max_offset) { return {d, g, filter, drift, max_offset}; }
}  // namespace

// Without absorption the paddle is its target, bit for bit (regular runs do not change).
TEST(Absorption, OffIsTheTargetMotionExactly) {
  const sph::PistonMotion m = sf05_target();
  const sph::Paddle p(m);
  EXPECT_FALSE(p.absorbing());
  for (double t = -0.1; t < 3 * T; t += 0.0137) {
    EXPECT_EQ(p.position(t), m.position(t));
    EXPECT_EQ(p.velocity(t), m.velocity(t));
  }
  EXPECT_EQ(p.max_excursion(), m.max_excursion());
}

// A surface 10 mm above the target (a wave coming back, towards the paddle) carries the water
// at -sqrt(g/d) 0.01 = -53.7 mm/s: the paddle retreats at that speed, on top of its target.
TEST(Absorption, CorrectionSignAndMagnitude) {
  const sph::PistonMotion m = sf05_target();
  sph::Paddle p(m, params(0.0, 1e6, 1.0));
  p.calibrate(0.34);  // the gauge reads 0.34 m in still water
  const double t = 5.0, target = 0.02;
  p.update(t, 0.34 + target + 0.01, target);
  const double u = -std::sqrt(g / d) * 0.01;
  EXPECT_NEAR(u, -0.053715, 1e-6);
  EXPECT_NEAR(p.correction_velocity(), u, 1e-15);  // the drift term: -0 / 1e6
  for (double dt : {0.0, 0.004, 0.01}) {
    EXPECT_NEAR(p.offset(t + dt), u * dt, 1e-15);
    EXPECT_NEAR(p.position(t + dt), m.position(t + dt) + u * dt, 1e-15);
    EXPECT_NEAR(p.velocity(t + dt), m.velocity(t + dt) + u, 1e-15);
  }
  // a trough below the target: the paddle moves forward
  sph::Paddle q(m, params(0.0, 1e6, 1.0));
  q.update(t, -0.004, 0.0);
  EXPECT_NEAR(q.correction_velocity(), std::sqrt(g / d) * 0.004, 1e-15);
  // X(t) stays continuous across an update, and U = dX/dt between updates
  const double before = q.position(t + 0.01);
  q.update(t + 0.01, 0.002, 0.0);
  EXPECT_NEAR(q.position(t + 0.01), before, 1e-15);
  const double e = 1e-6;
  EXPECT_NEAR((q.position(t + 0.015 + e) - q.position(t + 0.015 - e)) / (2 * e), q.velocity(t + 0.015), 1e-8);
}

// The filter: a step of the error reaches e (1 - exp(-t/tau)), whatever the update times.
TEST(Absorption, LowPassFilterStepResponse) {
  const double tau = 0.05, e = 0.01;
  sph::Paddle even(sf05_target(), params(tau, 1e6, 1.0)), uneven(sf05_target(), params(tau, 1e6, 1.0));
  for (int i = 1; i <= 30; ++i) even.update(0.01 * i, e, 0.0);
  for (double t : {0.003, 0.0071, 0.05, 0.0501, 0.13, 0.2, 0.3}) uneven.update(t, e, 0.0);
  const double expected = e * (1.0 - std::exp(-0.3 / tau));
  EXPECT_NEAR(even.state().filtered, expected, 1e-15);
  EXPECT_NEAR(uneven.state().filtered, expected, 1e-15);
  EXPECT_NEAR(even.correction_velocity(), -std::sqrt(g / d) * expected - even.offset(0.3) / 1e6, 1e-15);
  // at t = tau: 1 - 1/e of the step
  sph::Paddle one(sf05_target(), params(tau, 1e6, 1.0));
  one.update(tau, e, 0.0);
  EXPECT_NEAR(one.state().filtered / e, 1.0 - std::exp(-1.0), 1e-15);
  // a sinusoid at w tau = 1 comes out at 1/sqrt(2) of its amplitude, 45 degrees late
  sph::Paddle s(sf05_target(), params(tau, 1e6, 1.0));
  const double w = 1.0 / tau, dt = 1e-4;
  double peak = 0, t_peak = 0;
  for (int i = 1; i * dt < 20 * 2 * std::numbers::pi / w; ++i) {
    const double t = i * dt;
    s.update(t, std::sin(w * (t - 0.5 * dt)), 0.0);  // the input held over the interval, sampled at its middle
    if (t > 10 * 2 * std::numbers::pi / w && s.state().filtered > peak) { peak = s.state().filtered; t_peak = t; }
  }
  EXPECT_NEAR(peak, 1.0 / std::sqrt(2.0), 1e-4);
  EXPECT_NEAR(std::remainder(w * t_peak - 0.5 * std::numbers::pi, 2 * std::numbers::pi), 0.25 * std::numbers::pi, 2e-3);
}

// The drift correction: a constant bias of the measured surface (a set-down, a mean level the
// gauge reads) is no returning wave. Its mean over the last period (zero before t = 0) takes it
// out of the error within one period, so the paddle moves by the ramp's integral,
// -sqrt(g/d) b dt (N - 1)/2 for N updates a period, and no further (without the mean it walks
// away at -sqrt(g/d) b, 10.7 mm per second here); then the drift term brings it back to zero
// as D_k+1 = D_k (1 - dt/tau_d), exp(-t/tau_d) to O(dt/tau_d).
TEST(Absorption, DriftCorrectionBringsABiasedPaddleBack) {
  const double bias = 0.002, dt = 0.01, s = std::sqrt(g / d);
  const int N = 242;  // T / dt
  sph::AbsorptionParams held = params(0.0, 1e12, 1.0);
  held.mean_samples = N;
  sph::Paddle p(sf05_target(), held);
  double t = 0;
  for (int i = 0; i < N; ++i) p.update(t += dt, bias, 0.0);
  const double after_one_period = -s * bias * dt * (N - 1) / 2;
  EXPECT_NEAR(after_one_period, -0.012945, 1e-6);
  EXPECT_NEAR(p.offset(t), after_one_period, 1e-12);
  for (int i = 0; i < 9 * N; ++i) p.update(t += dt, bias, 0.0);
  EXPECT_NEAR(p.offset(t), after_one_period, 1e-12) << "the bias held for 10 periods moved the paddle no further";
  sph::Paddle free(sf05_target(), params(0.0, 1e12, 1.0));
  free.update(1.0, bias, 0.0);
  EXPECT_NEAR(free.offset(11.0), -10.0 * s * bias, 1e-9);
  // the drift term: a paddle displaced by 20 mm, no error, comes back
  const double tau_d = 5 * T;
  sph::AbsorptionParams drift = params(0.0, tau_d, 1.0);
  drift.mean_samples = N;
  sph::Paddle q(sf05_target(), drift);
  q.state().offset = 0.02;
  t = 0;
  for (int i = 0; i < 1210; ++i) q.update(t += dt, 0.0, 0.0);  // one drift time
  EXPECT_NEAR(q.offset(t), 0.02 * std::pow(1.0 - dt / tau_d, 1209), 1e-11 * 0.02);  // the first update starts it from D_0
  EXPECT_NEAR(q.offset(t) / 0.02, std::exp(-1.0), dt / tau_d);
  for (int i = 0; i < 12100; ++i) q.update(t += dt, 0.0, 0.0);
  EXPECT_LT(std::abs(q.offset(t)), 1e-4 * 0.02);
  // with both: a biased paddle ends where it started
  sph::Paddle r(sf05_target(), drift);
  t = 0;
  for (int i = 0; i < 20 * N; ++i) r.update(t += dt, bias, 0.0);
  EXPECT_GT(r.state().max_abs_offset, 0.5 * std::abs(after_one_period));
  EXPECT_LT(std::abs(r.offset(t)), std::abs(after_one_period) * std::exp(-19 * T / tau_d));  // decaying since the first period
}

// The clamp: |D| never exceeds D_max, and while clamped the paddle moves as its target.
TEST(Absorption, OffsetIsClampedToItsLimit) {
  const sph::PistonMotion m = sf05_target();
  sph::Paddle p(m, params(0.0, 1e6, 0.05));
  double t = 0;
  for (int i = 0; i < 200; ++i) {
    p.update(t += 0.01, 0.05, 0.0);  // 0.27 m/s backwards: the limit after about 0.2 s
    EXPECT_LE(std::abs(p.offset(t + 0.009)), 0.05);
  }
  EXPECT_EQ(p.offset(t + 0.005), -0.05);
  EXPECT_EQ(p.velocity(t + 0.005), m.velocity(t + 0.005));
  EXPECT_GT(p.state().clamped_updates, 150);
  EXPECT_EQ(p.state().max_abs_offset, 0.05);
  EXPECT_NEAR(p.max_excursion(), m.max_excursion() + 0.05, 1e-15);
  // an error of the other sign moves it off the limit at once
  p.update(t += 0.01, -0.01, 0.0);
  EXPECT_GT(p.velocity(t + 0.001), m.velocity(t + 0.001));
  EXPECT_GT(p.offset(t + 0.005), -0.05);
}

// A checkpoint's state continues the paddle bit for bit.
TEST(Absorption, StateRoundTrips) {
  sph::AbsorptionParams k = params(0.03, 12.1, 0.2);
  k.mean_samples = 7;
  sph::Paddle a(sf05_target(), k);
  a.calibrate(0.3412);
  for (int i = 1; i <= 50; ++i) a.update(0.0123 * i, 0.3412 + 0.01 * std::sin(0.3 * i), 0.002 * std::cos(0.1 * i));
  sph::Paddle b(sf05_target(), k);
  EXPECT_EQ(a.state_values().size(), 11u + 7u);
  b.restore(a.state_values());
  for (int i = 51; i <= 60; ++i) {
    a.update(0.0123 * i, 0.35, 0.001);
    b.update(0.0123 * i, 0.35, 0.001);
    EXPECT_EQ(a.position(0.0123 * i + 0.004), b.position(0.0123 * i + 0.004));
    EXPECT_EQ(a.velocity(0.0123 * i + 0.004), b.velocity(0.0123 * i + 0.004));
  }
  EXPECT_EQ(a.state_values(), b.state_values());
  EXPECT_THROW(b.restore({1.0, 2.0}), std::invalid_argument);
}

// The target surface: (H/2) cos(wt - kx) after the ramp, its crest where the paddle moves
// forward fastest; Stokes' bound second harmonic (Dean & Dalrymple 1991, §11) where asked for.
TEST(Absorption, TargetSurfaceIsTheWaveThePaddleMakes) {
  const sph::PistonMotion m = sf05_target();
  const sph::TargetWave w = sph::TargetWave::make(T, H, d, g, false, 2.0);
  const double k = sph::wavenumber(T, d, g), omega = 2 * std::numbers::pi / T;
  double u_max = 0;
  for (double t = 2 * T; t < 3 * T; t += 1e-3) u_max = std::max(u_max, m.velocity(t));
  for (double t = 2 * T; t < 4 * T; t += 0.0371) {
    EXPECT_NEAR(w.eta(0.0, t), 0.5 * H * m.velocity(t) / u_max, 1e-6);  // in phase with U
    EXPECT_NEAR(w.eta(0.1, t), 0.5 * H * std::cos(omega * t - k * 0.1), 1e-15);
  }
  EXPECT_EQ(w.eta(0.0, 0.0), 0.0);
  EXPECT_NEAR(w.eta(0.0, T), 0.5 * 0.5 * H, 1e-12);  // half way up the ramp (r(T) = 1/2 for a 2-period ramp)
  // second order at kd = 1 (T = 1.3 s at d = 0.34 m would be about that): crest - |trough| = 2 a2
  const double T2 = 1.3, H2 = 0.03, k2 = sph::wavenumber(T2, d, g), kd = k2 * d;
  const double a2 = k2 * H2 * H2 / 16 * std::cosh(kd) * (2 + std::cosh(2 * kd)) / std::pow(std::sinh(kd), 3);
  const sph::TargetWave w2 = sph::TargetWave::make(T2, H2, d, g, true, 0.0);
  const double w2o = 2 * std::numbers::pi / T2;
  const double crest = w2.eta(0.0, 10 * T2), trough = w2.eta(0.0, 10 * T2 + 0.5 * T2);
  EXPECT_NEAR(crest - std::abs(trough), 2 * a2, 1e-12);
  EXPECT_NEAR(crest + std::abs(trough), H2, 1e-12);
  EXPECT_NEAR(w2.eta(0.2, 3.3), 0.5 * H2 * std::cos(w2o * 3.3 - k2 * 0.2) + a2 * std::cos(2 * (w2o * 3.3 - k2 * 0.2)), 1e-15);
}

// The [wavemaker] keys: off by default, resolved defaults, the bed's reach, bad input named.
TEST(Absorption, CaseKeys) {
  const cases::CaseConfig plain = surfsph::testing::load_project_case("sf05.toml", {"wavemaker.absorption=false"});
  EXPECT_FALSE(plain.wavemaker.absorption);
  const sph::PistonMotion m = sph::PistonMotion::make(plain.wavemaker.period, plain.wavemaker.height, plain.wavemaker.depth, 9.81,
                                                      plain.wavemaker.second_order, plain.wavemaker.ramp_periods);
  EXPECT_EQ(plain.geometry.paddle_reach, m.max_excursion());
  const cases::CaseConfig c = surfsph::testing::load_project_case("sf05.toml");
  const cases::WavemakerConfig& w = c.wavemaker;
  ASSERT_TRUE(w.absorption);
  EXPECT_EQ(w.absorption_gauge, 0.1);
  EXPECT_NEAR(w.absorption_filter_time, 0.1 / std::sqrt(9.81 * 0.34), 1e-12);
  EXPECT_NEAR(w.absorption_drift_time, 5 * 2.42, 1e-12);
  EXPECT_EQ(w.absorption_max_offset, m.max_excursion());
  EXPECT_EQ(w.absorption_interval, 0.01);
  EXPECT_NEAR(c.geometry.paddle_reach, 2 * m.max_excursion(), 1e-15);  // the bed behind the paddle reaches the correction too
  const cases::CaseConfig set = surfsph::testing::load_project_case(
      "sf05.toml", {"wavemaker.absorption_gauge=0.2", "wavemaker.absorption_filter_time=0", "wavemaker.absorption_max_offset=0.05"});
  EXPECT_EQ(set.wavemaker.absorption_filter_time, 0.0);
  EXPECT_NEAR(set.geometry.paddle_reach, m.max_excursion() + 0.05, 1e-15);
  auto rejects = [](const std::vector<std::string>& sets, const std::string& key, const std::string& why) {
    try {
      surfsph::testing::load_project_case("sf05.toml", sets);
      ADD_FAILURE() << "accepted: " << sets.back();
    } catch (const cases::CaseError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("key '" + key + "'"), std::string::npos) << msg;
      EXPECT_NE(msg.find(why), std::string::npos) << msg;
    }
  };
  rejects({"wavemaker.absorption_drift_time=1.0"}, "wavemaker.absorption_drift_time", "must be in [2.42");
  rejects({"wavemaker.absorption_gauge=0.01"}, "wavemaker.absorption_gauge", "must be in [0.02");  // dx = 10 mm
  rejects({"wavemaker.absorption_filter_time=-1"}, "wavemaker.absorption_filter_time", "must be in [0");
  rejects({"wavemaker.absorption_max_offset=0"}, "wavemaker.absorption_max_offset", "must be in");
  rejects({"wavemaker.absorption_interval=1.0"}, "wavemaker.absorption_interval", "must be in");
  rejects({"wavemaker.absorption=1"}, "wavemaker.absorption", "must be true or false");
  rejects({"wavemaker.absorption=false", "wavemaker.absorption_gauge=0.2"}, "wavemaker.absorption_gauge", "applies only with absorption = true");
}
