#pragma once
// rig.yaml: the calibration of the three cameras (sequence-format.md), an OpenCV
// FileStorage YAML file.

#include <string>

#include "core/geometry/rig.h"

namespace triact {

// Reads and checks rig.yaml: every key present, positive image sizes and focal lengths,
// R orthonormal (|R^T R - I| <= 1e-6) with det +1, dist of 5 coefficients.
Rig readRig(const std::string& path);
void writeRig(const std::string& path, const Rig& rig);
// Throws a triact::Error naming `source` when the rig breaks a rule of the format.
void checkRig(const Rig& rig, const std::string& source);

}  // namespace triact
