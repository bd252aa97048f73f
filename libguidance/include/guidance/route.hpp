// Routes of straight legs between way-points, and the path-relative errors on them.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace guidance {

struct Waypoint {
  double north_m = 0.0;  // x [m]
  double east_m = 0.0;   // y [m]
};

// When the ship leaves a leg for the next (Fossen 2021, sec. 12.4.1).
enum class WaypointSwitching {
  along_track,  // when the along-track distance to the leg's end falls to switch_distance_m
  circle,       // when the ship is within acceptance_radius_m of the leg's end (circle of acceptance);
                // a ship that misses the circle stays on the leg, as the rule says
};

struct Route {
  std::vector<Waypoint> waypoints{{0.0, 0.0}, {20000.0, 0.0}};  // at least two, consecutive ones distinct
  WaypointSwitching switching = WaypointSwitching::along_track;  // the leg-switching rule
  double switch_distance_m = 0.0;  // along_track: switch when this far (along the leg) from its end [m]
  double acceptance_radius_m = std::numeric_limits<double>::quiet_NaN();  // circle: radius [m]; NaN = 2 ship lengths
  std::vector<double> leg_speeds_mps;  // commanded speed per leg [m/s], one per leg; empty = the ship's speed throughout
};

// The acceptance radius a route uses: its own, or two ship lengths (Fossen 2021's rule of thumb).
inline double acceptance_radius(const Route& route, double ship_length_m) {
  return std::isnan(route.acceptance_radius_m) ? 2.0 * ship_length_m : route.acceptance_radius_m;
}

// The leg-switching rule with its distance resolved (along-track distance or acceptance radius).
struct LegSwitch {
  WaypointSwitching rule = WaypointSwitching::along_track;
  double distance_m = 0.0;  // switch_distance_m (along_track) or the acceptance radius (circle) [m]
};

inline LegSwitch leg_switch(const Route& route, double ship_length_m) {
  if (route.switching == WaypointSwitching::circle) return {WaypointSwitching::circle, acceptance_radius(route, ship_length_m)};
  return {WaypointSwitching::along_track, route.switch_distance_m};
}

// One leg, precomputed: start point, course and its sine/cosine, length.
struct Leg {
  double x0, y0;   // start way-point [m]
  double course;   // chi_p = atan2(dy, dx) [rad]
  double sin_c, cos_c;
  double length;   // [m]
};

inline std::vector<Leg> make_legs(const Route& route) {
  std::vector<Leg> legs;
  for (std::size_t i = 0; i + 1 < route.waypoints.size(); ++i) {
    const Waypoint& a = route.waypoints[i];
    const Waypoint& b = route.waypoints[i + 1];
    const double dx = b.north_m - a.north_m;
    const double dy = b.east_m - a.east_m;
    const double c = std::atan2(dy, dx);
    legs.push_back({a.north_m, a.east_m, c, std::sin(c), std::cos(c), std::hypot(dx, dy)});
  }
  return legs;
}

// Path-fixed errors of a position on a leg (seed 001 eq. 8-10, 16).
template <class S>
struct PathErrors {
  S along;        // along-track distance from the leg start [m]
  S cross_track;  // Pe, positive when the ship is to starboard of the path [m]
};

template <class S>
PathErrors<S> path_errors(const Leg& leg, const S& x, const S& y) {
  const S dx = x - leg.x0;
  const S dy = y - leg.y0;
  return {dx * leg.cos_c + dy * leg.sin_c, -dx * leg.sin_c + dy * leg.cos_c};
}

// Leg switching rule: leave leg i for i+1 once the along-track distance passes
// length - switch_distance (the foot point reaches the next way-point, or comes
// within switch_distance of it). The last leg is followed beyond its end.
template <class S>
std::size_t active_leg(const std::vector<Leg>& legs, std::size_t current, const S& x, const S& y,
                       double switch_distance) {
  while (current + 1 < legs.size()) {
    const PathErrors<S> e = path_errors(legs[current], x, y);
    if (e.along < legs[current].length - switch_distance) break;
    ++current;
  }
  return current;
}

// The same under either rule. Circle of acceptance: leave leg i once the ship is within the
// radius of its end way-point, (x_end - x)^2 + (y_end - y)^2 <= R^2.
template <class S>
std::size_t active_leg(const std::vector<Leg>& legs, std::size_t current, const S& x, const S& y, const LegSwitch& rule) {
  if (rule.rule == WaypointSwitching::along_track) return active_leg(legs, current, x, y, rule.distance_m);
  const double r2 = rule.distance_m * rule.distance_m;
  while (current + 1 < legs.size()) {
    const S dx = x - legs[current + 1].x0;
    const S dy = y - legs[current + 1].y0;
    if (!(dx * dx + dy * dy <= r2)) break;
    ++current;
  }
  return current;
}

// Signed distance from the route's polyline: the nearest point over every leg (the first leg
// extended backwards, the last one onwards, as the guidance follows them), signed as Pe of the leg
// that holds it (positive to starboard; outside a corner both legs give the same sign). One leg:
// exactly its Pe.
template <class S>
S route_cross_track(const std::vector<Leg>& legs, const S& x, const S& y) {
  using std::abs;
  using std::sqrt;
  const PathErrors<S> e0 = path_errors(legs.front(), x, y);
  if (legs.size() == 1) return e0.cross_track;
  S best_d(0.0), best_signed(0.0);
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const Leg& L = legs[i];
    const PathErrors<S> e = i == 0 ? e0 : path_errors(L, x, y);
    S d;
    if (i > 0 && e.along < 0.0) d = sqrt(e.along * e.along + e.cross_track * e.cross_track);  // before the leg's start
    else if (i + 1 < legs.size() && e.along > L.length) {
      const S over = e.along - L.length;  // past the leg's end
      d = sqrt(over * over + e.cross_track * e.cross_track);
    } else {
      d = abs(e.cross_track);
    }
    if (i == 0 || d < best_d) {
      best_d = d;
      best_signed = e.cross_track < 0.0 ? S(-d) : d;
    }
  }
  return best_signed;
}

}  // namespace guidance
