#pragma once
// Particle vorticity with the kernel-gradient correction of Bonet & Lok (1999).
//
// SPEC §2's omega_a = sum_b V_b [w_ab dW/dx_a - u_ab dW/dz_a] is exact for a linear
// velocity field only where the lattice moment B_a = -sum_b V_b F_ab r_ab (x) r_ab (with
// grad_a W_ab = F_ab r_ab) is the identity. On a square lattice at h = 1.3 dx it is not
// (1.1 % off for the cubic spline, 3.3 % for the Wendland kernel), on a disordered set it
// scatters, and at the free surface it is about half. Multiplying the velocity gradient
// by B_a^-1 makes it exact for any linear field on any arrangement:
//   grad u_a = [sum_b V_b (u_b - u_a) grad_a W_ab] B_a^-1,  omega_a = du/dz - dw/dx.
// Where B_a is nearly singular (a lone spray particle: det B < 0.01) the sum is left
// uncorrected.
namespace surfsph::sph {

struct VorticityBonetLok1999 {
  // accumulated over the neighbours b of a
  double gu_x = 0, gu_z = 0, gw_x = 0, gw_z = 0;  // sum V (u_b - u_a) grad W
  double b_xx = 0, b_xz = 0, b_zz = 0;            // B_a

  void add(double V_b, double F, double rx, double rz, double du_ba, double dw_ba) {
    const double gx = F * rx, gz = F * rz;
    gu_x += V_b * du_ba * gx; gu_z += V_b * du_ba * gz;
    gw_x += V_b * dw_ba * gx; gw_z += V_b * dw_ba * gz;
    b_xx -= V_b * gx * rx; b_xz -= V_b * gx * rz; b_zz -= V_b * gz * rz;
  }
  double omega() const {
    const double det = b_xx * b_zz - b_xz * b_xz;
    if (!(det > 0.01)) return gu_z - gw_x;
    // rows times B^-1 (B symmetric): (g_x, g_z) B^-1 = (g_x b_zz - g_z b_xz, g_z b_xx - g_x b_xz) / det
    const double du_dz = (gu_z * b_xx - gu_x * b_xz) / det;
    const double dw_dx = (gw_x * b_zz - gw_z * b_xz) / det;
    return du_dz - dw_dx;
  }
};

}  // namespace surfsph::sph
