#pragma once
// Subcommands `triact run` and `triact eval` (cli.md).

#include <iosfwd>
#include <string>
#include <vector>

#include "core/pipeline/run_controller.h"

namespace triact::cli {

struct RunCommand {
  std::string sequence;
  std::string out;         // default SEQ/triact
  std::string hand = "auto";  // auto or X,Y,Z
  std::string hand_at;     // X,Y,Z (same as --hand X,Y,Z)
  std::string model;       // stage 3 model folder (not used until recognition exists)
  PipelineOptions options;
};
int runRun(const RunCommand& cmd, bool progress, std::ostream& out, std::ostream& err);

struct EvalCommand {
  std::vector<std::string> sequences;
  std::string json;
  std::string results;  // results folder name inside each sequence (default triact)
};
int runEval(const EvalCommand& cmd, std::ostream& out, std::ostream& err);

// "X,Y,Z" (mm) -> point; throws triact::Error naming the option.
Eigen::Vector3d parsePoint(const std::string& text, const std::string& option);

}  // namespace triact::cli
