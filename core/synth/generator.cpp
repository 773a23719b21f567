#include "core/synth/generator.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "core/io/csv.h"
#include "core/io/sequence_writer.h"
#include "core/util/error.h"

namespace fs = std::filesystem;

namespace triact::synth {

namespace {

constexpr double kPi = 3.14159265358979323846;

void require(bool ok, const std::string& option, const std::string& expected) {
  if (!ok) throw Error("synth option " + option + ": expected " + expected);
}

// A camera of the rig at `position` (cam0 frame) with cam0's orientation, perturbed like a
// real calibration unless the rig is ideal.
Camera makeCamera(const SynthOptions& o, const Eigen::Vector3d& position, std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Camera cam;
  cam.width = o.width;
  cam.height = o.height;
  const double cx = (o.width - 1) / 2.0, cy = (o.height - 1) / 2.0;
  cam.K << o.focal(), 0.0, cx, 0.0, o.focal(), cy, 0.0, 0.0, 1.0;
  if (!o.ideal_rig) {
    cam.K(0, 0) *= 1.0 + 0.004 * U(rng);
    cam.K(1, 1) = cam.K(0, 0) * (1.0 + 0.001 * U(rng));
    cam.K(0, 2) += 3.0 * U(rng);
    cam.K(1, 2) += 3.0 * U(rng);
    cam.dist << -0.04 + 0.015 * U(rng), 0.012 * U(rng), 0.0004 * U(rng), 0.0004 * U(rng), 0.0;
    const Eigen::Vector3d axis = Eigen::Vector3d(U(rng), U(rng), U(rng)).normalized();
    cam.R = Eigen::AngleAxisd(0.3 * kPi / 180.0 * std::abs(U(rng)), axis).toRotationMatrix();
  }
  cam.t = -cam.R * position;
  return cam;
}

uint64_t noiseSeed(unsigned seed, int frame, int camera) {
  return (static_cast<uint64_t>(seed) << 32) ^ (static_cast<uint64_t>(frame) * 2654435761ull) ^
         (static_cast<uint64_t>(camera + 1) * 0x9E3779B97F4A7C15ull);
}

}  // namespace

void SynthOptions::check() const {
  require(frames >= 1 && frames <= 999999, "--frames", "1 to 999999 frames");
  require(first_frame >= 0 && first_frame + frames <= 1000000, "first_frame", "frame numbers of 6 digits");
  require(width >= 32 && width <= 4096 && height >= 32 && height <= 4096, "--width/--height", "32 to 4096 px");
  require(focal_px >= 0.0 && std::isfinite(focal_px), "--focal", "a positive focal length, or 0 for the default");
  require(std::isfinite(roll_deg) && std::abs(roll_deg) <= 360.0, "--roll", "-360 to 360 degrees");
  require(baseline_mm > 0.0 && baseline_mm <= 1000.0, "--baseline", "0 to 1000 mm");
  require(frame_interval_ms >= 10.0 && frame_interval_ms <= 1000.0, "--interval/--fps",
          "a frame interval of 10 to 1000 ms (1 to 100 fps)");
  require(noise_sigma >= 0.0 && noise_sigma <= 50.0, "--noise", "0 to 50 grey levels");
  require(contrast > 0.0 && contrast <= 2.0, "--contrast", "a factor in (0, 2]");
  require(interruptions >= -1, "--interruptions", "a count, or -1 for automatic");
  if (interruptions > 0) {
    // Automatic (-1) asks for one per 30 s, which always fits.
    const double need_s = minimumSecondsForInterruptions(interruptions);
    const int need_frames = static_cast<int>(std::ceil(need_s * 1000.0 / frame_interval_ms)) - 2;
    require(motionSeconds() >= need_s, "--interruptions",
            "at most as many as fit: " + std::to_string(interruptions) + " need --frames " +
                std::to_string(need_frames) + " or more at this frame interval");
  }
  require(distractors >= 0 && distractors <= 3, "--distractors", "0 to 3");
  require(drop_rate >= 0.0 && drop_rate < 0.5, "--drop-rate", "a fraction in [0, 0.5)");
  require(distance_mm == 0.0 || (distance_mm >= 1000.0 && distance_mm <= 6000.0), "--distance", "1000 to 6000 mm");
  require(std::abs(yaw_deg) <= 60.0, "--yaw", "-60 to 60 degrees");
}

SyntheticSequence::SyntheticSequence(const SynthOptions& options) : options_(options) {
  options_.check();
  const SynthOptions& o = options_;
  person_ = personParams(o.person);
  workcell_ = buildWorkcell(o.seed, person_.clothing.albedo);
  Viewpoint vp = viewpointParams(o.viewpoint);
  if (o.distance_mm > 0.0) vp.distance_mm = o.distance_mm;
  vp.yaw_deg += o.yaw_deg;
  cam0Pose(vp, &R_, &C_);
  // The rig rolled: cam0's axes turned about its optical axis (world = cam0's frame).
  if (o.roll_deg != 0.0)
    R_ = Eigen::AngleAxisd(o.roll_deg * kPi / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R_;

  std::mt19937 rng(o.seed * 747796405u + 11u);
  rig_.frame_interval_ms = o.frame_interval_ms;
  rig_.cameras[0] = makeCamera(o, Eigen::Vector3d::Zero(), rng);
  rig_.cameras[0].R.setIdentity();  // world = cam0 frame
  rig_.cameras[0].t.setZero();
  const double side = o.partner_left ? -o.baseline_mm : o.baseline_mm;
  const double below = o.partner_above ? -o.baseline_mm : o.baseline_mm;
  rig_.cameras[1] = makeCamera(o, Eigen::Vector3d(side, 0.0, 0.0), rng);   // beside cam0
  rig_.cameras[2] = makeCamera(o, Eigen::Vector3d(0.0, below, 0.0), rng);  // below or above cam0
  if (o.write_up) rig_.up = up();
  if (!o.ideal_rig) {
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    for (int c = 1; c < 3; ++c) {
      gain_[c] = 1.0 + 0.04 * U(rng);
      offset_[c] = 3.0 * U(rng);
    }
  }

  task_.cycle = Task::defaultTask().cycle;
  for (const auto& name : task_.cycle) task_.actions.push_back({name, toWorld(workcell_.locations.at(name))});

  const double duration = o.motionSeconds();
  const int interruptions = o.interruptions >= 0 ? o.interruptions : static_cast<int>(duration / 30.0);
  motion_ = std::make_unique<WorkerMotion>(person_, workcell_, task_.cycle, duration, interruptions, o.seed);

  // Frames and labels: every frame number has a label, dropped frames included.
  std::bernoulli_distribution drop(o.drop_rate);
  for (int i = 0; i < o.frames; ++i) {
    const int frame = o.first_frame + i;
    if (i > 0 && i + 1 < o.frames && drop(rng)) continue;
    frames_.push_back(frame);
  }
  const auto& timed = motion_->segments();
  size_t seg = 0;
  for (int i = 0; i < o.frames; ++i) {
    const int frame = o.first_frame + i;
    const double t = timeSeconds(frame);
    while (seg + 1 < timed.size() && t >= timed[seg].t1) ++seg;
    const std::string& action = timed[seg].action;
    if (!labels_.empty() && labels_.back().action == action) labels_.back().end_frame = frame;
    else labels_.push_back({frame, frame, action});
  }

  lighting_.direction = R_ * Eigen::Vector3d(-0.35, -0.45, 0.82).normalized();
  std::vector<Primitive> statics;
  for (const auto& p : workcell_.static_primitives) statics.push_back(toWorld(p));
  for (const auto& p : legPrimitives(person_, workcell_.worker_base)) statics.push_back(toWorld(p));
  for (int c = 0; c < 3; ++c) {
    renderers_.emplace_back(rig_.cameras[c]);
    static_buffers_.push_back(renderers_.back().clearBuffers());
    renderers_.back().render(statics, lighting_, &static_buffers_.back());
  }
}

double SyntheticSequence::timeSeconds(int frame) const {
  return (frame - options_.first_frame) * options_.frame_interval_ms / 1000.0;
}

Primitive SyntheticSequence::toWorld(Primitive p) const {
  p.center = R_ * (p.center - C_);
  p.rotation = R_ * p.rotation;
  return p;
}

BodyPose SyntheticSequence::poseAt(int frame) const { return motion_->pose(timeSeconds(frame)); }

HandGroundTruth SyntheticSequence::handAt(int frame) const {
  const HandPoints h = handPoints(person_, poseAt(frame));
  HandGroundTruth gt;
  gt.fingertip = toWorld(h.fingertip);
  gt.wrist = toWorld(h.wrist);
  gt.forearm = toWorld(h.forearm);
  return gt;
}

std::vector<Primitive> SyntheticSequence::dynamicPrimitives(int frame) const {
  std::vector<Primitive> out;
  for (const auto& p : personPrimitives(person_, poseAt(frame))) out.push_back(toWorld(p));
  for (const auto& p : distractorPrimitives(options_.distractors, options_.seed, timeSeconds(frame)))
    out.push_back(toWorld(p));
  return out;
}

FrameTriple SyntheticSequence::render(int frame) const {
  FrameTriple ft;
  ft.frame = frame;
  ft.time_ms = frame * options_.frame_interval_ms;
  ft.hand = handAt(frame);
  ft.label = labelAt(labels_, frame);
  const std::vector<Primitive> dynamic = dynamicPrimitives(frame);
  // Exposure maps the scene's radiance to grey levels; the contrast setting compresses the
  // image around mid grey.
  const double exposure = 255.0 * 1.35;
  cv::parallel_for_(cv::Range(0, 3), [&](const cv::Range& range) {
    for (int c = range.start; c < range.end; ++c) {
      RenderBuffers b;
      b.range = static_buffers_[c].range.clone();
      b.radiance = static_buffers_[c].radiance.clone();
      b.ids = static_buffers_[c].ids.clone();
      renderers_[c].render(dynamic, lighting_, &b);
      cv::Mat noise(b.radiance.size(), CV_32F);
      cv::RNG rng(noiseSeed(options_.seed, frame, c));
      rng.fill(noise, cv::RNG::NORMAL, 0.0, options_.noise_sigma);
      const double scale = exposure * gain_[c] * options_.contrast;
      const double shift = 128.0 * (1.0 - options_.contrast) + offset_[c];
      cv::Mat grey = b.radiance * scale + shift + noise;
      grey.convertTo(ft.images[c], CV_8U);  // rounds and saturates to 0-255
      ft.depth[c] = renderers_[c].depth(b);
      ft.ids[c] = b.ids;
    }
  });
  return ft;
}

namespace {

// Never writes over data that the generator did not make: `dir` must be missing, empty, or
// carry the generator's `marker` file.
void checkOutputFolder(const std::string& dir, const char* marker) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir, ec)) throw fileError(dir, "exists and is not a folder");
  if (fs::is_empty(dir, ec) || fs::exists(fs::path(dir) / marker, ec)) return;
  throw fileError(dir, std::string("exists, is not empty and was not written by the generator (no ") + marker +
                           "); choose a new folder so that nothing is overwritten");
}

