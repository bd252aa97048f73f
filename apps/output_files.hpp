// Output files are written whole or not at all: into a temporary next to the
// target, then renamed, so a failed run never leaves a partial file behind.
#pragma once

#include <string>

namespace guidance::apps {

class OutputError : public std::exception {
 public:
  explicit OutputError(std::string m) : msg_(std::move(m)) {}
  const char* what() const noexcept override { return msg_.c_str(); }

 private:
  std::string msg_;
};

// Throws OutputError naming the path when the file cannot be written.
void write_file_atomically(const std::string& path, const std::string& content);

// Checks early (before a long run) that `path`'s directory exists and is writable.
void check_writable(const std::string& path);

}  // namespace guidance::apps
