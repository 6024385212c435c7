// Support polygons of HRP-2's feet for the walking tests: the sole box of docs/simulator.md
// (0.2412 × 0.138 m centred 0.015 m ahead of and 0.010 m outward from the ankle).
#pragma once

#include <sot/pattern_generator/gait_schedule.hh>

#include <Eigen/Geometry>

#include <algorithm>
#include <vector>

namespace sot::pattern_generator::test {

inline std::vector<Eigen::Vector2d> soleCorners(const AnklePose& ankle, Foot foot) {
  const double outward = foot == Foot::Right ? -0.010 : 0.010;
  const Eigen::Rotation2Dd R(ankle.yaw);
  std::vector<Eigen::Vector2d> corners;
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      corners.push_back(ankle.position.head<2>() + R * Eigen::Vector2d(0.015 + sx * 0.1206, outward + sy * 0.069));
    }
  }
  return corners;
}

inline double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

// Convex hull, counter-clockwise (Andrew's monotone chain).
inline std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(),
            [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

// Distance from z to the boundary of a counter-clockwise convex polygon, positive inside.
inline double insideMargin(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& z) {
  double margin = 1e9;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d edge = (polygon[(i + 1) % polygon.size()] - a).normalized();
    margin = std::min(margin, edge.x() * (z - a).y() - edge.y() * (z - a).x());
  }
  return margin;
}

inline std::vector<Eigen::Vector2d> supportPolygon(const AnklePose& right, const AnklePose& left, ContactPhase phase) {
  std::vector<Eigen::Vector2d> points;
  if (phase != ContactPhase::LeftSupport) {
    const auto c = soleCorners(right, Foot::Right);
    points.insert(points.end(), c.begin(), c.end());
  }
  if (phase != ContactPhase::RightSupport) {
    const auto c = soleCorners(left, Foot::Left);
    points.insert(points.end(), c.begin(), c.end());
  }
  return convexHull(points);
}

}  // namespace sot::pattern_generator::test
