#include "colav/replay_html.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "colav/angles.hpp"
#include "text.hpp"

namespace colav {

using detail::number;

namespace {

// Beyond this (m, s or rad) a value is taken as corrupt like NaN: 1e6 km or 31 years is no
// encounter, and squaring it in the script could overflow to inf.
constexpr double kMaxAbs = 1e9;
constexpr int kHeadingDecimals = 4;  // 1e-4 rad: 0.015 m at the bow of a 300 m ship
constexpr int kFontPx = 12;

bool usable(double v) { return std::isfinite(v) && std::abs(v) <= kMaxAbs; }

// Fixed-point text independent of the C locale (to_chars), with "-0.0" written as "0.0" so that
// a value that rounds to zero does not depend on the sign of its rounding error.
std::string fixed(double v, int decimals) {
  std::array<char, 64> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed, decimals);
  std::string s(buf.data(), r.ec == std::errc{} ? r.ptr : buf.data());
  if (!s.empty() && s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

// Shortest exact text of a double (for scale factors whose digits matter at any magnitude).
std::string exact(double v) {
  std::array<char, 64> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), r.ec == std::errc{} ? r.ptr : buf.data());
}

std::string escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string ship_who(const ReplayShip& s, std::size_t i) { return "replay ship " + std::to_string(i) + " '" + s.name + "'"; }

struct Track {
  std::vector<ReplaySample> s;  // finite, strictly increasing times, heading in [0, 2pi); thinned
  std::vector<ReplaySample> finite;  // before thinning: the own ship's for relative positions
  std::size_t dropped = 0;      // non-finite or absurd samples
  std::size_t thinned = 0;      // finite samples left out to respect max_frames
};

Track clean_track(const ReplayShip& ship, std::size_t index, std::size_t max_frames) {
  const std::string who = ship_who(ship, index);
  if (ship.track.empty()) throw std::invalid_argument(who + ": empty track");
  if (!std::isfinite(ship.length_m) || ship.length_m <= 0.0 || ship.length_m > kMaxAbs)
    throw std::invalid_argument(who + ": length_m must be finite and > 0, got " + number(ship.length_m));
  if (!std::isfinite(ship.beam_m) || ship.beam_m <= 0.0 || ship.beam_m > kMaxAbs)
    throw std::invalid_argument(who + ": beam_m must be finite and > 0, got " + number(ship.beam_m));
  Track t;
  std::size_t last_index = 0;
  for (std::size_t i = 0; i < ship.track.size(); ++i) {
    ReplaySample p = ship.track[i];
    if (!usable(p.t_s) || !usable(p.north_m) || !usable(p.east_m) || !usable(p.heading_rad)) {
      ++t.dropped;
      continue;
    }
    if (!t.s.empty() && !(p.t_s > t.s.back().t_s))
      throw std::invalid_argument(who + ": sample " + std::to_string(i) + " time " + number(p.t_s) +
                                  " s is not after sample " + std::to_string(last_index) + " time " +
                                  number(t.s.back().t_s) + " s (times must increase strictly)");
    p.heading_rad = wrap_2pi(p.heading_rad);
    t.s.push_back(p);
    last_index = i;
  }
  if (t.s.empty()) throw std::invalid_argument(who + ": no finite sample among " + std::to_string(ship.track.size()));
  t.finite = t.s;
  if (t.s.size() > max_frames) {
    // Evenly spaced indices, first and last kept: i (n-1) / (m-1) is strictly increasing for n > m.
    const std::size_t n = t.s.size();
    std::vector<ReplaySample> kept;
    kept.reserve(max_frames);
    for (std::size_t k = 0; k < max_frames; ++k) kept.push_back(t.s[k * (n - 1) / (max_frames - 1)]);
    t.thinned = n - kept.size();
    t.s = std::move(kept);
  }
  return t;
}

// The ship at time t: linear between samples, heading the short way round; held at the ends.
// The page's script does the same, so the SVG as written equals the script's first frame.
ReplaySample at(const std::vector<ReplaySample>& s, double t) {
  if (t <= s.front().t_s) return s.front();
  if (t >= s.back().t_s) return s.back();
  const auto hi = std::upper_bound(s.begin(), s.end(), t, [](double v, const ReplaySample& p) { return v < p.t_s; });
  const ReplaySample& b = *hi;
  const ReplaySample& a = *(hi - 1);
  const double f = (t - a.t_s) / (b.t_s - a.t_s);
  return {t, a.north_m + f * (b.north_m - a.north_m), a.east_m + f * (b.east_m - a.east_m),
          a.heading_rad + f * wrap_pi(b.heading_rad - a.heading_rad)};
}

struct Box {
  double n0 = std::numeric_limits<double>::infinity(), n1 = -n0, e0 = n0, e1 = -n0;
  void add(double n, double e) { n0 = std::min(n0, n); n1 = std::max(n1, n); e0 = std::min(e0, e); e1 = std::max(e1, e); }
  void add(double n, double e, double r) { add(n - r, e - r); add(n + r, e + r); }
  bool empty() const { return n0 > n1; }
};

const char* const kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

// Pentagon hull in the body frame (ahead, starboard): a pointed bow over the fore quarter.
std::array<Vec2, 5> hull_body(double l, double b) {
  return {{{0.5 * l, 0.0}, {0.25 * l, 0.5 * b}, {-0.5 * l, 0.5 * b}, {-0.5 * l, -0.5 * b}, {0.25 * l, -0.5 * b}}};
}

std::string hull_points(double l, double b, const ReplaySample& p, int dec) {
  std::string out;
  for (const Vec2 v : hull_body(l, b)) {
    const Vec2 w = Vec2{p.north_m, p.east_m} + rotated(v, p.heading_rad);
    if (!out.empty()) out += ' ';
    out += fixed(w.east, dec) + ',' + fixed(-w.north, dec);
  }
  return out;
}

std::string clock_text(double t, int dec) {
  const long long whole = std::llround(std::abs(t));
  const long long m = whole / 60, s = whole % 60;
  std::string mm = std::to_string(m), ss = std::to_string(s);
  if (mm.size() < 2) mm = "0" + mm;
  if (ss.size() < 2) ss = "0" + ss;
  return "t = " + fixed(t, dec) + " s (" + (t < 0 && whole > 0 ? "-" : "") + mm + ":" + ss + ")";
}

// 1, 2 or 5 times a power of ten, at most `target`.
double nice_length(double target) {
  const double p = std::pow(10.0, std::floor(std::log10(target)));
  for (const double m : {5.0, 2.0, 1.0})
    if (m * p <= target) return m * p;
  return p;
}

const char* kStyle = R"(body{font-family:sans-serif;margin:16px;color:#222;background:#fff}
h1{font-size:18px;margin:0 0 8px}
.layout{display:flex;flex-wrap:wrap;gap:16px;align-items:flex-start}
svg{border:1px solid #99a;max-width:100%;height:auto}
.sea{fill:#eaf2fa}
.track{fill:none;stroke-width:1.5px;stroke-opacity:.55;vector-effect:non-scaling-stroke}
.shape{fill-opacity:.08;stroke-width:1.5px;vector-effect:non-scaling-stroke}
.dashed{stroke-dasharray:6 4}
.hull{stroke:#000;stroke-width:1px;vector-effect:non-scaling-stroke}
.off{opacity:.35}
#cpa,.cpa-other{stroke:#000;stroke-width:1.5px;stroke-dasharray:4 3;vector-effect:non-scaling-stroke}
#cpa.now,.cpa-other.now{stroke:#c00;stroke-width:3px}
.overlay text{font-size:12px}
.controls{display:flex;gap:8px;align-items:center;margin-top:6px}
#slider{flex:1}
#clock{font-variant-numeric:tabular-nums;min-width:14em}
table.key{border-collapse:collapse;font-size:13px}
table.key td{border-bottom:1px solid #ddd;padding:2px 8px;vertical-align:top}
.swatch{display:inline-block;width:12px;height:12px;margin-right:4px;vertical-align:middle}
)";

// The player. Only numbers reach it (D below): names and colours stay in the escaped SVG/HTML.
const char* kScript = R"(
(function () {
  var svg = document.getElementById('map');
  var slider = document.getElementById('slider');
  var clock = document.getElementById('clock');
  var play = document.getElementById('play');
  var cpaLine = document.getElementById('cpa');
  var otherCpas = Array.prototype.slice.call(document.querySelectorAll('line.cpa-other'));
  var timer = null;
  function frameTime(i) { return D.n > 1 ? D.t0 + (D.t1 - D.t0) * i / (D.n - 1) : D.t0; }
  function wrapPi(a) { return a - 2 * Math.PI * Math.floor((a + Math.PI) / (2 * Math.PI)); }
  function at(s, t) {
    var first = s[0], last = s[s.length - 1];
    if (t <= first[0]) return [first[1], first[2], first[3], t >= first[0]];
    if (t >= last[0]) return [last[1], last[2], last[3], t <= last[0]];
    var lo = 0, hi = s.length - 1;
    while (hi - lo > 1) { var m = (lo + hi) >> 1; if (s[m][0] <= t) lo = m; else hi = m; }
    var a = s[lo], b = s[hi], f = (t - a[0]) / (b[0] - a[0]);
    return [a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2]), a[3] + f * wrapPi(b[3] - a[3]), true];
  }
  function hull(L, B, p) {
    var body = [[L / 2, 0], [L / 4, B / 2], [-L / 2, B / 2], [-L / 2, -B / 2], [L / 4, -B / 2]];
    var c = Math.cos(p[2]), s = Math.sin(p[2]), out = [];
    for (var k = 0; k < body.length; k++) {
      var n = p[0] + c * body[k][0] - s * body[k][1], e = p[1] + s * body[k][0] + c * body[k][1];
      out.push(e.toFixed(D.dec) + ',' + (-n).toFixed(D.dec));
    }
    return out.join(' ');
  }
  function pad(v) { return (v < 10 ? '0' : '') + v; }
  function clockText(t) {
    var w = Math.round(Math.abs(t));
    return 't = ' + t.toFixed(D.dec) + ' s (' + (t < 0 && w > 0 ? '-' : '') + pad(Math.floor(w / 60)) + ':' + pad(w % 60) + ')';
  }
  function inWindow(sh, t) { return (sh.from === null || t >= sh.from) && (sh.to === null || t <= sh.to); }
  function show(i) {
    var t = frameTime(i), pos = [];
    for (var k = 0; k < D.ships.length; k++) {
      var sh = D.ships[k], p = at(sh.s, t);
      pos.push(p);
      var h = document.getElementById('hull' + k), nm = document.getElementById('name' + k);
      h.setAttribute('points', hull(sh.L, sh.B, p));
      h.classList.toggle('off', !p[3]);
      nm.setAttribute('x', (p[1] + D.lab).toFixed(D.dec));
      nm.setAttribute('y', (-p[0] - D.lab).toFixed(D.dec));
    }
    for (var j = 0; j < D.shapes.length; j++) {
      var s = D.shapes[j], g = document.getElementById('shape' + j);
      g.setAttribute('visibility', inWindow(s, t) ? 'visible' : 'hidden');
      if (s.ship >= 0) {
        var q = pos[s.ship], tr = 'translate(' + q[1].toFixed(D.dec) + ' ' + (-q[0]).toFixed(D.dec) + ')';
        if (s.rot) tr += ' rotate(' + (q[2] * 180 / Math.PI).toFixed(2) + ')';
        g.setAttribute('transform', tr);
      } else if (D.origin) {
        var o = at(D.origin, t);
        g.setAttribute('transform', 'translate(' + (-o[1]).toFixed(D.dec) + ' ' + o[0].toFixed(D.dec) + ')');
      }
    }
    if (cpaLine && D.cpa !== null) cpaLine.classList.toggle('now', Math.abs(t - D.cpa) <= D.halfStep);
    otherCpas.forEach(function (l) { l.classList.toggle('now', Math.abs(t - +l.getAttribute('data-t')) <= D.halfStep); });
    clock.textContent = clockText(t);
  }
  function stop() { if (timer !== null) { clearInterval(timer); timer = null; } play.textContent = 'Play'; }
  play.addEventListener('click', function () {
    if (timer !== null) { stop(); return; }
    if (+slider.value >= D.n - 1) slider.value = 0;
    play.textContent = 'Pause';
    var stride = Math.max(1, Math.round(D.n / 500));  // about 20 s for the whole replay
    timer = setInterval(function () {
      var i = Math.min(+slider.value + stride, D.n - 1);
      if (+slider.value >= D.n - 1) { stop(); return; }
      slider.value = i;
      show(i);
    }, 40);
  });
  slider.addEventListener('input', function () { show(+slider.value); });
  var toCpa = document.getElementById('tocpa');
  if (toCpa) toCpa.addEventListener('click', function () { stop(); slider.value = D.cpaFrame; show(D.cpaFrame); });
  // #t=SECONDS opens the page at that time (links to a moment, screenshots of the CPA).
  var m = /^#t=(-?[0-9.]+)$/.exec(location.hash);
  if (m && D.n > 1) slider.value = Math.max(0, Math.min(D.n - 1, Math.round((+m[1] - D.t0) / (D.t1 - D.t0) * (D.n - 1))));
  show(+slider.value);
})();
)";

}  // namespace

