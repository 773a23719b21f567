#include "core/io/groundtruth.h"

#include <cmath>

#include "core/io/csv.h"
#include "core/util/error.h"
#include "core/util/strings.h"

namespace triact {

namespace {

const std::vector<std::string> kHeader = {"frame",   "fingertip_x", "fingertip_y", "fingertip_z", "wrist_x",
                                          "wrist_y", "wrist_z",     "forearm_x",   "forearm_y",   "forearm_z"};

}  // namespace

std::optional<HandGroundTruth::ArmOffset> HandGroundTruth::alongArm(const Eigen::Vector3d& p) const {
  if (!hasWristAndFingertip() || !forearm.allFinite()) return std::nullopt;
  const Eigen::Vector3d up = forearm - wrist, down = fingertip - wrist;
  if (up.norm() <= 0.0 || down.norm() <= 0.0) return std::nullopt;
  const Eigen::Vector3d off = p - wrist;
  return ArmOffset{off.dot(up.normalized()), off.dot(down.normalized())};
}

GroundTruth readGroundTruth(const std::string& path) {
  GroundTruth gt;
  readCsv(path, kHeader, [&](int line, const std::vector<std::string>& f) {
    const auto frame = parseInt(f[0]);
    if (!frame || *frame < 0) throw lineError(path, line, "frame '" + f[0] + "' is not a non-negative integer");
    HandGroundTruth h;
    Eigen::Vector3d* points[3] = {&h.fingertip, &h.wrist, &h.forearm};
    for (int p = 0; p < 3; ++p) {
      int empty = 0;
      for (int k = 0; k < 3; ++k) {
        const std::string& field = f[1 + 3 * p + k];
        if (field.empty()) {
          ++empty;
          continue;
        }
        const auto v = parseDouble(field);
        if (!v || !std::isfinite(*v))
          throw lineError(path, line, kHeader[1 + 3 * p + k] + " '" + field + "' is not a number");
        (*points[p])[k] = *v;
      }
      // An empty field means the point is unknown in that frame.
      if (empty > 0) points[p]->setConstant(std::numeric_limits<double>::quiet_NaN());
    }
    if (!gt.emplace(static_cast<int>(*frame), h).second)
      throw lineError(path, line, "frame " + f[0] + " has a second row");
  });
  return gt;
}

void writeGroundTruth(const std::string& path, const GroundTruth& gt) {
  std::string out = joinCsv(kHeader) + "\n";
  for (const auto& [frame, h] : gt) {
    out += std::to_string(frame);
    for (const Eigen::Vector3d* p : {&h.fingertip, &h.wrist, &h.forearm})
      for (int k = 0; k < 3; ++k) out += "," + formatNumber(p->allFinite() ? std::round((*p)[k] * 1000.0) / 1000.0 : NAN);
    out += "\n";
  }
  writeFileAtomic(path, out);
}

}  // namespace triact
