#pragma once
// Recognition scores (method.md, "Scoring"; the paper's Table 1): per class, after aligning
// the recognised segment sequence with the true one by Levenshtein (as HTK's HResults and
// NIST's sclite do): total N, correct H, deletions D, substitutions S, insertions I,
// duplicates, RR = H / N, WER = (S + D + I) / N, and the begin/end offsets of the matched
// segments; plus frame accuracy, segmental edit score, F1@{10,25,50}, how often and how
// fast safety mode was entered on `unknown` segments, each listed, and how much of the known
// actions' time it took (what safety costs).

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/io/labels.h"

namespace triact {

// One scored sequence.
struct RecognitionInput {
  std::string name;
  std::vector<Segment> truth, recognised;
  std::map<int, bool> safety;      // frame -> in safety mode (recognition.csv)
  std::map<int, double> time_ms;   // frame -> time
};

struct ClassScore {
  int total = 0, correct = 0, deletions = 0, substitutions = 0, insertions = 0, duplicates = 0;
  // Of the deletions, those of a sequence's last true segment: the recording may have ended
  // before the recogniser saw a window of its action (counted in `deletions` as well).
  int last_segment_deletions = 0;
  std::vector<double> begin_offsets_ms, end_offsets_ms;
  double rr() const { return total ? double(correct) / total : 0.0; }
  double wer() const { return total ? double(substitutions + deletions + insertions) / total : 0.0; }
};

// One true `unknown` segment: whether and how soon safety mode was entered in it.
struct UnknownSegmentScore {
  std::string sequence;
  int begin_frame = 0, end_frame = 0;
  bool safety = false;
  double latency_ms = 0.0;  // from its first frame to the first in safety mode (if safety)
  // [ours] ... to the first from which safety mode holds for kSafetyHeldMs, or to the
  // segment's end: a safety mode entered for a frame and left again does not stop a robot.
  bool held = false;
  double held_latency_ms = 0.0;
  // [ours] Once in safety mode, the frames of the segment (with a result) from there to its
  // end, and of those the ones in regular mode: safety mode left while the interruption
  // went on (a robot would move again).
  int frames_after_entry = 0, regular_after_entry = 0;
};

constexpr double kSafetyHeldMs = 500.0;

// [ours] One sequence's share of the score: where the errors are.
struct SequenceRecognitionScore {
  std::string name;
  int edits = 0;          // S + D + I of its alignment, duplicates included
  int true_segments = 0;  // of the truth
  int frames = 0, frames_correct = 0;
  double frameAccuracy() const { return frames ? double(frames_correct) / frames : 0.0; }
};

struct RecognitionScore {
  std::vector<std::string> classes;  // in the order of the rows
  std::map<std::string, ClassScore> per_class;
  int frames = 0, frames_correct = 0;
  double edit_score = 0.0;          // mean over sequences, 0-100
  double f1[3] = {0, 0, 0};         // @10, @25, @50, 0-100
  std::vector<UnknownSegmentScore> unknowns;  // every true unknown segment, in input order
  std::vector<SequenceRecognitionScore> sequences;  // in input order
  // Frames of true known actions (transfer and the task's), and of transfers, in all / in safety mode.
  int known_frames = 0, known_frames_in_safety = 0, transfer_frames = 0, transfer_frames_in_safety = 0;
  double frameAccuracy() const { return frames ? double(frames_correct) / frames : 0.0; }
  int unknownInSafety() const;                    // of `unknowns`, those put into safety mode
  std::vector<double> safetyLatenciesMs() const;  // theirs, in order
  int unknownHeldInSafety() const;                // of `unknowns`, those held in safety mode
  std::vector<double> heldSafetyLatenciesMs() const;  // theirs, in order
  int unknownLeftSafety() const;  // of `unknowns`, those with regular frames after entering safety mode
  // Over `unknowns`: their frames_after_entry, and their regular_after_entry.
  int unknownFramesAfterEntry() const;
  int unknownRegularFramesAfterEntry() const;
  nlohmann::json toJson() const;
};

// The alignment of one sequence: per true class H/S/D, per recognised class I and duplicates.
// Returns the Levenshtein distance of the two label sequences (S + D + I, duplicates included).
int alignSegments(const std::vector<Segment>& truth, const std::vector<Segment>& recognised,
                  const std::map<int, double>& time_ms, std::map<std::string, ClassScore>& per_class);

RecognitionScore scoreRecognition(const std::vector<RecognitionInput>& inputs, const std::vector<std::string>& classes);
std::string formatRecognitionScore(const RecognitionScore& score);

}  // namespace triact
