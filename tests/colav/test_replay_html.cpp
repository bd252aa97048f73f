// The encounter replay page: self-contained (one SVG, no URL but the SVG namespace), escaped
// text, finite data only, hulls turned the right way, the own-centred view, input checks.
// The [replay-sample] case also writes its page to $COLAV_REPLAY_SAMPLE for the browser test
// (tests/cli/replay_render_test.sh --from-test).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "colav/replay_html.hpp"
#include "colav/ship_state.hpp"

using namespace colav;

namespace {

std::size_t count_of(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

// A ship on a straight line: dt_s apart, course and speed fixed, heading = course.
ReplayShip straight(std::string name, Vec2 start, double course_deg, double speed_mps, int n, double dt_s = 10.0) {
  ReplayShip s;
  s.name = std::move(name);
  s.length_m = 200.0;
  s.beam_m = 32.0;
  const double chi = deg_to_rad(course_deg);
  for (int i = 0; i < n; ++i) {
    const Vec2 p = start + (speed_mps * dt_s * i) * unit_from_course(chi);
    s.track.push_back({dt_s * i, p.north, p.east, chi});
  }
  return s;
}

Replay crossing() {
  Replay r;
  r.title = "crossing";
  r.ships = {straight("own", {-2000, 0}, 0, 5, 41), straight("target", {0, 2000}, 270, 5, 41)};
  return r;
}

// The points="..." of the first element whose opening tag contains `marker`, as (x, y) pairs.
std::vector<std::pair<double, double>> points_after(const std::string& page, const std::string& marker) {
  const std::size_t tag = page.find(marker);
  REQUIRE(tag != std::string::npos);
  const std::size_t from = page.find("points=\"", tag);
  REQUIRE(from != std::string::npos);
  const std::size_t to = page.find('"', from + 8);
  std::istringstream in(page.substr(from + 8, to - from - 8));
  std::vector<std::pair<double, double>> out;
  std::string pair;
  while (in >> pair) {
    const std::size_t comma = pair.find(',');
    out.emplace_back(std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1)));
  }
  return out;
}

std::string data_block(const std::string& page) {
  const std::size_t from = page.find("var D = {");
  const std::size_t to = page.find("\n};", from);
  REQUIRE(from != std::string::npos);
  REQUIRE(to != std::string::npos);
  return page.substr(from, to - from);
}

// Embedded ship samples: the [t,north,east,heading] arrays (the own-ship origin track has three).
std::size_t embedded_samples(const std::string& page) {
  const std::string d = data_block(page);
  const std::regex sample(R"(\[-?[0-9.]+,-?[0-9.]+,-?[0-9.]+,-?[0-9.]+\])");
  return static_cast<std::size_t>(std::distance(std::sregex_iterator(d.begin(), d.end(), sample), std::sregex_iterator()));
}

}  // namespace

TEST_CASE("replay page: self-contained, one SVG, a slider, deterministic", "[colav][replay]") {
  const Replay r = crossing();
  const std::string page = replay_html(r);
  CHECK(page.rfind("<!DOCTYPE html>", 0) == 0);
  CHECK(count_of(page, "<svg") == 1);
  CHECK(count_of(page, "</svg>") == 1);
  // The SVG namespace is the only URL; nothing is fetched (no https, no src=, no link).
  CHECK(count_of(page, "https://") == 0);
  CHECK(count_of(page, "http://") == 1);
  CHECK(count_of(page, "http://www.w3.org/2000/svg") == 1);
  CHECK(count_of(page, "src=") == 0);
  CHECK(count_of(page, "<link") == 0);
  CHECK(count_of(page, "@import") == 0);
  CHECK(page.find("<input type=\"range\" id=\"slider\"") != std::string::npos);
  CHECK(page.find("id=\"play\"") != std::string::npos);
  CHECK(page.find("t = 0.0 s (00:00)") != std::string::npos);  // the first frame's clock, without script
  CHECK(replay_html(r) == page);
}

