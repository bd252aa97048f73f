#include "voyage/analysis/track_feature_spool.hpp"

#include <cstring>

#include "temp_file.hpp"

namespace voyage::analysis {

TrackFeatureSpool::TrackFeatureSpool(bool in_memory)
    : file_(in_memory ? nullptr : std::make_unique<detail::TempFile>()) {}
TrackFeatureSpool::~TrackFeatureSpool() = default;

void TrackFeatureSpool::put(std::uint32_t mmsi, std::string_view features) {
  const std::lock_guard<std::mutex> lock(mutex_);
  const std::uint64_t at = file_ ? file_->size() : memory_.size();
  if (file_) file_->append(features.data(), features.size());
  else memory_.append(features);
  spans_[mmsi] = {at, features.size()};
}

bool TrackFeatureSpool::has(std::uint32_t mmsi) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return spans_.count(mmsi) != 0;
}

std::string TrackFeatureSpool::get(std::uint32_t mmsi) const {
  Span s;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = spans_.find(mmsi);
    if (it == spans_.end()) return {};
    s = it->second;
    if (!file_) return memory_.substr(s.offset, s.size);
  }
  std::string out(s.size, '\0');
  if (s.size > 0) file_->read(s.offset, out.data(), out.size());  // pread: safe beside other readers and appends
  return out;
}

std::uint64_t TrackFeatureSpool::bytes() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return file_ ? file_->size() : memory_.size();
}

}  // namespace voyage::analysis
