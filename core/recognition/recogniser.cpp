#include "core/recognition/recogniser.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/recognition/training.h"
#include "core/util/error.h"

namespace triact {

namespace {

// The soft step from 0 to 1 that the recogniser's factors share: 0.5 at x = 0, `width` its
// scale.
double logistic(double x, double width) { return 1.0 / (1.0 + std::exp(-x / width)); }

}  // namespace

void RecognitionOptions::check() const {
  if (particles < 1 || fresh < 0 || fresh > particles)
    throw Error("recognition options: expected particles >= 1 and 0 <= fresh <= particles");
  if (fresh_weight < 0.0 || fresh_weight > 1.0) throw Error("recognition option fresh_weight: expected 0 to 1");
  if (!(fresh_on_working >= 0.0) || fresh_on_working > 1.0)
    throw Error("recognition option fresh_on_working: expected 0 to 1");
  if (!(min_class_share >= 0.0) || min_class_share > 1.0)
    throw Error("recognition option min_class_share: expected 0 to 1");
  if (!(epsilon_mm > 0.0)) throw Error("recognition option epsilon_mm: expected a distance > 0");
  if (phase_offsets < 0) throw Error("recognition option phase_offsets: expected >= 0");
  if (!(destination_tolerance_mm >= 0.0) || !(destination_softness_mm >= 0.0))
    throw Error("recognition options destination_*: expected distances >= 0");
  if (!(reach_margin_mm >= 0.0) || !(reach_softness_mm >= 0.0))
    throw Error("recognition options reach_*: expected distances >= 0");
  if (regular_after < 1 || regular_after_other_track < 1 || regular_after_lost_track < 1)
    throw Error("recognition options regular_after*: expected >= 1");
  if (confirm_transfer_steps < -1)
    throw Error("recognition option confirm_transfer_steps: expected >= 0, or -1 (the whole transfer)");
  if (max_frame_gap < 1) throw Error("recognition option max_frame_gap: expected >= 1");
  if (!(unknown_hand_mm >= 0.0)) throw Error("recognition option unknown_hand_mm: expected a distance >= 0 (0: off)");
  if (handover_frames < 0) throw Error("recognition option handover_frames: expected a count >= 0 (0: off)");
  if (!(min_interruption_s >= 0.0))
    throw Error("recognition option min_interruption_s: expected a duration >= 0 s (0: off)");
}

Recogniser::Recogniser(const RecognitionModel& model, const Task& task, const Eigen::Vector3d& up,
                       const RecognitionOptions& options)
    : model_(model), task_(task), up_(up), options_(options), rng_(options.seed) {
  options_.check();
  bool same = task.cycle == model.task.cycle && task.actions.size() == model.task.actions.size();
  for (size_t i = 0; same && i < task.actions.size(); ++i) same = task.actions[i].name == model.task.actions[i].name;
  if (!same)
    throw Error("recognition: the sequence's task.yaml has other actions or another cycle than the model's (trained for " +
                std::to_string(model.task.actions.size()) + " actions); train a model for this task");
  references_.resize(model_.states.size());
  for (const auto& r : model_.references) references_[r.state].push_back(r.points);
  // A transfer state leads to the action state after it; where that action is done.
  const auto classes = model_.classNames();
  transfer_class_ = static_cast<int>(std::find(classes.begin(), classes.end(), kTransfer) - classes.begin());
  // An action state is done at its action's location.
  destination_.resize(model_.states.size());
  location_.resize(model_.states.size());
  for (size_t s = 0; s < model_.states.size(); ++s) {
    const bool transfer = model_.states[s].class_index == transfer_class_;
    const std::string& at = transfer ? model_.states[model_.states[s].next].name : model_.states[s].name;
    for (const auto& a : task_.actions)
      if (a.name == at) (transfer ? destination_ : location_)[s] = a.location;
  }
  particles_.resize(options_.particles);
  for (auto& p : particles_) spread(p, {});
}

void Recogniser::spread(Particle& p, const std::vector<int>& candidates) {
  std::uniform_int_distribution<int> state(0, static_cast<int>(model_.states.size()) - 1);
  std::uniform_real_distribution<double> phase(0.0, 1.0);
  p.state = state(rng_);
  p.phase = phase(rng_);
  if (candidates.empty()) {
    p.track = -1;
  } else {
    std::uniform_int_distribution<size_t> pick(0, candidates.size() - 1);
    p.track = candidates[pick(rng_)];
  }
  p.weight = 1.0 / static_cast<double>(particles_.size());
}

int recognisedState(const std::vector<HmmState>& states, const std::vector<double>& weights) {
  std::map<int, double> by_class;
  for (size_t s = 0; s < states.size(); ++s) by_class[states[s].class_index] += weights[s];
  const int best_class = std::max_element(by_class.begin(), by_class.end(), [](const auto& a, const auto& b) {
                           return a.second < b.second;
                         })->first;
  int best = -1;
  for (size_t s = 0; s < states.size(); ++s)
    if (states[s].class_index == best_class && (best < 0 || weights[s] > weights[best])) best = static_cast<int>(s);
  return best;
}

double destinationFactor(const Trajectory& window, const Eigen::Vector3d& destination, const RecognitionOptions& o) {
  if (!(o.destination_softness_mm > 0.0) || window.empty()) return 1.0;
  const double nearer = (window.front() - destination).norm() - (window.back() - destination).norm();
  return logistic(nearer + o.destination_tolerance_mm, o.destination_softness_mm);
}

double reachFactor(const Trajectory& window, const Eigen::Vector3d& location, double reach_mm,
                   const RecognitionOptions& o) {
  if (!(o.reach_softness_mm > 0.0) || !(reach_mm > 0.0) || window.empty()) return 1.0;
  const double inside = reach_mm + o.reach_margin_mm - (newestPosition(window) - location).norm();
  return logistic(inside, o.reach_softness_mm);
}

double Recogniser::match(int track, const Trajectory& window, int state, double phase) {
  // Phase in bins of 1/20: particles of one state and track share their matches.
  const int bin = std::clamp(static_cast<int>(phase * 20.0), 0, 24);
  const auto key = std::make_tuple(track, state, bin);
  if (auto it = match_cache_.find(key); it != match_cache_.end()) return it->second;
  const Trajectory observed = centred(window);
  const int w = static_cast<int>(window.size());
  double best = 0.0;
  for (const Trajectory& ref : references_[state]) {
    const int n = static_cast<int>(ref.size());
    const int centre = static_cast<int>(std::lround((bin + 0.5) / 20.0 * (n - 1)));
    for (int offset = -options_.phase_offsets; offset <= options_.phase_offsets; ++offset) {
      const int end = std::clamp(centre + offset, std::min(w, n) - 1, n - 1);
      const int begin = std::max(0, end - w + 1);
      const Trajectory sub = centred(Trajectory(ref.begin() + begin, ref.begin() + end + 1));
      best = std::max(best, ldtSimilarity(observed, sub, options_.epsilon_mm));
      if (best >= 1.0) break;
    }
  }
  match_cache_[key] = best;
  return best;
}

RecognitionFrame Recogniser::step(int frame, double time_s, const std::vector<TrackPosition>& tracks, int hand_track) {
  const bool handed_over = hand_track >= 0 && hand_track_ >= 0 && hand_track != hand_track_;
  if (hand_track >= 0) {
    if (handed_over) working_track_ = hand_track;
    hand_track_ = hand_track;
  }
  RecognitionFrame out;
  out.frame = frame;
  const auto classes = model_.classNames();
  out.likelihood.assign(classes.size(), 0.0);
  const bool dropped = last_frame_ >= 0 && frame - last_frame_ > options_.max_frame_gap;
  const double dt = last_frame_ >= 0 ? std::max(1e-3, time_s - last_time_) : 0.0;
  last_frame_ = frame;
  last_time_ = time_s;
  match_cache_.clear();

  // Track histories: the last W positions of every track in this frame; a dropped frame
  // breaks every window.
  std::set<int> present;
  for (const auto& t : tracks) {
    present.insert(t.id);
    History& h = histories_[t.id];
    if (dropped) h = History{};
    h.frames.push_back(frame);
    h.times.push_back(time_s);
    h.points.push_back(t.center);
    h.observed.push_back(t.observed);
    if (h.points.size() > static_cast<size_t>(model_.window)) {
      h.frames.erase(h.frames.begin());
      h.times.erase(h.times.begin());
      h.points.erase(h.points.begin());
      h.observed.erase(h.observed.begin());
    }
  }
  for (auto it = histories_.begin(); it != histories_.end();)
    it = present.count(it->first) ? std::next(it) : histories_.erase(it);
  if (dropped) recent_.clear();
  recent_.push_back({frame, time_s});
  if (recent_.size() > static_cast<size_t>(model_.window)) recent_.pop_front();
  // Stage 2 handed the hand over to a track too young for a full window (see handover_frames):
  // once it has handover_frames of its own, its window begins at its first position.
  if (handed_over) pad_track_ = options_.handover_frames > 0 ? hand_track : -1;
  const auto padded = histories_.find(pad_track_);
  if (padded == histories_.end()) {
    pad_track_ = -1;  // none, or the track has gone
  } else if (padded->second.points.size() >= static_cast<size_t>(std::min(options_.handover_frames, model_.window))) {
    pad_track_ = -1;
    History& h = padded->second;
    if (h.points.size() < static_cast<size_t>(model_.window)) {
      std::vector<int> frames;
      std::vector<double> times;
      for (const auto& [f, t] : recent_)
        if (f < h.frames.front()) frames.push_back(f), times.push_back(t);
      const Eigen::Vector3d first = h.points.front();
      h.frames.insert(h.frames.begin(), frames.begin(), frames.end());
      h.times.insert(h.times.begin(), times.begin(), times.end());
      h.points.insert(h.points.begin(), frames.size(), first);
      h.observed.insert(h.observed.begin(), frames.size(), false);
    }
  }
  // Candidates: tracks with a full window; their discriminants.
  std::vector<int> candidates;
  std::map<int, std::vector<double>> discriminant;
  std::map<int, Window> windows;
  for (const auto& [id, h] : histories_) {
    Window w;
    if (!windowAt(h.frames, h.times, h.points, h.points.size() - 1, model_.window, options_.max_frame_gap, w)) continue;
    // A track the tracker has not seen over the window (the hand's, gone, keeps its last
    // position) says nothing about what is done: without it the recogniser may have no
    // candidate, which is safety mode.
    if (std::none_of(h.observed.begin() + 1, h.observed.end(), [](bool b) { return b; })) continue;
    candidates.push_back(id);
    discriminant[id] = model_.classifiers.discriminant(w, task_, up_);
    windows[id] = std::move(w);
  }
  if (candidates.empty()) {
    // Nothing to decide on: safety, and the particles start afresh when tracks come back.
    safety_ = true;
    evidence_steps_ = 0;
    decided_steps_ = 0;
    last_class_ = -1;
    out.safety = true;
    out.action = kUnknown;
    out.likelihood[0] = 1.0;
    return out;
  }

  // The working hand's track (see regular_after_other_track), when it is a candidate.
  const bool working_seen =
      working_track_ >= 0 && std::find(candidates.begin(), candidates.end(), working_track_) != candidates.end();

  // Select: N - M by weight (systematic resampling), M spread over states and tracks
  // (fresh_on_working of them on the working hand's track).
  const int n = options_.particles, keep = n - options_.fresh;
  std::vector<Particle> next;
  next.reserve(n);
  double total = 0.0;
  for (const auto& p : particles_) total += p.weight;
  for (auto& p : particles_) p.fresh = false;
  if (total > 0.0 && keep > 0) {
    std::uniform_real_distribution<double> u(0.0, total / keep);
    double target = u(rng_), acc = 0.0;
    size_t i = 0;
    for (int k = 0; k < keep; ++k) {
      while (i + 1 < particles_.size() && acc + particles_[i].weight < target) acc += particles_[i++].weight;
      next.push_back(particles_[i]);
      target += total / keep;
    }
  }
  while (static_cast<int>(next.size()) < n) {
    Particle p;
    spread(p, candidates);
    if (working_seen && std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < options_.fresh_on_working)
      p.track = working_track_;
    p.fresh = true;
    next.push_back(p);
  }
  particles_ = std::move(next);

  // Predict and update.
  std::normal_distribution<double> noise(0.0, options_.phase_noise);
  std::uniform_real_distribution<double> coin(0.0, 1.0);
  double likelihood_sum = 0.0;
  for (auto& p : particles_) {
    if (!discriminant.count(p.track)) {
      // Its track is gone or has no full window yet: another one takes it over.
      std::uniform_int_distribution<size_t> pick(0, candidates.size() - 1);
      p.track = candidates[pick(rng_)];
    }
    const HmmState& s = model_.states[p.state];
    p.phase += dt / s.duration_s * std::max(0.0, 1.0 + noise(rng_));
    // Non-stationary transitions: moving on grows likely near the end of the state.
    const double leave = logistic(p.phase - 1.0, 0.08);
    if (coin(rng_) < leave) {
      p.state = s.next;
      p.phase = 0.0;
    }
    const Trajectory& window = windows.at(p.track).points;
    const double similarity = match(p.track, window, p.state, std::min(p.phase, 1.0));
    const double d = discriminant.at(p.track)[model_.states[p.state].class_index];
    double where = 1.0;  // where the window goes (a transfer) or is (an action)
    if (destination_[p.state]) where = destinationFactor(window, *destination_[p.state], options_);
    if (location_[p.state]) where = reachFactor(window, *location_[p.state], model_.states[p.state].reach_mm, options_);
    const double likelihood = std::pow(similarity, options_.sharpness) * d * where;
    p.likelihood = likelihood;
    p.weight = p.fresh ? options_.fresh_weight * likelihood : likelihood;
    likelihood_sum += p.weight;
  }
  if (likelihood_sum <= 0.0)
    for (auto& p : particles_) p.weight = 1.0;

  // The estimate: the recognised class and state, the state's most likely track.
  std::vector<double> by_state(model_.states.size(), 0.0);
  for (const auto& p : particles_) by_state[p.state] += p.weight;
  const int best = recognisedState(model_.states, by_state);
  std::map<int, double> by_track;
  for (const auto& p : particles_)
    if (p.state == best) by_track[p.track] += p.weight;
  int relevant = candidates.front();
  double relevant_w = -1.0;
  for (const auto& [id, w] : by_track)
    if (w > relevant_w) relevant_w = w, relevant = id;
  const double unknown = discriminant.at(relevant)[0];
  double state_total = 0.0;
  for (double w : by_state) state_total += w;
  for (size_t s = 0; s < by_state.size(); ++s)
    out.likelihood[model_.states[s].class_index] += (1.0 - unknown) * by_state[s] / state_total;
  out.likelihood[0] += unknown;

  // Mode: regular only with evidence for a known action, `regular_after` steps in a row
  // (regular_after_other_track or regular_after_lost_track when it is for another track than
  // the working hand's).
  double state_likelihood = 0.0;  // the best match of the recognised state and track
  for (const auto& p : particles_)
    if (p.state == best && p.track == relevant) state_likelihood = std::max(state_likelihood, p.likelihood);
  // No evidence either on a track far from stage 2's hand while that reads as unknown (see
  // unknown_hand_mm).
  const bool far_from_unknown_hand =
      options_.unknown_hand_mm > 0.0 && hand_track >= 0 && relevant != hand_track && discriminant.count(hand_track) &&
      discriminant.at(hand_track)[0] > options_.unknown_threshold &&
      (newestPosition(windows.at(relevant).points) - newestPosition(windows.at(hand_track).points)).norm() >
          options_.unknown_hand_mm;
  const bool evidence = !dropped && unknown <= options_.unknown_threshold &&
                        state_likelihood >= options_.min_likelihood && !far_from_unknown_hand;
  evidence_steps_ = evidence ? evidence_steps_ + 1 : 0;
  int needed = options_.regular_after;
  if (safety_ && working_track_ >= 0 && relevant != working_track_)
    needed = working_seen ? options_.regular_after_other_track : options_.regular_after_lost_track;
  safety_ = evidence_steps_ < needed;
  const int recognised_class = model_.states[best].class_index;
  if (!safety_ && recognised_class != transfer_class_) working_track_ = relevant;
  // A transfer begun is not yet told from the way out of an interruption (see
  // confirm_transfer_steps): safety mode, the transfer still the recognised action. A transfer
  // of another track, or one after safety mode, has begun anew.
  const bool same = recognised_class == last_class_ && relevant == last_relevant_;
  class_steps_ = same ? class_steps_ + 1 : 1;
  last_class_ = safety_ ? -1 : recognised_class;
  last_relevant_ = relevant;
  const bool unconfirmed = recognised_class == transfer_class_ &&
                           (options_.confirm_transfer_steps < 0 || class_steps_ <= options_.confirm_transfer_steps);
  const bool undecided = out.likelihood[recognised_class] < options_.min_class_share;
  // Regular mode only after regular_after steps in a row that allow it (see min_class_share).
  if (!evidence || undecided)
    decided_steps_ = 0;
  else if (unconfirmed)
    decided_steps_ = std::max(decided_steps_, options_.regular_after - 1);
  else
    ++decided_steps_;
  out.safety = safety_ || unconfirmed || decided_steps_ < options_.regular_after;
  out.track_id = relevant;
  out.action = safety_ ? kUnknown : classes[recognised_class];
  return out;
}

}  // namespace triact
