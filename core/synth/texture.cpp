#include "core/synth/texture.h"

#include <algorithm>
#include <cmath>

namespace triact::synth {

namespace {

inline uint32_t hash3(int x, int y, int z, uint32_t seed) {
  uint32_t h = seed * 0x9E3779B1u;
  h ^= static_cast<uint32_t>(x) * 0x8DA6B343u;
  h ^= static_cast<uint32_t>(y) * 0xD8163841u;
  h ^= static_cast<uint32_t>(z) * 0xCB1AB31Fu;
  h ^= h >> 15;
  h *= 0x2C1B3C6Du;
  h ^= h >> 12;
  h *= 0x297A2D39u;
  h ^= h >> 15;
  return h;
}

inline float lattice(int x, int y, int z, uint32_t seed) {
  return static_cast<float>(hash3(x, y, z, seed) & 0xFFFFu) * (2.0f / 65535.0f) - 1.0f;
}

inline float smooth(float t) { return t * t * (3.0f - 2.0f * t); }

}  // namespace

float valueNoise(const Eigen::Vector3f& p, uint32_t seed) {
  const float fx = std::floor(p.x()), fy = std::floor(p.y()), fz = std::floor(p.z());
  const int x = static_cast<int>(fx), y = static_cast<int>(fy), z = static_cast<int>(fz);
  const float tx = smooth(p.x() - fx), ty = smooth(p.y() - fy), tz = smooth(p.z() - fz);
  const float c000 = lattice(x, y, z, seed), c100 = lattice(x + 1, y, z, seed);
  const float c010 = lattice(x, y + 1, z, seed), c110 = lattice(x + 1, y + 1, z, seed);
  const float c001 = lattice(x, y, z + 1, seed), c101 = lattice(x + 1, y, z + 1, seed);
  const float c011 = lattice(x, y + 1, z + 1, seed), c111 = lattice(x + 1, y + 1, z + 1, seed);
  const float x00 = c000 + tx * (c100 - c000), x10 = c010 + tx * (c110 - c010);
  const float x01 = c001 + tx * (c101 - c001), x11 = c011 + tx * (c111 - c011);
  const float y0 = x00 + ty * (x10 - x00), y1 = x01 + ty * (x11 - x01);
  return y0 + tz * (y1 - y0);
}

float fractalNoise(const Eigen::Vector3f& p, uint32_t seed, int octaves) {
  float sum = 0.0f, amp = 1.0f, norm = 0.0f;
  Eigen::Vector3f q = p;
  for (int o = 0; o < octaves; ++o) {
    sum += amp * valueNoise(q, seed + 101u * o);
    norm += amp;
    amp *= 0.5f;
    q *= 2.03f;
  }
  return sum / norm;
}

float Material::reflectance(const Eigen::Vector3f& local) const {
  const Eigen::Vector3f p = local / scale;
  float t = 0.0f;
  switch (texture) {
    case Texture::kFlat:
      t = 0.25f * valueNoise(p * 4.0f, seed);
      break;
    case Texture::kNoise:
      t = 1.6f * fractalNoise(p, seed, 3);
      break;
    case Texture::kStripes: {
      const float phase = 6.2831853f * p.dot(stripe_direction) + 1.5f * valueNoise(p * 0.5f, seed);
      t = 0.8f * std::sin(phase) + 0.35f * valueNoise(p * 3.0f, seed + 7u);
      break;
    }
    case Texture::kChecker: {
      const int parity = static_cast<int>(std::floor(p.x()) + std::floor(p.y()) + std::floor(p.z())) & 1;
      t = (parity ? 0.7f : -0.7f) + 0.4f * valueNoise(p * 3.0f, seed);
      break;
    }
    case Texture::kCells: {
      const Eigen::Vector3f cell(std::floor(p.x()), std::floor(p.y()), std::floor(p.z()));
      t = lattice(static_cast<int>(cell.x()), static_cast<int>(cell.y()), static_cast<int>(cell.z()), seed) +
          0.3f * valueNoise(p * 5.0f, seed + 3u);
      break;
    }
  }
  return std::clamp(albedo + amplitude * t, 0.02f, 1.0f);
}

}  // namespace triact::synth
