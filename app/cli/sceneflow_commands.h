#pragma once
// Subcommands of stage 1: `triact sceneflow` and `triact stereo-pair`.

#include <iosfwd>
#include <string>
#include <vector>

#include "app/cli/progress_printer.h"
#include "core/sceneflow/scene_flow.h"

namespace triact::cli {

struct SceneFlowCommand {
  std::vector<std::string> sequences;
  int frame = -1;           // one frame (with the one before, for velocities)
  std::string ply;          // write that frame's cloud here
  int every = 1;            // evaluate every k-th frame (each with the frame before it)
  std::string json;         // write the figures here as JSON
  std::string flow = "dis"; // dis or tvl1
  SceneFlowOptions options;
};

int runSceneFlow(const SceneFlowCommand& cmd, bool progress, std::ostream& out, std::ostream& err);

struct StereoPairCommand {
  std::string left, right, out;
  int min_disparity = 0;
  int max_disparity = 64;
};

int runStereoPair(const StereoPairCommand& cmd, std::ostream& out, std::ostream& err);

}  // namespace triact::cli
