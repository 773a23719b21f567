#include "core/recognition/training.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "core/util/error.h"

namespace triact {

bool windowAt(const std::vector<int>& frames, const std::vector<double>& times, const Trajectory& points, size_t end,
              int window, int max_gap, Window& out) {
  if (end + 1 < static_cast<size_t>(window) || end >= frames.size()) return false;
  const size_t begin = end + 1 - static_cast<size_t>(window);
  for (size_t i = begin + 1; i <= end; ++i)
    if (frames[i] - frames[i - 1] > max_gap) return false;
  out.points.assign(points.begin() + static_cast<long>(begin), points.begin() + static_cast<long>(end) + 1);
  out.times.assign(times.begin() + static_cast<long>(begin), times.begin() + static_cast<long>(end) + 1);
  return true;
}

namespace {

bool sameTask(const Task& a, const Task& b) {
  if (a.cycle != b.cycle || a.actions.size() != b.actions.size()) return false;
  for (size_t i = 0; i < a.actions.size(); ++i)
    if (a.actions[i].name != b.actions[i].name) return false;
  return true;
}

}  // namespace

int segmentState(const std::vector<HmmState>& states, const std::vector<Segment>& labels, size_t i) {
  const std::string& action = labels[i].action;
  std::string name = action;
  if (action == kUnknown) return -1;
  if (action == kTransfer) {
    if (i == 0 || i + 1 >= labels.size()) return -1;
    name = transferStateName(labels[i - 1].action, labels[i + 1].action);
  }
  for (size_t s = 0; s < states.size(); ++s)
    if (states[s].name == name) return static_cast<int>(s);
  return -1;
}

TrainingSequence withTrackingError(const TrainingSequence& truth, const TrainingOptions& o, unsigned seed) {
  if (!(o.noise_mm >= 0.0) || !(o.jitter_mm >= 0.0) || !(o.noise_correlation >= 0.0) || !(o.noise_correlation < 1.0))
    throw Error("train options noise_mm, jitter_mm, noise_correlation: expected >= 0 mm and a correlation in [0, 1)");
  TrainingSequence noisy = truth;
  noisy.name = truth.name + " (simulated tracking error " + std::to_string(seed) + ")";
  noisy.references = false;
  noisy.ground_truth = false;
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  auto draw = [&] { return Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)); };
  const double a = o.noise_correlation, innovation = std::sqrt(std::max(0.0, 1.0 - a * a)) * o.noise_mm;
  Eigen::Vector3d offset = o.noise_mm * draw();  // stationary from the first step
  for (auto& p : noisy.points) {
    offset = a * offset + innovation * draw();
    p += offset + o.jitter_mm * draw();
  }
  return noisy;
}

namespace {

bool isLost(const TrainingSequence& seq, size_t i) { return i < seq.lost.size() && seq.lost[i]; }

// Whether any frame from index `begin` to `end` (inclusive) of `seq` is lost.
bool anyLost(const TrainingSequence& seq, size_t begin, size_t end) {
  for (size_t i = begin; i <= end; ++i)
    if (isLost(seq, i)) return true;
  return false;
}

// A labelled segment of a state, wholly inside the sequence (not cut off by its start or end)
// and of 3 frames or more: the trajectory over it, its duration, whether the hand was lost in it.
struct CutSegment {
  ReferenceTrajectory reference;
  double duration_s = 0.0;
  bool lost = false;
};

std::vector<CutSegment> cutSegments(const TrainingSequence& seq, const std::vector<HmmState>& states) {
  std::vector<CutSegment> cuts;
  if (seq.frames.empty()) return cuts;
  std::map<int, size_t> index_of_frame;
  for (size_t i = 0; i < seq.frames.size(); ++i) index_of_frame[seq.frames[i]] = i;
  for (size_t i = 0; i < seq.labels.size(); ++i) {
    const int s = segmentState(states, seq.labels, i);
    if (s < 0) continue;
    const Segment& segment = seq.labels[i];
    // A segment cut off by the sequence's start or end gives neither reference nor duration.
    if (segment.begin_frame <= seq.frames.front() || segment.end_frame >= seq.frames.back()) continue;
    CutSegment cut;
    ReferenceTrajectory& ref = cut.reference;
    ref.state = s;
    ref.sequence = seq.name;
    ref.begin_frame = segment.begin_frame;
    ref.end_frame = segment.end_frame;
    std::vector<size_t> indices;  // of the segment's frames
    for (auto it = index_of_frame.lower_bound(segment.begin_frame);
         it != index_of_frame.end() && it->first <= segment.end_frame; ++it)
      indices.push_back(it->second);
    if (indices.size() < 3) continue;
    cut.duration_s = std::max(seq.times_s[indices.back()] - seq.times_s[indices.front()], 1e-3);
    for (size_t i : indices) {
      ref.points.push_back(seq.points[i]);
      cut.lost = cut.lost || isLost(seq, i);
    }
    if (cut.lost && seq.truth.size() == seq.frames.size()) {
      // The true hand's trajectory over the segment, where it has one all along.
      Trajectory truth;
      for (size_t i : indices) truth.push_back(seq.truth[i]);
      if (std::all_of(truth.begin(), truth.end(), [](const Eigen::Vector3d& p) { return p.allFinite(); })) {
        ref.points = std::move(truth);
        ref.sequence = seq.name + " (ground truth)";
        cut.lost = false;
      }
    }
    cuts.push_back(std::move(cut));
  }
  return cuts;
}

// Each action state's reach: the quantile of the hand's distance from the action's location
// (the sequence's own task.yaml) over the frames labelled with it, from the ground-truth
// trajectories when there are any (the tracked one also carries the tracker's excursions).
void learnReach(const std::vector<TrainingSequence>& sequences, double quantile, RecognitionModel& m) {
  const bool truth = std::any_of(sequences.begin(), sequences.end(), [](const auto& s) { return s.ground_truth; });
  for (auto& state : m.states) {
    std::vector<double> distances;
    for (const auto& seq : sequences) {
      if (truth ? !seq.ground_truth : !seq.references) continue;
      const auto action = std::find_if(seq.task.actions.begin(), seq.task.actions.end(),
                                       [&](const TaskAction& a) { return a.name == state.name; });
      if (action == seq.task.actions.end()) break;  // a transfer
      for (size_t i = 0; i < seq.frames.size(); ++i)
        if (!isLost(seq, i) && labelAt(seq.labels, seq.frames[i]) == state.name)
          distances.push_back((seq.points[i] - action->location).norm());
    }
    if (distances.empty()) continue;
    const size_t k =
        std::min(distances.size() - 1, static_cast<size_t>(quantile * static_cast<double>(distances.size())));
    std::nth_element(distances.begin(), distances.begin() + static_cast<long>(k), distances.end());
    state.reach_mm = distances[k];
  }
}

}  // namespace