nlohmann::json optionsJson(const SynthOptions& o) {
  return {{"seed", o.seed},
          {"frames", o.frames},
          {"first_frame", o.first_frame},
          {"person", o.person},
          {"viewpoint", o.viewpoint},
          {"distance_mm", o.distance_mm},
          {"yaw_deg", o.yaw_deg},
          {"width", o.width},
          {"height", o.height},
          {"focal_px", o.focal_px},
          {"baseline_mm", o.baseline_mm},
          {"frame_interval_ms", o.frame_interval_ms},
          {"ideal_rig", o.ideal_rig},
          {"noise_sigma", o.noise_sigma},
          {"contrast", o.contrast},
          {"interruptions", o.interruptions},
          {"distractors", o.distractors},
          {"drop_rate", o.drop_rate},
          {"write_depth", o.write_depth},
          {"partner_left", o.partner_left},
          {"partner_above", o.partner_above},
          {"roll_deg", o.roll_deg},
          {"write_up", o.write_up}};
}

}  // namespace

void generateSequence(const std::string& dir, const SynthOptions& options, const Progress& progress) {
  options.check();
  checkOutputFolder(dir, "synth.json");
  progress.report(0, static_cast<size_t>(options.frames), "planning " + dir);
  const SyntheticSequence seq(options);
  std::error_code ec;
  for (const char* sub : {"cam0", "cam1", "cam2", "depth"}) fs::remove_all(fs::path(dir) / sub, ec);
  fs::create_directories(dir, ec);
  // synth.json records the options and whether the run completed; it also marks the folder
  // as the generator's, so that it may write here again (after a stop, say).
  const std::string info_path = (fs::path(dir) / "synth.json").string();
  auto writeInfo = [&](bool complete) {
    const nlohmann::json info = {
        {"generator", "triact synth"}, {"version", 1}, {"complete", complete}, {"options", optionsJson(options)}};
    writeFileAtomic(info_path, info.dump(2) + "\n");
  };
  writeInfo(false);
  SequenceWriter writer(dir, seq.rig());
  writer.writeTask(seq.task());
  writer.writeLabels(seq.labels());
  std::vector<std::pair<int, double>> times;
  GroundTruth gt;
  const auto& frames = seq.frames();
  for (size_t i = 0; i < frames.size(); ++i) {
    if (progress.stopRequested()) throw Error("synth: stopped; " + dir + " is incomplete");
    const FrameTriple ft = seq.render(frames[i]);
    cv::Mat depth16;
    if (options.write_depth) ft.depth[0].convertTo(depth16, CV_16U);
    writer.writeFrame(ft.frame, ft.images, depth16);
    times.emplace_back(ft.frame, ft.time_ms);
    gt[ft.frame] = ft.hand;
    progress.report(i + 1, frames.size(), "rendering " + dir);
  }
  writer.writeFrameTimes(times);
  writer.writeGroundTruth(gt);
  writeInfo(true);
}

