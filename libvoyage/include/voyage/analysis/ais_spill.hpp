// AIS position reports moved out of memory into temporary files, so that a long log's millions of
// reports need not be held until the tracks are built (issue 13: memory bounded by the targets,
// not by the log's length).
//
// The reports are kept in kBuckets buckets by MMSI (every report of one MMSI is in one bucket, in
// input order), each an unlinked temporary file under $TMPDIR (else /tmp): build_tracks reads back
// one bucket at a time, so what it holds at once is about a 64th of the reports. The files vanish
// with the last copy of the spill (copies share them) or with the process.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

namespace voyage::analysis {

struct AisPosition;  // observations.hpp

// A temporary file of the spill could not be made, written or read (its message names the
// directory and the system's reason).
class SpillError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class AisSpill {
 public:
  static constexpr std::size_t kBuckets = 64;
  // The bucket of an MMSI: the top six bits of a multiplicative hash (consecutive MMSIs, as a
  // fleet's often are, spread over all buckets).
  static std::size_t bucket_of(std::uint32_t mmsi) { return static_cast<std::uint32_t>(mmsi * 2654435761u) >> 26; }

  // How many reports `mb` megabytes hold (at least 1); no limit for mb <= 0 (keep all in memory).
  static std::size_t reports_in(double mb);

  AisSpill();
  std::uint64_t size() const;                      // reports in the files
  bool empty() const { return size() == 0; }
  std::uint64_t bucket_size(std::size_t bucket) const;
  // Appends every report to its bucket's file, in order, and empties `reports` (its capacity is
  // kept for the next ones). Throws SpillError naming the directory and the system's
  // reason when a file cannot be made or written (a full disk).
  void spill(std::vector<AisPosition>& reports);
  // After the last report: once anything was spilled, the rest go too and `reports` gives its
  // memory back (the tracks are then built from the files alone); else nothing happens.
  void spill_rest(std::vector<AisPosition>& reports);
  // The bucket's reports in the order they were spilled. Throws SpillError on a read error.
  std::vector<AisPosition> read(std::size_t bucket) const;

 private:
  struct Files;
  std::shared_ptr<Files> files_;  // null until the first spill
};

}  // namespace voyage::analysis
