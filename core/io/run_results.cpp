#include "core/io/run_results.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/io/csv.h"
#include "core/io/yaml.h"
#include "core/util/error.h"
#include "core/util/strings.h"

namespace fs = std::filesystem;

namespace triact {

namespace {

const std::vector<std::string> kTracksHeader = {"frame", "track_id", "cx", "cy", "cz", "theta", "a", "b", "c"};
const std::vector<std::string> kHandHeader = {"frame", "track_id", "x", "y", "z", "reinit"};
const std::vector<std::string> kRecognitionFixed = {"frame", "mode", "action", "track_id"};
const std::vector<std::string> kSegmentsHeader = {"begin_frame", "end_frame", "action"};
const std::vector<std::string> kHandTraceHeader = {
    "frame",       "track_id",    "start_x",     "start_y", "start_z",    "flow_x", "flow_y",       "flow_z",
    "shift_found", "shift_x",     "shift_y",     "shift_z", "near_start", "probe",  "held_still",   "speed_limited",
    "palm_x",      "palm_y",      "palm_z",      "axis_x",  "axis_y",     "axis_z", "hidden_steps", "shift_residual",
    "raw_wrist_x", "raw_wrist_y", "raw_wrist_z", "wrist_x", "wrist_y",    "wrist_z"};

std::string join(const std::string& dir, const char* name) { return (fs::path(dir) / name).string(); }

int parseFrame(const std::string& path, int line, const std::string& field) {
  const auto v = parseInt(field);
  if (!v || *v < 0) throw lineError(path, line, "frame '" + field + "' is not a non-negative integer");
  return static_cast<int>(*v);
}

int parseTrackId(const std::string& path, int line, const std::string& field, long long min) {
  const auto v = parseInt(field);
  if (!v || *v < min) throw lineError(path, line, "track_id '" + field + "' is not an integer >= " + std::to_string(min));
  return static_cast<int>(*v);
}

double parseFinite(const std::string& path, int line, const std::string& name, const std::string& field) {
  const auto v = parseDouble(field);
  if (!v || !std::isfinite(*v)) throw lineError(path, line, name + " '" + field + "' is not a number");
  return *v;
}

// Rows are written frame by frame; a file out of order was not written by a run.
void checkOrder(const std::string& path, int line, int frame, int previous, bool strict) {
  if (frame < previous || (strict && frame == previous))
    throw lineError(path, line,
                    "frame " + std::to_string(frame) + (frame == previous ? " has a second row" : " is before frame ") +
                        (frame == previous ? "" : std::to_string(previous)));
}

std::vector<TrackRecord> readTracks(const std::string& path) {
  std::vector<TrackRecord> out;
  readCsv(path, kTracksHeader, [&](int line, const std::vector<std::string>& f) {
    TrackRecord r;
    r.frame = parseFrame(path, line, f[0]);
    r.track_id = parseTrackId(path, line, f[1], 0);
    if (!out.empty()) {
      checkOrder(path, line, r.frame, out.back().frame, false);
      for (auto it = out.rbegin(); it != out.rend() && it->frame == r.frame; ++it)
        if (it->track_id == r.track_id)
          throw lineError(path, line, "track " + f[1] + " has a second row in frame " + f[0]);
    }
    for (int k = 0; k < 3; ++k) r.ellipsoid.center[k] = parseFinite(path, line, kTracksHeader[2 + k], f[2 + k]);
    r.ellipsoid.theta = parseFinite(path, line, "theta", f[5]);
    for (int k = 0; k < 3; ++k) {
      r.ellipsoid.axes[k] = parseFinite(path, line, kTracksHeader[6 + k], f[6 + k]);
      if (r.ellipsoid.axes[k] <= 0.0) throw lineError(path, line, kTracksHeader[6 + k] + " must be positive");
    }
    out.push_back(r);
  });
  return out;
}

std::vector<HandRecord> readHand(const std::string& path) {
  std::vector<HandRecord> out;
  readCsv(path, kHandHeader, [&](int line, const std::vector<std::string>& f) {
    HandRecord r;
    r.frame = parseFrame(path, line, f[0]);
    if (!out.empty()) checkOrder(path, line, r.frame, out.back().frame, true);
    r.track_id = parseTrackId(path, line, f[1], 0);
    for (int k = 0; k < 3; ++k) r.wrist[k] = parseFinite(path, line, kHandHeader[2 + k], f[2 + k]);
    if (f[5] != "0" && f[5] != "1") throw lineError(path, line, "reinit '" + f[5] + "' is not 0 or 1");
    r.reinit = f[5] == "1";
    out.push_back(r);
  });
  return out;
}

std::vector<HandTraceRecord> readHandTrace(const std::string& path) {
  std::vector<HandTraceRecord> out;
  readCsv(path, kHandTraceHeader, [&](int line, const std::vector<std::string>& f) {
    size_t k = 0;
    auto vec = [&] {
      Eigen::Vector3d v;
      for (int i = 0; i < 3; ++i, ++k) v[i] = parseFinite(path, line, kHandTraceHeader[k], f[k]);
      return v;
    };
    auto flag = [&] {
      if (f[k] != "0" && f[k] != "1")
        throw lineError(path, line, kHandTraceHeader[k] + " '" + f[k] + "' is not 0 or 1");
      return f[k++] == "1";
    };
    auto count = [&] {
      const auto v = parseInt(f[k]);
      if (!v || *v < 0) throw lineError(path, line, kHandTraceHeader[k] + " '" + f[k] + "' is not a count");
      ++k;
      return static_cast<int>(*v);
    };
    HandTraceRecord r;
    r.frame = parseFrame(path, line, f[k++]);
    if (!out.empty()) checkOrder(path, line, r.frame, out.back().frame, true);
    r.track_id = parseTrackId(path, line, f[k++], 0);
    r.step.start = vec();
    r.step.flow = vec();
    r.step.shift_found = flag();
    r.step.shift = vec();
    r.step.near_start = count();
    r.step.probe = flag();
    r.step.held_still = flag();
    r.step.speed_limited = flag();
    r.step.palm = vec();
    r.step.axis = vec();
    r.step.hidden_steps = count();
    r.step.shift_residual_mm = parseFinite(path, line, kHandTraceHeader[k], f[k]);
    ++k;
    r.raw_wrist = vec();
    r.wrist = vec();
    out.push_back(r);
  });
  return out;
}

// recognition.csv's header names its classes (p_<class>), so it is read first, then the
// file is read against it.
std::vector<std::string> readRecognitionHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fileError(path, "cannot be opened for reading");
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line_number == 1 && line.size() >= 3 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
    const std::string trimmed = trim(line);
    if (trimmed.empty()) continue;
    const std::vector<std::string> fields = splitCsvLine(trimmed);
    const std::string expected = joinCsv(kRecognitionFixed) + ",p_<class>...";
    if (fields.size() <= kRecognitionFixed.size() ||
        !std::equal(kRecognitionFixed.begin(), kRecognitionFixed.end(), fields.begin()))
      throw lineError(path, line_number, "expected the header '" + expected + "', found '" + trimmed + "'");
    for (size_t i = kRecognitionFixed.size(); i < fields.size(); ++i)
      if (fields[i].size() < 3 || fields[i].compare(0, 2, "p_") != 0 || !isLowercaseIdentifier(fields[i].substr(2)))
        throw lineError(path, line_number, "header field '" + fields[i] + "' is not p_<class>");
    return fields;
  }
  throw fileError(path, "is empty; expected a header 'frame,mode,action,track_id,p_<class>...'");
}

