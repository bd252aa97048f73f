// Routes of straight legs between way-points, and the path-relative errors on them.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace guidance {

struct Waypoint {
  double north_m = 0.0;  // x [m]
  double east_m = 0.0;   // y [m]
};

struct Route {
  std::vector<Waypoint> waypoints{{0.0, 0.0}, {20000.0, 0.0}};  // at least two, consecutive ones distinct
  double switch_distance_m = 0.0;  // switch legs when the along-track distance to the leg's end falls to this [m]
};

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

}  // namespace guidance
