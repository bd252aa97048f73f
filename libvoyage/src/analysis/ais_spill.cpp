#include "voyage/analysis/ais_spill.hpp"

#include <algorithm>
#include <array>
#include <limits>

#include "temp_file.hpp"
#include "voyage/analysis/observations.hpp"

namespace voyage::analysis {

// Reports gathered per bucket before a write: large sequential writes, each report read once.
constexpr std::size_t kBuffered = 512;

struct AisSpill::Files {
  std::array<detail::TempFile, kBuckets> file;
  std::array<std::uint64_t, kBuckets> count{};
  std::vector<AisPosition> buffer = std::vector<AisPosition>(kBuckets * kBuffered);  // 2 MB, made once

  void append(std::size_t b, const AisPosition* p, std::size_t n) {
    file[b].append(p, n * sizeof(AisPosition));
    count[b] += n;
  }
};

AisSpill::AisSpill() = default;

std::size_t AisSpill::reports_in(double mb) {
  if (!(mb > 0.0)) return std::numeric_limits<std::size_t>::max();
  return std::max<std::size_t>(1, static_cast<std::size_t>(mb * 1e6 / sizeof(AisPosition)));
}

void AisSpill::spill_rest(std::vector<AisPosition>& reports) {
  if (empty()) return;
  spill(reports);
  std::vector<AisPosition>().swap(reports);
}

std::uint64_t AisSpill::size() const {
  std::uint64_t n = 0;
  if (files_)
    for (std::uint64_t c : files_->count) n += c;
  return n;
}

std::uint64_t AisSpill::bucket_size(std::size_t bucket) const {
  return files_ && bucket < kBuckets ? files_->count[bucket] : 0;
}

void AisSpill::spill(std::vector<AisPosition>& reports) {
  if (reports.empty()) return;
  if (!files_) files_ = std::make_shared<Files>();
  // One pass through the reports into the per-bucket buffers, each written out when full.
  std::vector<AisPosition>& buffer = files_->buffer;
  std::array<std::size_t, kBuckets> used{};
  for (const AisPosition& p : reports) {
    const std::size_t b = bucket_of(p.mmsi);
    buffer[b * kBuffered + used[b]++] = p;
    if (used[b] == kBuffered) {
      files_->append(b, &buffer[b * kBuffered], kBuffered);
      used[b] = 0;
    }
  }
  for (std::size_t b = 0; b < kBuckets; ++b)
    if (used[b]) files_->append(b, &buffer[b * kBuffered], used[b]);
  reports.clear();
}

std::vector<AisPosition> AisSpill::read(std::size_t bucket) const {
  std::vector<AisPosition> out;
  if (!files_ || bucket >= kBuckets || files_->count[bucket] == 0) return out;
  out.resize(files_->count[bucket]);
  files_->file[bucket].read(0, out.data(), out.size() * sizeof(AisPosition));
  return out;
}

}  // namespace voyage::analysis
