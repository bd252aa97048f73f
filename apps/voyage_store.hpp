// The voyage programs' SQLite side: `voyage decode --sqlite FILE` stores each decoded log's
// observations and rejects (one transaction per log, a log already stored is skipped, see
// voyage/store/observation_store.hpp), `voyage analyse --sqlite FILE` reads them back.
#pragma once

#include <string>
#include <string_view>

#include "voyage/analysis/observations.hpp"
#include "voyage/voyage_decoder.hpp"

namespace guidance::apps {

// Decodes `content` once more into observations and stores them with the rejects under `name`.
// Returns the store's verdict ("stored as file N" or why it was skipped), for stderr.
std::string store_log(const std::string& sqlite_path, const std::string& name, std::string_view content,
                      const voyage::DecoderOptions& options);

// Every log's observations in the store, merged. InputError when it is missing or not ours.
voyage::analysis::Observations load_store(const std::string& sqlite_path, double ais_memory_mb = 0.0);

}  // namespace guidance::apps