RecognitionModel trainModel(const std::vector<TrainingSequence>& sequences, const TrainingOptions& o) {
  if (sequences.empty()) throw Error("train: no sequences");
  if (o.window < 2) throw Error("train option window: expected at least 2 time steps");
  if (!(o.reach_quantile > 0.0) || o.reach_quantile > 1.0) throw Error("train option reach_quantile: expected (0, 1]");
  RecognitionModel m;
  m.task = sequences[0].task;
  m.window = o.window;
  m.states = taskStates(m.task);
  const auto classes = m.task.classNames();
  std::map<std::string, int> action_index;
  for (size_t i = 0; i < m.task.actions.size(); ++i) action_index[m.task.actions[i].name] = static_cast<int>(i);

  std::vector<std::vector<float>> known_x, transfer_x, action_x;
  std::vector<int> known_y, transfer_y, action_y;
  std::vector<double> duration_sum(m.states.size(), 0.0);
  std::vector<int> duration_count(m.states.size(), 0);
  std::mt19937 rng(17);  // deterministic: one model for one set of sequences
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> distance(o.far_min_mm, o.far_max_mm);
  for (const auto& seq : sequences) {
    if (!sameTask(seq.task, m.task))
      throw Error(seq.name + ": its task.yaml differs from " + sequences[0].name + "'s; a model is trained for one task");
    if (seq.references) m.trained_from.push_back(seq.name);
    Window w;
    for (size_t end = 0; end < seq.frames.size(); ++end) {
      if (!windowAt(seq.frames, seq.times_s, seq.points, end, o.window, o.max_frame_gap, w)) continue;
      if (anyLost(seq, end + 1 - static_cast<size_t>(o.window), end)) continue;
      const std::string label = labelAt(seq.labels, seq.frames[end]);
      if (label.empty()) continue;
      const bool known = label != kUnknown;
      known_x.push_back(windowFeatures(w, m.task, seq.up, FeatureSet::kSpatial));
      known_y.push_back(known ? 1 : 0);
      if (known && o.far_examples > 0 && end % static_cast<size_t>(o.far_examples) == 0) {
        // [ours] Known motion moved away from the workpiece is unknown motion: working
        // actions happen only at their locations (the distance classifier's premise), and
        // labelled interruptions are few.
        Window far = w;
        Eigen::Vector3d offset(gauss(rng), gauss(rng), gauss(rng));
        offset = offset.normalized() * distance(rng);
        for (auto& p : far.points) p += offset;
        known_x.push_back(windowFeatures(far, m.task, seq.up, FeatureSet::kSpatial));
        known_y.push_back(0);
      }
      if (!known) continue;
      const bool transfer = label == kTransfer;
      transfer_x.push_back(windowFeatures(w, m.task, seq.up, FeatureSet::kMotion));
      transfer_y.push_back(transfer ? 1 : 0);
      if (transfer) continue;
      action_x.push_back(windowFeatures(w, m.task, seq.up, FeatureSet::kSpatial));
      action_y.push_back(action_index.at(label));
    }
    for (const auto& other : seq.others) {
      known_x.push_back(windowFeatures(other, m.task, seq.up, FeatureSet::kSpatial));
      known_y.push_back(0);
    }
    if (!seq.references) continue;
    // Reference trajectories and durations from the labelled segments; a segment where the
    // hand was lost gives its duration only.
    for (auto& cut : cutSegments(seq, m.states)) {
      duration_sum[cut.reference.state] += cut.duration_s;
      ++duration_count[cut.reference.state];
      if (!cut.lost) m.references.push_back(std::move(cut.reference));
    }
  }
  for (size_t s = 0; s < m.states.size(); ++s) {
    if (duration_count[s] == 0)
      throw Error("train: no labelled segment of state " + m.states[s].name +
                  " lies wholly inside the sequences; every state of the cycle needs at least one");
    m.states[s].duration_s = duration_sum[s] / duration_count[s];
  }
  learnReach(sequences, o.reach_quantile, m);
  m.classifiers.known.train(known_x, known_y, 2, o.forest, "train: the distance classifier (unknown or known)");
  m.classifiers.transfer.train(transfer_x, transfer_y, 2, o.forest, "train: the transfer classifier");
  m.classifiers.action.train(action_x, action_y, static_cast<int>(m.task.actions.size()), o.forest,
                             "train: the working-action classifier");
  return m;
}

}  // namespace triact
