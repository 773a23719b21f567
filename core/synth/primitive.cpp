#include "core/synth/primitive.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

namespace triact::synth {

namespace {

// Smallest root of a t^2 + 2 b t + c = 0 above t_min.
bool smallestRoot(double a, double b, double c, double t_min, double* t) {
  const double disc = b * b - a * c;
  if (disc < 0.0 || a == 0.0) return false;
  const double s = std::sqrt(disc);
  const double t0 = (-b - s) / a, t1 = (-b + s) / a;
  if (t0 > t_min) {
    *t = t0;
    return true;
  }
  if (t1 > t_min) {
    *t = t1;
    return true;
  }
  return false;
}

}  // namespace

bool Primitive::intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_min, double* t,
                          Eigen::Vector3d* n) const {
  switch (shape) {
    case Shape::kEllipsoid: {
      const Eigen::Vector3d inv = size.cwiseInverse();
      const Eigen::Vector3d os = o.cwiseProduct(inv), ds = d.cwiseProduct(inv);
      if (!smallestRoot(ds.squaredNorm(), os.dot(ds), os.squaredNorm() - 1.0, t_min, t)) return false;
      const Eigen::Vector3d p = o + *t * d;
      *n = p.cwiseProduct(inv).cwiseProduct(inv).normalized();
      return true;
    }
    case Shape::kBox: {
      double t_near = -std::numeric_limits<double>::infinity(), t_far = std::numeric_limits<double>::infinity();
      int axis = 0;
      double sign = 1.0;
      for (int k = 0; k < 3; ++k) {
        if (std::abs(d[k]) < 1e-15) {
          if (std::abs(o[k]) > size[k]) return false;
          continue;
        }
        double ta = (-size[k] - o[k]) / d[k], tb = (size[k] - o[k]) / d[k];
        double s = -1.0;
        if (ta > tb) {
          std::swap(ta, tb);
          s = 1.0;
        }
        if (ta > t_near) {
          t_near = ta;
          axis = k;
          sign = s;
        }
        t_far = std::min(t_far, tb);
      }
      if (t_near > t_far || t_far <= t_min || t_near <= t_min) return false;
      *t = t_near;
      *n = Eigen::Vector3d::Zero();
      (*n)[axis] = sign;
      return true;
    }
    case Shape::kCylinder: {
      const double r = size.x(), h = size.z();
      double best = std::numeric_limits<double>::infinity();
      Eigen::Vector3d best_n = Eigen::Vector3d::Zero();
      double ts;
      // Side: x^2 + y^2 = r^2 with |z| <= h.
      if (smallestRoot(d.x() * d.x() + d.y() * d.y(), o.x() * d.x() + o.y() * d.y(),
                       o.x() * o.x() + o.y() * o.y() - r * r, t_min, &ts)) {
        const Eigen::Vector3d p = o + ts * d;
        if (std::abs(p.z()) <= h) {
          best = ts;
          best_n = Eigen::Vector3d(p.x(), p.y(), 0.0) / r;
        }
      }
      // Caps: z = +-h with x^2 + y^2 <= r^2.
      if (std::abs(d.z()) > 1e-15) {
        for (double zc : {-h, h}) {
          const double tc = (zc - o.z()) / d.z();
          if (tc <= t_min || tc >= best) continue;
          const Eigen::Vector3d p = o + tc * d;
          if (p.x() * p.x() + p.y() * p.y() <= r * r) {
            best = tc;
            best_n = Eigen::Vector3d(0.0, 0.0, zc > 0 ? 1.0 : -1.0);
          }
        }
      }
      if (!std::isfinite(best)) return false;
      *t = best;
      *n = best_n;
      return true;
    }
    case Shape::kRectangle: {
      if (std::abs(d.z()) < 1e-15) return false;
      const double tr = -o.z() / d.z();
      if (tr <= t_min) return false;
      const Eigen::Vector3d p = o + tr * d;
      if (std::abs(p.x()) > size.x() || std::abs(p.y()) > size.y()) return false;
      *t = tr;
      *n = Eigen::Vector3d(0.0, 0.0, d.z() < 0 ? 1.0 : -1.0);
      return true;
    }
  }
  return false;
}

void Primitive::boundingCorners(Eigen::Vector3d corners[8]) const {
  Eigen::Vector3d half = size;
  if (shape == Shape::kCylinder) half = Eigen::Vector3d(size.x(), size.x(), size.z());
  if (shape == Shape::kRectangle) half.z() = 0.0;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d s((i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0);
    corners[i] = center + rotation * half.cwiseProduct(s);
  }
}

Primitive limbBetween(Shape shape, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                      const Material& material, int object_id, double overlap) {
  Primitive p;
  p.shape = shape;
  p.center = 0.5 * (a + b);
  const Eigen::Vector3d axis = b - a;
  const double half = 0.5 * axis.norm() + overlap;
  p.rotation = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis.normalized()).toRotationMatrix();
  p.size = Eigen::Vector3d(radius, radius, half);
  p.material = material;
  p.object_id = object_id;
  return p;
}

}  // namespace triact::synth