std::vector<BenchmarkEntry> benchmarkSet(double length_scale) {
  if (!(length_scale > 0.0 && length_scale <= 1.0)) throw Error("synth-set: --scale expects a factor in (0, 1]");
  auto frames = [&](int n) { return std::max(10, static_cast<int>(std::lround(n * length_scale))); };
  auto name = [](const char* prefix, int i) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%s_%02d", prefix, i);
    return std::string(buf);
  };
  std::vector<BenchmarkEntry> set;
  // Tracking: 9 sequences by 5 persons (0-4), several viewpoints.
  for (int i = 0; i < 9; ++i) {
    SynthOptions o;
    o.seed = 1000 + i;
    o.person = i % 5;
    o.viewpoint = i == 0 ? 0 : 100 + i;
    o.frames = frames(320);
    o.interruptions = i % 3 == 2 ? 1 : 0;
    set.push_back({name("track", i + 1), o});
  }
  // Training: 2 teacher persons (100, 101), frontal viewpoint, several full cycles.
  for (int i = 0; i < 2; ++i) {
    SynthOptions o;
    o.seed = 2000 + i;
    o.person = 100 + i;
    o.viewpoint = i == 0 ? 0 : 200;
    o.frames = frames(640);
    o.interruptions = 1;
    set.push_back({name("train", i + 1), o});
  }
  // Test: 20 sequences by 8 persons (300-307), each from its own viewpoint.
  for (int i = 0; i < 20; ++i) {
    SynthOptions o;
    o.seed = 3000 + i;
    o.person = 300 + i % 8;
    o.viewpoint = 300 + i;
    o.frames = frames(420);
    o.interruptions = 1;
    set.push_back({name("test", i + 1), o});
  }
  // Rigs: the scenes of test_01-06 seen by rigs mounted otherwise, at other frame rates and
  // image sizes; the same scene upright is the test sequence of the same number.
  for (int i = 0; i < 6; ++i) {
    SynthOptions o = set[11 + static_cast<size_t>(i)].options;
    switch (i) {
      case 0: o.partner_left = true; break;
      case 1: o.partner_above = true; break;
      case 2: o.roll_deg = 180.0; break;
      case 3: o.roll_deg = 90.0, o.partner_left = true, o.partner_above = true; break;
      case 4: o.frame_interval_ms = 100.0, o.width = 1280, o.height = 960; break;
      default: o.frame_interval_ms = 1000.0 / 30.0, o.width = 752, o.height = 480; break;
    }
    // The same duration as the upright scene, at the rig's frame rate.
    o.frames = std::max(10, static_cast<int>(std::lround(o.frames * 71.0 / o.frame_interval_ms)));
    set.push_back({name("rig", i + 1), o});
  }
  return set;
}

