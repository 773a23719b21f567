#pragma once
// Point clouds as PLY (binary little endian), readable by CloudCompare and MeshLab: x y z,
// optionally a velocity (vx vy vz) and a colour (red green blue).

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace triact {

struct PlyCloud {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> velocities;        // empty, or one per position
  std::vector<std::array<uint8_t, 3>> colours;    // empty, or one per position
};

void writePly(const std::string& path, const PlyCloud& cloud);
// Reads what writePly writes (for tests and tools); throws triact::Error naming the file.
PlyCloud readPly(const std::string& path);

}  // namespace triact
