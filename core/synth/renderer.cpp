#include "core/synth/renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace triact::synth {

CameraRenderer::CameraRenderer(const Camera& camera) : camera_(camera), origin_(camera.center()) {
  rays_.resize(static_cast<size_t>(camera.width) * camera.height);
  z_per_range_.create(camera.height, camera.width, CV_32F);
  const Eigen::Vector3d axis = camera.opticalAxis();
  for (int v = 0; v < camera.height; ++v)
    for (int u = 0; u < camera.width; ++u) {
      const Eigen::Vector3d d = camera.rayDirection(Eigen::Vector2d(u, v));
      rays_[static_cast<size_t>(v) * camera.width + u] = d;
      z_per_range_.at<float>(v, u) = static_cast<float>(d.dot(axis));
    }
}

RenderBuffers CameraRenderer::clearBuffers() const {
  RenderBuffers b;
  b.range = cv::Mat(camera_.height, camera_.width, CV_32F, cv::Scalar(std::numeric_limits<float>::infinity()));
  b.radiance = cv::Mat(camera_.height, camera_.width, CV_32F, cv::Scalar(0));
  b.ids = cv::Mat(camera_.height, camera_.width, CV_16S, cv::Scalar(-1));
  return b;
}

cv::Rect CameraRenderer::footprint(const Primitive& p) const {
  const cv::Rect whole(0, 0, camera_.width, camera_.height);
  Eigen::Vector3d corners[8];
  p.boundingCorners(corners);
  double u0 = 1e18, v0 = 1e18, u1 = -1e18, v1 = -1e18;
  for (const auto& c : corners) {
    const Eigen::Vector3d xc = camera_.toCamera(c);
    if (xc.z() < 50.0) return whole;  // crosses the camera plane: test every pixel
    const Eigen::Vector2d px = camera_.projectCamera(xc);
    u0 = std::min(u0, px.x());
    u1 = std::max(u1, px.x());
    v0 = std::min(v0, px.y());
    v1 = std::max(v1, px.y());
  }
  // Pad for lens distortion bending the box's edges outwards.
  const double pad = 2.0 + 0.03 * std::max(u1 - u0, v1 - v0);
  const int iu0 = static_cast<int>(std::floor(u0 - pad)), iv0 = static_cast<int>(std::floor(v0 - pad));
  const int iu1 = static_cast<int>(std::ceil(u1 + pad)) + 1, iv1 = static_cast<int>(std::ceil(v1 + pad)) + 1;
  return cv::Rect(cv::Point(iu0, iv0), cv::Point(iu1, iv1)) & whole;
}

void CameraRenderer::render(const std::vector<Primitive>& primitives, const Lighting& lighting,
                            RenderBuffers* buffers) const {
  struct Prepared {
    const Primitive* p;
    cv::Rect rect;
    Eigen::Matrix3d to_local;  // world -> object
    Eigen::Vector3d origin_local;
  };
  std::vector<Prepared> prepared;
  prepared.reserve(primitives.size());
  for (const auto& p : primitives) {
    const cv::Rect r = footprint(p);
    if (r.area() == 0) continue;
    prepared.push_back({&p, r, p.rotation.transpose(), p.rotation.transpose() * (origin_ - p.center)});
  }
  const int width = camera_.width;
  cv::parallel_for_(cv::Range(0, camera_.height), [&](const cv::Range& rows) {
    for (const Prepared& pr : prepared) {
      const int v_begin = std::max(rows.start, pr.rect.y), v_end = std::min(rows.end, pr.rect.y + pr.rect.height);
      for (int v = v_begin; v < v_end; ++v) {
        float* range = buffers->range.ptr<float>(v);
        float* radiance = buffers->radiance.ptr<float>(v);
        int16_t* ids = buffers->ids.ptr<int16_t>(v);
        for (int u = pr.rect.x; u < pr.rect.x + pr.rect.width; ++u) {
          const Eigen::Vector3d& ray = rays_[static_cast<size_t>(v) * width + u];
          const Eigen::Vector3d d_local = pr.to_local * ray;
          double t;
          Eigen::Vector3d n_local;
          if (!pr.p->intersect(pr.origin_local, d_local, 1.0, &t, &n_local)) continue;
          if (t >= range[u]) continue;
          Eigen::Vector3d n = pr.p->rotation * n_local;
          if (n.dot(ray) > 0.0) n = -n;  // seen from behind (thin shapes): light the visible side
          const double shade = lighting.ambient + lighting.diffuse * std::max(0.0, n.dot(lighting.direction));
          const Eigen::Vector3f hit_local = (pr.origin_local + t * d_local).cast<float>();
          range[u] = static_cast<float>(t);
          radiance[u] = static_cast<float>(shade) * pr.p->material.reflectance(hit_local);
          ids[u] = static_cast<int16_t>(pr.p->object_id);
        }
      }
    }
  });
}

cv::Mat CameraRenderer::depth(const RenderBuffers& buffers) const {
  cv::Mat z(camera_.height, camera_.width, CV_32F);
  for (int v = 0; v < camera_.height; ++v) {
    const float* r = buffers.range.ptr<float>(v);
    const float* k = z_per_range_.ptr<float>(v);
    float* out = z.ptr<float>(v);
    for (int u = 0; u < camera_.width; ++u) out[u] = std::isfinite(r[u]) ? r[u] * k[u] : 0.0f;
  }
  return z;
}

}  // namespace triact::synth
