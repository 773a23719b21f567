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
  std::string wrist_model;  // default: defaultWristModelPath(); "none": no correction
  PipelineOptions options;
};
int runRun(const RunCommand& cmd, bool progress, std::ostream& out, std::ostream& err);

struct TrainWristCommand {
  std::vector<std::string> sequences;
  std::string out;  // the model file to write
  WristForestOptions forest;
  double max_error_mm = 150.0;  // frames whose estimate is farther off are not learned from (a lost hand)
  std::string samples;          // also write every frame's sample here (CSV), for a look at them
  PipelineOptions options;
};
int runTrainWrist(const TrainWristCommand& cmd, bool progress, std::ostream& out, std::ostream& err);

// The wrist model `triact run` uses when none is given: resources/hand/wrist_model.yaml.gz ("" when absent).
std::string defaultWristModelPath();
// Sets options' wrist model from --wrist-model's value: a file, "none", or "" (the built-in one).
void setWristModel(PipelineOptions& options, const std::string& value);

struct EvalCommand {
  std::vector<std::string> sequences;
  std::string json;
  std::string results;  // results folder name inside each sequence (default triact)
  bool events = false;  // also list each run's tracking events (those of the workbench's event list)
};
int runEval(const EvalCommand& cmd, std::ostream& out, std::ostream& err);

// "X,Y,Z" (mm) -> point; throws triact::Error naming the option.
Eigen::Vector3d parsePoint(const std::string& text, const std::string& option);

}  // namespace triact::cli
