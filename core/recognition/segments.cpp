#include "core/recognition/segments.h"

#include <algorithm>

namespace triact {

std::vector<Segment> segmentsFromFrames(const std::vector<RecognitionFrame>& frames, int min_frames, int lag) {
  std::vector<Segment> runs;
  for (const auto& f : frames) {
    if (!runs.empty() && runs.back().action == f.action) {
      runs.back().end_frame = f.frame;
    } else {
      if (!runs.empty()) runs.back().end_frame = f.frame - 1;  // a run lasts until the next one starts
      runs.push_back({f.frame, f.frame, f.action});
    }
  }
  std::vector<Segment> out;
  for (const auto& r : runs) {
    const bool short_run = r.end_frame - r.begin_frame + 1 < min_frames;
    if (!out.empty() && (short_run || out.back().action == r.action)) {
      out.back().end_frame = r.end_frame;
    } else {
      out.push_back(r);
    }
  }
  if (lag > 0 && !out.empty()) {
    const int first = out.front().begin_frame, last = out.back().end_frame;
    for (size_t i = 0; i < out.size(); ++i) {
      out[i].begin_frame = i == 0 ? first : std::max(first, out[i].begin_frame - lag);
      out[i].end_frame = i + 1 == out.size() ? last : std::max(first, out[i].end_frame - lag);
    }
    // A segment shorter than the lag may vanish at the start.
    out.erase(std::remove_if(out.begin(), out.end(), [](const Segment& s) { return s.end_frame < s.begin_frame; }),
              out.end());
  }
  return out;
}

}  // namespace triact
