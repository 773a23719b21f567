// main() of the command line: signals become a stop request, everything else is in
// app/cli/commands.cpp.
#include <opencv2/core/utils/logger.hpp>

#include <csignal>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/stop.h"

namespace {

void requestStop(int) { triact::cli::stopFlag().store(true); }

}  // namespace

int main(int argc, char** argv) {
  // Errors reach the user as one line from the command; OpenCV's own warnings would add noise.
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
  std::signal(SIGPIPE, SIG_IGN);
  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  std::vector<std::string> args(argv, argv + argc);
  return triact::cli::runCommandLine(args, std::cout, std::cerr);
}