std::vector<Vec2> circle_outline(double radius_m, int points) {
  require_finite(radius_m, "circle radius (m)");
  if (radius_m <= 0.0) throw std::invalid_argument("circle radius must be > 0 m, got " + number(radius_m));
  if (points < 3) throw std::invalid_argument("an outline needs at least 3 points, got " + std::to_string(points));
  std::vector<Vec2> out;
  for (int i = 0; i < points; ++i) out.push_back(radius_m * unit_from_course(kTwoPi * i / points));
  return out;
}

std::vector<Vec2> safe_guard_ring_outline(const SafeGuardRing& ring, int points) {
  if (points < 3) throw std::invalid_argument("an outline needs at least 3 points, got " + std::to_string(points));
  // Start on the course so that the stretched tip, a corner, is one of the points.
  std::vector<Vec2> out;
  for (int i = 0; i < points; ++i) {
    const double dir = ring.course_rad + kTwoPi * i / points;
    out.push_back(ring.boundary_range_m(dir) * unit_from_course(dir));
  }
  return out;
}

std::vector<Vec2> domain_outline(const Domain& domain, int points) {
  if (points < 3) throw std::invalid_argument("an outline needs at least 3 points, got " + std::to_string(points));
  std::vector<Vec2> out;
  for (int i = 0; i < points; ++i) {
    const double rb = kTwoPi * i / points;
    out.push_back(boundary_range_m(domain, rb) * unit_from_course(rb));
  }
  return out;
}

