#include "voyage_store.hpp"

#include <vector>

#include "guidance/config.hpp"
#include "output_files.hpp"
#include "voyage/store/observation_store.hpp"

namespace guidance::apps {
namespace {

namespace va = voyage::analysis;
namespace vst = voyage::store;

// The collector, keeping the rejects too (the store keeps both).
class CollectingSink : public va::ObservationCollector {
 public:
  std::vector<vst::StoredReject> rejects;
  void rejected(const voyage::RejectEvent& e) override { rejects.push_back(vst::StoredReject::from(e)); }
};

}  // namespace

std::string store_log(const std::string& sqlite_path, const std::string& name, std::string_view content,
                      const voyage::DecoderOptions& options) {
  CollectingSink sink;
  sink.begin_file();
  {
    voyage::VoyageDecoder decoder(sink, options);
    voyage::feed_text(decoder, content);
  }
  try {
    vst::ObservationStore store(sqlite_path);
    const auto r = store.add_file(name, content, sink.take(), sink.rejects);
    return r.written ? "stored in " + sqlite_path + " as file " + std::to_string(r.file_id) : r.reason;
  } catch (const vst::StoreError& e) {
    throw OutputError(std::string("--sqlite: ") + e.what());
  }
}

va::Observations load_store(const std::string& sqlite_path, double ais_memory_mb) {
  try {
    const vst::ObservationStore store(sqlite_path, vst::OpenMode::read_only);
    return store.read_observations_spilling(ais_memory_mb);
  } catch (const vst::StoreError& e) {
    throw InputError(std::string("--sqlite: ") + e.what());
  }
}

}  // namespace guidance::apps
