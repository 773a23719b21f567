#include "core/io/labels.h"

#include <algorithm>

#include "core/io/csv.h"
#include "core/util/error.h"
#include "core/util/strings.h"

namespace triact {

namespace {

const std::vector<std::string> kLabelsHeader = {"begin_frame", "end_frame", "action"};

std::string knownNames(const Task& task) {
  std::string s;
  for (const auto& n : task.classNames()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

void checkSegment(const Segment& s, const Segment* previous, const Task& task,
                  const std::function<Error(const std::string&)>& error) {
  if (s.begin_frame < 0) throw error("begin_frame must not be negative");
  if (s.end_frame < s.begin_frame)
    throw error("end_frame " + std::to_string(s.end_frame) + " is before begin_frame " +
                std::to_string(s.begin_frame));
  if (!task.isKnownLabel(s.action))
    throw error("unknown action '" + s.action + "'; expected one of " + knownNames(task));
  if (previous && s.begin_frame <= previous->end_frame)
    throw error("segment " + std::to_string(s.begin_frame) + "-" + std::to_string(s.end_frame) +
                (s.begin_frame < previous->begin_frame ? " is not sorted after" : " overlaps") + " the segment " +
                std::to_string(previous->begin_frame) + "-" + std::to_string(previous->end_frame));
}

}  // namespace

std::vector<Segment> readLabels(const std::string& path, const Task& task) {
  std::vector<Segment> segments;
  CsvReadOptions options;
  options.allow_comments = true;
  readCsv(
      path, kLabelsHeader,
      [&](int line, const std::vector<std::string>& f) {
        const auto b = parseInt(f[0]), e = parseInt(f[1]);
        if (!b) throw lineError(path, line, "begin_frame '" + f[0] + "' is not an integer");
        if (!e) throw lineError(path, line, "end_frame '" + f[1] + "' is not an integer");
        Segment s{static_cast<int>(*b), static_cast<int>(*e), f[2]};
        checkSegment(s, segments.empty() ? nullptr : &segments.back(), task,
                     [&](const std::string& m) { return lineError(path, line, m); });
        segments.push_back(s);
      },
      options);
  return segments;
}

void checkLabels(const std::vector<Segment>& segments, const Task& task, const std::string& source) {
  for (size_t i = 0; i < segments.size(); ++i)
    checkSegment(segments[i], i ? &segments[i - 1] : nullptr, task,
                 [&](const std::string& m) { return Error(source + ": segment " + std::to_string(i + 1) + ": " + m); });
}

void writeLabels(const std::string& path, const std::vector<Segment>& segments, bool keep_backup) {
  std::string out = joinCsv(kLabelsHeader) + "\n";
  for (const auto& s : segments)
    out += std::to_string(s.begin_frame) + "," + std::to_string(s.end_frame) + "," + s.action + "\n";
  writeFileAtomic(path, out, keep_backup);
}

std::string labelAt(const std::vector<Segment>& segments, int frame) {
  auto it = std::upper_bound(segments.begin(), segments.end(), frame,
                             [](int f, const Segment& s) { return f < s.begin_frame; });
  if (it == segments.begin()) return "";
  --it;
  return frame <= it->end_frame ? it->action : "";
}

std::vector<Segment> segmentsUpTo(std::vector<Segment> segments, int last) {
  segments.erase(
      std::remove_if(segments.begin(), segments.end(), [last](const Segment& s) { return s.begin_frame > last; }),
      segments.end());
  for (auto& s : segments) s.end_frame = std::min(s.end_frame, last);
  return segments;
}

}  // namespace triact
