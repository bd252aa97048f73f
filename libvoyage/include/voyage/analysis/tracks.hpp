// Tracks on a common clock: one for the own ship, one per target MMSI, in a local tangent plane.
//
// - Positions go from WGS84 to a local north-east plane with GeographicLib's LocalCartesian
//   (origin: the own ship's first fix), so ranges and bearings are metres and radians.
// - Raw points are sorted by time (stable: equal times keep their input order); a point at the same
//   time as the one before is a duplicate (dropped, counted); a point whose implied speed from the
//   last kept point exceeds max_speed_mps is an outlier (dropped, counted).
// - A gap longer than max_gap_s between kept points splits the track into segments; nothing is
//   interpolated across a gap. Each segment is resampled at the clock t = k*step_s (whole multiples
//   of step_s in UTC seconds) that falls inside it: position linearly, SOG linearly, COG and heading
//   along the shorter arc. A missing SOG/COG is taken from the positions either side.
// - Own ship: the GPS fixes (RMC, GGA, GLL) with the heading observations resampled onto the same
//   clock (within max_gap_s of a heading observation, else NaN); the VDO reports when the log has no
//   GPS fix. Targets: AIS position reports (VDM), one track per MMSI, with the static data.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "voyage/analysis/observations.hpp"

namespace voyage::analysis {

// WGS84 to a local north-east plane about an origin (GeographicLib::LocalCartesian, height 0).
class LocalFrame {
 public:
  LocalFrame(double origin_lat_deg, double origin_lon_deg);
  ~LocalFrame();
  LocalFrame(const LocalFrame&);
  LocalFrame& operator=(const LocalFrame&);
  struct NorthEast {
    double north_m, east_m;
  };
  NorthEast to_local(double lat_deg, double lon_deg) const;
  struct LatLon {
    double lat_deg, lon_deg;
  };
  LatLon to_geodetic(double north_m, double east_m) const;
  double origin_lat_deg() const { return lat0_; }
  double origin_lon_deg() const { return lon0_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double lat0_, lon0_;
};

struct RawPoint {
  UtcSeconds t = 0.0;
  double lat_deg = 0.0, lon_deg = 0.0;
  double sog_mps = kNaN, cog_rad = kNaN, heading_rad = kNaN;
};

struct TrackSample {
  UtcSeconds t = 0.0;
  double north_m = 0.0, east_m = 0.0;
  double sog_mps = 0.0;
  double cog_rad = 0.0;       // [0, 2pi)
  double heading_rad = kNaN;  // [0, 2pi); NaN when the source has none
};

struct TrackSegment {
  std::vector<TrackSample> samples;  // consecutive clock ticks, step_s apart
};

struct TrackCounts {
  std::uint64_t raw = 0;         // points given
  std::uint64_t duplicates = 0;  // dropped: same time as the point before
  std::uint64_t outliers = 0;    // dropped: implied speed above max_speed_mps
  std::uint64_t gaps = 0;        // gaps longer than max_gap_s (segments - 1)
  std::uint64_t segments = 0;    // segments on the clock
  std::uint64_t samples = 0;     // clock ticks in them (both kept when the track is thinned)
};

// A vertex of an outline: where and when, no more (a day's outlines are 4 million of them).
struct TrackVertex {
  UtcSeconds t = 0.0;
  double north_m = 0.0, east_m = 0.0;
};

// A segment drawn with fewer vertices: its samples at every k-th tick and its last (not
// consecutive ticks: for maps and plots, not for sample_at).
struct TrackOutline {
  std::vector<TrackVertex> vertices;
  std::size_t samples = 0;  // clock ticks of the segment it stands for
};

struct Track {
  std::uint32_t mmsi = 0;        // 0 for an own ship known only from its GPS
  bool own = false;
  std::vector<TrackSegment> segments;
  TrackCounts counts;
  std::optional<AisStatic> statics;
  std::string source;            // "GPS (RMC, GGA)", "AIS VDO", "AIS VDM"
  // A thinned track (thin_track): segments is empty and this is the track for drawing. Empty
  // otherwise.
  std::vector<TrackOutline> outline;
  // A trimmed track (trim_track): its samples at every plot_every-th tick of each segment as it
  // was, what track.png draws (tracks_plot_data). Empty otherwise.
  std::vector<TrackOutline> plot;
};

// Replaces the track's segments by their outline, one vertex per `every` ticks and each segment's
// last (what tracks.geojson draws of a target). voyage analyse thins every target that has no
// encounter as soon as it is built, so that a day of 500 targets does not hold 43 million samples.
void thin_track(Track& track, std::size_t every = 10);
// Keeps of the track's samples only those within the spans [from, to] (inclusive; its
// encounters), the segments cut there, and draws the rest into `plot` first: each segment's
// samples at ticks 0, plot_every, 2 plot_every, ... (not its last). voyage analyse trims a target
// it met, so that a day-long target does not hold 86 400 samples for a 20-minute encounter.
void trim_track(Track& track, const std::vector<std::pair<UtcSeconds, UtcSeconds>>& spans, std::size_t plot_every = 5);
// One segment's outline: its samples at ticks 0, every, 2 every, ... with the last in place of the
// final one short of it.
TrackOutline outline_of(const TrackSegment& segment, std::size_t every);

struct TrackOptions {
  double step_s = 1.0;            // the common clock's step [s]
  double max_gap_s = 60.0;        // no interpolation across a longer gap between points [s]
  double own_max_gap_s = 10.0;    // the same for the own ship's GPS (1 Hz or faster) [s]
  double max_speed_mps = 30.0;    // implied speed above this is an outlier (about 58 kn) [m/s]
};

// One track from raw points (any order). `own` only labels it.
Track build_track(std::vector<RawPoint> points, const LocalFrame& frame, double max_gap_s, const TrackOptions& options);

struct Tracks {
  std::optional<LocalFrame> frame;  // empty when the log has no own-ship position at all
  Track own;
  std::vector<Track> targets;       // by MMSI, ascending; the own ship's MMSI is never a target
  std::vector<std::string> notes;   // what was missing, chosen or dropped, for the report
};

// Called with each target's track as soon as it is built, before it is stored, with the local
// frame and the own track already complete: a caller may find its encounters there and thin or
// trim it. Targets are built on several threads: the hook is called once per target, for
// different targets at the same time and in no set order, so it must be thread-safe.
using TargetHook = std::function<void(const LocalFrame& frame, const Track& own, Track& target)>;

// The own ship (MMSI `own_mmsi`, else the VDO sender) and every other MMSI's track. When the
// reports were spilled (obs.ais_spill), the targets are built one bucket at a time, from the
// files. Targets are built on `threads` OpenMP threads (0 = OpenMP's default); the result
// (tracks by ascending MMSI, notes) is the same for any number.
Tracks build_tracks(const Observations& obs, std::optional<std::uint32_t> own_mmsi, const TrackOptions& options,
                    const TargetHook& on_target = {}, int threads = 0);

// The sample of `track` at clock time t (exact tick), if a segment holds it.
const TrackSample* sample_at(const Track& track, UtcSeconds t, double step_s);

}  // namespace voyage::analysis
