// Tait equation of state: round trip, sound speed and internal energy as derivatives.
#include <gtest/gtest.h>

#include "sph/eos_tait.hpp"

using surfsph::sph::TaitEos;

TEST(TaitEos, PressureDensityRoundTrip) {
  const TaitEos eos(1000.0, 18.26);
  EXPECT_DOUBLE_EQ(eos.pressure(1000.0), 0.0);
  for (double p : {-1e3, 0.0, 10.0, 3335.4, 5e4, 2e5}) EXPECT_NEAR(eos.pressure(eos.density(p)), p, 1e-9 * (1 + std::abs(p)));
  for (double rho : {990.0, 1000.0, 1003.3, 1030.0}) EXPECT_NEAR(eos.density(eos.pressure(rho)), rho, 1e-10 * rho);
}

TEST(TaitEos, SoundSpeedAndInternalEnergyAreDerivatives) {
  const TaitEos eos(1000.0, 34.3);
  EXPECT_DOUBLE_EQ(eos.sound_speed(1000.0), 34.3);
  EXPECT_DOUBLE_EQ(eos.internal_energy(1000.0), 0.0);
  for (double rho : {995.0, 1001.0, 1010.0}) {
    const double d = 1e-4;
    const double dp = (eos.pressure(rho + d) - eos.pressure(rho - d)) / (2 * d);
    EXPECT_NEAR(std::sqrt(dp), eos.sound_speed(rho), 1e-6 * eos.sound_speed(rho));
    const double de = (eos.internal_energy(rho + d) - eos.internal_energy(rho - d)) / (2 * d);
    EXPECT_NEAR(de, eos.pressure(rho) / (rho * rho), 1e-7 * (1 + std::abs(eos.pressure(rho) / (rho * rho))));
  }
}

TEST(TaitEos, GeneralGammaMatchesTheGamma7FastPath) {
  const TaitEos e7(1000.0, 20.0, 7.0), e7b(1000.0, 20.0, 7.0 + 1e-12);
  for (double rho : {990.0, 1000.0, 1020.0}) EXPECT_NEAR(e7.pressure(rho), e7b.pressure(rho), 1e-6 * (1 + std::abs(e7.pressure(rho))));
}

// The solver's SIMD derive calls pressure7 / sound_speed7 directly; everything else calls
// pressure() / sound_speed(). They must agree to the bit, or a density would have two
// pressures (GCC fused the last product and the - 1 only in the inlined fast path).
TEST(TaitEos, Gamma7HelpersAreBitIdenticalToTheGeneralCalls) {
  volatile double gamma = 7.0;  // a run-time value, as from a case file: no branch folded away
  const TaitEos eos(1000.0, 34.3, gamma);
  for (int k = 0; k <= 2000; ++k) {
    const double rho = 980.0 + 0.0213 * k;
    ASSERT_EQ(eos.pressure7(rho), eos.pressure(rho)) << rho;
    ASSERT_EQ(eos.sound_speed7(rho), eos.sound_speed(rho)) << rho;
  }
}
