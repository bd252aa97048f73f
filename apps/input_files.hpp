// Input logs read whole: a missing, unreadable or directory path is an InputError (exit 3) before
// any output is created.
#pragma once

#include <string>

namespace guidance::apps {

// Throws InputError naming the path and the system's reason; "-" (standard input) always passes.
void check_readable(const std::string& path);
// The whole file (or standard input for "-") in memory.
std::string read_all(const std::string& path);

}  // namespace guidance::apps
