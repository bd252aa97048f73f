// A 3-DOF surface ship around any manoeuvring model (body_rates.hpp): NED kinematics, an
// earth-fixed irrotational current and the steering gear, so the model is only hydrodynamics.
//
// State (x, y, psi, u, v, r, delta): position north/east of the model's reference point [m],
// heading [rad], surge and sway THROUGH THE WATER [m/s], yaw rate [rad/s], rudder angle [rad].
// A constant, irrotational current leaves the water-relative dynamics unchanged (Fossen 2021,
// sec. 10.3): the model sees (u, v, r) and the kinematics add the current,
//   x' = u cos(psi) - v sin(psi) + Vc_n,   y' = u sin(psi) + v cos(psi) + Vc_e.
// Steering gear: with a servo time constant T_s > 0 (mariner.m: 1 s) the rudder is a state,
//   delta' = clamp((delta_c - delta)/T_s, -rate, rate),
// and the command is only saturated outside; with T_s = 0 the rudder is the command after the
// per-step saturation and rate limit of simulate() (RudderLimits), and delta' = 0.
#pragma once

#include <array>
#include <cmath>
#include <limits>

#include "guidance/angles.hpp"
#include "guidance/current.hpp"
#include "guidance/lane_math.hpp"
#include "guidance/nomoto_plant.hpp"
#include "guidance/ship.hpp"
#include "guidance/ships/body_rates.hpp"

namespace guidance {

template <class Model>
class ThreeDofPlant {
 public:
  static constexpr int kStates = 7;  // x, y, psi, u, v, r, delta
  template <class S>
  using State = std::array<S, kStates>;

  ThreeDofPlant(Model model, const Ship& ship)
      : model_(std::move(model)),
        trim_(model_.straight_trim()),
        servo_s_(ship.rudder_time_constant_s),
        rate_(ship.rudder_rate_max_radps > 0.0 ? ship.rudder_rate_max_radps : std::numeric_limits<double>::infinity()),
        speed_(ship.speed_mps) {}

  // What rk4_step holds over a step: the rudder command and, when it is the rudder itself (no
  // servo) and the model takes them, its sine and cosine, computed once per step, not per stage.
  template <class S>
  struct HeldRudder {
    S delta;
    SinCos<S> trig;
  };
  template <class S>
  static constexpr bool kModelTakesTrig = requires(const Model& m, const S& x, const SinCos<S>& t) { m.accel(x, x, x, x, t); };

  template <class S>
  HeldRudder<S> hold(const S& delta_in) const {
    if constexpr (kModelTakesTrig<S>) {
      if (!has_servo()) return {delta_in, lane_sincos(delta_in)};
    }
    return {delta_in, SinCos<S>{S(0.0), S(1.0)}};  // unused
  }

  // The derivative takes the held rudder and sin and cos of the heading (rk4_step carries them
  // across its stages).
  static constexpr int kHeadingIndex = 2;
  template <class S>
  static const S& heading_angle(const State<S>& s) { return s[2]; }
  template <class S>
  GUIDANCE_ALWAYS_INLINE State<S> derivative(const State<S>& s, const HeldRudder<S>& in, const CurrentModel& current,
                                             const SinCos<S>& heading) const {
    const S& delta_in = in.delta;
    const S& psi = s[2];
    const S& u = s[3];
    const S& v = s[4];
    const S& r = s[5];
    const S delta = has_servo() ? s[6] : delta_in;
    BodyRates<S> a;
    if constexpr (kModelTakesTrig<S>) {
      // One call site of the model (a second would double the inlined physics).
      a = model_.accel(u, v, r, delta, has_servo() ? lane_sincos(delta) : in.trig);
    } else {
      a = model_.accel(u, v, r, delta);
    }
    const CurrentVelocity<S> c = current.evaluate(psi);
    const S& cp = heading.cos;
    const S& sp = heading.sin;
    S ddelta(0.0);
    if (has_servo()) ddelta = clamp_between(S((delta_in - s[6]) / servo_s_), S(-rate_), S(rate_));
    return {u * cp - v * sp + c.north, u * sp + v * cp + c.east, r, a.u_dot, a.v_dot, a.r_dot, ddelta};
  }

  // The straight-run trim unless the initial state says otherwise (u_mps, v_mps given; the
  // rudder at trim unless rudder_at_trim is false).
  template <class S>
  State<S> initial(const InitialState& i) const {
    const double u = std::isnan(i.u_mps) ? trim_.u_mps : i.u_mps;
    const double v = std::isnan(i.v_mps) ? trim_.v_mps : i.v_mps;
    return {S(i.x_m), S(i.y_m), S(i.psi_rad), S(u), S(v), S(i.r_radps), S(initial_rudder(i))};
  }
  double initial_rudder(const InitialState& i) const { return i.rudder_at_trim ? trim_.delta_rad : i.delta_rad; }

  template <class S> static const S& x(const State<S>& s) { return s[0]; }
  template <class S> static const S& y(const State<S>& s) { return s[1]; }
  template <class S> static const S& psi(const State<S>& s) { return s[2]; }
  template <class S> static const S& r(const State<S>& s) { return s[5]; }
  template <class S> S surge_of(const State<S>& s) const { return s[3]; }
  template <class S> S sway_of(const State<S>& s) const { return s[4]; }

  // The speed guidance uses: through the water, U = sqrt(u^2 + v^2) (what a log measures).
  template <class S>
  S guidance_speed(const State<S>& s) const {
    using std::sqrt;
    return sqrt(s[3] * s[3] + s[4] * s[4]);
  }
  // The rudder angle at the ship: the servo's state, or the command the steering gear passed.
  template <class S>
  S rudder(const State<S>& s, const S& applied) const {
    return has_servo() ? s[6] : applied;
  }

  bool has_servo() const { return servo_s_ > 0.0; }
  double speed_mps() const { return speed_; }  // the approach speed U0 (nominal)
  const StraightTrim& trim() const { return trim_; }
  const Model& model() const { return model_; }

 private:
  Model model_;
  StraightTrim trim_;
  double servo_s_;
  double rate_;
  double speed_;
};

}  // namespace guidance
