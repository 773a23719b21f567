#include "app/cli/sceneflow_commands.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <ostream>

#include "app/cli/stop.h"
#include "core/eval/sceneflow_eval.h"
#include "core/io/csv.h"
#include "core/io/pfm.h"
#include "core/io/ply.h"
#include "core/io/sequence.h"
#include "core/util/error.h"

namespace triact::cli {

namespace {

// Colour of a point in the PLY: grey when static, a colour per object when clustered,
// orange when moving but in no object.
std::array<uint8_t, 3> colourOf(const ScenePoint& p) {
  static const std::array<std::array<uint8_t, 3>, 8> palette = {{{230, 25, 75}, {60, 180, 75}, {0, 130, 200},
                                                                 {245, 130, 48}, {145, 30, 180}, {70, 240, 240},
                                                                 {240, 50, 230}, {210, 245, 60}}};
  if (p.cluster >= 0) return palette[p.cluster % palette.size()];
  if (p.moving) return {255, 160, 0};
  return {150, 150, 150};
}

int runOneFrame(const SceneFlowCommand& cmd, std::ostream& out) {
  const auto seq = Sequence::open(cmd.sequences.front());
  const int index = seq->indexOf(cmd.frame);
  if (index < 0) throw Error(seq->path() + ": has no frame " + std::to_string(cmd.frame));
  SceneFlow flow(seq->rig(), cmd.options);
  if (index > 0) {
    const int prev = seq->frames()[index - 1];
    flow.process(prev, seq->timeMs(prev), seq->images(prev));
  }
  const SceneFlowFrame f = flow.process(cmd.frame, seq->timeMs(cmd.frame), seq->images(cmd.frame));
  int moving = 0;
  for (const auto& p : f.points) moving += p.moving;
  out << "frame " << cmd.frame << ": " << f.points.size() << " points, " << moving << " moving, " << f.objects.size()
      << " objects" << (f.has_velocity ? "" : " (no velocities: first frame or after a gap)") << "\n";
  for (size_t i = 0; i < f.objects.size(); ++i) {
    const auto& e = f.objects[i].ellipsoid;
    out << "  object " << i << ": centre [" << formatNumber(std::round(e.center.x())) << ", "
        << formatNumber(std::round(e.center.y())) << ", " << formatNumber(std::round(e.center.z())) << "] mm, axes ["
        << formatNumber(std::round(e.axes.x())) << ", " << formatNumber(std::round(e.axes.y())) << ", "
        << formatNumber(std::round(e.axes.z())) << "] mm, theta " << formatNumber(std::round(e.theta * 1000) / 1000)
        << " rad, " << f.objects[i].num_points << " points, speed "
        << formatNumber(std::round(f.objects[i].velocity.norm())) << " mm/s\n";
  }
  if (!cmd.ply.empty()) {
    PlyCloud cloud;
    for (const auto& p : f.points) {
      cloud.positions.push_back(p.world);
      cloud.velocities.push_back(p.velocity);
      cloud.colours.push_back(colourOf(p));
    }
    writePly(cmd.ply, cloud);
    out << "wrote " << cmd.ply << " (x y z in mm, vx vy vz in mm/s, colour: grey static, orange moving, one "
        << "colour per object)\n";
  }
  return 0;
}

}  // namespace

int runSceneFlow(const SceneFlowCommand& cmd_in, bool progress, std::ostream& out, std::ostream& err) {
  SceneFlowCommand cmd = cmd_in;
  cmd.options.flow.method = parseFlowMethod(cmd.flow);
  cmd.options.check();
  if (cmd.every < 1) throw Error("sceneflow: --every expects a positive number of frames");
  if (cmd.frame >= 0) {
    if (cmd.sequences.size() != 1) throw Error("sceneflow: --frame takes exactly one sequence");
    return runOneFrame(cmd, out);
  }
  if (!cmd.ply.empty()) throw Error("sceneflow: --ply needs --frame N");
  std::vector<SceneFlowReport> reports;
  std::unique_ptr<SceneFlowEvaluator> total;
  nlohmann::json json;
  for (const auto& dir : cmd.sequences) {
    const auto seq = Sequence::open(dir);
    SceneFlow flow(seq->rig(), cmd.options);
    SceneFlowEvaluator eval(seq->rig());
    ProgressPrinter printer(err, progress);
    const auto& frames = seq->frames();
    for (size_t i = 1; i < frames.size(); i += static_cast<size_t>(cmd.every)) {
      if (stopFlag().load()) throw Error("sceneflow: stopped");
      const int prev = frames[i - 1], frame = frames[i];
      // With --every > 1 each scored frame needs its predecessor processed first.
      if (cmd.every > 1 || i == 1) {
        flow.reset();
        flow.process(prev, seq->timeMs(prev), seq->images(prev));
      }
      const SceneFlowFrame f = flow.process(frame, seq->timeMs(frame), seq->images(frame));
      const auto& gt = seq->groundTruth();
      const auto hand = gt.find(frame), previous = gt.find(prev);
      eval.add(f, seq->depth(frame), hand != gt.end() ? &hand->second : nullptr,
               previous != gt.end() ? &previous->second : nullptr, seq->timeMs(frame) - seq->timeMs(prev));
      printer.update(i, frames.size() - 1, "scene flow " + dir);
    }
    printer.finish();
    reports.push_back(eval.report(seq->name()));
    if (!total) total = std::make_unique<SceneFlowEvaluator>(seq->rig());
    total->merge(eval);
  }
  if (reports.size() > 1) reports.push_back(total->report("all"));
  out << formatSceneFlowReports(reports);
  out << "(density: of cam0's matching grid, " << cmd.options.stereo.downsample << "x" << cmd.options.stereo.downsample
      << " px per cell; hand det.: frames with a detected object within 100 mm of the hand, of the frames in which "
         "the hand moves laterally faster than 100 mm/s)\n";
  if (!cmd.json.empty()) {
    for (const auto& r : reports) json["sequences"].push_back(r.toJson());
    writeFileAtomic(cmd.json, json.dump(2) + "\n");
  }
  return 0;
}

int runStereoPair(const StereoPairCommand& cmd, std::ostream& out, std::ostream& err) {
  const cv::Mat left = readGreyImage(cmd.left), right = readGreyImage(cmd.right);
  if (left.size() != right.size())
    throw Error(cmd.right + ": is " + std::to_string(right.cols) + "x" + std::to_string(right.rows) + "; " + cmd.left +
                " is " + std::to_string(left.cols) + "x" + std::to_string(left.rows) + " (a rectified pair has one size)");
  if (cmd.max_disparity <= cmd.min_disparity + 2)
    throw Error("stereo-pair: --max-disparity must exceed --min-disparity by more than 2");
  BlockMatcherOptions o;
  o.min_disparity = cmd.min_disparity;
  o.num_disparities = cmd.max_disparity - cmd.min_disparity;
  const cv::Mat d = matchRectifiedPair(left, right, o);
  writePfm(cmd.out, d);
  out << "wrote " << cmd.out << ": " << left.cols << "x" << left.rows << ", "
      << formatNumber(std::round(1000.0 * cv::countNonZero(d == d) / d.total()) / 10.0) << "% of pixels matched\n";
  return 0;
}

}  // namespace triact::cli
