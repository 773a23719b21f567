#pragma once
// ELAN's annotation format (.eaf, EAF 3.0): one tier of time-aligned annotations per labels
// file, so that labels made here can be checked and edited in ELAN and come back. Times are
// milliseconds from frames.csv: a segment [b, e] runs from the time of frame b to the time
// of frame e + 1 (where the next frame would begin), so that touching segments share a time
// slot, as they do in ELAN. Frame numbers that are not in the sequence (dropped frames, or
// one after the last) get their time by linear interpolation between the neighbouring
// frames, or by the mean frame interval beyond the ends; the import maps times back to the
// nearest frame number the same way, so export and import give back the same segments.

#include <string>
#include <vector>

#include "core/io/labels.h"

namespace triact {

// The map between frame numbers and times (ms) of one sequence.
class FrameClock {
 public:
  // `frames` strictly increasing, `times_ms` one per frame, strictly increasing; at least
  // one frame. Throws triact::Error otherwise.
  FrameClock(std::vector<int> frames, std::vector<double> times_ms);
  double timeOf(int frame) const;
  // The frame number whose time is nearest `time_ms` (frame numbers >= 0).
  int frameAt(double time_ms) const;

 private:
  double period() const;
  std::vector<int> frames_;
  std::vector<double> times_;
};

struct EafTier {
  std::string name;               // TIER_ID
  std::vector<Segment> segments;  // in frames
};

// Writes the tiers (each checked with checkLabels) to `path` atomically; `media_file` goes
// into the header (may be empty).
void writeEaf(const std::string& path, const std::vector<EafTier>& tiers, const FrameClock& clock, const Task& task,
              const std::string& media_file = "");
// Reads every tier of `path`. Throws triact::Error naming the file and the line for a file
// that is not EAF, a missing or undefined time slot, a value that is no action of `task`,
// or a tier whose annotations overlap.
std::vector<EafTier> readEaf(const std::string& path, const FrameClock& clock, const Task& task);

}  // namespace triact
