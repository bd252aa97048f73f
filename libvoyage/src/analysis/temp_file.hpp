// Internal to libvoyage's analysis (not installed): an unlinked temporary file under $TMPDIR (else
// /tmp) that is appended to and read back, for what a long log would otherwise hold in memory
// (AisSpill's reports, TrackFeatureSpool's GeoJSON). Nothing is left behind, whatever ends the
// process. Every failure throws SpillError naming the directory and the system's reason.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace voyage::analysis::detail {

class TempFile {
 public:
  TempFile() = default;
  ~TempFile();
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  // Appends n bytes (the file is made at the first append).
  void append(const void* bytes, std::size_t n);
  // n bytes from `offset` into `out`.
  void read(std::uint64_t offset, void* out, std::size_t n) const;
  std::uint64_t size() const { return size_; }

  static std::string directory();  // $TMPDIR, else /tmp

 private:
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

}  // namespace voyage::analysis::detail
