#include "app/cli/stop.h"

namespace triact::cli {

std::atomic<bool>& stopFlag() {
  static std::atomic<bool> flag{false};
  return flag;
}

}  // namespace triact::cli
