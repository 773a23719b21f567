#pragma once
// Subcommand `triact train` (cli.md), and the recognition half of `triact eval`.

#include <iosfwd>
#include <string>
#include <vector>

#include "core/eval/recognition_eval.h"
#include "core/recognition/recogniser.h"
#include "core/pipeline/recognition_run.h"

namespace triact {
class Sequence;
}

namespace triact::cli {

struct TrainCommand {
  std::vector<std::string> sequences;
  std::string model;  // output folder
  TrainingOptions options;
  bool with_truth = true;  // also learn the classifiers from the ground-truth hand of sequences that have one
  std::string wrist_model;  // of the tracking of sequences without a run's tracks, as `run --wrist-model`
};
int runTrain(const TrainCommand& cmd, bool progress, std::ostream& out, std::ostream& err);

// `triact recognise SEQ...`: stage 3 alone, over the tracks of an earlier run.
struct RecogniseCommand {
  std::vector<std::string> sequences;
  std::string model;    // default: defaultModelDir()
  std::string results;  // inside each SEQ; default triact
  RecognitionOptions options;
  // [ours] The ground truth's hand in place of the tracked one (withTrueHand), to judge stage 3
  // alone; the results go to <results>/true-hand, and the run's own are kept.
  bool true_hand = false;
};
int runRecognise(const RecogniseCommand& cmd, bool progress, std::ostream& out, std::ostream& err);

// The model `triact run` uses when none is given: resources/model, trained on the
// benchmark set's training sequences ("" when there is none).
std::string defaultModelDir();

// Scores the recognition results of `sequences` (SEQ/<results>/segments.csv and
// recognition.csv against SEQ/labels.csv); sequences without segments.csv are skipped.
// Returns false when none had recognition results.
bool scoreRecognitionOf(const std::vector<std::string>& sequences, const std::string& results, RecognitionScore& score);

}  // namespace triact::cli