void readRecognition(const std::string& path, RunResults* results) {
  const std::vector<std::string> header = readRecognitionHeader(path);
  std::vector<std::string> classes;
  for (size_t i = kRecognitionFixed.size(); i < header.size(); ++i) classes.push_back(header[i].substr(2));
  std::vector<RecognitionRecord> out;
  readCsv(path, header, [&](int line, const std::vector<std::string>& f) {
    RecognitionRecord r;
    r.frame = parseFrame(path, line, f[0]);
    if (!out.empty()) checkOrder(path, line, r.frame, out.back().frame, true);
    if (f[1] != "regular" && f[1] != "safety")
      throw lineError(path, line, "mode '" + f[1] + "' is not regular or safety");
    r.safety = f[1] == "safety";
    if (std::find(classes.begin(), classes.end(), f[2]) == classes.end())
      throw lineError(path, line, "action '" + f[2] + "' is not one of the header's classes");
    r.action = f[2];
    r.track_id = parseTrackId(path, line, f[3], -1);
    for (size_t i = kRecognitionFixed.size(); i < header.size(); ++i)
      r.likelihood.push_back(parseFinite(path, line, header[i], f[i]));
    out.push_back(std::move(r));
  });
  results->classes = std::move(classes);
  results->recognition = std::move(out);
}

