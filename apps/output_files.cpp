#include "output_files.hpp"

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

namespace guidance::apps {

namespace fs = std::filesystem;

namespace {

std::string reason(int err) { return std::strerror(err); }

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw OutputError("cannot write '" + path + "': " + why);
}

std::string parent_of(const std::string& p) {
  const fs::path fp(p);
  return fp.has_parent_path() ? fp.parent_path().string() : std::string(".");
}

// The descriptor N that a path names when it is one of this process's own open files
// (/dev/stdout, /dev/stderr, /dev/fd/N, /proc/self/fd/N), else -1. Such a path is a magic link
// whose text ("pipe:[123]") is not a path: it must not be followed as one.
int descriptor_of(const std::string& p) {
  if (p == "/dev/stdout") return 1;
  if (p == "/dev/stderr") return 2;
  const std::string prefixes[] = {"/dev/fd/", "/proc/self/fd/", "/proc/" + std::to_string(::getpid()) + "/fd/"};
  for (const std::string& prefix : prefixes) {
    if (p.size() <= prefix.size() || p.compare(0, prefix.size(), prefix) != 0) continue;
    int n = 0;
    for (std::size_t i = prefix.size(); i < p.size(); ++i) {
      if (p[i] < '0' || p[i] > '9' || n > 100000) return -1;
      n = n * 10 + (p[i] - '0');
    }
    return n;
  }
  return -1;
}

// Follows a chain of symlinks to the path that is finally written (it may not exist yet); stops
// at one of this process's descriptors (descriptor_of).
std::string follow_links(const std::string& named) {
  std::string p = named;
  for (int depth = 0; depth < 40; ++depth) {
    if (descriptor_of(p) >= 0) return p;
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
    std::error_code ec;
    const fs::path link = fs::read_symlink(p, ec);
    if (ec) fail(named, "cannot read the symlink '" + p + "': " + ec.message());
    p = link.is_absolute() ? link.string() : (fs::path(parent_of(p)) / link).string();
  }
  fail(named, reason(ELOOP));
}

// Creates the temporary beside `target` with the mode the file would get (or already has).
int make_temporary(const std::string& named, const std::string& target, bool exists, mode_t old_mode, std::string& tmp) {
  const fs::path t(target);
  tmp = (fs::path(parent_of(target)) / ("." + t.filename().string() + ".tmp-XXXXXX")).string();
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) fail(named, reason(errno));
  mode_t mode = old_mode & 07777;
  if (!exists) {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0666 & ~mask;
  }
  ::fchmod(fd, mode);
  return fd;
}

// A Unix-domain socket is written through a connection (open() cannot open one).
int connect_socket(const std::string& named, const std::string& path) {
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  if (path.size() >= sizeof addr.sun_path) fail(named, "socket path too long");
  std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
  for (int type : {SOCK_STREAM, SOCK_DGRAM}) {
    const int fd = ::socket(AF_UNIX, type | SOCK_CLOEXEC, 0);
    if (fd < 0) fail(named, reason(errno));
    if (::connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) == 0) return fd;
    const int err = errno;
    ::close(fd);
    if (err != EPROTOTYPE) fail(named, reason(err));
  }
  fail(named, reason(EPROTOTYPE));
}

void write_all(int fd, std::string_view text, const std::string& named) {
  while (!text.empty()) {
    const ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(named, reason(errno));
    }
    text.remove_prefix(static_cast<std::size_t>(n));
  }
}

}  // namespace

OutputTarget resolve_output(const std::string& path) {
  OutputTarget t;
  t.named = path;
  if (path == "-") {
    t.kind = OutputTarget::Kind::standard_output;
    return t;
  }
  if (path.empty()) fail(path, "empty path");
  t.resolved = follow_links(path);
  if (const int fd = descriptor_of(t.resolved); fd >= 0) {
    if (::fcntl(fd, F_GETFD) < 0) fail(path, "descriptor " + std::to_string(fd) + " is not open");
    t.kind = OutputTarget::Kind::descriptor;
    t.descriptor = fd;
    return t;
  }
  struct stat st {};
  if (::stat(t.resolved.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) fail(path, "it is a directory");
    if (S_ISREG(st.st_mode)) {
      t.kind = OutputTarget::Kind::regular;
    } else {
      t.kind = OutputTarget::Kind::stream;  // character or block device, FIFO, socket: written through
      if (!S_ISSOCK(st.st_mode) && ::access(t.resolved.c_str(), W_OK) != 0) fail(path, reason(errno));
      return t;
    }
  } else if (errno != ENOENT) {
    fail(path, reason(errno));
  }
  // Regular or new: the temporary is created in the target's directory, which must be writable.
  const std::string dir = parent_of(t.resolved);
  struct stat ds {};
  if (::stat(dir.c_str(), &ds) != 0) fail(path, "directory '" + dir + "': " + reason(errno));
  if (!S_ISDIR(ds.st_mode)) fail(path, "'" + dir + "' is not a directory");
  if (::access(dir.c_str(), W_OK | X_OK) != 0) fail(path, "directory '" + dir + "': " + reason(errno));
  return t;
}