void generateBenchmarkSet(const std::string& dir, double length_scale, const Progress& progress) {
  const auto set = benchmarkSet(length_scale);
  checkOutputFolder(dir, "set.json");
  fs::create_directories(dir);
  nlohmann::json manifest;
  manifest["version"] = 1;
  manifest["length_scale"] = length_scale;
  manifest["complete"] = false;
  manifest["sequences"] = nlohmann::json::array();
  const std::string manifest_path = (fs::path(dir) / "set.json").string();
  writeFileAtomic(manifest_path, manifest.dump(2) + "\n");
  size_t total = 0, done = 0;
  for (const auto& e : set) total += static_cast<size_t>(e.options.frames);
  for (const auto& e : set) {
    Progress inner;
    inner.stop = progress.stop;
    inner.callback = [&](size_t d, size_t, const std::string& what) { progress.report(done + d, total, what); };
    generateSequence((fs::path(dir) / e.name).string(), e.options, inner);
    done += static_cast<size_t>(e.options.frames);
    const Viewpoint vp = viewpointParams(e.options.viewpoint);
    manifest["sequences"].push_back({{"name", e.name},
                                     {"seed", e.options.seed},
                                     {"person", e.options.person},
                                     {"viewpoint", e.options.viewpoint},
                                     {"distance_mm", vp.distance_mm},
                                     {"yaw_deg", vp.yaw_deg},
                                     {"elevation_deg", vp.elevation_deg},
                                     {"frames", e.options.frames},
                                     {"interruptions", e.options.interruptions},
                                     {"roll_deg", e.options.roll_deg},
                                     {"partner_left", e.options.partner_left},
                                     {"partner_above", e.options.partner_above},
                                     {"frame_interval_ms", e.options.frame_interval_ms},
                                     {"width", e.options.width},
                                     {"height", e.options.height}});
  }
  manifest["complete"] = true;
  writeFileAtomic(manifest_path, manifest.dump(2) + "\n");
}

}  // namespace triact::synth
