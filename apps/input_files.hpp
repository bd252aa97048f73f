// Input logs read whole: a missing, unreadable or directory path is an InputError (exit 3) before
// any output is created.
#pragma once

#include <functional>
#include <string>
#include <string_view>

namespace guidance::apps {

// Throws InputError naming the path and the system's reason; "-" (standard input) always passes.
void check_readable(const std::string& path);
// The whole file (or standard input for "-") in memory.
std::string read_all(const std::string& path);
// The file's lines (split at '\n', the '\n' not included; a last line without one included), read
// in blocks so that memory does not grow with the file: the same lines voyage::feed_text gives.
void for_each_line(const std::string& path, const std::function<void(std::string_view)>& on_line);

}  // namespace guidance::apps