// segments.csv is written by writeLabels (labels.csv's format), but its actions are the
// model's classes rather than a task's, so they are checked against recognition.csv.
std::vector<Segment> readSegments(const std::string& path, const std::vector<std::string>& classes) {
  std::vector<Segment> out;
  CsvReadOptions options;
  options.allow_comments = true;
  readCsv(
      path, kSegmentsHeader,
      [&](int line, const std::vector<std::string>& f) {
        const auto b = parseInt(f[0]), e = parseInt(f[1]);
        if (!b || *b < 0) throw lineError(path, line, "begin_frame '" + f[0] + "' is not a non-negative integer");
        if (!e) throw lineError(path, line, "end_frame '" + f[1] + "' is not an integer");
        Segment s{static_cast<int>(*b), static_cast<int>(*e), f[2]};
        if (s.end_frame < s.begin_frame)
          throw lineError(path, line, "end_frame " + f[1] + " is before begin_frame " + f[0]);
        if (!out.empty() && s.begin_frame <= out.back().end_frame)
          throw lineError(path, line, "segment " + f[0] + "-" + f[1] + " overlaps or precedes the segment " +
                                          std::to_string(out.back().begin_frame) + "-" +
                                          std::to_string(out.back().end_frame));
        if (std::find(classes.begin(), classes.end(), s.action) == classes.end())
          throw lineError(path, line, "action '" + s.action + "' is not one of recognition.csv's classes");
        out.push_back(std::move(s));
      },
      options);
  return out;
}

}  // namespace

std::pair<const TrackRecord*, const TrackRecord*> RunResults::tracksAt(int frame) const {
  const TrackRecord* begin = tracks.data();
  const TrackRecord* end = begin + tracks.size();
  const TrackRecord* first =
      std::lower_bound(begin, end, frame, [](const TrackRecord& t, int f) { return t.frame < f; });
  const TrackRecord* last = std::upper_bound(first, end, frame, [](int f, const TrackRecord& t) { return f < t.frame; });
  return {first, last};
}

const HandRecord* RunResults::handAt(int frame) const {
  auto it = std::lower_bound(hand.begin(), hand.end(), frame, [](const HandRecord& h, int f) { return h.frame < f; });
  return it != hand.end() && it->frame == frame ? &*it : nullptr;
}

const RecognitionRecord* RunResults::recognitionAt(int frame) const {
  auto it = std::lower_bound(recognition.begin(), recognition.end(), frame,
                             [](const RecognitionRecord& r, int f) { return r.frame < f; });
  return it != recognition.end() && it->frame == frame ? &*it : nullptr;
}

bool hasRunResults(const std::string& dir) {
  std::error_code ec;
  return fs::is_regular_file(join(dir, "tracks.csv"), ec) || fs::is_regular_file(join(dir, "hand.csv"), ec);
}

RunResults readRunResults(const std::string& dir) {
  RunResults r;
  r.dir = dir;
  r.tracks = readTracks(join(dir, "tracks.csv"));
  r.hand = readHand(join(dir, "hand.csv"));
  std::error_code ec;
  const std::string recognition = join(dir, "recognition.csv"), segments = join(dir, "segments.csv");
  if (fs::exists(recognition, ec)) readRecognition(recognition, &r);
  if (fs::exists(segments, ec)) {
    // A run without stage 3 removes both; segments alone are left over from something else.
    if (!r.hasRecognition()) throw fileError(segments, "without recognition.csv, whose classes it names");
    r.segments = readSegments(segments, r.classes);
  }
  const std::string trace = join(dir, "hand_trace.csv");
  if (fs::exists(trace, ec)) r.hand_trace = readHandTrace(trace);
  r.frames = readRunFrames(dir);
  return r;
}

