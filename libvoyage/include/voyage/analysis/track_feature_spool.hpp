// The GeoJSON features of tracks kept in a temporary file until tracks.geojson is written, so
// that memory holds neither the thinned targets' outlines nor their text (for a day of 500
// targets, about 100 MB each; issue 13: memory bounded by the targets, not by the log's length).
// voyage analyse puts a target here as soon as it is built without an encounter; tracks.geojson
// copies the text back in MMSI order (write_tracks_geojson), the same bytes as from memory.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>

namespace voyage::analysis {

namespace detail {
class TempFile;
}

class TrackFeatureSpool {
 public:
  // in_memory: keep the text in memory instead (no temporary file; voyage analyse
  // --ais-memory-mb 0, for a machine without a writable temporary directory).
  explicit TrackFeatureSpool(bool in_memory = false);
  ~TrackFeatureSpool();
  TrackFeatureSpool(const TrackFeatureSpool&) = delete;
  TrackFeatureSpool& operator=(const TrackFeatureSpool&) = delete;

  // Keeps one track's feature text (as track_features_geojson writes it); a second put of the
  // same MMSI replaces the first. Thread-safe. Throws SpillError when the file cannot be written.
  void put(std::uint32_t mmsi, std::string_view features);
  bool has(std::uint32_t mmsi) const;
  // The text put for `mmsi` (empty when none). Throws SpillError when it cannot be read back.
  std::string get(std::uint32_t mmsi) const;
  std::uint64_t bytes() const;  // held in the file

 private:
  struct Span {
    std::uint64_t offset = 0, size = 0;
  };
  mutable std::mutex mutex_;
  std::unique_ptr<detail::TempFile> file_;  // null when in memory
  std::string memory_;
  std::map<std::uint32_t, Span> spans_;
};

}  // namespace voyage::analysis