OutputFile::OutputFile(const std::string& path) : target_(resolve_output(path)) {
  using K = OutputTarget::Kind;
  if (target_.kind == K::standard_output) {
    fd_ = STDOUT_FILENO;
  } else if (target_.kind == K::regular || target_.kind == K::absent) {
    struct stat st {};
    const bool exists = target_.kind == K::regular && ::stat(target_.resolved.c_str(), &st) == 0;
    fd_ = make_temporary(target_.named, target_.resolved, exists, st.st_mode, tmp_);
  }
  // Streams are opened on first write: opening a FIFO blocks until a reader comes.
}

OutputFile::OutputFile(OutputFile&& o) noexcept
    : target_(std::move(o.target_)), tmp_(std::move(o.tmp_)), fd_(o.fd_), committed_(o.committed_) {
  o.fd_ = -1;
  o.tmp_.clear();
  o.committed_ = true;
}

OutputFile::~OutputFile() {
  if (fd_ >= 0 && fd_ != STDOUT_FILENO) ::close(fd_);
  if (!committed_ && !tmp_.empty()) ::unlink(tmp_.c_str());
}

void OutputFile::open_stream() {
  if (target_.kind == OutputTarget::Kind::descriptor) {
    fd_ = ::fcntl(target_.descriptor, F_DUPFD_CLOEXEC, 3);
    if (fd_ < 0) fail(target_.named, reason(errno));
    return;
  }
  struct stat st {};
  if (::stat(target_.resolved.c_str(), &st) == 0 && S_ISSOCK(st.st_mode)) {
    fd_ = connect_socket(target_.named, target_.resolved);
    return;
  }
  do {
    fd_ = ::open(target_.resolved.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
  } while (fd_ < 0 && errno == EINTR);
  if (fd_ < 0) fail(target_.named, reason(errno));
}

void OutputFile::write(std::string_view text) {
  if (committed_) throw std::logic_error("OutputFile::write after commit: " + target_.named);
  if (fd_ < 0) open_stream();
  write_all(fd_, text, is_standard_output() ? "standard output" : target_.named);
}

void OutputFile::commit() {
  if (committed_) return;
  if (fd_ < 0 && (target_.kind == OutputTarget::Kind::stream || target_.kind == OutputTarget::Kind::descriptor)) open_stream();  // an empty output still reaches the stream
  if (fd_ == STDOUT_FILENO) {
    committed_ = true;
    return;
  }
  const int fd = fd_;
  fd_ = -1;
  if (!tmp_.empty() && ::fsync(fd) != 0 && errno != EINVAL) {
    const int err = errno;
    ::close(fd);
    fail(target_.named, reason(err));
  }
  if (::close(fd) != 0) fail(target_.named, reason(errno));
  if (!tmp_.empty()) {
    if (::rename(tmp_.c_str(), target_.resolved.c_str()) != 0) fail(target_.named, reason(errno));
    tmp_.clear();
  }
  committed_ = true;
}

void OutputSet::add(const std::string& path, std::string content) {
  auto f = std::make_unique<OutputFile>(path);
  f->write(content);
  files_.push_back(std::move(f));
}

void OutputSet::add_streamed(const std::string& path, const std::function<void(OutputFile&)>& write) {
  auto f = std::make_unique<OutputFile>(path);
  write(*f);
  files_.push_back(std::move(f));
}

void OutputSet::commit() {
  // Streams and standard output first (already written through), then the renames.
  for (auto& f : files_)
    if (f->is_standard_output()) f->commit();
  finish_standard_output();
  for (auto& f : files_) f->commit();
  files_.clear();
}

void make_output_directory(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw OutputError("cannot create the output directory '" + dir + "': " + ec.message());
  if (!fs::is_directory(dir, ec)) throw OutputError("cannot create the output directory '" + dir + "': it is not a directory");
}

void write_file_atomically(const std::string& path, std::string_view content) {
  OutputFile f(path);
  f.write(content);
  f.commit();
}

void write_stdout(std::string_view text) {
  std::cout.flush();
  std::fflush(stdout);
  write_all(STDOUT_FILENO, text, "standard output");
}

void finish_standard_output() {
  std::cout.flush();
  const bool cout_bad = !std::cout;
  errno = 0;
  if (std::fflush(stdout) != 0 || std::ferror(stdout) || cout_bad) {
    const int err = errno;
    std::clearerr(stdout);
    std::cout.clear();
    throw OutputError(std::string("cannot write 'standard output': ") + (err ? reason(err) : "write failed"));
  }
}

void check_out_dir(const std::string& out_dir) {
  std::error_code ec;
  if (std::filesystem::exists(out_dir, ec) && !std::filesystem::is_directory(out_dir, ec))
    throw OutputError("--out '" + out_dir + "' exists and is not a directory");
}

void commit_outputs(const std::string& out_dir, std::vector<std::pair<std::string, std::string>> files,
                    bool with_replay_dir, const std::vector<StreamedOutput>& streamed) {
  namespace fs = std::filesystem;
  make_output_directory(out_dir);
  if (with_replay_dir) make_output_directory((fs::path(out_dir) / "replay").string());
  OutputSet out;
  for (auto& [name, text] : files) out.add((fs::path(out_dir) / name).string(), std::move(text));  // freed once staged
  for (const auto& [name, write] : streamed) out.add_streamed((fs::path(out_dir) / name).string(), write);
  out.commit();
}

}  // namespace guidance::apps
