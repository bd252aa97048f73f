// From a Ship (data) to the plant that moves it: the one place that knows every model, so a new
// ship reaches simulate(), the batch evaluator, the tuners and every program without a special case.
#pragma once

#include <array>
#include <cmath>
#include <type_traits>
#include <utility>
#include <vector>

#include "guidance/nomoto_plant.hpp"
#include "guidance/route.hpp"
#include "guidance/ship.hpp"
#include "guidance/ships/mariner_nonlinear.hpp"
#include "guidance/ships/mmg.hpp"
#include "guidance/ships/three_dof_plant.hpp"

namespace guidance {

using MarinerNonlinearPlant = ThreeDofPlant<MarinerNonlinear>;
using MmgPlant = ThreeDofPlant<MmgModel>;

// Calls f(plant) with the ship's plant (NomotoPlant, MarinerNonlinearPlant or MmgPlant) and
// returns what f returns; f is a generic lambda, instantiated once per model.
// The plant of a ship whose model is known by type (one overload per model).
inline NomotoPlant plant_for(const Ship& ship, std::type_identity<NomotoPlant>) { return NomotoPlant(ship); }
inline MarinerNonlinearPlant plant_for(const Ship& ship, std::type_identity<MarinerNonlinearPlant>) {
  return MarinerNonlinearPlant(MarinerNonlinear(ship.length_m, ship.speed_mps), ship);
}
inline MmgPlant plant_for(const Ship& ship, std::type_identity<MmgPlant>) {
  return MmgPlant(MmgModel(ship.mmg, ship.length_m, ship.speed_mps), ship);
}

template <class F>
decltype(auto) with_plant(const Ship& ship, F&& f) {
  switch (ship.model) {
    case ShipModel::mariner_nonlinear:
      return f(plant_for(ship, std::type_identity<MarinerNonlinearPlant>{}));
    case ShipModel::mmg:
      return f(plant_for(ship, std::type_identity<MmgPlant>{}));
    case ShipModel::nomoto:
      break;
  }
  return f(plant_for(ship, std::type_identity<NomotoPlant>{}));
}

// The same ship commanded to another speed U (a route leg's speed):
// - Nomoto: K and T scale so that the non-dimensional K' = K L/U and T' = T U/L stay (the usual
//   assumption for a ship whose hull does not change; Fossen 2021, sec. 7.2); the speed changes at once.
// - nonlinear Mariner: mariner.m's nominal speed U0 (its third argument); the surge equation balances there.
// - MMG: the propeller revolutions of the straight run at U, solved again; the ship accelerates or
//   slows to it through its surge equation.
inline Ship ship_at_speed(const Ship& ship, double speed_mps) {
  Ship s = ship;
  s.speed_mps = speed_mps;
  if (ship.model == ShipModel::nomoto) {
    s.nomoto_K_per_s = ship.nomoto_K_per_s * speed_mps / ship.speed_mps;
    s.nomoto_T_s = ship.nomoto_T_s * ship.speed_mps / speed_mps;
  }
  return s;
}

// One plant per route leg when the route commands a speed per leg; empty otherwise (the ship's own
// plant drives every leg). Only for the ship models plant_for knows.
template <class Plant>
std::vector<Plant> plants_per_leg(const Ship& ship, const Route& route) {
  std::vector<Plant> out;
  if constexpr (requires { plant_for(ship, std::type_identity<Plant>{}); }) {
    out.reserve(route.leg_speeds_mps.size());
    for (double u : route.leg_speeds_mps) out.push_back(plant_for(ship_at_speed(ship, u), std::type_identity<Plant>{}));
  }
  return out;
}

// The first-order Nomoto ship that a ship's sway-yaw dynamics reduce to for small rudder angles
// about its straight-run trim: r/delta = K (1 + T3 s) / ((1 + T1 s)(1 + T2 s)), T = T1 + T2 - T3
// (Nomoto's first-order approximation). For the Nomoto model it is the model itself; for a 3-DOF
// model it comes from the Jacobian of its accelerations in (v, r, delta) at the trim, with the
// surge speed held at the trim (the classic linear sway-yaw model). The derivatives are one-sided,
// toward a starboard turn (v < 0, r > 0, delta > 0), second order (Richardson): the MMG method
// switches gamma_R and C_2 with the sign of the drift, so its straight run has one Jacobian per
// side (KVLCC2 is course-stable to starboard, unstable to port) and central differences would
// average them into a meaningless one.
struct NomotoEquivalent {
  double K_per_s;  // static yaw-rate gain [1/s]
  double T_s;      // equivalent first-order time constant T1 + T2 - T3 [s]
  double T1_s, T2_s, T3_s;  // second-order time constants [s] (T1 = T, T2 = T3 = 0 for a Nomoto ship)
};

namespace detail {
template <class Model>
NomotoEquivalent linearise_sway_yaw(const Model& m) {
  const StraightTrim tr = m.straight_trim();
  // Steps scaled to each variable: sway and yaw rate of a ship at speed U, rudder in radians.
  const double U = std::hypot(tr.u_mps, tr.v_mps);
  const std::array<double, 3> base{tr.v_mps, 0.0, tr.delta_rad};
  const std::array<double, 3> h{-1e-4 * U, 1e-6 * U, 1e-5};  // signed: toward a starboard turn
  double J[2][3];  // rows (v', r'), columns (v, r, delta)
  const BodyRates<double> f0 = m.accel(tr.u_mps, base[0], base[1], base[2]);
  for (int j = 0; j < 3; ++j) {
    auto at = [&](double frac) {
      std::array<double, 3> p = base;
      p[j] += frac * h[j];
      return m.accel(tr.u_mps, p[0], p[1], p[2]);
    };
    const BodyRates<double> half = at(0.5), full = at(1.0);
    J[0][j] = (4.0 * half.v_dot - full.v_dot - 3.0 * f0.v_dot) / h[j];
    J[1][j] = (4.0 * half.r_dot - full.r_dot - 3.0 * f0.r_dot) / h[j];
  }
  const double a11 = J[0][0], a12 = J[0][1], a21 = J[1][0], a22 = J[1][1], b1 = J[0][2], b2 = J[1][2];
  const double det = a11 * a22 - a12 * a21, tr_a = a11 + a22;
  const double num0 = a21 * b1 - a11 * b2;  // numerator of r/delta at s = 0, times det
  NomotoEquivalent e{};
  e.K_per_s = num0 / det;
  const double sum = -tr_a / det, prod = 1.0 / det;  // T1 + T2, T1*T2
  const double disc = std::sqrt(std::max(0.0, sum * sum - 4.0 * prod));
  e.T1_s = 0.5 * (sum + disc);
  e.T2_s = 0.5 * (sum - disc);
  e.T3_s = b2 / num0;
  e.T_s = sum - e.T3_s;
  return e;
}
}  // namespace detail

inline NomotoEquivalent nomoto_equivalent(const Ship& ship) {
  switch (ship.model) {
    case ShipModel::mariner_nonlinear:
      return detail::linearise_sway_yaw(MarinerNonlinear(ship.length_m, ship.speed_mps));
    case ShipModel::mmg:
      return detail::linearise_sway_yaw(MmgModel(ship.mmg, ship.length_m, ship.speed_mps));
    case ShipModel::nomoto:
      break;
  }
  return {ship.nomoto_K_per_s, ship.nomoto_T_s, ship.nomoto_T_s, 0.0, 0.0};
}

}  // namespace guidance
