#include "core/eval/tracking_eval.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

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

TrackingScore scoreTracking(const std::string& name, const std::vector<HandEstimate>& hand, const GroundTruth& gt) {
  TrackingScore s;
  s.name = name;
  std::map<int, const HandEstimate*> by_frame;
  for (const auto& h : hand) {
    by_frame[h.frame] = &h;
    s.reinitialisations += h.reinit;
  }
  std::vector<double> errors;
  for (const auto& [frame, g] : gt) {
    if (!g.hasWrist()) continue;
    ++s.frames;
    auto it = by_frame.find(frame);
    if (it == by_frame.end()) continue;
    ++s.estimated;
    errors.push_back((it->second->wrist - g.wrist).norm());
  }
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
  return {{"name", name},           {"frames", frames},
          {"estimated", estimated}, {"coverage", coverage()},
          {"mean_error_mm", mean_error_mm}, {"std_error_mm", std_error_mm},
          {"median_error_mm", median_error_mm}, {"max_error_mm", max_error_mm},
          {"reinitialisations", reinitialisations}};
}

std::string formatTrackingScores(const std::vector<TrackingScore>& scores) {
  std::string out = "sequence      frames  hand est.  mean err  std err  median  max     reinit\n";
  char line[256];
  for (const auto& s : scores) {
    std::snprintf(line, sizeof(line), "%-12s %7d  %7.1f%%  %6.1f mm  %5.1f mm  %5.1f  %6.1f  %5d\n", s.name.c_str(),
                  s.frames, 100.0 * s.coverage(), s.mean_error_mm, s.std_error_mm, s.median_error_mm, s.max_error_mm,
                  s.reinitialisations);
    out += line;
  }
  return out;
}

}  // namespace triact
