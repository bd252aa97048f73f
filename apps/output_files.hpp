// Output files are whole or absent, and a path the user named is never replaced by something else.
//
// - A regular file, or a path that does not exist yet: written into a temporary beside it and
//   renamed over it when complete, so a reader never sees half a file and a failed run leaves none.
// - A symlink is followed (to its final target, however many links deep): the target is replaced,
//   the link stays a link.
// - A character device, FIFO or socket (/dev/null, /dev/stdout, a named pipe): written through,
//   never renamed over (renaming over /dev/null as root would replace the machine's device).
// - "-" is standard output; /dev/stdout, /dev/fd/N and /proc/self/fd/N are this process's open
//   files, written through (a pipe or a shell's `>>` redirection keeps working).
// Every write and every close is checked; a failure throws OutputError with the path and the
// system's reason (the programs exit with 4).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace guidance::apps {

class OutputError : public std::exception {
 public:
  explicit OutputError(std::string m) : msg_(std::move(m)) {}
  const char* what() const noexcept override { return msg_.c_str(); }

 private:
  std::string msg_;
};

// What a named output path leads to, after following symlinks.
struct OutputTarget {
  // descriptor: /dev/stdout, /dev/stderr, /dev/fd/N, /proc/self/fd/N: the process's own open file N,
  // written through a duplicate so a shell's redirection (its offset, O_APPEND) is kept.
  enum class Kind { absent, regular, stream, standard_output, descriptor };
  std::string named;     // as the user wrote it
  std::string resolved;  // the file that is written (symlinks followed)
  Kind kind = Kind::absent;
  int descriptor = -1;   // Kind::descriptor: the file descriptor N
};

// Resolves `path`; throws OutputError when it cannot be written (a directory, a missing or
// read-only directory, a symlink loop, a device or file without write permission). Creates nothing.
OutputTarget resolve_output(const std::string& path);

// Checks early (before a long run) that `path` can be written; creates nothing.
inline void check_writable(const std::string& path) { (void)resolve_output(path); }

// Creates an output directory (and its parents); throws OutputError with the reason.
void make_output_directory(const std::string& dir);

// One output file, written in pieces and committed at the end. Destroyed uncommitted, it leaves
// nothing behind (its temporary is removed; a stream keeps what was written through).
class OutputFile {
 public:
  explicit OutputFile(const std::string& path);
  OutputFile(OutputFile&&) noexcept;
  OutputFile& operator=(OutputFile&&) = delete;
  OutputFile(const OutputFile&) = delete;
  ~OutputFile();

  void write(std::string_view text);  // throws OutputError
  void commit();                      // checks the close, renames the temporary into place
  const std::string& path() const { return target_.named; }
  bool is_standard_output() const { return target_.kind == OutputTarget::Kind::standard_output; }

 private:
  void open_stream();
  OutputTarget target_;
  std::string tmp_;  // temporary beside the target (regular and absent targets)
  int fd_ = -1;
  bool committed_ = false;
};

// Several outputs of one run, committed together: each is staged whole (temporaries written,
// streams written through), and only when every one is staged are the temporaries renamed. A
// failure before that leaves none of the files. Standard output goes out before the renames, so
// a failed stdout leaves no file either.
class OutputSet {
 public:
  void add(const std::string& path, std::string content);  // stages now; throws OutputError
  // Stages a file written in pieces: write(file) is called now, once (file.write throws OutputError).
  void add_streamed(const std::string& path, const std::function<void(OutputFile&)>& write);
  void commit();

 private:
  std::vector<std::unique_ptr<OutputFile>> files_;
};

// One file, whole: OutputSet of one.
void write_file_atomically(const std::string& path, std::string_view content);

// Refuses (OutputError) an --out that exists and is not a directory; creates nothing.
void check_out_dir(const std::string& out_dir);
// Creates out_dir (and out_dir/replay when `with_replay_dir`) and writes every (name relative to
// out_dir, content) into it, all staged first and then all renamed: whole or absent.
// `streamed` are files too large to hold whole: (name, a function that writes it in pieces).
using StreamedOutput = std::pair<std::string, std::function<void(OutputFile&)>>;
void commit_outputs(const std::string& out_dir, std::vector<std::pair<std::string, std::string>> files,
                    bool with_replay_dir, const std::vector<StreamedOutput>& streamed = {});

// Standard output, checked: throws OutputError("standard output: reason") when a write fails.
void write_stdout(std::string_view text);

// Flushes std::cout and stdout and reports a failure (run at every program's end).
void finish_standard_output();

}  // namespace guidance::apps
