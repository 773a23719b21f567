#include "core/io/ply.h"

#include <cstring>
#include <fstream>
#include <sstream>

#include "core/io/csv.h"
#include "core/util/error.h"

namespace triact {

void writePly(const std::string& path, const PlyCloud& cloud) {
  const size_t n = cloud.positions.size();
  const bool velocity = !cloud.velocities.empty(), colour = !cloud.colours.empty();
  if ((velocity && cloud.velocities.size() != n) || (colour && cloud.colours.size() != n))
    throw Error("writePly: velocities and colours must have one entry per point");
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment written by triact\nelement vertex " +
                    std::to_string(n) + "\nproperty float x\nproperty float y\nproperty float z\n";
  if (velocity) out += "property float vx\nproperty float vy\nproperty float vz\n";
  if (colour) out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "end_header\n";
  const size_t stride = 12 + (velocity ? 12 : 0) + (colour ? 3 : 0);
  const size_t header = out.size();
  out.resize(header + n * stride);
  char* p = out.data() + header;
  for (size_t i = 0; i < n; ++i) {
    std::memcpy(p, cloud.positions[i].data(), 12);
    p += 12;
    if (velocity) {
      std::memcpy(p, cloud.velocities[i].data(), 12);
      p += 12;
    }
    if (colour) {
      std::memcpy(p, cloud.colours[i].data(), 3);
      p += 3;
    }
  }
  writeFileAtomic(path, out);
}

PlyCloud readPly(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fileError(path, "cannot be opened for reading");
  std::string line;
  size_t n = 0;
  bool velocity = false, colour = false, binary = false;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line_number == 1 && line != "ply") throw lineError(path, 1, "not a PLY file");
    if (line.rfind("format binary_little_endian", 0) == 0) binary = true;
    if (line.rfind("element vertex ", 0) == 0) n = std::stoul(line.substr(15));
    if (line == "property float vx") velocity = true;
    if (line == "property uchar red") colour = true;
    if (line == "end_header") break;
  }
  if (!binary) throw fileError(path, "expected binary_little_endian PLY as triact writes it");
  PlyCloud cloud;
  cloud.positions.resize(n);
  if (velocity) cloud.velocities.resize(n);
  if (colour) cloud.colours.resize(n);
  for (size_t i = 0; i < n; ++i) {
    in.read(reinterpret_cast<char*>(cloud.positions[i].data()), 12);
    if (velocity) in.read(reinterpret_cast<char*>(cloud.velocities[i].data()), 12);
    if (colour) in.read(reinterpret_cast<char*>(cloud.colours[i].data()), 3);
  }
  if (!in) throw fileError(path, "is truncated: expected " + std::to_string(n) + " vertices");
  return cloud;
}

}  // namespace triact
