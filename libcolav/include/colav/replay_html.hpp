// A self-contained HTML page replaying an encounter: inline SVG, inline CSS and a small inline
// script (no network, no fonts, no external resources), so the page can be mailed, archived next
// to the PNGs and opened years later. Ships are hull polygons to scale turned to their heading,
// with their tracks, ring and domain outlines, the CPA line, a time slider with play/pause, a
// scale bar and a north arrow. The SVG as written already shows the first frame, so the page is
// readable (and a screenshot is not blank) without running the script.
//
// Coordinates: the SVG's user unit is the metre, svg_x = east, svg_y = -north (east to the right,
// north up). Times in seconds, headings in radians clockwise from north; degrees appear only in
// labels. Same input -> byte-identical page (fixed-precision numbers, no clock, no locale).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "colav/domain.hpp"
#include "colav/safe_guard_ring.hpp"
#include "colav/vec2.hpp"

namespace colav {

// One fix of a ship: where it is and where its bow points at time t_s.
struct ReplaySample {
  double t_s = 0.0;
  double north_m = 0.0;
  double east_m = 0.0;
  double heading_rad = 0.0;  // clockwise from north; the hull is drawn along it
};

struct ReplayShip {
  std::string name;                 // shown next to the hull and in the key (HTML-escaped)
  double length_m = 100.0;          // hull drawn to scale: > 0
  double beam_m = 16.0;             // > 0
  std::string colour;               // any CSS colour (an escaped attribute); empty: by index
                                    // from a fixed palette (blue, red, green, ...)
  // Strictly increasing in t_s. Samples with a non-finite field are dropped (and counted in the
  // page), never written: NaN or inf must not reach the script.
  std::vector<ReplaySample> track;
};

// An outline (a ring, a domain, a limit area) drawn as a closed polygon.
//  - ship >= 0, rotate_with_heading: points in that ship's body frame, Vec2{ahead, starboard}
//    (`north` = metres ahead of the ship's position, `east` = metres to starboard).
//  - ship >= 0, !rotate_with_heading: points are north/east offsets from the ship's position; the
//    outline moves with the ship but keeps its orientation (the Safe-Guard Ring, stretched along
//    the target's course when it was built).
//  - ship == -1: points are earth-fixed north/east positions (an area, a waypoint circle).
struct ReplayShape {
  std::string label;     // tooltip and key entry
  std::vector<Vec2> outline;
  int ship = -1;         // index into Replay::ships, or -1 for earth-fixed
  bool rotate_with_heading = false;
  std::string colour;    // empty: the ship's colour (grey when earth-fixed)
  bool dashed = false;
  // Shown only while from <= t <= to (either end open when empty): e.g. the ring at the CPA.
  std::optional<double> visible_from_s;
  std::optional<double> visible_to_s;
};

// The closest point of approach: a line between the two ships' positions at the CPA time.
struct ReplayCpa {
  double t_s = 0.0;
  Vec2 own_m;     // own ship's position at t_s (earth-fixed)
  Vec2 target_m;  // target's position at t_s (earth-fixed)
  std::string label = "CPA";
};

struct Replay {
  std::string title;
  // The case figures, shown in a key/value table beside the picture (HTML-escaped).
  std::vector<std::pair<std::string, std::string>> legend;
  std::vector<ReplayShip> ships;  // at least one
  std::vector<ReplayShape> shapes;
  std::optional<ReplayCpa> cpa;
  // The closest approaches of the other targets (several-target encounters): drawn like `cpa` and
  // highlighted at their time, without the slider mark and the button, which stay the main one's.
  std::vector<ReplayCpa> other_cpas;
};

enum class ReplayView {
  earth_fixed,  // the chart: every ship moves
  own_centred,  // relative motion: the own ship stays at the centre, north up
};

struct ReplayOptions {
  ReplayView view = ReplayView::earth_fixed;
  std::size_t own_ship = 0;  // which ship is "own" (the centre of own_centred, one end of the CPA)
  int width_px = 900;        // size of the picture; 200..4000
  int height_px = 700;
  // Slider steps, and the most samples kept per ship (more than one per frame cannot be seen;
  // thinning keeps the first and last and is counted in the page). 2..100000.
  std::size_t max_frames = 1200;
  int decimals = 1;          // decimal places of positions (m) and times (s) in the page; 0..6
  double margin = 0.06;      // empty border as a fraction of the picture; [0, 0.4)
};

// The whole page. Throws std::invalid_argument for: no ships; a ship with an empty track or no
// finite sample, or times not strictly increasing (the message names the ship and the sample
// index); a non-finite or non-positive length or beam; a shape naming a ship that does not exist;
// a non-finite CPA; own_ship out of range; options out of range.
std::string replay_html(const Replay& replay, const ReplayOptions& options = {});

// Outline helpers for ReplayShape::outline.
// The Safe-Guard Ring's outer boundary as north/east offsets from its centre (use with
// rotate_with_heading = false and ship = the target). Built with course_rad = 0 it is in the body
// frame instead (rotate_with_heading = true: stretched along the target's current heading).
std::vector<Vec2> safe_guard_ring_outline(const SafeGuardRing& ring, int points = 180);
// A domain's boundary in the carrying ship's body frame (rotate_with_heading = true).
std::vector<Vec2> domain_outline(const Domain& domain, int points = 360);
// A circle of radius_m about the origin (the ring's limit area, a fixed-distance circle).
std::vector<Vec2> circle_outline(double radius_m, int points = 90);

}  // namespace colav