int readRunFrames(const std::string& dir) {
  const std::string options = join(dir, "options.yaml");
  std::error_code ec;
  if (!fs::exists(options, ec)) return -1;
  const cv::FileStorage yaml = openYaml(options);
  const cv::FileNode frames = yaml["frames"];
  if (frames.empty()) return -1;
  if (!frames.isInt() || static_cast<int>(frames) < 0)
    throw fileError(options, "'frames' is not a count of frames (an integer >= 0)");
  return static_cast<int>(frames);
}

int lastRunFrame(int run_frames, const std::vector<int>& sequence_frames) {
  if (sequence_frames.empty() || run_frames == 0) return -1;
  if (run_frames < 0 || static_cast<size_t>(run_frames) >= sequence_frames.size()) return sequence_frames.back();
  return sequence_frames[static_cast<size_t>(run_frames) - 1];
}

namespace {

constexpr double kPerMm = 10.0;     // positions and axes: to 0.1 mm
constexpr double kPerRadian = 1e4;  // theta

Eigen::Vector3d roundedMm(const Eigen::Vector3d& v) {
  return {roundedTo(v.x(), kPerMm), roundedTo(v.y(), kPerMm), roundedTo(v.z(), kPerMm)};
}

}  // namespace

TrackRecord roundedAsWritten(TrackRecord record) {
  Ellipsoid& e = record.ellipsoid;
  e.center = roundedMm(e.center);
  e.axes = roundedMm(e.axes);
  e.theta = roundedTo(e.theta, kPerRadian);
  return record;
}

HandRecord roundedAsWritten(HandRecord record) {
  record.wrist = roundedMm(record.wrist);
  return record;
}

void writeTracksCsv(const std::string& path, const std::vector<TrackRecord>& tracks) {
  std::string text = joinCsv(kTracksHeader) + "\n";
  for (const auto& r : tracks) {
    const Ellipsoid& e = r.ellipsoid;
    text += std::to_string(r.frame) + "," + std::to_string(r.track_id) + "," + formatRounded(e.center.x(), kPerMm) +
            "," + formatRounded(e.center.y(), kPerMm) + "," + formatRounded(e.center.z(), kPerMm) + "," +
            formatRounded(e.theta, kPerRadian) + "," + formatRounded(e.axes.x(), kPerMm) + "," +
            formatRounded(e.axes.y(), kPerMm) + "," + formatRounded(e.axes.z(), kPerMm) + "\n";
  }
  writeFileAtomic(path, text);
}

void writeHandTraceCsv(const std::string& path, const std::vector<HandTraceRecord>& rows) {
  std::string csv = joinCsv(kHandTraceHeader) + "\n";
  auto add = [&csv](const Eigen::Vector3d& v, double scale) {
    for (int k = 0; k < 3; ++k) csv += "," + formatRounded(v[k], scale);
  };
  auto flag = [&csv](bool on) { csv += on ? ",1" : ",0"; };
  for (const auto& r : rows) {
    csv += std::to_string(r.frame) + "," + std::to_string(r.track_id);
    add(r.step.start, kPerMm);
    add(r.step.flow, kPerMm);
    flag(r.step.shift_found);
    add(r.step.shift, kPerMm);
    csv += "," + std::to_string(r.step.near_start);
    flag(r.step.probe);
    flag(r.step.held_still);
    flag(r.step.speed_limited);
    add(r.step.palm, kPerMm);
    add(r.step.axis, 1e4);
    csv += "," + std::to_string(r.step.hidden_steps) + "," + formatRounded(r.step.shift_residual_mm, kPerMm);
    add(r.raw_wrist, kPerMm);
    add(r.wrist, kPerMm);
    csv += "\n";
  }
  writeFileAtomic(path, csv);
}

void writeHandCsv(const std::string& path, const std::vector<HandRecord>& hand) {
  std::string text = joinCsv(kHandHeader) + "\n";
  for (const auto& r : hand)
    text += std::to_string(r.frame) + "," + std::to_string(r.track_id) + "," + formatRounded(r.wrist.x(), kPerMm) +
            "," + formatRounded(r.wrist.y(), kPerMm) + "," + formatRounded(r.wrist.z(), kPerMm) + "," +
            (r.reinit ? "1" : "0") + "\n";
  writeFileAtomic(path, text);
}

}  // namespace triact
