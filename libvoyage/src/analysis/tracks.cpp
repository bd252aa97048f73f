// Tracks on a common clock (see tracks.hpp).
#include "voyage/analysis/tracks.hpp"

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <GeographicLib/Math.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <stdexcept>
#include <utility>

#include "parallel_for.hpp"

namespace voyage::analysis {

// ---------------------------------------------------------------------------------------------
// LocalFrame

struct LocalFrame::Impl {
  GeographicLib::LocalCartesian lc;
  // For to_geodetic: the origin in earth-centred, earth-fixed coordinates and the frame's east,
  // north and up axes there (the rotation LocalCartesian applies), and WGS84's 1/a^2, 1/b^2.
  double origin[3], east[3], north[3], up[3];
  double w[3];

  Impl(double lat_deg, double lon_deg) : lc(lat_deg, lon_deg, 0.0) {
    const GeographicLib::Geocentric& earth = GeographicLib::Geocentric::WGS84();
    earth.Forward(lat_deg, lon_deg, 0.0, origin[0], origin[1], origin[2]);
    double sp = 0.0, cp = 0.0, sl = 0.0, cl = 0.0;
    GeographicLib::Math::sincosd(lat_deg, sp, cp);
    GeographicLib::Math::sincosd(lon_deg, sl, cl);
    const double e[3] = {-sl, cl, 0.0}, n[3] = {-sp * cl, -sp * sl, cp}, u[3] = {cp * cl, cp * sl, sp};
    const double a = earth.EquatorialRadius(), b = a * (1.0 - earth.Flattening());
    for (int i = 0; i < 3; ++i) {
      east[i] = e[i];
      north[i] = n[i];
      up[i] = u[i];
      w[i] = 1.0 / (i < 2 ? a * a : b * b);
    }
  }
};

LocalFrame::LocalFrame(double origin_lat_deg, double origin_lon_deg)
    : impl_(std::make_unique<Impl>(origin_lat_deg, origin_lon_deg)), lat0_(origin_lat_deg), lon0_(origin_lon_deg) {}

LocalFrame::~LocalFrame() = default;

LocalFrame::LocalFrame(const LocalFrame& other)
    : impl_(std::make_unique<Impl>(*other.impl_)), lat0_(other.lat0_), lon0_(other.lon0_) {}

// No move operations are declared, so impl_ is never null and a plain member copy is safe (also
// for self-assignment).
LocalFrame& LocalFrame::operator=(const LocalFrame& other) {
  *impl_ = *other.impl_;
  lat0_ = other.lat0_;
  lon0_ = other.lon0_;
  return *this;
}

LocalFrame::NorthEast LocalFrame::to_local(double lat_deg, double lon_deg) const {
  double x = 0.0, y = 0.0, z = 0.0;
  impl_->lc.Forward(lat_deg, lon_deg, 0.0, x, y, z);  // x east, y north, z up (z < 0 away from the origin)
  return {y, x};
}

LocalFrame::LatLon LocalFrame::to_geodetic(double north_m, double east_m) const {
  // to_local drops z, so its inverse is the point of the ellipsoid straight below (north, east) in
  // the frame: on the frame's vertical line P0 + z*up, with P0 = origin + east*e + north*n in
  // earth-centred coordinates, the root nearest 0 of the ellipsoid's quadratic
  //   A z^2 + 2 B z + C = 0,  A = up.W.up,  B = P0.W.up,  C = P0.W.P0 - 1,  W = diag(1/a^2, 1/a^2, 1/b^2),
  // taken as z = -C / (B + sqrt(B^2 - A C)) (no cancellation), then one geocentric inverse. Exact
  // up to rounding (C's cancellation costs about 1e-16 of the earth's radius: 1e-9 m); it replaced
  // an iteration of the frame's inverse whose passes grew with the distance from the origin (a
  // day's voyage spent a third of its time there, writing the GeoJSON).
  const Impl& f = *impl_;
  double p0[3];
  for (int i = 0; i < 3; ++i) p0[i] = f.origin[i] + east_m * f.east[i] + north_m * f.north[i];
  double A = 0.0, B = 0.0, C = -1.0;
  for (int i = 0; i < 3; ++i) {
    A += f.up[i] * f.up[i] * f.w[i];
    B += p0[i] * f.up[i] * f.w[i];
    C += p0[i] * p0[i] * f.w[i];
  }
  const double disc = B * B - A * C;
  if (!(disc >= 0.0) || !(B > 0.0)) return {kNaN, kNaN};  // the vertical misses the earth (beyond a quarter of it), or NaN in
  const double z = -C / (B + std::sqrt(disc));
  double lat = 0.0, lon = 0.0, h = 0.0;
  GeographicLib::Geocentric::WGS84().Reverse(p0[0] + z * f.up[0], p0[1] + z * f.up[1], p0[2] + z * f.up[2], lat, lon, h);
  return {lat, lon};
}

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// ---------------------------------------------------------------------------------------------
// Angles and interpolation

// fmod's answer, without the call where the angle is already in [0, 4pi) (every interpolated
// course and heading): a - 2pi is exact there (Sterbenz), as fmod is.
double wrap_2pi(double a) {
  if (a >= 0.0 && a < kTwoPi) return a;
  double r;
  if (a >= kTwoPi && a < 2.0 * kTwoPi) {
    r = a - kTwoPi;
  } else {
    r = std::fmod(a, kTwoPi);
    if (r < 0.0) r += kTwoPi;
  }
  return r >= kTwoPi ? 0.0 : r;  // -tiny + 2pi rounds to 2pi
}

// std::remainder(d, 2pi) (the shorter arc), without the call where |d| < 2pi: d itself on
// [-pi, pi] (the tie at pi keeps the even quotient 0, as remainder does), else d -+ 2pi, exact.
double shorter_arc(double d) {
  constexpr double kPi = std::numbers::pi;
  if (d >= -kPi && d <= kPi) return d;
  if (d > kPi && d < kTwoPi) return d - kTwoPi;
  if (d < -kPi && d > -kTwoPi) return d + kTwoPi;
  return std::remainder(d, kTwoPi);
}

double lerp(double a, double b, double w) { return a + (b - a) * w; }

// Along the shorter arc from a to b; at w = 0 or 1 the end itself, so an exact raw point keeps its
// value even when the other end is missing (NaN).
double lerp_angle(double a, double b, double w) {
  if (w == 0.0) return std::isnan(a) ? kNaN : wrap_2pi(a);
  if (w == 1.0) return std::isnan(b) ? kNaN : wrap_2pi(b);
  if (std::isnan(a) || std::isnan(b)) return kNaN;
  return wrap_2pi(a + w * shorter_arc(b - a));
}

// ---------------------------------------------------------------------------------------------
// One track

void require_positive(double value, const char* name) {
  if (!(value > 0.0)) throw std::invalid_argument(std::string("tracks: ") + name + " must be positive");
}

void check_options(const TrackOptions& o) {
  require_positive(o.step_s, "step_s");
  if (!std::isfinite(o.step_s)) throw std::invalid_argument("tracks: step_s must be finite");
  require_positive(o.max_gap_s, "max_gap_s");
  require_positive(o.own_max_gap_s, "own_max_gap_s");
  require_positive(o.max_speed_mps, "max_speed_mps");
}

// A kept raw point in the frame.
struct LocalPoint {
  double t, north, east, sog, cog, heading;
};

bool finite_point(const RawPoint& p) {
  return std::isfinite(p.t) && std::isfinite(p.lat_deg) && std::isfinite(p.lon_deg);
}

// What build_track does not report in TrackCounts, for build_tracks' notes.
struct Built {
  Track track;
  std::uint64_t tickless_segments = 0;  // runs between gaps that hold no clock tick (dropped)
  std::uint64_t tickless_points = 0;    // the kept points in them
};

// A duplicate may still carry what the kept point lacks (GGA then RMC in one epoch: only the RMC
// has speed and course): take it, so the order of sentences in an epoch does not lose data.
void borrow_missing(LocalPoint& kept, const RawPoint& dup) {
  if (std::isnan(kept.sog)) kept.sog = dup.sog_mps;
  if (std::isnan(kept.cog)) kept.cog = dup.cog_rad;
  if (std::isnan(kept.heading)) kept.heading = dup.heading_rad;
}

// Sorted by time (stable), without duplicates and outliers, in the frame. A point without a finite
// time or position cannot be placed or checked for speed: it counts as an outlier.
std::vector<LocalPoint> clean(std::vector<RawPoint>& points, const LocalFrame& frame, double max_speed_mps,
                              TrackCounts& counts) {
  const auto bad = std::stable_partition(points.begin(), points.end(), finite_point);
  counts.outliers += static_cast<std::uint64_t>(points.end() - bad);
  points.erase(bad, points.end());
  std::stable_sort(points.begin(), points.end(), [](const RawPoint& a, const RawPoint& b) { return a.t < b.t; });

  std::vector<LocalPoint> kept;
  kept.reserve(points.size());
  // Outliers in a row that agree with each other: when they outnumber the kept points since the
  // last re-anchoring, it is those kept points that were wrong (a bad first fix would otherwise
  // condemn the whole track): they become the outliers and the run is kept.
  constexpr std::size_t kReanchorRun = 3;
  std::vector<LocalPoint> run;
  std::size_t anchor = 0;  // kept[anchor..] agree with each other since the last re-anchoring
  auto speed_between = [](const LocalPoint& a, const LocalPoint& b) {
    return std::hypot(b.north - a.north, b.east - a.east) / (b.t - a.t);
  };
  for (const RawPoint& p : points) {
    const LocalFrame::NorthEast ne = frame.to_local(p.lat_deg, p.lon_deg);
    const LocalPoint here{p.t, ne.north_m, ne.east_m, p.sog_mps, p.cog_rad, p.heading_rad};
    if (!kept.empty()) {
      LocalPoint& last = kept.back();
      // Against the last KEPT point: a point at the time of a dropped outlier is judged on its own.
      if (p.t == last.t) {
        ++counts.duplicates;
        borrow_missing(last, p);
        continue;
      }
      if (speed_between(last, here) > max_speed_mps) {
        ++counts.outliers;
        if (!run.empty() && (p.t == run.back().t || speed_between(run.back(), here) > max_speed_mps)) run.clear();
        run.push_back(here);
        if (run.size() >= kReanchorRun && run.size() > kept.size() - anchor) {
          counts.outliers += kept.size() - anchor;  // the kept tail was the outlier
          counts.outliers -= run.size();            // and the run is not
          kept.erase(kept.begin() + static_cast<std::ptrdiff_t>(anchor), kept.end());
          anchor = kept.size();
          kept.insert(kept.end(), run.begin(), run.end());
          run.clear();
        }
        continue;
      }
    }
    run.clear();
    kept.push_back(here);
  }
  return kept;
}

// The kept points split where consecutive times are more than max_gap_s apart.
std::vector<std::vector<LocalPoint>> split_at_gaps(std::vector<LocalPoint> kept, double max_gap_s) {
  std::vector<std::vector<LocalPoint>> runs;
  for (LocalPoint& p : kept) {
    if (runs.empty() || p.t - runs.back().back().t > max_gap_s) runs.emplace_back();
    runs.back().push_back(p);
  }
  return runs;
}

// A missing SOG or COG from the positions: the central difference inside a run (the chord from the
// neighbour before to the one after), forward at its first point, backward at its last. A run of
// one point has no neighbour and keeps NaN.
void fill_motion(std::vector<LocalPoint>& run) {
  if (run.size() < 2) return;
  for (std::size_t i = 0; i < run.size(); ++i) {
    LocalPoint& p = run[i];
    if (!std::isnan(p.sog) && !std::isnan(p.cog)) continue;
    const LocalPoint& a = run[i == 0 ? 0 : i - 1];
    const LocalPoint& b = run[i + 1 == run.size() ? i : i + 1];
    const double dn = b.north - a.north, de = b.east - a.east;
    if (std::isnan(p.sog)) p.sog = std::hypot(dn, de) / (b.t - a.t);
    if (std::isnan(p.cog)) p.cog = wrap_2pi(std::atan2(de, dn));
  }
}

// The first and last k with k*step inside [first, last] (k0 > k1 when there is none). The quotient
// is rounded, so k is nudged where k*step lands on the wrong side of a bound.
std::pair<std::int64_t, std::int64_t> tick_range(double first, double last, double step) {
  auto k0 = static_cast<std::int64_t>(std::ceil(first / step));
  if (static_cast<double>(k0 - 1) * step >= first) --k0;
  if (static_cast<double>(k0) * step < first) ++k0;
  auto k1 = static_cast<std::int64_t>(std::floor(last / step));
  if (static_cast<double>(k1 + 1) * step <= last) ++k1;
  if (static_cast<double>(k1) * step > last) --k1;
  return {k0, k1};
}

TrackSample interpolate(const LocalPoint& a, const LocalPoint& b, double t) {
  const double w = b.t > a.t ? (t - a.t) / (b.t - a.t) : 0.0;
  TrackSample s;
  s.t = t;
  s.north_m = lerp(a.north, b.north, w);
  s.east_m = lerp(a.east, b.east, w);
  s.sog_mps = lerp(a.sog, b.sog, w);
  s.cog_rad = lerp_angle(a.cog, b.cog, w);
  s.heading_rad = lerp_angle(a.heading, b.heading, w);
  return s;
}

// The run at every clock tick inside it. Ticks without a speed or course (a lone point that
// reported neither) are not samples: TrackSample promises both.
std::vector<TrackSample> resample(const std::vector<LocalPoint>& run, double step) {
  std::vector<TrackSample> out;
  const auto [k0, k1] = tick_range(run.front().t, run.back().t, step);
  // Sized once: a day's target track is 86 400 samples, and growing it by doubling copied and
  // page-faulted it several times over (a day of 500 targets spent a third of its time in the kernel).
  if (k1 >= k0) out.reserve(static_cast<std::size_t>(k1 - k0 + 1));
  std::size_t i = 0;
  for (std::int64_t k = k0; k <= k1; ++k) {
    const double t = static_cast<double>(k) * step;
    while (i + 1 < run.size() && run[i + 1].t < t) ++i;  // run[i].t <= t <= run[i + 1].t
    const LocalPoint& b = run[std::min(i + 1, run.size() - 1)];
    TrackSample s = interpolate(run[i], b, t);
    if (std::isnan(s.sog_mps) || std::isnan(s.cog_rad)) continue;
    out.push_back(s);
  }
  return out;
}

Built build(std::vector<RawPoint> points, const LocalFrame& frame, double max_gap_s, const TrackOptions& options) {
  check_options(options);
  require_positive(max_gap_s, "max_gap_s");
  Built b;
  b.track.counts.raw = points.size();
  std::vector<LocalPoint> kept = clean(points, frame, options.max_speed_mps, b.track.counts);
  for (std::vector<LocalPoint>& run : split_at_gaps(std::move(kept), max_gap_s)) {
    fill_motion(run);
    TrackSegment seg{resample(run, options.step_s)};
    if (seg.samples.empty()) {
      ++b.tickless_segments;
      b.tickless_points += run.size();
      continue;
    }
    b.track.segments.push_back(std::move(seg));
  }
  // gaps = segments - 1 of the track as returned: a run dropped for want of a tick leaves one hole
  // where there were two gaps, and a caller sees only the holes (the dropped runs go in the notes).
  b.track.counts.gaps = b.track.segments.empty() ? 0 : b.track.segments.size() - 1;
  b.track.counts.segments = b.track.segments.size();
  for (const TrackSegment& seg : b.track.segments) b.track.counts.samples += seg.samples.size();
  return b;
}

// ---------------------------------------------------------------------------------------------
// Own ship and targets

RawPoint raw_from(const OwnFix& f) { return {f.t, f.lat_deg, f.lon_deg, f.sog_mps, f.cog_rad, kNaN}; }

RawPoint raw_from(const AisPosition& a) { return {a.t, a.lat_deg, a.lon_deg, a.sog_mps, a.cog_rad, a.heading_rad}; }

// What the own track is built from.
struct OwnSource {
  std::vector<RawPoint> points;
  std::optional<std::uint32_t> mmsi;  // never a target; Track::mmsi (0 when unknown)
  std::string source;
  double max_gap_s = 0.0;
  bool gps = false;  // heading from obs.headings
};

// "GPS (RMC, GGA)": the fix formatters present, the usual three first in that order.
std::string gps_source(const std::vector<OwnFix>& fixes) {
  std::set<std::string> formatters;
  for (const OwnFix& f : fixes)
    formatters.insert(f.source.size() >= 3 ? f.source.substr(f.source.size() - 3) : f.source);
  std::vector<std::string> names;
  for (const char* usual : {"RMC", "GGA", "GLL"})
    if (formatters.erase(usual)) names.emplace_back(usual);
  names.insert(names.end(), formatters.begin(), formatters.end());
  std::string out = "GPS (";
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
  return out + ")";
}

std::string mmsi_text(std::optional<std::uint32_t> mmsi) {
  return mmsi ? "MMSI " + std::to_string(*mmsi) : "no MMSI";
}

OwnSource choose_own(const Observations& obs, std::optional<std::uint32_t> own_mmsi, const TrackOptions& options,
                     std::vector<std::string>& notes) {
  OwnSource own;
  if (own_mmsi && own_mmsi != obs.vdo_mmsi) {
    own.mmsi = own_mmsi;
    own.source = "AIS VDM";
    own.max_gap_s = options.max_gap_s;  // AIS reporting intervals, not a GPS's
    for (const AisPosition& a : ais_bucket(obs, AisSpill::bucket_of(*own_mmsi)))
      if (a.mmsi == *own_mmsi) own.points.push_back(raw_from(a));
    notes.push_back("own ship: MMSI " + std::to_string(*own_mmsi) + " as asked, from its AIS reports (" +
                    std::to_string(own.points.size()) + ")" +
                    (obs.vdo_mmsi ? "; the VDO sender MMSI " + std::to_string(*obs.vdo_mmsi) + " is not used" : ""));
    return own;
  }
  own.mmsi = obs.vdo_mmsi;
  if (!obs.fixes.empty()) {
    own.source = gps_source(obs.fixes);
    own.max_gap_s = options.own_max_gap_s;
    own.gps = true;
    for (const OwnFix& f : obs.fixes) own.points.push_back(raw_from(f));
    std::size_t vdo = 0;
    for_each_ais(obs, [&](const AisPosition& a) { vdo += a.own_ship ? 1 : 0; });
    notes.push_back("own ship (" + mmsi_text(own.mmsi) + "): " + own.source + ", " + std::to_string(own.points.size()) +
                    " fixes" + (vdo ? "; its " + std::to_string(vdo) + " VDO reports are not used" : ""));
    return own;
  }
  own.source = "AIS VDO";
  own.max_gap_s = options.max_gap_s;
  for_each_ais(obs, [&](const AisPosition& a) {
    if (a.own_ship && (!obs.vdo_mmsi || a.mmsi == *obs.vdo_mmsi)) own.points.push_back(raw_from(a));
  });
  notes.push_back("own ship (" + mmsi_text(own.mmsi) + "): no GPS fix in the log, from the VDO reports (" +
                  std::to_string(own.points.size()) + ")");
  return own;
}

// The own ship's first raw point in time (the first of equal times in input order).
std::optional<LocalFrame> frame_of(const std::vector<RawPoint>& points) {
  const RawPoint* first = nullptr;
  for (const RawPoint& p : points)
    if (finite_point(p) && (!first || p.t < first->t)) first = &p;
  if (!first) return std::nullopt;
  return LocalFrame(first->lat_deg, first->lon_deg);
}

// Heading observations with a finite time and value, in time order.
std::vector<HeadingObs> sorted_headings(const std::vector<HeadingObs>& headings) {
  std::vector<HeadingObs> out;
  for (const HeadingObs& h : headings)
    if (std::isfinite(h.t) && std::isfinite(h.heading_rad)) out.push_back(h);
  std::stable_sort(out.begin(), out.end(), [](const HeadingObs& a, const HeadingObs& b) { return a.t < b.t; });
  return out;
}

// The heading at t: an observation at t itself, else along the shorter arc between the two either
// side when they are at most max_gap_s apart, else NaN.
double heading_at(const std::vector<HeadingObs>& h, double t, double max_gap_s) {
  const auto after = std::upper_bound(h.begin(), h.end(), t, [](double x, const HeadingObs& o) { return x < o.t; });
  if (after != h.begin() && std::prev(after)->t == t) return wrap_2pi(std::prev(after)->heading_rad);
  if (after == h.begin() || after == h.end()) return kNaN;
  const HeadingObs& a = *std::prev(after);
  if (after->t - a.t > max_gap_s) return kNaN;
  return lerp_angle(a.heading_rad, after->heading_rad, (t - a.t) / (after->t - a.t));
}

void apply_headings(Track& track, const std::vector<HeadingObs>& observations, double max_gap_s,
                    std::vector<std::string>& notes) {
  const std::vector<HeadingObs> h = sorted_headings(observations);
  std::uint64_t with = 0, total = 0;
  for (TrackSegment& seg : track.segments)
    for (TrackSample& s : seg.samples) {
      s.heading_rad = heading_at(h, s.t, max_gap_s);
      ++total;
      with += std::isnan(s.heading_rad) ? 0 : 1;
    }
  std::set<std::string> sources;
  for (const HeadingObs& o : h) sources.insert(o.source);
  std::string names;
  for (const std::string& s : sources) names += (names.empty() ? "" : ", ") + s;
  notes.push_back("own heading: " + std::to_string(h.size()) + " observations" + (names.empty() ? "" : " (" + names + ")") +
                  ", " + std::to_string(with) + " of " + std::to_string(total) + " ticks have one");
}

std::optional<AisStatic> statics_of(const Observations& obs, std::optional<std::uint32_t> mmsi) {
  if (!mmsi) return std::nullopt;
  const auto it = obs.statics.find(*mmsi);
  if (it == obs.statics.end()) return std::nullopt;
  return it->second;
}

std::string counts_text(const Built& b) {
  const TrackCounts& c = b.track.counts;
  return std::to_string(c.raw) + " points, " + std::to_string(c.duplicates) + " duplicates, " +
         std::to_string(c.outliers) + " outliers, " + std::to_string(b.tickless_segments) +
         " pieces between gaps without a clock tick (" + std::to_string(b.tickless_points) + " points)";
}

void label_own(Track& track, const Observations& obs, const OwnSource& own) {
  track.own = true;
  track.mmsi = own.mmsi.value_or(0);
  track.statics = statics_of(obs, own.mmsi);
  if (!own.points.empty()) track.source = own.source;
}

void build_own(Tracks& out, const Observations& obs, const OwnSource& own, const TrackOptions& options) {
  out.frame = frame_of(own.points);
  if (!out.frame) {
    label_own(out.own, obs, own);
    out.notes.push_back("no own-ship position in the log (" + own.source + "): no frame, no tracks");
    return;
  }
  Built b = build(own.points, *out.frame, own.max_gap_s, options);
  out.own = std::move(b.track);
  label_own(out.own, obs, own);
  if (own.gps) apply_headings(out.own, obs.headings, options.own_max_gap_s, out.notes);
  out.notes.push_back("own track: " + counts_text(b) + ", " + std::to_string(out.own.counts.gaps) + " gaps");
  if (out.own.segments.empty()) out.notes.push_back("own track: no sample on the clock");
}

// A built target waiting to be stored in MMSI order.
struct Slot {
  std::optional<Track> track;
  std::vector<std::string> notes;
};

// The targets among `reports` (all of each MMSI's, in input order), each built (and handed to the
// hook) on its own, on any thread, into slots by MMSI. Returns the number of MMSIs.
std::size_t build_group(const std::vector<AisPosition>& reports, Tracks& out, const Observations& obs,
                        std::optional<std::uint32_t> own_mmsi, const TrackOptions& options, const TargetHook& on_target,
                        int threads, std::map<std::uint32_t, Slot>& slots) {
  // Indices into the reports, not copies of the points: each target's points are made only while
  // its track is built (a day of 500 targets is 4.3 million reports).
  std::map<std::uint32_t, std::vector<std::size_t>> grouped;  // ascending MMSI, input order within
  // The own ship is --own-mmsi, else the VDO sender. With --own-mmsi naming another ship, the
  // logging ship (the VDO sender) is one of the targets that ship met; otherwise its VDO reports,
  // and any VDM report of its own MMSI, are the own ship and never a target.
  const std::optional<std::uint32_t> own = own_mmsi ? own_mmsi : obs.vdo_mmsi;
  for (std::size_t i = 0; i < reports.size(); ++i) {
    const AisPosition& a = reports[i];
    if (own && a.mmsi == *own) continue;
    if (a.own_ship && !own_mmsi) continue;
    grouped[a.mmsi].push_back(i);
  }
  std::vector<std::pair<std::uint32_t, std::vector<std::size_t>>> by_mmsi;
  by_mmsi.reserve(grouped.size());
  for (auto& [mmsi, indices] : grouped) by_mmsi.emplace_back(mmsi, std::move(indices));
  grouped.clear();

  std::vector<Slot> built(by_mmsi.size());
  detail::parallel_for(by_mmsi.size(), threads, [&](std::size_t idx) {
    auto& [mmsi, indices] = by_mmsi[idx];
    Slot& slot = built[idx];
    std::vector<RawPoint> points;
    points.reserve(indices.size());
    for (const std::size_t i : indices) points.push_back(raw_from(reports[i]));
    std::vector<std::size_t>().swap(indices);
    Built b = build(std::move(points), *out.frame, options.max_gap_s, options);
    if (b.track.segments.empty()) {
      slot.notes.push_back("target MMSI " + std::to_string(mmsi) + " dropped, no sample on the clock: " + counts_text(b));
      return;
    }
    // Many reports that cannot be reached at sea speed: two transmitters on one MMSI, or a bad GPS.
    if (b.track.counts.outliers >= 5 && 10 * b.track.counts.outliers >= b.track.counts.raw)
      slot.notes.push_back("target MMSI " + std::to_string(mmsi) + ": " + std::to_string(b.track.counts.outliers) +
                           " of " + std::to_string(b.track.counts.raw) +
                           " reports dropped as outliers (positions out of reach at sea speed): two ships on one "
                           "MMSI, or bad positions; the track keeps the consistent part");
    b.track.mmsi = mmsi;
    b.track.source = obs.vdo_mmsi && mmsi == *obs.vdo_mmsi ? "AIS VDO (the logging ship)" : "AIS VDM";
    b.track.statics = statics_of(obs, mmsi);
    if (on_target) on_target(*out.frame, out.own, b.track);
    slot.track = std::move(b.track);
  });
  for (std::size_t idx = 0; idx < by_mmsi.size(); ++idx) slots[by_mmsi[idx].first] = std::move(built[idx]);
  return by_mmsi.size();
}

void build_targets(Tracks& out, const Observations& obs, std::optional<std::uint32_t> own_mmsi,
                   const TrackOptions& options, const TargetHook& on_target, int threads) {
  // The tracks and the notes are stored in MMSI order, so the result depends neither on the
  // thread count nor on how the reports were held.
  std::map<std::uint32_t, Slot> slots;
  std::size_t mmsis = 0;
  if (obs.ais_spill.empty()) {
    mmsis = build_group(obs.ais, out, obs, own_mmsi, options, on_target, threads, slots);
  } else {
    // Spilled (ObservationOptions::ais_memory_mb): one bucket at a time, so that only its reports,
    // about a 64th, are in memory; every MMSI's are all in one bucket.
    for (std::size_t b = 0; b < AisSpill::kBuckets; ++b)
      mmsis += build_group(ais_bucket(obs, b), out, obs, own_mmsi, options, on_target, threads, slots);
  }
  for (auto& [mmsi, slot] : slots) {
    for (std::string& note : slot.notes) out.notes.push_back(std::move(note));
    if (slot.track) out.targets.push_back(std::move(*slot.track));
  }
  out.notes.push_back("targets: " + std::to_string(out.targets.size()) + " tracks of " + std::to_string(mmsis) +
                      " MMSIs");
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Public

Track build_track(std::vector<RawPoint> points, const LocalFrame& frame, double max_gap_s, const TrackOptions& options) {
  return build(std::move(points), frame, max_gap_s, options).track;
}

Tracks build_tracks(const Observations& obs, std::optional<std::uint32_t> own_mmsi, const TrackOptions& options,
                    const TargetHook& on_target, int threads) {
  check_options(options);
  Tracks out;
  OwnSource own = choose_own(obs, own_mmsi, options, out.notes);
  build_own(out, obs, own, options);
  std::vector<RawPoint>().swap(own.points);  // on the clock now: not held while the targets are built
  if (out.frame) build_targets(out, obs, own.mmsi, options, on_target, threads);
  return out;
}

TrackOutline outline_of(const TrackSegment& seg, std::size_t every) {
  if (every == 0) every = 1;
  TrackOutline o;
  o.samples = seg.samples.size();
  // Sized once: grown by doubling, a day's outlines took 1.8 times their size (374 MB for 207).
  o.vertices.reserve(seg.samples.size() / every + 2);
  for (std::size_t k = 0; k < seg.samples.size(); k += every) {
    const std::size_t idx = k + every >= seg.samples.size() ? seg.samples.size() - 1 : k;
    const TrackSample& x = seg.samples[idx];
    o.vertices.push_back({x.t, x.north_m, x.east_m});
    if (idx == seg.samples.size() - 1) break;
  }
  return o;
}

void thin_track(Track& track, std::size_t every) {
  for (const TrackSegment& seg : track.segments) track.outline.push_back(outline_of(seg, every));
  track.segments.clear();
  track.segments.shrink_to_fit();
}

void trim_track(Track& track, const std::vector<std::pair<UtcSeconds, UtcSeconds>>& spans, std::size_t plot_every) {
  if (plot_every == 0) plot_every = 1;
  std::vector<TrackSegment> kept;
  for (TrackSegment& seg : track.segments) {
    TrackOutline o;
    o.samples = seg.samples.size();
    o.vertices.reserve(seg.samples.size() / plot_every + 1);
    for (std::size_t k = 0; k < seg.samples.size(); k += plot_every)
      o.vertices.push_back({seg.samples[k].t, seg.samples[k].north_m, seg.samples[k].east_m});
    track.plot.push_back(std::move(o));
    // The pieces inside a span, in time order (the spans may come in any order, and overlap).
    TrackSegment piece;
    for (const TrackSample& x : seg.samples) {
      const bool inside = std::any_of(spans.begin(), spans.end(), [&](const auto& s) { return x.t >= s.first && x.t <= s.second; });
      if (inside) {
        piece.samples.push_back(x);
      } else if (!piece.samples.empty()) {
        kept.push_back(std::move(piece));
        piece = {};
      }
    }
    if (!piece.samples.empty()) kept.push_back(std::move(piece));
  }
  track.segments = std::move(kept);
}

const TrackSample* sample_at(const Track& track, UtcSeconds t, double step_s) {
  if (!(step_s > 0.0) || !std::isfinite(t)) return nullptr;
  // Tick times k*step computed elsewhere may differ in the last bits; a thousandth of a step is
  // far below any difference between two ticks.
  const double tol = 1e-3 * step_s;
  const auto& segs = track.segments;
  const auto seg = std::partition_point(segs.begin(), segs.end(), [&](const TrackSegment& s) {
    return !s.samples.empty() && s.samples.back().t + tol < t;
  });
  if (seg == segs.end() || seg->samples.empty() || t < seg->samples.front().t - tol) return nullptr;
  const long long last = static_cast<long long>(seg->samples.size()) - 1;
  const long long i = std::clamp(std::llround((t - seg->samples.front().t) / step_s), 0LL, last);
  return &seg->samples[static_cast<std::size_t>(i)];
}

}  // namespace voyage::analysis
