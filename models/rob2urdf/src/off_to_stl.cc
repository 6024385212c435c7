#include "off_to_stl.hh"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace sot::tools {
namespace {

struct Triangle {
  Eigen::Vector3d a, b, c;
};

std::vector<Triangle> readOff(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open '" + path + "'");
  std::string magic;
  std::size_t vertexCount = 0, faceCount = 0, edgeCount = 0;
  if (!(in >> magic >> vertexCount >> faceCount >> edgeCount) || magic != "OFF") {
    throw std::runtime_error(path + ": not an OFF file (expected 'OFF nv nf ne')");
  }
  std::vector<Eigen::Vector3d> vertices(vertexCount);
  for (auto& v : vertices) {
    if (!(in >> v.x() >> v.y() >> v.z())) throw std::runtime_error(path + ": truncated vertex list");
  }
  std::vector<Triangle> triangles;
  for (std::size_t f = 0; f < faceCount; ++f) {
    std::size_t n = 0;
    if (!(in >> n) || n < 3) throw std::runtime_error(path + ": bad face " + std::to_string(f));
    std::vector<std::size_t> corners(n);
    for (auto& index : corners) {
      if (!(in >> index) || index >= vertexCount) {
        throw std::runtime_error(path + ": face " + std::to_string(f) + " has a bad vertex index");
      }
    }
    for (std::size_t k = 1; k + 1 < n; ++k) {
      triangles.push_back({vertices[corners[0]], vertices[corners[k]], vertices[corners[k + 1]]});
    }
  }
  return triangles;
}

void writeFloat(std::ofstream& out, double value) {
  const auto single = static_cast<float>(value);
  char bytes[4];
  std::memcpy(bytes, &single, 4);
  out.write(bytes, 4);
}

void writeVector(std::ofstream& out, const Eigen::Vector3d& v) {
  for (int k = 0; k < 3; ++k) writeFloat(out, v[k]);
}

}  // namespace

void convertOffToStl(const std::string& offPath, const std::string& stlPath, const std::string& solidName) {
  const std::vector<Triangle> triangles = readOff(offPath);
  std::ofstream out(stlPath, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write '" + stlPath + "'");
  std::array<char, 80> header{};
  const std::string title = "binary STL " + solidName + " from sot-rob2urdf";
  std::memcpy(header.data(), title.data(), std::min(title.size(), header.size()));
  out.write(header.data(), header.size());
  const auto count = static_cast<std::uint32_t>(triangles.size());
  char countBytes[4];
  std::memcpy(countBytes, &count, 4);
  out.write(countBytes, 4);
  for (const Triangle& t : triangles) {
    const Eigen::Vector3d normal = (t.b - t.a).cross(t.c - t.a);
    const double length = normal.norm();
    writeVector(out, length > 0 ? Eigen::Vector3d(normal / length) : Eigen::Vector3d::Zero());
    writeVector(out, t.a);
    writeVector(out, t.b);
    writeVector(out, t.c);
    out.write("\0\0", 2);
  }
  if (!out) throw std::runtime_error("error writing '" + stlPath + "'");
}

}  // namespace sot::tools
