#include "temp_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "voyage/analysis/ais_spill.hpp"  // SpillError

namespace voyage::analysis::detail {
namespace {

[[noreturn]] void fail(const std::string& what, int err) {
  throw SpillError("temporary file in " + TempFile::directory() + ": " + what + ": " + std::strerror(err));
}

}  // namespace

std::string TempFile::directory() {
  const char* d = std::getenv("TMPDIR");
  return d && *d ? d : "/tmp";
}

TempFile::~TempFile() {
  if (fd_ >= 0) ::close(fd_);
}

void TempFile::append(const void* bytes, std::size_t n) {
  if (n == 0) return;  // no file for nothing
  if (fd_ < 0) {
    std::string name = directory() + "/voyage-XXXXXX";
    fd_ = ::mkostemp(name.data(), O_CLOEXEC);  // not inherited by gnuplot
    if (fd_ < 0) fail("cannot create", errno);
    ::unlink(name.c_str());  // gone from the directory now, and from the disk when closed
  }
  // At the file's logical end (pwrite): a failed append leaves size_ and the offsets of what is
  // already in the file as they were.
  const char* p = static_cast<const char*>(bytes);
  std::size_t left = n;
  auto at = static_cast<off_t>(size_);
  while (left > 0) {
    const ssize_t w = ::pwrite(fd_, p, left, at);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) fail("cannot write", w < 0 ? errno : ENOSPC);
    p += w;
    at += w;
    left -= static_cast<std::size_t>(w);
  }
  size_ += n;
}

void TempFile::read(std::uint64_t offset, void* out, std::size_t n) const {
  char* p = static_cast<char*>(out);
  std::size_t left = n;
  auto at = static_cast<off_t>(offset);
  while (left > 0) {
    const ssize_t r = fd_ < 0 ? 0 : ::pread(fd_, p, left, at);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) fail("cannot read back", r < 0 ? errno : EIO);
    p += r;
    at += r;
    left -= static_cast<std::size_t>(r);
  }
}

}  // namespace voyage::analysis::detail
