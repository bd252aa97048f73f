// Thinning the targets without encounters (what voyage analyse does as it builds each target, so
// that a day of 500 targets does not hold 43 million samples) changes no output: the GeoJSON, the
// statistics and the encounters are those of the full tracks; and the target-by-target finder is
// find_encounters.
#include <catch2/catch.hpp>

#include <cmath>
#include <thread>
#include <vector>

#include "voyage/analysis/analysis_outputs.hpp"
#include "voyage/analysis/encounters.hpp"
#include "voyage/analysis/tracks.hpp"

namespace va = voyage::analysis;

namespace {

// `ticks` one-second samples from t0 on a straight course, with the counts build_track sets.
va::TrackSegment straight(double t0, int ticks, double north0, double east0, double course, double speed) {
  va::TrackSegment seg;
  for (int k = 0; k < ticks; ++k) {
    va::TrackSample s;
    s.t = t0 + k;
    s.north_m = north0 + speed * std::cos(course) * k;
    s.east_m = east0 + speed * std::sin(course) * k;
    s.sog_mps = speed;
    s.cog_rad = course;
    seg.samples.push_back(s);
  }
  return seg;
}

va::Track track(std::uint32_t mmsi, std::vector<va::TrackSegment> segs) {
  va::Track t;
  t.mmsi = mmsi;
  t.own = mmsi == 0;
  t.source = t.own ? "GPS (GGA)" : "AIS VDM";
  t.segments = std::move(segs);
  t.counts.segments = t.segments.size();
  for (const auto& s : t.segments) t.counts.samples += s.samples.size();
  t.counts.gaps = t.segments.empty() ? 0 : t.segments.size() - 1;
  return t;
}

va::Tracks scene() {
  va::Tracks t;
  t.frame.emplace(58.0, 10.0);
  t.own = track(0, {straight(1e9, 1200, 0.0, 0.0, 0.0, 5.0)});  // north at 5 m/s for 20 min
  // Met: head-on 200 m to starboard. Not met: far east, in two segments (a gap), and one of 1 sample.
  t.targets.push_back(track(219000001, {straight(1e9, 1200, 6000.0, 200.0, M_PI, 5.0)}));
  t.targets.push_back(track(219000002, {straight(1e9, 437, 0.0, 20000.0, 0.3, 4.0), straight(1e9 + 600, 301, 1500.0, 20300.0, 0.3, 4.0)}));
  t.targets.push_back(track(219000003, {straight(1e9 + 50, 1, 0.0, -30000.0, 1.0, 2.0)}));
  return t;
}

}  // namespace

TEST_CASE("thinning targets without encounters changes no output", "[voyage][tracks][thinning]") {
  va::EncounterOptions eo;
  eo.own_length_m = 100.0;
  const va::Tracks full = scene();
  const va::EncounterResult r_full = va::find_encounters(full, eo, 1.0);
  REQUIRE(r_full.encounters.size() == 1);
  REQUIRE(r_full.encounters[0].target_mmsi == 219000001);

  // What voyage analyse does, target by target.
  va::Tracks thin = scene();
  va::EncounterFinder finder(thin.own, eo, 1.0);
  std::size_t thinned = 0;
  for (va::Track& target : thin.targets)
    if (finder.add(target) == 0) {
      va::thin_track(target);
      ++thinned;
    }
  const va::EncounterResult r_thin = std::move(finder).finish();
  CHECK(thinned == 2);
  CHECK(thin.targets[1].segments.empty());
  CHECK(thin.targets[1].outline.size() == 2);
  CHECK(thin.targets[1].outline[0].vertices.size() == 44);  // ticks 0, 10, ..., 420, then the last (436) for 430
  CHECK(thin.targets[1].outline[0].vertices.back().t == 1e9 + 436);
  CHECK(thin.targets[0].outline.empty());  // the target met keeps its full track

  CHECK(va::tracks_geojson(thin) == va::tracks_geojson(full));
  CHECK(va::encounters_csv(r_thin) == va::encounters_csv(r_full));
  CHECK(va::encounter_series_csv(r_thin) == va::encounter_series_csv(r_full));
  CHECK(r_thin.counts.targets == r_full.counts.targets);
  CHECK(r_thin.counts.targets_never_in_range == r_full.counts.targets_never_in_range);
  const va::Observations obs;
  va::AnalysisRun run;
  run.version = "test";
  CHECK(va::statistics_json(run, obs, thin, r_thin).dump() == va::statistics_json(run, obs, full, r_full).dump());
  CHECK(va::encounters_geojson(thin, r_thin) == va::encounters_geojson(full, r_full));
}

TEST_CASE("targets added from several threads in any order give find_encounters' result", "[voyage][encounters][threads]") {
  // build_tracks calls the finder from OpenMP threads in no set order: the encounters must still
  // come by start time, then MMSI (several here start at the same tick), with the same counts.
  va::EncounterOptions eo;
  eo.own_length_m = 100.0;
  va::Tracks t;
  t.frame.emplace(58.0, 10.0);
  t.own = track(0, {straight(1e9, 1800, 0.0, 0.0, 0.0, 5.0)});  // north at 5 m/s for 30 min
  for (std::uint32_t i = 0; i < 24; ++i) {
    const double north0 = 5000.0 + 1500.0 * static_cast<double>(i % 6);  // pairs of four start together
    if (i % 4 == 3) {
      t.targets.push_back(track(219000100 + i, {straight(1e9, 1800, north0, 40000.0, M_PI, 5.0)}));  // never met
    } else {
      t.targets.push_back(track(219000100 + i, {straight(1e9, 1800, north0, 150.0 + 50.0 * (i % 3), M_PI, 5.0)}));
    }
  }
  const va::EncounterResult sequential = va::find_encounters(t, eo, 1.0);
  REQUIRE(sequential.encounters.size() >= 12);
  bool tie = false;
  for (std::size_t k = 1; k < sequential.encounters.size(); ++k)
    tie = tie || sequential.encounters[k].series.front().t == sequential.encounters[k - 1].series.front().t;
  REQUIRE(tie);  // the MMSI tie-break is exercised

  va::EncounterFinder finder(t.own, eo, 1.0);
  const auto half = [&](std::size_t from) {
    for (std::size_t k = t.targets.size(); k-- > 0;)  // backwards, interleaved with the other thread
      if (k % 2 == from) finder.add(t.targets[k]);
  };
  std::thread a(half, 0), b(half, 1);
  a.join();
  b.join();
  const va::EncounterResult parallel = std::move(finder).finish();
  REQUIRE(parallel.encounters.size() == sequential.encounters.size());
  for (std::size_t k = 0; k < parallel.encounters.size(); ++k) {
    INFO("encounter " << k);
    CHECK(parallel.encounters[k].target_mmsi == sequential.encounters[k].target_mmsi);
    CHECK(parallel.encounters[k].series.front().t == sequential.encounters[k].series.front().t);
    CHECK(parallel.encounters[k].closest_approach_m == sequential.encounters[k].closest_approach_m);
  }
  CHECK(parallel.counts.targets == sequential.counts.targets);
  CHECK(parallel.counts.targets_never_in_range == sequential.counts.targets_never_in_range);
  CHECK(parallel.counts.short_runs == sequential.counts.short_runs);
}
