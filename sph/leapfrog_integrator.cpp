#include "sph/leapfrog_integrator.hpp"

namespace surfsph::sph {

namespace {
enum Carried { ax, az, drho, xu, xw, count };
}

// The rates of the evaluation just made, and the step they allow, into P for the next step.
// (swapped: the next evaluation writes every entry of the arrays rates_ gets back)
void LeapfrogIntegrator::carry(Particles& P, double dt) {
  P.carried.resize(count);
  P.carried[ax].swap(rates_.ax); P.carried[az].swap(rates_.az); P.carried[drho].swap(rates_.drho);
  P.carried[xu].swap(rates_.xu); P.carried[xw].swap(rates_.xw);
  P.carried_dt = dt;
}

double LeapfrogIntegrator::step(Particles& P, grid::CellList& cells, Scheme& scheme, double t, std::int64_t,
                                const Paddle* paddle) {
  if (!carries(P, count) || !(P.carried_dt > 0)) carry(P, evaluate(P, cells, scheme));
  const int n = static_cast<int>(P.size());
  const double dt = P.carried_dt, half = 0.5 * dt;
  const bool walls_evolve = scheme.wall_density_evolves();
  for (auto* v : {&s0_.x, &s0_.z, &s0_.u, &s0_.w, &s0_.rho}) v->resize(n);
  for (auto* v : {&u_half_, &w_half_, &rho_half_}) v->resize(n);
  {
    const double *Ax = P.carried[ax].data(), *Az = P.carried[az].data(), *Dr = P.carried[drho].data();
    const double *Xu = P.carried[xu].data(), *Xw = P.carried[xw].data();
    // the paddle's motion once per stage, not once per paddle particle (a sea sums hundreds of components)
    const double paddle_x_dt = paddle ? paddle->position(t + dt) : 0.0, paddle_u_dt = paddle ? paddle->velocity(t + dt) : 0.0;
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) {
      s0_.x[a] = P.x[a]; s0_.z[a] = P.z[a]; s0_.u[a] = P.u[a]; s0_.w[a] = P.w[a]; s0_.rho[a] = P.rho[a];
      if (P.kind[a] == Kind::fluid) {
        u_half_[a] = P.u[a] + half * Ax[a];
        w_half_[a] = P.w[a] + half * Az[a];
        rho_half_[a] = P.rho[a] + half * Dr[a];
        P.x[a] += dt * (u_half_[a] + Xu[a]);
        P.z[a] += dt * (w_half_[a] + Xw[a]);
        P.u[a] = u_half_[a] + half * Ax[a];
        P.w[a] = w_half_[a] + half * Az[a];
        P.rho[a] = rho_half_[a] + half * Dr[a];
      } else if (P.kind[a] == Kind::wall) {
        rho_half_[a] = walls_evolve ? wall_rho(P.rho[a] + half * Dr[a]) : P.rho[a];
        if (walls_evolve) P.rho[a] = wall_rho(rho_half_[a] + half * Dr[a]);
        if (paddle && P.moving[a]) { P.x[a] = P.rest_x[a] + paddle_x_dt; P.u[a] = paddle_u_dt; }
      }
    }
  }
  const double dt_next = evaluate(P, cells, scheme);
  if (resorted_)
    for (auto* v : {&s0_.x, &s0_.z, &s0_.u, &s0_.w, &s0_.rho, &u_half_, &w_half_, &rho_half_}) permute_array(*v, order_, scratch_);
  const Rates& R = rates_;
#pragma omp parallel for schedule(static)
  for (int a = 0; a < n; ++a) {
    if (P.kind[a] == Kind::fluid) {
      P.u[a] = u_half_[a] + half * R.ax[a];
      P.w[a] = w_half_[a] + half * R.az[a];
      P.rho[a] = rho_half_[a] + half * R.drho[a];
    } else if (P.kind[a] == Kind::wall && walls_evolve) {
      P.rho[a] = wall_rho(rho_half_[a] + half * R.drho[a]);
    }
  }
  carry(P, dt_next);
  return dt;
}

}  // namespace surfsph::sph
