#include "core/synth/scene.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/io/task.h"

namespace triact::synth {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kBenchTop = 900.0;

Material material(float albedo, float amplitude, Texture texture, float scale, uint32_t seed) {
  Material m;
  m.albedo = albedo;
  m.amplitude = amplitude;
  m.texture = texture;
  m.scale = scale;
  m.seed = seed;
  return m;
}

Primitive box(const Eigen::Vector3d& center, const Eigen::Vector3d& half, const Material& m, int id,
              double yaw = 0.0) {
  Primitive p;
  p.shape = Shape::kBox;
  p.center = center;
  p.size = half;
  p.rotation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  p.material = m;
  p.object_id = id;
  return p;
}

Primitive cylinder(const Eigen::Vector3d& center, const Eigen::Vector3d& axis, double radius, double half_length,
                   const Material& m, int id) {
  return limbBetween(Shape::kCylinder, center - axis.normalized() * half_length,
                     center + axis.normalized() * half_length, radius, m, id);
}

Primitive rectangle(const Eigen::Vector3d& center, const Eigen::Matrix3d& rotation, double hx, double hy,
                    const Material& m, int id) {
  Primitive p;
  p.shape = Shape::kRectangle;
  p.center = center;
  p.rotation = rotation;
  p.size = Eigen::Vector3d(hx, hy, 0.0);
  p.material = m;
  p.object_id = id;
  return p;
}

Primitive ellipsoid(const Eigen::Vector3d& center, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& axes,
                    const Material& m, int id) {
  Primitive p;
  p.shape = Shape::kEllipsoid;
  p.center = center;
  p.rotation = rotation;
  p.size = axes;
  p.material = m;
  p.object_id = id;
  return p;
}

// A frame whose z axis is `axis` and whose x axis is as close as possible to `hint`.
Eigen::Matrix3d frameAlong(const Eigen::Vector3d& axis, const Eigen::Vector3d& hint) {
  const Eigen::Vector3d z = axis.normalized();
  Eigen::Vector3d x = hint - hint.dot(z) * z;
  if (x.norm() < 1e-6) x = z.unitOrthogonal();
  x.normalize();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

}  // namespace

void cam0Pose(const Viewpoint& vp, Eigen::Matrix3d* R, Eigen::Vector3d* C) {
  const double yaw = vp.yaw_deg * kPi / 180.0, el = vp.elevation_deg * kPi / 180.0;
  const Eigen::Vector3d L = lookAtPoint();
  *C = L + vp.distance_mm *
               Eigen::Vector3d(-std::sin(yaw) * std::cos(el), -std::cos(yaw) * std::cos(el), std::sin(el));
  const Eigen::Vector3d z = (L - *C).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y = z.cross(x);
  R->row(0) = x.transpose();
  R->row(1) = y.transpose();
  R->row(2) = z.transpose();
}

Eigen::Vector3d lookAtPoint() { return Eigen::Vector3d(0.0, 150.0, 1050.0); }

PersonParams personParams(int id) {
  std::mt19937 rng(0x5EED0000u + static_cast<unsigned>(id) * 7919u);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  PersonParams p;
  p.id = id;
  p.height_scale = 0.92 + 0.16 * U(rng);
  p.upper_arm_mm = (285.0 + 30.0 * U(rng)) * p.height_scale;
  p.forearm_mm = (250.0 + 30.0 * U(rng)) * p.height_scale;
  p.palm_offset_mm = 65.0 + 20.0 * U(rng);
  p.shoulder_half_width_mm = (170.0 + 30.0 * U(rng)) * p.height_scale;
  p.speed = 0.8 + 0.45 * U(rng);
  p.amplitude = 0.75 + 0.5 * U(rng);
  p.long_sleeves = U(rng) < 0.6;
  p.gloves = U(rng) < 0.4;
  // Clothing close to the background's grey (0.40-0.55): the hard case of low contrast.
  const Texture clothing_textures[] = {Texture::kNoise, Texture::kStripes, Texture::kFlat, Texture::kChecker};
  p.clothing = material(static_cast<float>(0.38 + 0.17 * U(rng)), static_cast<float>(0.05 + 0.08 * U(rng)),
                        clothing_textures[static_cast<int>(U(rng) * 4) % 4], static_cast<float>(25 + 40 * U(rng)),
                        1000u + id);
  p.clothing.stripe_direction = Eigen::Vector3f(0.f, 0.f, 1.f);
  p.skin = material(static_cast<float>(0.50 + 0.22 * U(rng)), 0.04f, Texture::kNoise, 12.0f, 2000u + id);
  p.glove = material(static_cast<float>(0.25 + 0.45 * U(rng)), 0.05f, Texture::kNoise, 8.0f, 3000u + id);
  p.trousers = material(0.25f, 0.05f, Texture::kNoise, 30.0f, 4000u + id);
  return p;
}

Viewpoint viewpointParams(int id) {
  if (id == 0) return Viewpoint{};
  std::mt19937 rng(0xB1E70000u + static_cast<unsigned>(id) * 104729u);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  Viewpoint v;
  v.distance_mm = 2200.0 + 1100.0 * U(rng);
  v.yaw_deg = -30.0 + 60.0 * U(rng);
  v.elevation_deg = 10.0 + 14.0 * U(rng);
  return v;
}

Workcell buildWorkcell(unsigned seed, float backdrop) {
  Workcell w;
  // The action locations: the example task of sequence-format.md seen from viewpoint 0,
  // mapped back into S, so that viewpoint 0 reproduces Task::defaultTask() exactly.
  Eigen::Matrix3d R;
  Eigen::Vector3d C;
  cam0Pose(viewpointParams(0), &R, &C);
  for (const auto& a : Task::defaultTask().actions) {
    w.locations[a.name] = R.transpose() * a.location + C;
    w.approach[a.name] = Eigen::Vector3d(0.0, 0.75, 0.66).normalized();  // from the worker's side, above
  }
  // screw2 sits on the flange just in front of the block: the hand reaches over the block.
  w.approach["screw2"] = Eigen::Vector3d(0.0, -0.15, 1.0).normalized();

  std::mt19937 rng(seed * 2654435761u + 17u);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  auto& s = w.static_primitives;

  // Room: floor, back wall, a side wall and a ceiling-high pillar.
  s.push_back(rectangle({0, 1000, 0}, Eigen::Matrix3d::Identity(), 4000, 4000,
                        material(0.42f, 0.10f, Texture::kChecker, 400.f, seed + 1), kFloor));
  const Eigen::Matrix3d wall_rot = frameAlong(Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX());
  s.push_back(rectangle({0, 2300, 1500}, wall_rot, 4000, 1600,
                        material(backdrop + 0.03f, 0.10f, Texture::kNoise, 180.f, seed + 2), kWall));
  const Eigen::Matrix3d side_rot = frameAlong(Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());
  s.push_back(rectangle({-2600, 500, 1500}, side_rot, 1600, 2500,
                        material(0.55f, 0.08f, Texture::kNoise, 250.f, seed + 3), kWall));
  s.push_back(rectangle({2600, 500, 1500}, side_rot, 1600, 2500,
                        material(0.48f, 0.08f, Texture::kNoise, 250.f, seed + 4), kWall));
  // Pegboard with tools behind the worker: many edges at low contrast.
  s.push_back(rectangle({-200, 2290, 1500}, wall_rot, 900, 450, material(backdrop, 0.07f, Texture::kChecker, 30.f, seed + 5),
                        kShelves));
  for (int i = 0; i < 9; ++i) {
    const double x = -1000 + 200 * i + 60 * (U(rng) - 0.5), z = 1350 + 300 * U(rng);
    const float alb = static_cast<float>(0.3 + 0.4 * U(rng));
    if (i % 3 == 0)
      s.push_back(cylinder({x, 2260, z}, {0.2 * (U(rng) - 0.5), 0, 1}, 12 + 10 * U(rng), 90 + 60 * U(rng),
                           material(alb, 0.1f, Texture::kNoise, 10.f, seed + 10 + i), kClutter));
    else
      s.push_back(box({x, 2265, z}, {30 + 40 * U(rng), 20, 60 + 50 * U(rng)},
                      material(alb, 0.12f, Texture::kNoise, 15.f, seed + 10 + i), kClutter, 0.0));
  }
  // Shelving units left and right of the pegboard, loaded with boxes of all greys.
  for (double sx : {-1650.0, 1250.0}) {
    const Material frame = material(0.35f, 0.06f, Texture::kNoise, 40.f, seed + 30);
    for (double px : {-450.0, 450.0}) s.push_back(box({sx + px, 2050, 1000}, {25, 200, 1000}, frame, kShelves));
    for (int level = 0; level < 5; ++level) {
      const double z = 300 + 420 * level;
      s.push_back(box({sx, 2050, z}, {470, 200, 12}, material(0.45f, 0.1f, Texture::kNoise, 60.f, seed + 31), kShelves));
      double x = sx - 430;
      while (x < sx + 400) {
        const double hw = 40 + 70 * U(rng), hh = 50 + 130 * U(rng);
        if (x + 2 * hw > sx + 440) break;
        const Texture tex = U(rng) < 0.5 ? Texture::kCells : Texture::kNoise;
        s.push_back(box({x + hw, 2020 + 40 * U(rng), z + 12 + hh}, {hw, 120 + 40 * U(rng), hh},
                        material(static_cast<float>(0.25 + 0.5 * U(rng)), 0.15f, tex, static_cast<float>(20 + 40 * U(rng)),
                                 seed + 100 + static_cast<unsigned>(s.size())),
                        kClutter, 0.05 * (U(rng) - 0.5)));
        x += 2 * hw + 10 + 30 * U(rng);
      }
    }
  }
  // Floor clutter: boxes and a barrel.
  for (int i = 0; i < 6; ++i) {
    const double x = (i % 2 ? 1 : -1) * (900 + 500 * U(rng)), y = 900 + 800 * U(rng);
    const double hh = 100 + 200 * U(rng);
    s.push_back(box({x, y, hh}, {120 + 150 * U(rng), 120 + 100 * U(rng), hh},
                    material(static_cast<float>(0.3 + 0.4 * U(rng)), 0.12f, Texture::kCells, 60.f, seed + 200 + i),
                    kClutter, U(rng)));
  }
  s.push_back(cylinder({1500, 600, 450}, Eigen::Vector3d::UnitZ(), 280, 450,
                       material(0.4f, 0.15f, Texture::kStripes, 120.f, seed + 210), kClutter));
  // Conveyor frame behind the worker (the box on it moves: a distractor).
  s.push_back(box({0, 1400, 720}, {2200, 180, 30}, material(0.33f, 0.08f, Texture::kChecker, 80.f, seed + 220), kClutter));
  for (double x : {-2000.0, 0.0, 2000.0}) s.push_back(box({x, 1400, 345}, {30, 150, 345}, material(0.3f, 0.05f, Texture::kFlat, 50.f, seed + 221), kClutter));

  // Workbench: top, legs, front panel.
  const Material wood = material(0.55f, 0.12f, Texture::kNoise, 35.f, seed + 300);
  s.push_back(box({0, 0, kBenchTop - 20}, {700, 350, 20}, wood, kBench));
  for (double x : {-660.0, 660.0})
    for (double y : {-310.0, 310.0}) s.push_back(box({x, y, 430}, {30, 30, 430}, material(0.3f, 0.05f, Texture::kFlat, 20.f, seed + 301), kBench));
  s.push_back(box({0, -330, 500}, {640, 10, 330}, material(0.45f, 0.1f, Texture::kNoise, 90.f, seed + 302), kBench));

  // Engine-like workpiece, built around the action locations.
  const Material metal = material(0.5f, 0.14f, Texture::kNoise, 18.f, seed + 400);
  const Material dark_metal = material(0.32f, 0.1f, Texture::kNoise, 10.f, seed + 401);
  const Eigen::Vector3d screw1 = w.locations["screw1"], screw2 = w.locations["screw2"];
  const Eigen::Vector3d clean = w.locations["clean"], plug = w.locations["plug"];
  const double flange_top = std::min(screw1.z(), screw2.z()) - 8.0;
  s.push_back(box({0, 70, (kBenchTop + flange_top) / 2}, {290, 120, (flange_top - kBenchTop) / 2}, dark_metal, kWorkpiece));
  const double block_top = plug.z() - 8.0;
  s.push_back(box({-5, 95, (flange_top + block_top) / 2}, {150, 60, (block_top - flange_top) / 2}, metal, kWorkpiece));
  // Plug socket on top of the block, screw heads on the flange, the cover plate to clean.
  s.push_back(box({plug.x(), plug.y(), block_top + 4}, {22, 16, 4}, dark_metal, kWorkpiece));
  for (const Eigen::Vector3d& sc : {screw1, screw2})
    s.push_back(cylinder({sc.x(), sc.y(), flange_top + 5}, Eigen::Vector3d::UnitZ(), 11, 5,
                         material(0.65f, 0.05f, Texture::kFlat, 5.f, seed + 402), kWorkpiece));
  for (double x : {-250.0, 250.0})
    for (double y : {-30.0, 170.0})
      s.push_back(cylinder({x, y, flange_top + 4}, Eigen::Vector3d::UnitZ(), 9, 4,
                           material(0.6f, 0.05f, Texture::kFlat, 5.f, seed + 403), kWorkpiece));
  s.push_back(box({clean.x() + 10, clean.y() + 5, (flange_top + clean.z()) / 2}, {45, 60, (clean.z() - flange_top) / 2},
                  material(0.6f, 0.04f, Texture::kFlat, 30.f, seed + 404), kWorkpiece));
  for (double x : {-110.0, 90.0})
    s.push_back(cylinder({x, 125, block_top + 25}, Eigen::Vector3d::UnitZ(), 32, 25, metal, kWorkpiece));
  s.push_back(cylinder({-5, 40, block_top - 40}, Eigen::Vector3d::UnitX(), 18, 110, dark_metal, kWorkpiece));
  // Bench clutter away from the action locations: a toolbox, a tray, parts.
  s.push_back(box({-520, 120, kBenchTop + 60}, {110, 70, 60}, material(0.35f, 0.15f, Texture::kCells, 25.f, seed + 410), kClutter, 0.2));
  s.push_back(box({520, -80, kBenchTop + 15}, {120, 90, 15}, material(0.6f, 0.1f, Texture::kChecker, 20.f, seed + 411), kClutter, -0.3));
  for (int i = 0; i < 5; ++i)
    s.push_back(cylinder({430.0 + 40.0 * i, -140 + 30 * U(rng), kBenchTop + 35}, Eigen::Vector3d::UnitZ(), 12, 35,
                         material(static_cast<float>(0.3 + 0.4 * U(rng)), 0.05f, Texture::kFlat, 5.f, seed + 420 + i), kClutter));
  return w;
}

void shoulderPositions(const PersonParams& person, const Eigen::Vector3d& torso, Eigen::Vector3d out[2]) {
  const double up = 250.0 * person.height_scale;
  out[0] = torso + Eigen::Vector3d(-person.shoulder_half_width_mm, 0.0, up);
  out[1] = torso + Eigen::Vector3d(person.shoulder_half_width_mm, 0.0, up);
}

Eigen::Vector3d solveArm(const Eigen::Vector3d& shoulder, const Eigen::Vector3d& wrist_target, double upper,
                         double fore, const Eigen::Vector3d& pole, Eigen::Vector3d* elbow) {
  Eigen::Vector3d to = wrist_target - shoulder;
  double d = to.norm();
  const Eigen::Vector3d u = d > 1e-9 ? Eigen::Vector3d(to / d) : Eigen::Vector3d(0, 0, -1);
  d = std::clamp(d, std::abs(upper - fore) + 1.0, upper + fore - 1.0);
  const Eigen::Vector3d wrist = shoulder + d * u;
  const double a = (upper * upper - fore * fore + d * d) / (2.0 * d);
  const double h = std::sqrt(std::max(0.0, upper * upper - a * a));
  Eigen::Vector3d n = pole - pole.dot(u) * u;
  if (n.norm() < 1e-9) n = u.unitOrthogonal();
  *elbow = shoulder + a * u + h * n.normalized();
  return wrist;
}

HandPoints handPoints(const PersonParams& person, const BodyPose& pose) {
  HandPoints h;
  h.wrist = pose.wrist[0];
  h.fingertip = pose.wrist[0] + pose.hand_direction[0] * (person.palm_offset_mm + 105.0 * person.height_scale);
  h.forearm = pose.elbow[0] + (pose.wrist[0] - pose.elbow[0]) / 3.0;  // upper third of the forearm
  return h;
}

std::vector<Primitive> personPrimitives(const PersonParams& person, const BodyPose& pose) {
  std::vector<Primitive> out;
  const double k = person.height_scale;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  out.push_back(ellipsoid(pose.torso_center, I, Eigen::Vector3d(190, 115, 310) * k, person.clothing, kTorso));
  // Shoulder girdle: joins the upper arms to the torso.
  out.push_back(ellipsoid(0.5 * (pose.shoulder[0] + pose.shoulder[1]) - Eigen::Vector3d(0, 0, 25 * k), I,
                          Eigen::Vector3d(person.shoulder_half_width_mm + 20 * k, 95 * k, 85 * k), person.clothing,
                          kTorso));
  const Eigen::Matrix3d head_rot = Eigen::AngleAxisd(pose.head_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  out.push_back(ellipsoid(pose.head_center, head_rot, Eigen::Vector3d(80, 92, 112) * k, person.skin, kHead));
  out.push_back(limbBetween(Shape::kCylinder, pose.torso_center + Eigen::Vector3d(0, 0, 260 * k),
                            pose.head_center - Eigen::Vector3d(0, 0, 70 * k), 45 * k, person.skin, kHead));
  const int hand_id[2] = {kRightHand, kLeftHand}, fore_id[2] = {kRightForearm, kLeftForearm};
  const int upper_id[2] = {kRightUpperArm, kLeftUpperArm};
  for (int side = 0; side < 2; ++side) {
    out.push_back(limbBetween(Shape::kEllipsoid, pose.shoulder[side], pose.elbow[side], 50 * k, person.clothing,
                              upper_id[side], 35 * k));
    out.push_back(limbBetween(Shape::kEllipsoid, pose.elbow[side], pose.wrist[side], 38 * k,
                              person.long_sleeves ? person.clothing : person.skin, fore_id[side], 25 * k));
    // The hand: palm and fingers, the palm centre palm_offset_mm from the wrist.
    const Eigen::Vector3d dir = pose.hand_direction[side];
    Eigen::Matrix3d frame = frameAlong(dir, Eigen::Vector3d::UnitX());
    frame = frame * Eigen::AngleAxisd(pose.hand_roll[side], Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Material& hand = person.gloves ? person.glove : person.skin;
    out.push_back(ellipsoid(pose.wrist[side] + dir * person.palm_offset_mm, frame, Eigen::Vector3d(44, 17, 55) * k,
                            hand, hand_id[side]));
    out.push_back(ellipsoid(pose.wrist[side] + dir * (person.palm_offset_mm + 62 * k), frame,
                            Eigen::Vector3d(38, 13, 45) * k, hand, hand_id[side]));
  }
  return out;
}

std::vector<Primitive> legPrimitives(const PersonParams& person, const Eigen::Vector3d& base) {
  std::vector<Primitive> out;
  const double k = person.height_scale;
  for (double x : {-100.0, 100.0})
    out.push_back(limbBetween(Shape::kCylinder, base + Eigen::Vector3d(x * k, 0, 0),
                              base + Eigen::Vector3d(x * k, 0, 960 * k), 70 * k, person.trousers, kLegs));
  return out;
}

std::vector<Primitive> distractorPrimitives(int count, unsigned seed, double t) {
  std::vector<Primitive> out;
  std::mt19937 rng(seed * 40503u + 5u);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  if (count >= 1) {
    // A box travelling along the conveyor, wrapping around.
    const double speed = 250.0 + 150.0 * U(rng), span = 4000.0;
    const double x = std::fmod(t * speed + span * U(rng), span) - span / 2;
    out.push_back(box({x, 1400, 830}, {140, 110, 80}, material(0.5f, 0.18f, Texture::kCells, 40.f, seed + 500),
                      kConveyorBox, 0.1));
  }
  if (count >= 2) {
    // A person walking past between the conveyor and the shelves, turning at the ends.
    const double speed = 500.0 + 300.0 * U(rng), span = 3600.0;
    const double s = std::fmod(t * speed + span * U(rng), 2 * span);
    const double x = (s < span ? s : 2 * span - s) - span / 2;
    const double bob = 15.0 * std::sin(t * 2 * kPi * 1.8);
    const Material coat = material(0.42f, 0.1f, Texture::kNoise, 40.f, seed + 501);
    out.push_back(ellipsoid({x, 1750, 1200 + bob}, Eigen::Matrix3d::Identity(), {170, 110, 320}, coat, kWalker));
    out.push_back(ellipsoid({x, 1750, 1620 + bob}, Eigen::Matrix3d::Identity(), {80, 90, 110},
                            material(0.6f, 0.05f, Texture::kNoise, 12.f, seed + 502), kWalker));
    out.push_back(limbBetween(Shape::kCylinder, {x - 90, 1750, 900}, {x - 90 + 120 * std::sin(t * 3.6 * kPi), 1750, 40}, 60,
                              material(0.3f, 0.05f, Texture::kNoise, 30.f, seed + 503), kWalker));
  }
  if (count >= 3) {
    // A lamp swinging on its cable above the bench's right end.
    const double swing = 0.25 * std::sin(t * 2 * kPi * 0.45 + 6.0 * U(rng));
    const Eigen::Vector3d pivot(900, 700, 2600);
    const Eigen::Vector3d bob = pivot + 700.0 * Eigen::Vector3d(std::sin(swing), 0, -std::cos(swing));
    out.push_back(limbBetween(Shape::kCylinder, pivot, bob, 5, material(0.2f, 0.0f, Texture::kFlat, 10.f, seed + 504), kLamp));
    out.push_back(ellipsoid(bob, Eigen::Matrix3d::Identity(), {110, 110, 70},
                            material(0.7f, 0.1f, Texture::kStripes, 30.f, seed + 505), kLamp));
  }
  return out;
}

}  // namespace triact::synth
