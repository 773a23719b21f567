#pragma once
// The stop flag of the command line: set by SIGINT/SIGTERM, read by long work.

#include <atomic>

namespace triact::cli {

std::atomic<bool>& stopFlag();

}  // namespace triact::cli
