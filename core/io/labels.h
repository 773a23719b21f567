#pragma once
// labels.csv / segments.csv: action segments, `end_frame` inclusive, sorted, not overlapping.

#include <string>
#include <vector>

#include "core/io/task.h"

namespace triact {

struct Segment {
  int begin_frame = 0;
  int end_frame = 0;  // inclusive
  std::string action;
  bool operator==(const Segment& o) const {
    return begin_frame == o.begin_frame && end_frame == o.end_frame && action == o.action;
  }
};

// Reads and checks a labels file against the task's action names.
std::vector<Segment> readLabels(const std::string& path, const Task& task);
// Checks order, overlap and action names; `source` names the file in the message.
void checkLabels(const std::vector<Segment>& segments, const Task& task, const std::string& source);
// Atomic write; with keep_backup the previous file stays as `path`.bak.
void writeLabels(const std::string& path, const std::vector<Segment>& segments, bool keep_backup = false);
// The action of `frame`, or "" when no segment covers it.
std::string labelAt(const std::vector<Segment>& segments, int frame);
// The segments up to frame `last` (inclusive): later ones dropped, one across it cut there.
std::vector<Segment> segmentsUpTo(std::vector<Segment> segments, int last);

}  // namespace triact
