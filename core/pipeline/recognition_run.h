#pragma once
// Stage 3 over a run's tracks, and training from tracked, labelled sequences: what
// `triact recognise` and `triact train` do, and what the workbench does when a user records a
// reference trajectory and retrains. No threads here; the callers own them.

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/io/groundtruth.h"
#include "core/io/run_results.h"
#include "core/pipeline/run_controller.h"
#include "core/recognition/model.h"
#include "core/recognition/recogniser.h"
#include "core/recognition/training.h"
#include "core/util/progress.h"

namespace triact {

class Sequence;

// The relevant trajectory of a run for training: the centre of the hand's track in every
// frame with a hand estimate (tracks.csv, hand.csv in `results_dir`), and the other tracks'
// windows away from the hand as unknown examples. With `lost_hand_mm` > 0 and ground truth,
// the frames whose wrist estimate lies farther than that from the true wrist are lost
// (TrainingSequence::lost), and other tracks within 250 mm of the true palm are no examples.
TrainingSequence trainingSequence(const Sequence& sequence, const std::string& results_dir, int window = 8,
                                  double lost_hand_mm = 0.0);
// The ground-truth hand's trajectory (the palm, where the hand's track centres are) of a
// sequence with groundtruth.csv, as classifier training data; no references, no others.
TrainingSequence truthSequence(const Sequence& sequence);

// Trains a model from labelled sequences (folders). A sequence without a run's tracks is
// tracked first (stages 1-2 with `tracking`, which should be what runs use, the wrist model
// included: the hand's track is where it puts it, see TrackerOptions::hand_track_corrected)
// and its results kept in SEQ/triact; `log` hears about it (a kInfo message). It hears, as a
// kNote, of what a user should know about the data learned from: runs tracked with other
// options or not to the end, frames where a run lost the hand. With `with_truth`, the
// ground-truth hand of sequences that have one is classifier data too, with
// options.noisy_copies copies of it that carry a simulated tracking error, and the actions'
// reach is learned from it. The references recorded by a user in `keep_from` (if given) are
// kept. Throws triact::Error (a sequence without labels or task, a state without any labelled
// segment) and when stopped.
enum class TrainingMessage { kInfo, kNote };
using TrainingLog = std::function<void(TrainingMessage, const std::string&)>;
RecognitionModel trainFromSequences(const std::vector<std::string>& sequence_dirs, const TrainingOptions& options,
                                    bool with_truth, const PipelineOptions& tracking, const Progress& progress = {},
                                    const TrainingLog& log = {}, const RecognitionModel* keep_from = nullptr);

// Appends the references that a user recorded in `from` to `model`, by state name (those
// of states `model` lacks are dropped).
void keepRecordedReferences(RecognitionModel& model, const RecognitionModel& from);

// Stage 3's input from the rows of tracks.csv, a frame at a time: what `triact run` gives the
// recogniser as it tracks, and `triact recognise` as it reads a run's tracks back, so that both
// recognise the same (with the same model, options and seed). The file does not say which
// tracks the tracker observed; it keeps an unobserved track where it was, so a track that has
// not moved since its previous row counts as unobserved.
class TrackPositionFeed {
 public:
  // The rows of the next frame, [begin, end).
  std::vector<TrackPosition> next(const TrackRecord* begin, const TrackRecord* end);

 private:
  std::map<int, Eigen::Vector3d> last_;  // by track id
};

// The tracks of `results` (tracks.csv) by frame, as the recogniser takes them (TrackPositionFeed).
std::map<int, std::vector<TrackPosition>> trackPositionsByFrame(const RunResults& results);

// The palm's centre of the ground-truth hand, where the hand's track centre belongs: 0.42 of
// the way from the wrist to the fingertip.
Eigen::Vector3d truePalm(const HandGroundTruth& truth);

// `results` with the tracked hand replaced by the ground truth's, to judge stage 3 without
// the tracking's error: in every frame with a hand estimate and a true wrist and fingertip,
// the hand's track is moved to the true palm (truePalm) and the estimate to the true wrist;
// the other tracks stay. The true hand keeps the id of the run's first hand track throughout:
// after a re-initialisation or hand-over the new hand track's rows take that id, and the old
// track's rows an id no track has. Throws triact::Error when the sequence has no such ground
// truth.
RunResults withTrueHand(const Sequence& sequence, RunResults results);

// Stage 3 over every frame of `sequence` that the run of `results` processed (all, when it
// does not say), with its tracks (tracks.csv).
// Throws triact::Error when stopped.
std::vector<RecognitionFrame> recogniseTracks(const Sequence& sequence, const RunResults& results,
                                              const RecognitionModel& model, const RecognitionOptions& options,
                                              const Progress& progress = {});

// The trajectory of track `track_id` over labelled segment `segment` of `labels`, as a
// reference of that segment's state, recorded by a user. Throws triact::Error when the
// segment belongs to no state (unknown, a transfer without actions on both sides) or the
// track has fewer than 3 positions in it.
ReferenceTrajectory recordReference(const RecognitionModel& model, const std::string& sequence_name,
                                    const RunResults& results, int track_id, const std::vector<Segment>& labels,
                                    size_t segment);

}  // namespace triact
