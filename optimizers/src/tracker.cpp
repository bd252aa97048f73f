#include "guidance/opt/tracker.hpp"

namespace guidance::opt {

std::atomic<bool>& stop_requested() {
  static std::atomic<bool> flag{false};
  return flag;
}

}  // namespace guidance::opt
