#include "core/eval/recognition_eval.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace triact {

namespace {

double timeOf(const std::map<int, double>& t, int frame) {
  auto it = t.find(frame);
  return it != t.end() ? it->second : frame * (1000.0 / 14.0);
}

bool overlaps(const Segment& a, const Segment& b) { return a.begin_frame <= b.end_frame && b.begin_frame <= a.end_frame; }

double iou(const Segment& a, const Segment& b) {
  const int inter = std::min(a.end_frame, b.end_frame) - std::max(a.begin_frame, b.begin_frame) + 1;
  if (inter <= 0) return 0.0;
  const int uni = std::max(a.end_frame, b.end_frame) - std::min(a.begin_frame, b.begin_frame) + 1;
  return double(inter) / uni;
}

double meanOf(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / v.size();
}
double maxOf(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }
double stdOf(const std::vector<double>& v) {
  const double m = meanOf(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return v.empty() ? 0.0 : std::sqrt(s / v.size());
}

}  // namespace

int alignSegments(const std::vector<Segment>& truth, const std::vector<Segment>& rec,
                  const std::map<int, double>& time_ms, std::map<std::string, ClassScore>& per_class) {
  const size_t n = truth.size(), m = rec.size();
  // Fewest edits first; of the alignments with as few, the one whose matched segments lie
  // nearest in time (the sum of their begin and end offsets, frames): with the edits alone a
  // recognised segment could be matched to a true one of its action far away (an insertion of
  // unknown 80 frames after the true interruption taken for it, the true one's begin offset 6 s).
  using Cost = std::pair<int, long>;  // edits, frames of offset of the matches
  auto apart = [&](size_t i, size_t j) {
    return static_cast<long>(std::abs(truth[i].begin_frame - rec[j].begin_frame) +
                             std::abs(truth[i].end_frame - rec[j].end_frame));
  };
  auto plus = [](const Cost& c, int edits, long frames) { return Cost{c.first + edits, c.second + frames}; };
  std::vector<std::vector<Cost>> d(n + 1, std::vector<Cost>(m + 1));
  for (size_t i = 0; i <= n; ++i) d[i][0] = {static_cast<int>(i), 0};
  for (size_t j = 0; j <= m; ++j) d[0][j] = {static_cast<int>(j), 0};
  auto diagonal = [&](size_t i, size_t j) {
    return truth[i - 1].action == rec[j - 1].action ? plus(d[i - 1][j - 1], 0, apart(i - 1, j - 1))
                                                    : plus(d[i - 1][j - 1], 1, 0);
  };
  for (size_t i = 1; i <= n; ++i)
    for (size_t j = 1; j <= m; ++j)
      d[i][j] = std::min({diagonal(i, j), plus(d[i - 1][j], 1, 0), plus(d[i][j - 1], 1, 0)});
  // Backtrace; matches first, then substitutions, deletions, insertions.
  enum class Op { kMatch, kSub, kDel, kIns };
  std::vector<std::pair<Op, std::pair<int, int>>> ops;
  size_t i = n, j = m;
  while (i > 0 || j > 0) {
    if (i > 0 && j > 0 && d[i][j] == diagonal(i, j)) {
      ops.push_back({truth[i - 1].action == rec[j - 1].action ? Op::kMatch : Op::kSub, {int(i - 1), int(j - 1)}});
      --i, --j;
    } else if (i > 0 && d[i][j] == plus(d[i - 1][j], 1, 0)) {
      ops.push_back({Op::kDel, {int(i - 1), -1}}), --i;
    } else {
      ops.push_back({Op::kIns, {-1, int(j - 1)}}), --j;
    }
  }
  std::reverse(ops.begin(), ops.end());
  // The true segment each recognised one was matched to, for duplicates.
  std::vector<int> matched_to(m, -1);
  for (const auto& [op, ij] : ops)
    if (op == Op::kMatch) matched_to[ij.second] = ij.first;
  for (const auto& t : truth) ++per_class[t.action].total;
  for (const auto& [op, ij] : ops) {
    const auto [ti, ri] = ij;
    switch (op) {
      case Op::kMatch: {
        ClassScore& c = per_class[truth[ti].action];
        ++c.correct;
        c.begin_offsets_ms.push_back(timeOf(time_ms, rec[ri].begin_frame) - timeOf(time_ms, truth[ti].begin_frame));
        c.end_offsets_ms.push_back(timeOf(time_ms, rec[ri].end_frame) - timeOf(time_ms, truth[ti].end_frame));
        break;
      }
      case Op::kSub: ++per_class[truth[ti].action].substitutions; break;
      case Op::kDel: {
        ClassScore& c = per_class[truth[ti].action];
        ++c.deletions;
        if (ti + 1 == static_cast<int>(n)) ++c.last_segment_deletions;
        break;
      }
      case Op::kIns: {
        // A duplicate: next to a recognised segment of the same action that was matched to a
        // true segment this one overlaps too. Counted, not an error.
        bool duplicate = false;
        for (int k : {ri - 1, ri + 1}) {
          if (k < 0 || k >= static_cast<int>(m) || rec[k].action != rec[ri].action || matched_to[k] < 0) continue;
          duplicate = duplicate || overlaps(truth[matched_to[k]], rec[ri]);
        }
        ClassScore& c = per_class[rec[ri].action];
        if (duplicate) ++c.duplicates;
        else ++c.insertions;
        break;
      }
    }
  }
  return d[n][m].first;
}

RecognitionScore scoreRecognition(const std::vector<RecognitionInput>& inputs, const std::vector<std::string>& classes) {
  RecognitionScore s;
  s.classes = classes;
  for (const auto& c : classes) s.per_class[c];
  const double thresholds[3] = {0.10, 0.25, 0.50};
  int tp[3] = {0, 0, 0}, fp[3] = {0, 0, 0}, fn[3] = {0, 0, 0};
  for (const auto& in : inputs) {
    const int edits = alignSegments(in.truth, in.recognised, in.time_ms, s.per_class);
    SequenceRecognitionScore& seq = s.sequences.emplace_back();
    seq.name = in.name;
    seq.edits = edits;
    seq.true_segments = static_cast<int>(in.truth.size());
    // Frame accuracy over the frames the truth labels; and what safety costs: the frames of
    // known actions in safety mode (of those with a result; the start-up has one: safety).
    for (const auto& t : in.truth)
      for (int f = t.begin_frame; f <= t.end_frame; ++f) {
        const bool correct = labelAt(in.recognised, f) == t.action;
        ++s.frames, ++seq.frames;
        s.frames_correct += correct;
        seq.frames_correct += correct;
        const auto it = in.safety.find(f);
        if (t.action == "unknown" || it == in.safety.end()) continue;
        ++s.known_frames;
        s.known_frames_in_safety += it->second;
        if (t.action == "transfer") ++s.transfer_frames, s.transfer_frames_in_safety += it->second;
      }
    // Segmental edit score: the alignment's edit count over the longer segment sequence.
    const size_t longer = std::max(in.truth.size(), in.recognised.size());
    s.edit_score += longer ? 100.0 * (1.0 - double(edits) / longer) : 100.0;
    // F1@k: a recognised segment is a true positive when its IoU with a not yet matched true
    // segment of its action reaches k.
    for (int k = 0; k < 3; ++k) {
      std::vector<bool> used(in.truth.size(), false);
      for (const auto& r : in.recognised) {
        int best = -1;
        double best_iou = 0.0;
        for (size_t t = 0; t < in.truth.size(); ++t) {
          if (used[t] || in.truth[t].action != r.action) continue;
          const double v = iou(r, in.truth[t]);
          if (v > best_iou) best_iou = v, best = static_cast<int>(t);
        }
        if (best >= 0 && best_iou >= thresholds[k]) used[best] = true, ++tp[k];
        else ++fp[k];
      }
      for (bool u : used) fn[k] += !u;
    }
    // Safety mode on unknown segments.
    for (const auto& t : in.truth) {
      if (t.action != "unknown") continue;
      UnknownSegmentScore u{in.name, t.begin_frame, t.end_frame};
      for (auto it = in.safety.lower_bound(t.begin_frame); it != in.safety.end() && it->first <= t.end_frame; ++it) {
        if (!u.safety && it->second) {
          u.safety = true;
          u.latency_ms = std::max(0.0, timeOf(in.time_ms, it->first) - timeOf(in.time_ms, t.begin_frame));
        }
        if (!u.safety) continue;
        ++u.frames_after_entry;
        u.regular_after_entry += !it->second;
      }
      // Held: the first run of frames in safety mode that lasts kSafetyHeldMs or to the
      // segment's end (frames without a result break a run).
      int run = -1;  // first frame of the current run, -1: none
      for (int f = t.begin_frame; f <= t.end_frame + 1; ++f) {
        if (run >= 0 && (f > t.end_frame || timeOf(in.time_ms, f) - timeOf(in.time_ms, run) >= kSafetyHeldMs)) {
          u.held = true;
          u.held_latency_ms = std::max(0.0, timeOf(in.time_ms, run) - timeOf(in.time_ms, t.begin_frame));
          break;
        }
        const auto it = f <= t.end_frame ? in.safety.find(f) : in.safety.end();
        if (it != in.safety.end() && it->second) {
          if (run < 0) run = f;
        } else {
          run = -1;
        }
      }
      s.unknowns.push_back(u);
    }
  }
  if (!inputs.empty()) s.edit_score /= inputs.size();
  for (int k = 0; k < 3; ++k) {
    const double p = tp[k] + fp[k] ? double(tp[k]) / (tp[k] + fp[k]) : 0.0;
    const double r = tp[k] + fn[k] ? double(tp[k]) / (tp[k] + fn[k]) : 0.0;
    s.f1[k] = p + r > 0 ? 100.0 * 2 * p * r / (p + r) : 0.0;
  }
  return s;
}

namespace {

// Of the unknown segments, the latencies of those where `flag` holds.
std::vector<double> latenciesWhere(const std::vector<UnknownSegmentScore>& unknowns, bool UnknownSegmentScore::*flag,
                                   double UnknownSegmentScore::*latency) {
  std::vector<double> ms;
  for (const auto& u : unknowns)
    if (u.*flag) ms.push_back(u.*latency);
  return ms;
}

}  // namespace

int RecognitionScore::unknownInSafety() const { return static_cast<int>(safetyLatenciesMs().size()); }

std::vector<double> RecognitionScore::safetyLatenciesMs() const {
  return latenciesWhere(unknowns, &UnknownSegmentScore::safety, &UnknownSegmentScore::latency_ms);
}

int RecognitionScore::unknownLeftSafety() const {
  return static_cast<int>(std::count_if(unknowns.begin(), unknowns.end(),
                                        [](const UnknownSegmentScore& u) { return u.regular_after_entry > 0; }));
}

int RecognitionScore::unknownFramesAfterEntry() const {
  int n = 0;
  for (const auto& u : unknowns) n += u.frames_after_entry;
  return n;
}

int RecognitionScore::unknownRegularFramesAfterEntry() const {
  int n = 0;
  for (const auto& u : unknowns) n += u.regular_after_entry;
  return n;
}

int RecognitionScore::unknownHeldInSafety() const { return static_cast<int>(heldSafetyLatenciesMs().size()); }

std::vector<double> RecognitionScore::heldSafetyLatenciesMs() const {
  return latenciesWhere(unknowns, &UnknownSegmentScore::held, &UnknownSegmentScore::held_latency_ms);
}

nlohmann::json RecognitionScore::toJson() const {
  nlohmann::json j;
  for (const auto& name : classes) {
    const ClassScore& c = per_class.at(name);
    j["classes"].push_back(
        {{"class", name},
         {"total", c.total},
         {"correct", c.correct},
         {"duplicates", c.duplicates},
         {"deletions", c.deletions},
         {"last_segment_deletions", c.last_segment_deletions},
         {"substitutions", c.substitutions},
         {"insertions", c.insertions},
         {"rr", c.rr()},
         {"wer", c.wer()},
         {"begin_offset_ms", {{"mean", meanOf(c.begin_offsets_ms)}, {"std", stdOf(c.begin_offsets_ms)}}},
         {"end_offset_ms", {{"mean", meanOf(c.end_offsets_ms)}, {"std", stdOf(c.end_offsets_ms)}}}});
  }
  j["frame_accuracy"] = frameAccuracy();
  j["edit_score"] = edit_score;
  j["f1"] = {{"10", f1[0]}, {"25", f1[1]}, {"50", f1[2]}};
  const std::vector<double> latencies = safetyLatenciesMs();
  j["unknown_segments"] = unknowns.size();
  j["unknown_in_safety"] = unknownInSafety();
  j["safety_latency_ms"] = {{"mean", meanOf(latencies)}, {"max", maxOf(latencies)}};
  const std::vector<double> held = heldSafetyLatenciesMs();
  j["unknown_held_in_safety"] = unknownHeldInSafety();
  j["safety_held_ms"] = kSafetyHeldMs;
  j["safety_held_latency_ms"] = {{"mean", meanOf(held)}, {"max", maxOf(held)}};
  j["unknown_left_safety"] = unknownLeftSafety();
  j["unknown_frames_after_entry"] = unknownFramesAfterEntry();
  j["unknown_regular_frames_after_entry"] = unknownRegularFramesAfterEntry();
  j["known_frames"] = known_frames;
  j["known_frames_in_safety"] = known_frames_in_safety;
  j["transfer_frames"] = transfer_frames;
  j["transfer_frames_in_safety"] = transfer_frames_in_safety;
  j["sequences"] = nlohmann::json::array();
  for (const auto& q : sequences)
    j["sequences"].push_back({{"sequence", q.name},
                              {"edits", q.edits},
                              {"true_segments", q.true_segments},
                              {"frame_accuracy", q.frameAccuracy()}});
  j["unknown"] = nlohmann::json::array();
  for (const auto& u : unknowns)
    j["unknown"].push_back({{"sequence", u.sequence},
                            {"begin_frame", u.begin_frame},
                            {"end_frame", u.end_frame},
                            {"safety", u.safety},
                            {"latency_ms", u.safety ? nlohmann::json(u.latency_ms) : nlohmann::json()},
                            {"held", u.held},
                            {"held_latency_ms", u.held ? nlohmann::json(u.held_latency_ms) : nlohmann::json()},
                            {"frames_after_entry", u.frames_after_entry},
                            {"regular_after_entry", u.regular_after_entry}});
  return j;
}

std::string formatRecognitionScore(const RecognitionScore& s) {
  std::ostringstream o;
  char line[256];
  std::snprintf(line, sizeof line, "%-10s %5s %5s %4s %4s %4s %4s %6s %6s %17s %17s\n", "class", "N", "H", "dup", "D", "S",
                "I", "RR", "WER", "begin ms mean/std", "end ms mean/std");
  o << line;
  for (const auto& name : s.classes) {
    const ClassScore& c = s.per_class.at(name);
    // Without true instances RR and WER are undefined: "-" (insertions still count).
    char rr[16] = "     -", wer[16] = "     -";
    if (c.total > 0) {
      std::snprintf(rr, sizeof rr, "%5.1f%%", 100.0 * c.rr());
      std::snprintf(wer, sizeof wer, "%5.1f%%", 100.0 * c.wer());
    }
    std::snprintf(line, sizeof line, "%-10s %5d %5d %4d %4d %4d %4d %s %s %8.0f/%-8.0f %8.0f/%-8.0f\n", name.c_str(),
                  c.total, c.correct, c.duplicates, c.deletions, c.substitutions, c.insertions, rr, wer,
                  meanOf(c.begin_offsets_ms), stdOf(c.begin_offsets_ms), meanOf(c.end_offsets_ms),
                  stdOf(c.end_offsets_ms));
    o << line;
  }
  std::snprintf(line, sizeof line, "frame accuracy %.1f%%, edit score %.1f, F1@{10,25,50} %.1f %.1f %.1f\n",
                100.0 * s.frameAccuracy(), s.edit_score, s.f1[0], s.f1[1], s.f1[2]);
  o << line;
  const std::vector<double> latencies = s.safetyLatenciesMs();
  const std::vector<double> held = s.heldSafetyLatenciesMs();
  if (s.unknowns.empty()) {
    o << "safety mode on unknown segments: the ground truth has none\n";
  } else {
    std::snprintf(line, sizeof line, "safety mode on unknown segments: %d of %zu, latency mean %.0f ms, max %.0f ms\n",
                  s.unknownInSafety(), s.unknowns.size(), meanOf(latencies), maxOf(latencies));
    o << line;
    constexpr double kSoonMs = 500.0;  // how soon it should be held (the recognition issue's goal)
    const int soon = static_cast<int>(std::count_if(held.begin(), held.end(), [](double ms) { return ms <= kSoonMs; }));
    std::snprintf(line, sizeof line,
                  "  held for %.1f s (or to the segment's end): %d of %zu, after mean %.0f ms, max %.0f ms; within "
                  "%.1f s: %d\n",
                  kSafetyHeldMs / 1000.0, s.unknownHeldInSafety(), s.unknowns.size(), meanOf(held), maxOf(held),
                  kSoonMs / 1000.0, soon);
    o << line;
    const int after_entry = s.unknownFramesAfterEntry(), regular = s.unknownRegularFramesAfterEntry();
    std::snprintf(line, sizeof line,
                  "  left again before the segment's end: %d of %zu, regular mode in %d of the %d frames after it was "
                  "entered (%.1f%%)\n",
                  s.unknownLeftSafety(), s.unknowns.size(), regular, after_entry,
                  after_entry ? 100.0 * regular / after_entry : 0.0);
    o << line;
  }
  // Where to look first: the unknown segments never held in safety mode, then the slowest to be.
  std::vector<const UnknownSegmentScore*> worst;
  for (const auto& u : s.unknowns) worst.push_back(&u);
  std::stable_sort(worst.begin(), worst.end(), [](const auto* a, const auto* b) {
    return a->held != b->held ? !a->held : a->held_latency_ms > b->held_latency_ms;
  });
  if (worst.size() > 3) worst.resize(3);
  std::string slowest;
  for (const auto* u : worst) {
    if (!slowest.empty()) slowest += ", ";
    slowest += u->sequence + " frames " + std::to_string(u->begin_frame) + "-" + std::to_string(u->end_frame) + " ";
    if (!u->held) {
      slowest += u->safety ? "never held" : "never";
    } else {
      std::snprintf(line, sizeof line, "%.0f ms", u->held_latency_ms);
      slowest += line;
    }
  }
  if (!slowest.empty()) o << "  slowest: " << slowest << "\n";
  auto percent = [](int part, int whole) { return whole ? 100.0 * part / whole : 0.0; };
  std::snprintf(line, sizeof line, "safety mode on known actions: %.1f%% of their frames (transfer %.1f%%)\n",
                percent(s.known_frames_in_safety, s.known_frames),
                percent(s.transfer_frames_in_safety, s.transfer_frames));
  o << line;
  std::string cut;
  for (const auto& name : s.classes) {
    const int k = s.per_class.at(name).last_segment_deletions;
    if (k > 0) cut += (cut.empty() ? "" : ", ") + name + " " + std::to_string(k);
  }
  if (!cut.empty())
    o << "deletions of a sequence's last segment (the recording may end before a window of it): " << cut << "\n";
  // Where the errors are: the sequences with the most edits (JSON `sequences`: all of them).
  std::vector<const SequenceRecognitionScore*> most;
  for (const auto& q : s.sequences)
    if (q.edits > 0) most.push_back(&q);
  std::stable_sort(most.begin(), most.end(), [](const auto* a, const auto* b) { return a->edits > b->edits; });
  if (s.sequences.size() > 1 && !most.empty()) {
    if (most.size() > 3) most.resize(3);
    o << "most edits (S + D + I):";
    for (const auto* q : most) {
      std::snprintf(line, sizeof line, " %s %d of %d segments (frame accuracy %.1f%%)%s", q->name.c_str(), q->edits,
                    q->true_segments, 100.0 * q->frameAccuracy(), q == most.back() ? "" : ",");
      o << line;
    }
    o << "\n";
  }
  return o.str();
}

}  // namespace triact
