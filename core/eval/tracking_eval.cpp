#include "core/eval/tracking_eval.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <opencv2/core/utility.hpp>

#include "core/io/csv.h"
#include "core/util/error.h"
#include "core/util/statistics.h"
#include "core/util/strings.h"

namespace triact {

std::vector<HandEstimate> readHandCsv(const std::string& path) {
  std::vector<HandEstimate> out;
  readCsv(path, {"frame", "track_id", "x", "y", "z", "reinit"}, [&](int line, const std::vector<std::string>& f) {
    HandEstimate h;
    const auto frame = parseInt(f[0]), id = parseInt(f[1]), reinit = parseInt(f[5]);
    const auto x = parseDouble(f[2]), y = parseDouble(f[3]), z = parseDouble(f[4]);
    if (!frame || !id || !x || !y || !z || !reinit || (*reinit != 0 && *reinit != 1))
      throw lineError(path, line, "expected integers frame and track_id, numbers x y z and reinit 0 or 1");
    h.frame = static_cast<int>(*frame);
    h.track_id = static_cast<int>(*id);
    h.wrist = Eigen::Vector3d(*x, *y, *z);
    h.reinit = *reinit == 1;
    out.push_back(h);
  });
  return out;
}

std::map<int, bool> handHiddenInCam0(const GroundTruth& gt, const Camera& cam0,
                                     const std::function<cv::Mat(int)>& depth, double margin_mm) {
  std::vector<std::pair<int, const HandGroundTruth*>> frames;
  for (const auto& [frame, g] : gt)
    if (g.hasWristAndFingertip()) frames.emplace_back(frame, &g);
  std::vector<int> verdict(frames.size(), -1);  // -1: no depth map, 0: seen, 1: hidden
  // The depth maps are decoded in parallel; each frame's verdict is its own.
  cv::parallel_for_(cv::Range(0, static_cast<int>(frames.size())), [&](const cv::Range& range) {
    for (int k = range.start; k < range.end; ++k) {
      const HandGroundTruth& g = *frames[static_cast<size_t>(k)].second;
      const cv::Mat d = depth(frames[static_cast<size_t>(k)].first);
      if (d.empty()) continue;
      int behind = 0;
      for (double along : {0.2, 0.4, 0.6, 0.8}) {
        const Eigen::Vector3d p = g.wrist + along * (g.fingertip - g.wrist);
        const double z = cam0.depth(p);
        const Eigen::Vector2d px = z > 0.0 ? cam0.project(p) : Eigen::Vector2d(-1.0, -1.0);
        const int u = static_cast<int>(std::lround(px.x())), v = static_cast<int>(std::lround(px.y()));
        if (u < 0 || v < 0 || u >= d.cols || v >= d.rows) {
          ++behind;  // out of sight
          continue;
        }
        const uint16_t seen = d.at<uint16_t>(v, u);
        if (seen > 0 && seen < z - margin_mm) ++behind;
      }
      verdict[static_cast<size_t>(k)] = behind >= 2;
    }
  });
  std::map<int, bool> hidden;
  for (size_t k = 0; k < frames.size(); ++k)
    if (verdict[k] >= 0) hidden[frames[k].first] = verdict[k] == 1;
  return hidden;
}

TrackingScore scoreTracking(const std::string& name, const std::vector<HandEstimate>& hand, const GroundTruth& gt,
                            const std::vector<Segment>& labels, const std::map<int, bool>& hidden) {
  TrackingScore s;
  s.name = name;
  if (!hidden.empty()) s.hidden_frames = 0;
  std::map<int, const HandEstimate*> by_frame;
  for (const auto& h : hand) {
    by_frame[h.frame] = &h;
    s.reinitialisations += h.reinit;
  }
  for (const auto& segment : labels) {
    const bool known = std::any_of(s.by_action.begin(), s.by_action.end(),
                                   [&](const ActionError& a) { return a.action == segment.action; });
    if (!known) s.by_action.push_back({segment.action, 0, 0.0});
  }
  std::vector<double> errors;
  int run_begin = -1;  // first frame of the current run of far frames, -1: none
  for (const auto& [frame, g] : gt) {
    if (!g.hasWrist()) continue;
    ++s.frames;
    auto it = by_frame.find(frame);
    const double error = it == by_frame.end() ? 0.0 : (it->second->wrist - g.wrist).norm();
    const bool far = it != by_frame.end() && error > s.far_error_mm;
    if (!far) {
      run_begin = -1;
    } else {
      ++s.far_frames;
      if (run_begin < 0) run_begin = frame;
      if (s.longest_far_begin < 0 || frame - run_begin > s.longest_far_end - s.longest_far_begin)
        s.longest_far_begin = run_begin, s.longest_far_end = frame;
    }
    if (it == by_frame.end()) continue;
    ++s.estimated;
    errors.push_back(error);
    const std::string action = labelAt(labels, frame);
    for (auto& a : s.by_action)
      if (a.action == action) ++a.frames, a.mean_error_mm += error;
    if (const auto along = g.alongArm(it->second->wrist)) {
      ++s.arm_frames;
      s.up_forearm_mm += along->up_forearm_mm;
      s.to_fingertip_mm += along->to_fingertip_mm;
    }
    if (const auto h = hidden.find(frame); h != hidden.end()) {
      if (h->second)
        ++s.hidden_frames, s.hidden_error_mm += error;
      else
        ++s.visible_frames, s.visible_error_mm += error;
    }
  }
  for (auto& a : s.by_action)
    if (a.frames > 0) a.mean_error_mm /= a.frames;
  if (s.hidden_frames > 0) s.hidden_error_mm /= s.hidden_frames;
  if (s.arm_frames > 0) s.up_forearm_mm /= s.arm_frames, s.to_fingertip_mm /= s.arm_frames;
  if (s.visible_frames > 0) s.visible_error_mm /= s.visible_frames;
  if (!errors.empty()) {
    double sum = 0.0, sum2 = 0.0;
    for (double e : errors) sum += e, sum2 += e * e;
    s.mean_error_mm = sum / errors.size();
    s.std_error_mm = std::sqrt(std::max(0.0, sum2 / errors.size() - s.mean_error_mm * s.mean_error_mm));
    s.median_error_mm = upperMedian(errors);
    s.max_error_mm = *std::max_element(errors.begin(), errors.end());
  }
  return s;
}

nlohmann::json TrackingScore::toJson() const {
  nlohmann::json longest = nullptr, actions = nlohmann::json::array();
  if (far_frames > 0)
    longest = {{"begin_frame", longest_far_begin}, {"end_frame", longest_far_end}, {"frames", longestFarFrames()}};
  for (const auto& a : by_action) {
    nlohmann::json mean = nullptr;
    if (a.frames > 0) mean = a.mean_error_mm;
    actions.push_back({{"action", a.action}, {"frames", a.frames}, {"mean_error_mm", mean}});
  }
  nlohmann::json visibility = nullptr;
  if (hidden_frames >= 0) {
    visibility = {{"hidden_frames", hidden_frames}, {"visible_frames", visible_frames}};
    visibility["hidden_error_mm"] = hidden_frames > 0 ? nlohmann::json(hidden_error_mm) : nlohmann::json(nullptr);
    visibility["visible_error_mm"] = visible_frames > 0 ? nlohmann::json(visible_error_mm) : nlohmann::json(nullptr);
  }
  nlohmann::json along_arm = nullptr;
  if (arm_frames > 0)
    along_arm = {{"frames", arm_frames}, {"up_forearm_mm", up_forearm_mm}, {"to_fingertip_mm", to_fingertip_mm}};
  return {{"name", name},
          {"frames", frames},
          {"estimated", estimated},
          {"coverage", coverage()},
          {"mean_error_mm", mean_error_mm},
          {"std_error_mm", std_error_mm},
          {"median_error_mm", median_error_mm},
          {"max_error_mm", max_error_mm},
          {"reinitialisations", reinitialisations},
          {"far_error_mm", far_error_mm},
          {"far_frames", far_frames},
          {"longest_far", longest},
          {"by_action", actions},
          {"cam0_visibility", visibility},
          {"error_along_arm", along_arm}};
}

namespace {

std::string actionTable(const std::vector<TrackingScore>& scores, const std::vector<std::string>& actions) {
  char line[256];
  std::string out = "\nmean error (mm) while each labelled action is done\nsequence    ";
  for (const auto& action : actions) {
    std::snprintf(line, sizeof(line), " %9s", action.c_str());
    out += line;
  }
  out += "\n";
  for (const auto& s : scores) {
    std::snprintf(line, sizeof(line), "%-12s", s.name.c_str());
    out += line;
    for (const auto& action : actions) {
      const auto a = std::find_if(s.by_action.begin(), s.by_action.end(),
                                  [&](const ActionError& e) { return e.action == action; });
      if (a != s.by_action.end() && a->frames > 0)
        std::snprintf(line, sizeof(line), " %9.1f", a->mean_error_mm);
      else
        std::snprintf(line, sizeof(line), " %9s", "-");
      out += line;
    }
    out += "\n";
  }
  return out;
}

std::string visibilityTable(const std::vector<TrackingScore>& scores) {
  char line[256];
  std::string out =
      "\nthe true hand hidden from cam0 (its ground-truth depth: a surface nearer than the hand)\n"
      "sequence      hidden  mean err hidden  mean err visible\n";
  auto mm = [](int frames, double error) {
    char text[32] = "-";
    if (frames > 0) std::snprintf(text, sizeof(text), "%.1f", error);
    return std::string(text);
  };
  for (const auto& s : scores) {
    if (s.hidden_frames < 0) {
      std::snprintf(line, sizeof(line), "%-12s       -  (no depth maps)\n", s.name.c_str());
    } else {
      const int n = s.hidden_frames + s.visible_frames;
      std::snprintf(line, sizeof(line), "%-12s  %5.1f%%  %15s  %16s\n", s.name.c_str(),
                    n ? 100.0 * s.hidden_frames / n : 0.0, mm(s.hidden_frames, s.hidden_error_mm).c_str(),
                    mm(s.visible_frames, s.visible_error_mm).c_str());
    }
    out += line;
  }
  return out;
}

std::string alongArmTable(const std::vector<TrackingScore>& scores) {
  char line[256];
  std::string out =
      "\nwhere the estimates lie from the true wrist (mean of the error's signed component, mm)\n"
      "sequence    up the forearm  towards the fingertip\n";
  for (const auto& s : scores) {
    if (s.arm_frames > 0)
      std::snprintf(line, sizeof(line), "%-12s %13.1f  %21.1f\n", s.name.c_str(), s.up_forearm_mm, s.to_fingertip_mm);
    else
      std::snprintf(line, sizeof(line), "%-12s %13s  %21s\n", s.name.c_str(), "-", "-");
    out += line;
  }
  return out;
}

}  // namespace

TrackingSummary summarizeTracking(const std::vector<TrackingScore>& scores) {
  TrackingSummary sum;
  for (const auto& s : scores) {
    if (s.frames == 0) continue;
    const bool first = sum.sequences++ == 0;
    sum.mean_of_means_mm += s.mean_error_mm;
    sum.min_mean_mm = first ? s.mean_error_mm : std::min(sum.min_mean_mm, s.mean_error_mm);
    sum.max_mean_mm = first ? s.mean_error_mm : std::max(sum.max_mean_mm, s.mean_error_mm);
    sum.min_std_mm = first ? s.std_error_mm : std::min(sum.min_std_mm, s.std_error_mm);
    sum.max_std_mm = first ? s.std_error_mm : std::max(sum.max_std_mm, s.std_error_mm);
    sum.reinitialisations += s.reinitialisations;
    sum.frames += s.frames;
    sum.estimated += s.estimated;
  }
  if (sum.sequences > 0) sum.mean_of_means_mm /= sum.sequences;
  return sum;
}

nlohmann::json TrackingSummary::toJson() const {
  return {{"sequences", sequences},
          {"mean_of_means_mm", mean_of_means_mm},
          {"mean_error_mm_range", {min_mean_mm, max_mean_mm}},
          {"std_error_mm_range", {min_std_mm, max_std_mm}},
          {"reinitialisations", reinitialisations},
          {"frames", frames},
          {"estimated", estimated}};
}

std::string formatTrackingScores(const std::vector<TrackingScore>& scores) {
  char line[256];
  const std::string far = ">" + formatNumber(TrackingScore{}.far_error_mm) + " mm";
  std::snprintf(line, sizeof(line),
                "sequence      frames  hand est.  mean err  std err  median  max     reinit  %7s  longest run %s\n",
                far.c_str(), far.c_str());
  std::string out = line;
  for (const auto& s : scores) {
    std::snprintf(line, sizeof(line), "%-12s %7d  %7.1f%%  %6.1f mm  %5.1f mm  %5.1f  %6.1f  %5d  %6.1f%%",
                  s.name.c_str(), s.frames, 100.0 * s.coverage(), s.mean_error_mm, s.std_error_mm, s.median_error_mm,
                  s.max_error_mm, s.reinitialisations, s.frames ? 100.0 * s.far_frames / s.frames : 0.0);
    out += line;
    if (s.far_frames > 0) {
      std::snprintf(line, sizeof(line), "  %d frames (%d-%d)", s.longestFarFrames(), s.longest_far_begin,
                    s.longest_far_end);
      out += line;
    }
    out += "\n";
  }
  if (const TrackingSummary sum = summarizeTracking(scores); sum.sequences > 1) {
    std::snprintf(line, sizeof(line),
                  "over the %d: mean error %.1f mm (the sequences' means %.1f-%.1f), std %.1f-%.1f mm, %d "
                  "re-initialisation%s, a hand estimate in %.1f%% of the frames\n",
                  sum.sequences, sum.mean_of_means_mm, sum.min_mean_mm, sum.max_mean_mm, sum.min_std_mm, sum.max_std_mm,
                  sum.reinitialisations, sum.reinitialisations == 1 ? "" : "s",
                  sum.frames ? 100.0 * sum.estimated / sum.frames : 0.0);
    out += line;
  }
  // The actions of all labels, in the order they first occur.
  std::vector<std::string> actions;
  for (const auto& s : scores)
    for (const auto& a : s.by_action)
      if (std::find(actions.begin(), actions.end(), a.action) == actions.end()) actions.push_back(a.action);
  if (!actions.empty()) out += actionTable(scores, actions);
  if (std::any_of(scores.begin(), scores.end(), [](const TrackingScore& s) { return s.hidden_frames >= 0; }))
    out += visibilityTable(scores);
  if (std::any_of(scores.begin(), scores.end(), [](const TrackingScore& s) { return s.arm_frames > 0; }))
    out += alongArmTable(scores);
  return out;
}

}  // namespace triact
