#include "sph/verlet_integrator.hpp"

namespace surfsph::sph {

double VerletIntegrator::step(Particles& P, grid::CellList& cells, Scheme& scheme, double t, std::int64_t step_index,
                              const Paddle* paddle) {
  const int n = static_cast<int>(P.size());
  const double dt = evaluate(P, cells, scheme);  // sorts P, and the state n-1 with it
  const bool euler = !carries(P, 3) || (cfg_.verlet_euler_steps > 0 && step_index % cfg_.verlet_euler_steps == 0);
  P.carried.resize(3);
  for (auto& v : P.carried) v.resize(n);
  double *u_prev = P.carried[0].data(), *w_prev = P.carried[1].data(), *rho_prev = P.carried[2].data();
  for (auto* v : {&s0_.x, &s0_.z, &s0_.u, &s0_.w, &s0_.rho}) v->resize(n);
  const double k = euler ? dt : 2.0 * dt, half_dt2 = 0.5 * dt * dt;
  const bool walls_evolve = scheme.wall_density_evolves();
  const Rates& R = rates_;
  // the paddle's motion once per stage, not once per paddle particle (a sea sums hundreds of components)
  const double paddle_x_dt = paddle ? paddle->position(t + dt) : 0.0, paddle_u_dt = paddle ? paddle->velocity(t + dt) : 0.0;
#pragma omp parallel for schedule(static)
  for (int a = 0; a < n; ++a) {
    const double u = P.u[a], w = P.w[a], rho = P.rho[a];
    s0_.x[a] = P.x[a]; s0_.z[a] = P.z[a]; s0_.u[a] = u; s0_.w[a] = w; s0_.rho[a] = rho;
    // the base of the kick: step n-1 (leapfrog over 2 dt) or step n (Euler over dt)
    const double u_base = euler ? u : u_prev[a], w_base = euler ? w : w_prev[a], rho_base = euler ? rho : rho_prev[a];
    u_prev[a] = u; w_prev[a] = w; rho_prev[a] = rho;
    if (P.kind[a] == Kind::fluid) {
      P.x[a] += dt * (u + R.xu[a]) + half_dt2 * R.ax[a];
      P.z[a] += dt * (w + R.xw[a]) + half_dt2 * R.az[a];
      P.u[a] = u_base + k * R.ax[a];
      P.w[a] = w_base + k * R.az[a];
      P.rho[a] = rho_base + k * R.drho[a];
    } else if (P.kind[a] == Kind::wall) {
      if (walls_evolve) P.rho[a] = wall_rho(rho_base + k * R.drho[a]);
      if (paddle && P.moving[a]) { P.x[a] = P.rest_x[a] + paddle_x_dt; P.u[a] = paddle_u_dt; }
    }
  }
  return dt;
}

void VerletIntegrator::scale_carried_velocities(Particles& P, double factor) const {
  // step n-1's velocities too, or the leapfrog from them would undo half the damping
  if (!carries(P, 3)) return;
  for (std::size_t a = 0; a < P.size(); ++a)
    if (P.kind[a] == Kind::fluid) { P.carried[0][a] *= factor; P.carried[1][a] *= factor; }
}

}  // namespace surfsph::sph