TEST_CASE("replay page: names and legend are HTML-escaped", "[colav][replay]") {
  Replay r = crossing();
  r.ships[0].name = "Own <&> \"A\" 'B'";
  r.title = "<script>alert(1)</script>";
  r.legend = {{"DCPA <m>", "1 & 2"}};
  r.ships[1].colour = "red\" onclick=\"x";
  const std::string page = replay_html(r);
  CHECK(page.find("Own &lt;&amp;&gt; &quot;A&quot; &#39;B&#39;") != std::string::npos);
  CHECK(page.find("<&>") == std::string::npos);
  CHECK(page.find("<script>alert") == std::string::npos);
  CHECK(page.find("&lt;script&gt;alert(1)&lt;/script&gt;") != std::string::npos);
  CHECK(page.find("DCPA &lt;m&gt;") != std::string::npos);
  CHECK(page.find("1 &amp; 2") != std::string::npos);
  CHECK(page.find("onclick=\"x") == std::string::npos);
  CHECK(count_of(page, "<script>") == 1);
}

TEST_CASE("replay page: non-finite samples are dropped, counted, and never written", "[colav][replay]") {
  Replay r = crossing();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  r.ships[0].track[3].north_m = nan;
  r.ships[0].track[7].heading_rad = inf;
  r.ships[1].track[10].t_s = -inf;
  r.ships[1].track[40].east_m = 1e300;  // absurd, treated like inf
  const std::size_t input = r.ships[0].track.size() + r.ships[1].track.size();
  const std::string page = replay_html(r);
  CHECK(embedded_samples(page) == input - 4);
  CHECK(page.find("id=\"dropped\">4<") != std::string::npos);
  const std::string d = data_block(page);
  for (const char* bad : {"nan", "NaN", "inf", "Infinity", "e+"}) {
    INFO(bad);
    CHECK(d.find(bad) == std::string::npos);
  }
  // Nothing dropped: every sample is there and the count says 0.
  const std::string clean = replay_html(crossing());
  CHECK(embedded_samples(clean) == input);
  CHECK(clean.find("id=\"dropped\">0<") != std::string::npos);
}

TEST_CASE("replay page: the frame cap thins long tracks, keeping both ends", "[colav][replay]") {
  Replay r;
  r.ships = {straight("long", {0, 0}, 45, 3, 250, 1.0)};
  ReplayOptions o;
  o.max_frames = 50;
  const std::string page = replay_html(r, o);
  CHECK(embedded_samples(page) == 50);
  CHECK(page.find("samples thinned (frame cap)</td><td>200<") != std::string::npos);
  CHECK(page.find("max=\"49\"") != std::string::npos);
  CHECK(data_block(page).find("[249.0,") != std::string::npos);  // the last sample survives
}

TEST_CASE("replay page: the hull's bow points along the heading in the SVG as written", "[colav][replay]") {
  // svg_x = east, svg_y = -north: heading 090 points to +x, heading 000 to -y, 180 to +y.
  for (const double heading_deg : {0.0, 90.0, 180.0, 270.0}) {
    INFO("heading " << heading_deg);
    Replay r;
    r.ships = {straight("one", {100, 300}, heading_deg, 4, 5)};
    const auto hull = points_after(replay_html(r), "class=\"hull");
    REQUIRE(hull.size() == 5);
    double cx = 0, cy = 0;
    for (const auto& [x, y] : hull) { cx += x / 5; cy += y / 5; }
    const double bx = hull[0].first - cx, by = hull[0].second - cy;  // the bow, from the centroid
    const double ex = std::sin(deg_to_rad(heading_deg)), ey = -std::cos(deg_to_rad(heading_deg));
    CHECK(bx * ex + by * ey > 0.9 * std::hypot(bx, by));  // within 26 deg of the heading
    // The bow is the extreme point along the heading, and the hull is to scale (200 m long).
    for (const auto& [x, y] : hull) CHECK((x - cx) * ex + (y - cy) * ey <= bx * ex + by * ey + 1e-9);
    const double stern = (hull[2].first - cx) * ex + (hull[2].second - cy) * ey;
    CHECK((bx * ex + by * ey) - stern == Approx(200.0).margin(0.2));
  }
  Replay r;
  r.ships = {straight("east", {100, 300}, 90, 4, 5)};
  const auto hull = points_after(replay_html(r), "class=\"hull");
  CHECK(hull[0].first == Approx(400.0).margin(0.05));   // bow 100 m east of 300 m east
  CHECK(hull[0].second == Approx(-100.0).margin(0.05));  // 100 m north -> y = -100
}

