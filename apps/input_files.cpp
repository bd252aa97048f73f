#include "input_files.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

#include "guidance/config.hpp"

namespace guidance::apps {

// Whole file (or stdin for "-") in memory: one read, then lines are views into it.
std::string read_all(const std::string& path) {
  check_readable(path);
  std::FILE* f = path == "-" ? stdin : std::fopen(path.c_str(), "rb");
  if (!f) throw InputError("cannot read input file '" + path + "': " + std::strerror(errno));
  std::string data;
  // A regular file is read in one go into a buffer of its size (growing a string by appends
  // copied a 55 MB log twice and cost a third of a decode); pipes are read in chunks.
  if (std::fseek(f, 0, SEEK_END) == 0) {
    const long size = std::ftell(f);
    std::rewind(f);
    if (size > 0) data.reserve(static_cast<std::size_t>(size) + 1);
  }
  char buf[1 << 16];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) data.append(buf, n);
  const bool failed = std::ferror(f);
  if (f != stdin) std::fclose(f);
  if (failed) throw InputError("error while reading '" + path + "'");
  return data;
}

void for_each_line(const std::string& path, const std::function<void(std::string_view)>& on_line) {
  check_readable(path);
  std::FILE* f = path == "-" ? stdin : std::fopen(path.c_str(), "rb");
  if (!f) throw InputError("cannot read input file '" + path + "': " + std::strerror(errno));
  std::string carry;  // the unfinished line at the end of the last block
  std::vector<char> buf(1 << 20);
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0) {
    std::string_view block(buf.data(), n);
    std::size_t pos = 0;
    while (true) {
      const std::size_t nl = block.find('\n', pos);
      if (nl == std::string_view::npos) break;
      if (carry.empty()) {
        on_line(block.substr(pos, nl - pos));
      } else {
        carry.append(block.substr(pos, nl - pos));
        on_line(carry);
        carry.clear();
      }
      pos = nl + 1;
    }
    carry.append(block.substr(pos));
  }
  const bool failed = std::ferror(f);
  if (f != stdin) std::fclose(f);
  if (failed) throw InputError("error while reading '" + path + "'");
  if (!carry.empty()) on_line(carry);
}

// An input that cannot be decoded is refused before any output is created: a directory, a
// missing or unreadable file.
void check_readable(const std::string& path) {
  if (path == "-") return;
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw InputError("cannot read input file '" + path + "': " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw InputError("cannot read input file '" + path + "': it is a directory");
  if (::access(path.c_str(), R_OK) != 0) throw InputError("cannot read input file '" + path + "': " + std::strerror(errno));
}

}  // namespace guidance::apps