std::string replay_html(const Replay& replay, const ReplayOptions& o) {
  if (replay.ships.empty()) throw std::invalid_argument("replay: no ships");
  if (o.own_ship >= replay.ships.size())
    throw std::invalid_argument("replay: own_ship " + std::to_string(o.own_ship) + " but only " +
                                std::to_string(replay.ships.size()) + " ships");
  if (o.width_px < 200 || o.width_px > 4000 || o.height_px < 200 || o.height_px > 4000)
    throw std::invalid_argument("replay: picture size must be 200..4000 px, got " + std::to_string(o.width_px) + " x " +
                                std::to_string(o.height_px));
  // Above 100000 steps a slider cannot be placed on one, and the page would be tens of MB.
  if (o.max_frames < 2 || o.max_frames > 100000)
    throw std::invalid_argument("replay: max_frames must be 2..100000, got " + std::to_string(o.max_frames));
  if (o.decimals < 0 || o.decimals > 6) throw std::invalid_argument("replay: decimals must be 0..6, got " + std::to_string(o.decimals));
  if (!(o.margin >= 0.0 && o.margin < 0.4)) throw std::invalid_argument("replay: margin must be in [0, 0.4), got " + number(o.margin));
  const int dec = o.decimals;
  const bool centred = o.view == ReplayView::own_centred;

  // Clean tracks (earth-fixed), then the view's coordinates: the same, or minus the own ship.
  std::vector<Track> earth;
  std::size_t dropped = 0, thinned = 0;
  for (std::size_t i = 0; i < replay.ships.size(); ++i) {
    earth.push_back(clean_track(replay.ships[i], i, o.max_frames));
    dropped += earth.back().dropped;
    thinned += earth.back().thinned;
  }
  const std::vector<ReplaySample>& own = earth[o.own_ship].s;
  auto to_view = [&](Vec2 p, double t) {
    if (!centred) return p;
    const ReplaySample q = at(earth[o.own_ship].finite, t);  // not thinned: exact at every sample
    return Vec2{p.north - q.north_m, p.east - q.east_m};
  };
  std::vector<std::vector<ReplaySample>> view;
  double t0 = std::numeric_limits<double>::infinity(), t1 = -t0;
  for (const Track& tr : earth) {
    std::vector<ReplaySample> v = tr.s;
    for (ReplaySample& p : v) {
      const Vec2 w = to_view({p.north_m, p.east_m}, p.t_s);
      p.north_m = w.north;
      p.east_m = w.east;
    }
    view.push_back(std::move(v));
    t0 = std::min(t0, tr.s.front().t_s);
    t1 = std::max(t1, tr.s.back().t_s);
  }

  // Shapes: check the references, drop non-finite outline points (counted like samples).
  std::size_t dropped_points = 0;
  std::vector<std::vector<Vec2>> outlines;
  for (std::size_t j = 0; j < replay.shapes.size(); ++j) {
    const ReplayShape& sh = replay.shapes[j];
    const std::string who = "replay shape " + std::to_string(j) + " '" + sh.label + "'";
    if (sh.ship < -1 || sh.ship >= static_cast<int>(replay.ships.size()))
      throw std::invalid_argument(who + ": ship " + std::to_string(sh.ship) + " does not exist (-1 for earth-fixed)");
    for (const auto& end : {sh.visible_from_s, sh.visible_to_s})
      if (end && !usable(*end)) throw std::invalid_argument(who + ": visibility time must be finite, got " + number(*end));
    if (sh.visible_from_s && sh.visible_to_s && *sh.visible_from_s > *sh.visible_to_s)
      throw std::invalid_argument(who + ": visible_from_s " + number(*sh.visible_from_s) + " is after visible_to_s " +
                                  number(*sh.visible_to_s));
    std::vector<Vec2> pts;
    for (const Vec2 p : sh.outline) {
      if (usable(p.north) && usable(p.east)) pts.push_back(p);
      else ++dropped_points;
    }
    outlines.push_back(std::move(pts));
  }
  const auto cpa_in_view = [&](const ReplayCpa& c) {
    for (const double v : {c.t_s, c.own_m.north, c.own_m.east, c.target_m.north, c.target_m.east})
      if (!usable(v)) throw std::invalid_argument("replay CPA: time and points must be finite, got " + number(v));
    return std::make_pair(to_view(c.own_m, c.t_s), to_view(c.target_m, c.t_s));
  };
  std::optional<std::pair<Vec2, Vec2>> cpa_view;
  if (replay.cpa) cpa_view = cpa_in_view(*replay.cpa);
  std::vector<std::pair<Vec2, Vec2>> other_views;
  for (const ReplayCpa& c : replay.other_cpas) other_views.push_back(cpa_in_view(c));

  // Extent of everything that can be drawn at any time, in view coordinates.
  Box box;
  for (std::size_t i = 0; i < view.size(); ++i) {
    const double r = 0.5 * std::max(replay.ships[i].length_m, replay.ships[i].beam_m);
    for (const ReplaySample& p : view[i]) box.add(p.north_m, p.east_m, r);
  }
  for (std::size_t j = 0; j < outlines.size(); ++j) {
    const ReplayShape& sh = replay.shapes[j];
    if (outlines[j].empty()) continue;
    Box local;
    double reach = 0.0;
    for (const Vec2 p : outlines[j]) { local.add(p.north, p.east); reach = std::max(reach, norm(p)); }
    if (sh.ship >= 0) {
      for (const ReplaySample& p : view[static_cast<std::size_t>(sh.ship)]) {
        if (sh.rotate_with_heading) box.add(p.north_m, p.east_m, reach);
        else { box.add(p.north_m + local.n0, p.east_m + local.e0); box.add(p.north_m + local.n1, p.east_m + local.e1); }
      }
    } else if (centred) {
      for (const ReplaySample& q : own) { box.add(local.n0 - q.north_m, local.e0 - q.east_m); box.add(local.n1 - q.north_m, local.e1 - q.east_m); }
    } else {
      box.add(local.n0, local.e0);
      box.add(local.n1, local.e1);
    }
  }
  if (cpa_view) { box.add(cpa_view->first.north, cpa_view->first.east); box.add(cpa_view->second.north, cpa_view->second.east); }
  for (const auto& v : other_views) { box.add(v.first.north, v.first.east); box.add(v.second.north, v.second.east); }
  if (centred) {  // symmetric about the own ship, which then sits at the centre
    const double hn = std::max(std::abs(box.n0), std::abs(box.n1)), he = std::max(std::abs(box.e0), std::abs(box.e1));
    box = Box{};
    box.add(-hn, -he);
    box.add(hn, he);
  }
  const double span_floor = 100.0;  // a lone ship at rest still gets a picture of some size
  const double cn = 0.5 * (box.n0 + box.n1), ce = 0.5 * (box.e0 + box.e1);
  const double span_n = std::max(box.n1 - box.n0, span_floor), span_e = std::max(box.e1 - box.e0, span_floor);
  const double w_px = o.width_px, h_px = o.height_px;
  const double px_per_m = std::min(w_px * (1.0 - 2.0 * o.margin) / span_e, h_px * (1.0 - 2.0 * o.margin) / span_n);
  const double vb_w = w_px / px_per_m, vb_h = h_px / px_per_m;
  const double vb_x = ce - 0.5 * vb_w, vb_y = -cn - 0.5 * vb_h;
  const double m_per_px = 1.0 / px_per_m;
  const int dsize = dec + 2;  // sizes derived from pixels: a little finer than positions

  const std::size_t frames = t1 > t0 ? o.max_frames : 1;
  const double step = frames > 1 ? (t1 - t0) / static_cast<double>(frames - 1) : 0.0;
  std::size_t cpa_frame = 0;
  if (replay.cpa && frames > 1)
    cpa_frame = static_cast<std::size_t>(std::clamp(std::llround((replay.cpa->t_s - t0) / step), 0LL, static_cast<long long>(frames - 1)));

  std::string h;
  h.reserve(4096 + 64 * o.max_frames * replay.ships.size());
  const std::string title = escape(replay.title.empty() ? std::string("Encounter replay") : replay.title);
  h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  h += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  h += "<title>" + title + "</title>\n<style>\n" + kStyle + "</style>\n</head>\n<body>\n";
  h += "<h1>" + title + "</h1>\n<div class=\"layout\">\n<div class=\"stage\">\n";
  // The one namespace URL of the page: inline SVG needs none, but a saved-out SVG would.
  h += "<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"map\" width=\"" + std::to_string(o.width_px) + "\" height=\"" +
       std::to_string(o.height_px) + "\" viewBox=\"" + fixed(vb_x, dsize) + ' ' + fixed(vb_y, dsize) + ' ' +
       fixed(vb_w, dsize) + ' ' + fixed(vb_h, dsize) + "\" role=\"img\" aria-label=\"" + title + "\">\n";
  h += "<rect class=\"sea\" x=\"" + fixed(vb_x, dsize) + "\" y=\"" + fixed(vb_y, dsize) + "\" width=\"" + fixed(vb_w, dsize) +
       "\" height=\"" + fixed(vb_h, dsize) + "\"/>\n";

  auto ship_colour = [&](std::size_t i) {
    const std::string& c = replay.ships[i].colour;
    return escape(c.empty() ? std::string(kPalette[i % std::size(kPalette)]) : c);
  };

  h += "<g id=\"tracks\">\n";
  for (std::size_t i = 0; i < view.size(); ++i) {
    h += "<polyline class=\"track\" stroke=\"" + ship_colour(i) + "\" points=\"";
    for (std::size_t k = 0; k < view[i].size(); ++k) {
      if (k) h += ' ';
      h += fixed(view[i][k].east_m, dec) + ',' + fixed(-view[i][k].north_m, dec);
    }
    h += "\"/>\n";
  }
  h += "</g>\n<g id=\"shapes\">\n";
  std::vector<ReplaySample> now;  // every ship at the first frame, in view coordinates
  for (const auto& v : view) now.push_back(at(v, t0));
  for (std::size_t j = 0; j < outlines.size(); ++j) {
    const ReplayShape& sh = replay.shapes[j];
    const bool visible = (!sh.visible_from_s || t0 >= *sh.visible_from_s) && (!sh.visible_to_s || t0 <= *sh.visible_to_s);
    std::string transform;
    if (sh.ship >= 0) {
      const ReplaySample& p = now[static_cast<std::size_t>(sh.ship)];
      transform = "translate(" + fixed(p.east_m, dec) + ' ' + fixed(-p.north_m, dec) + ')';
      if (sh.rotate_with_heading) transform += " rotate(" + fixed(rad_to_deg(p.heading_rad), 2) + ')';
    } else if (centred) {
      const ReplaySample q = at(own, t0);
      transform = "translate(" + fixed(-q.east_m, dec) + ' ' + fixed(q.north_m, dec) + ')';
    }
    const std::string colour = !sh.colour.empty() ? escape(sh.colour) : sh.ship >= 0 ? ship_colour(static_cast<std::size_t>(sh.ship)) : std::string("#555");
    h += "<g id=\"shape" + std::to_string(j) + "\" visibility=\"" + (visible ? "visible" : "hidden") + '"';
    if (!transform.empty()) h += " transform=\"" + transform + '"';
    h += "><polygon class=\"shape" + std::string(sh.dashed ? " dashed" : "") + "\" stroke=\"" + colour + "\" fill=\"" + colour +
         "\" points=\"";
    // Body frame (ahead, starboard) -> SVG (starboard right, ahead up) before rotate(heading);
    // earth offsets (north, east) -> SVG (east, -north). Both are (east-like, -north-like).
    for (std::size_t k = 0; k < outlines[j].size(); ++k) {
      if (k) h += ' ';
      h += fixed(outlines[j][k].east, dec) + ',' + fixed(-outlines[j][k].north, dec);
    }
    h += "\"><title>" + escape(sh.label) + "</title></polygon></g>\n";
  }
  h += "</g>\n";
  // One CPA line: the main one has the id the player and the button use, the others a class and
  // their time.
  const auto cpa_line = [&](const ReplayCpa& c, const std::pair<Vec2, Vec2>& v, bool main) {
    const bool now = std::abs(t0 - c.t_s) <= 0.5 * step;
    std::string attrs = main ? std::string(" id=\"cpa\"") + (now ? " class=\"now\"" : "")
                             : std::string(" class=\"cpa-other") + (now ? " now" : "") + "\" data-t=\"" + fixed(c.t_s, dec + 3) + "\"";
    h += "<line" + attrs + " x1=\"" + fixed(v.first.east, dec) + "\" y1=\"" + fixed(-v.first.north, dec) + "\" x2=\"" +
         fixed(v.second.east, dec) + "\" y2=\"" + fixed(-v.second.north, dec) + "\"><title>" + escape(c.label) + " " +
         fixed(norm(v.second - v.first), dec) + " m at t = " + fixed(c.t_s, dec) + " s</title></line>\n";
  };
  if (cpa_view) cpa_line(*replay.cpa, *cpa_view, true);
  for (std::size_t k = 0; k < other_views.size(); ++k) cpa_line(replay.other_cpas[k], other_views[k], false);
  const double label_offset = 8.0 * m_per_px;
  h += "<g id=\"ships\">\n";
  for (std::size_t i = 0; i < view.size(); ++i) {
    const ReplayShip& s = replay.ships[i];
    const ReplaySample& p = now[i];
    const bool live = t0 >= view[i].front().t_s && t0 <= view[i].back().t_s;
    h += "<polygon class=\"hull" + std::string(live ? "" : " off") + "\" id=\"hull" + std::to_string(i) + "\" fill=\"" +
         ship_colour(i) + "\" points=\"" + hull_points(s.length_m, s.beam_m, p, dec) + "\"><title>" + escape(s.name) +
         "</title></polygon>\n";
    h += "<text class=\"name\" id=\"name" + std::to_string(i) + "\" x=\"" + fixed(p.east_m + label_offset, dec) + "\" y=\"" +
         fixed(-p.north_m - label_offset, dec) + "\" font-size=\"" + fixed(kFontPx * m_per_px, dsize) + "\">" +
         escape(s.name) + "</text>\n";
  }
  h += "</g>\n";

  // Overlay in pixels: scale the user unit back to one pixel from the picture's top left.
  const double bar_m = nice_length(0.2 * vb_w);
  const double bar_px = bar_m * px_per_m;
  h += "<g class=\"overlay\" transform=\"translate(" + fixed(vb_x, dsize) + ' ' + fixed(vb_y, dsize) + ") scale(" +
       exact(m_per_px) + ")\">\n";
  h += "<rect x=\"16\" y=\"" + std::to_string(o.height_px - 26) + "\" width=\"" + fixed(bar_px, 1) +
       "\" height=\"6\" fill=\"#222\"/>\n";
  h += "<text x=\"16\" y=\"" + std::to_string(o.height_px - 32) + "\">" + fixed(bar_m, 0) + " m = " +
       fixed(bar_m / kMetresPerNauticalMile, 2) + " NM</text>\n";
  const std::string nx = std::to_string(o.width_px - 30);
  h += "<polygon points=\"" + nx + ",14 " + std::to_string(o.width_px - 38) + ",40 " + nx + ",34 " +
       std::to_string(o.width_px - 22) + ",40\" fill=\"#222\"/>\n";
  h += "<text x=\"" + nx + "\" y=\"54\" text-anchor=\"middle\">N</text>\n";
  h += "<text x=\"16\" y=\"20\">" + std::string(centred ? "own-ship centred, north up" : "earth-fixed, north up") + "</text>\n";
  h += "</g>\n</svg>\n";

  h += "<div class=\"controls\">\n<button id=\"play\" type=\"button\">Play</button>\n";
  h += "<input type=\"range\" id=\"slider\" min=\"0\" max=\"" + std::to_string(frames - 1) +
       "\" step=\"1\" value=\"0\" aria-label=\"time\"" + std::string(replay.cpa ? " list=\"marks\"" : "") + ">\n";
  if (replay.cpa) h += "<datalist id=\"marks\"><option value=\"" + std::to_string(cpa_frame) + "\"></option></datalist>\n";
  h += "<output id=\"clock\">" + clock_text(t0, dec) + "</output>\n";
  if (replay.cpa) h += "<button id=\"tocpa\" type=\"button\">" + escape(replay.cpa->label) + "</button>\n";
  h += "</div>\n</div>\n";

  // The key: ships, shapes, the case figures, and what was left out.
  h += "<aside>\n<table class=\"key\">\n";
  for (std::size_t i = 0; i < replay.ships.size(); ++i) {
    const ReplayShip& s = replay.ships[i];
    h += "<tr><td><span class=\"swatch\" style=\"background:" + ship_colour(i) + "\"></span>" + escape(s.name) +
         (i == o.own_ship ? " (own)" : "") + "</td><td>" + fixed(s.length_m, dec) + " m x " + fixed(s.beam_m, dec) +
         " m</td></tr>\n";
  }
  for (const ReplayShape& sh : replay.shapes)
    if (!sh.label.empty()) h += "<tr><td>outline</td><td>" + escape(sh.label) + "</td></tr>\n";
  for (const auto& [k, v] : replay.legend) h += "<tr><td>" + escape(k) + "</td><td>" + escape(v) + "</td></tr>\n";
  h += "<tr><td>time span</td><td>" + fixed(t0, dec) + " .. " + fixed(t1, dec) + " s</td></tr>\n";
  h += "<tr><td>samples dropped (not finite)</td><td id=\"dropped\">" + std::to_string(dropped) + "</td></tr>\n";
  if (thinned) h += "<tr><td>samples thinned (frame cap)</td><td>" + std::to_string(thinned) + "</td></tr>\n";
  if (dropped_points) h += "<tr><td>outline points dropped (not finite)</td><td>" + std::to_string(dropped_points) + "</td></tr>\n";
  h += "</table>\n</aside>\n</div>\n";

  // Data for the player: [t, north, east, heading] per sample, in view coordinates.
  h += "<script>\nvar D = {\n";
  h += "t0: " + fixed(t0, dec + 3) + ", t1: " + fixed(t1, dec + 3) + ", n: " + std::to_string(frames) +
       ", dec: " + std::to_string(dec) + ", lab: " + fixed(label_offset, dsize) + ",\n";
  h += "cpa: " + (replay.cpa ? fixed(replay.cpa->t_s, dec + 3) : std::string("null")) + ", cpaFrame: " + std::to_string(cpa_frame) +
       ", halfStep: " + fixed(0.5 * step, dec + 3) + ",\n";
  h += "ships: [\n";
  for (std::size_t i = 0; i < view.size(); ++i) {
    h += "{L: " + fixed(replay.ships[i].length_m, dec) + ", B: " + fixed(replay.ships[i].beam_m, dec) + ", s: [\n";
    for (const ReplaySample& p : view[i])
      h += '[' + fixed(p.t_s, dec) + ',' + fixed(p.north_m, dec) + ',' + fixed(p.east_m, dec) + ',' +
           fixed(p.heading_rad, kHeadingDecimals) + "],\n";
    h += "]},\n";
  }
  h += "],\nshapes: [\n";
  for (const ReplayShape& sh : replay.shapes)
    h += "{ship: " + std::to_string(sh.ship) + ", rot: " + (sh.rotate_with_heading ? "1" : "0") +
         ", from: " + (sh.visible_from_s ? fixed(*sh.visible_from_s, dec + 3) : std::string("null")) +
         ", to: " + (sh.visible_to_s ? fixed(*sh.visible_to_s, dec + 3) : std::string("null")) + "},\n";
  h += "],\norigin: ";
  if (centred) {  // the own ship's earth positions, to move earth-fixed outlines against it
    h += "[\n";
    for (const ReplaySample& q : own) h += '[' + fixed(q.t_s, dec) + ',' + fixed(q.north_m, dec) + ',' + fixed(q.east_m, dec) + "],\n";
    h += "]";
  } else {
    h += "null";
  }
  h += "\n};\n";
  h += kScript;
  h += "</script>\n</body>\n</html>\n";
  return h;
}

}  // namespace colav