TEST_CASE("replay page: own-centred view keeps the own ship at the centre", "[colav][replay]") {
  const Replay r = crossing();
  auto centre_offset = [&](ReplayView v, std::size_t own) {
    ReplayOptions o;
    o.view = v;
    o.own_ship = own;
    const std::string page = replay_html(r, o);
    const std::size_t vb = page.find("viewBox=\"");
    std::istringstream in(page.substr(vb + 9));
    double x = 0, y = 0, w = 0, h = 0;
    in >> x >> y >> w >> h;
    const auto hull = points_after(page, "id=\"hull" + std::to_string(own) + "\"");
    double cx = 0, cy = 0;
    for (const auto& [px, py] : hull) { cx += px / 5; cy += py / 5; }
    return std::hypot(cx - (x + 0.5 * w), cy - (y + 0.5 * h)) / w;  // as a fraction of the width
  };
  // The mean of the hull's corners is the ship's position (to rounding).
  CHECK(centre_offset(ReplayView::own_centred, 0) < 0.01);
  CHECK(centre_offset(ReplayView::own_centred, 1) < 0.01);
  CHECK(centre_offset(ReplayView::earth_fixed, 0) > 0.1);  // the earth-fixed chart does not
  // In the relative view the own ship's embedded samples are all at the origin.
  ReplayOptions o;
  o.view = ReplayView::own_centred;
  const std::string d = data_block(replay_html(r, o));
  CHECK(count_of(d, ",0.0,0.0,0.0000]") == r.ships[0].track.size());
  CHECK(d.find("origin: [") != std::string::npos);
}

TEST_CASE("replay page: shapes, CPA line and outline helpers", "[colav][replay]") {
  Replay r = crossing();
  const ShipState target{0, 2000, deg_to_rad(270), 5};
  const SafeGuardRing ring = make_safe_guard_ring(target, 700.0);
  const std::vector<Vec2> outline = safe_guard_ring_outline(ring, 120);
  REQUIRE(outline.size() == 120);
  CHECK(outline[0].north == Approx(0.0).margin(1e-9));  // the tip, 700 m along 270 (west)
  CHECK(outline[0].east == Approx(-700.0));
  for (const Vec2 p : outline) CHECK(ring.contains(ring.centre_m + 0.999 * p));
  r.shapes.push_back({"ring", outline, 1, false, "", false, {}, {}});
  r.shapes.push_back({"domain", domain_outline(FujiiTanakaDomain{200.0}, 8), 0, true, "", true, 150.0, {}});
  r.cpa = ReplayCpa{100.0, {-1000, 0}, {0, 1000}, "CPA <1>"};
  const std::string page = replay_html(r);
  CHECK(page.find("<g id=\"shape0\" visibility=\"visible\" transform=\"translate(2000.0 0.0)\">") != std::string::npos);
  // Body frame: 800 m ahead is written as (0, -800) and turned by the heading (0 deg here).
  CHECK(page.find("<g id=\"shape1\" visibility=\"hidden\" transform=\"translate(0.0 2000.0) rotate(0.00)\">") !=
        std::string::npos);
  CHECK(points_after(page, "id=\"shape1\"")[0] == std::make_pair(0.0, -800.0));
  CHECK(page.find("<line id=\"cpa\" x1=\"0.0\" y1=\"1000.0\" x2=\"1000.0\" y2=\"0.0\">") != std::string::npos);
  CHECK(page.find("CPA &lt;1&gt; 1414.2 m at t = 100.0 s") != std::string::npos);
  CHECK(page.find("list=\"marks\"") != std::string::npos);
  CHECK(page.find("<option value=\"300\">") != std::string::npos);  // 100 s of 400 s over 1199 steps: 299.75
  CHECK(page.find("<line class=\"cpa-other") == std::string::npos);  // no other target, no other line

  // Several targets: the other targets' CPA lines are drawn too, each with its time and title, and
  // the main one keeps the id, the slider mark and the button.
  r.other_cpas = {ReplayCpa{250.0, {500, 0}, {500, 300}, "CPA T2"}, ReplayCpa{0.0, {-2000, 0}, {-2000, -600}, "CPA T3"}};
  const std::string multi = replay_html(r);
  std::size_t lines = 0;
  for (std::size_t at = multi.find("<line class=\"cpa-other"); at != std::string::npos; at = multi.find("<line class=\"cpa-other", at + 1))
    ++lines;
  CHECK(lines == 2);
  CHECK(multi.find("<line class=\"cpa-other\" data-t=\"250.0000\" x1=\"0.0\" y1=\"-500.0\" x2=\"300.0\" y2=\"-500.0\">") !=
        std::string::npos);
  CHECK(multi.find("<line class=\"cpa-other now\" data-t=\"0.0000\"") != std::string::npos);  // at the first frame
  CHECK(multi.find("CPA T2 300.0 m at t = 250.0 s") != std::string::npos);
  CHECK(multi.find("<line id=\"cpa\"") != std::string::npos);
  r.other_cpas.push_back(ReplayCpa{std::numeric_limits<double>::infinity(), {}, {}, "bad"});
  CHECK_THROWS_AS(replay_html(r), std::invalid_argument);
}

TEST_CASE("replay page: invalid input is refused, naming the ship and the sample", "[colav][replay]") {
  auto message = [](const Replay& r, const ReplayOptions& o = {}) -> std::string {
    try {
      (void)replay_html(r, o);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no exception)";
  };
  Replay r = crossing();
  r.ships[1].track.clear();
  CHECK_THAT(message(r), Catch::Contains("ship 1 'target'") && Catch::Contains("empty track"));

  r = crossing();
  r.ships[1].track[5].t_s = r.ships[1].track[4].t_s;  // equal time: not strictly increasing
  CHECK_THAT(message(r), Catch::Contains("'target'") && Catch::Contains("sample 5") && Catch::Contains("sample 4"));
  r = crossing();
  r.ships[0].track[9].t_s = 3.0;
  CHECK_THAT(message(r), Catch::Contains("'own'") && Catch::Contains("sample 9"));

  r = crossing();
  for (ReplaySample& s : r.ships[0].track) s.east_m = std::numeric_limits<double>::quiet_NaN();
  CHECK_THAT(message(r), Catch::Contains("'own'") && Catch::Contains("no finite sample"));

  r = crossing();
  r.ships[0].beam_m = 0.0;
  CHECK_THAT(message(r), Catch::Contains("beam_m"));
  CHECK_THAT(message(Replay{}), Catch::Contains("no ships"));

  r = crossing();
  ReplayOptions o;
  o.own_ship = 2;
  CHECK_THAT(message(r, o), Catch::Contains("own_ship 2"));
  o = {};
  o.max_frames = 1;
  CHECK_THAT(message(r, o), Catch::Contains("max_frames"));

  r.shapes.push_back({"stray", circle_outline(100.0), 5, false, "", false, {}, {}});
  CHECK_THAT(message(r), Catch::Contains("shape 0 'stray'") && Catch::Contains("ship 5"));
  r.shapes.back().ship = -1;
  r.shapes.back().visible_from_s = std::numeric_limits<double>::infinity();
  CHECK_THAT(message(r), Catch::Contains("visibility time"));

  r = crossing();
  r.cpa = ReplayCpa{std::numeric_limits<double>::quiet_NaN(), {}, {}, "CPA"};
  CHECK_THAT(message(r), Catch::Contains("CPA"));
  CHECK_THROWS_AS(circle_outline(-1.0), std::invalid_argument);
}

TEST_CASE("replay page: a sample page for the browser test", "[colav][replay][replay-sample]") {
  // Two ships crossing with the target's Safe-Guard Ring and the CPA: what `colav grid` draws.
  Replay r = crossing();
  r.title = "Sample crossing <GW>";
  r.ships[0].colour = "#1f77b4";
  r.ships[1].colour = "#d62728";
  const ShipState target{0, 2000, deg_to_rad(270), 5};
  r.shapes.push_back({"Safe-Guard Ring", safe_guard_ring_outline(make_safe_guard_ring(target, 700.0)), 1, false, "", false, {}, {}});
  r.shapes.push_back({"limit area", circle_outline(300.0), 1, false, "", true, {}, {}});
  r.cpa = ReplayCpa{200.0, {-1000, 0}, {0, 1000}, "CPA"};
  r.legend = {{"DCPA", "1414.2 m"}, {"TCPA", "200.0 s"}};
  const std::string page = replay_html(r);
  CHECK(count_of(page, "<svg") == 1);
  if (const char* path = std::getenv("COLAV_REPLAY_SAMPLE")) {
    std::ofstream out(path, std::ios::binary);
    out << page;
    out.close();
    REQUIRE(out.good());
  }
}
