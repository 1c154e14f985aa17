#include "pera/urdf/robot_meshes.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <numbers>

namespace pera::urdf {

namespace {

namespace fs = std::filesystem;

// Limits on one mesh file, checked before the work: 64 MB and 4 million triangles are far
// above a robot's visual meshes and below what takes minutes and gigabytes to load.
constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t{64} << 20;
constexpr std::size_t kMaxMeshTriangles = 4'000'000;

[[noreturn]] void fail(const std::string& source, const std::string& message) {
  throw DescriptionError(source + ": " + message);
}

// Appends a triangle mesh given in a local frame, mapped into the link frame by `to_link` after
// the per-axis `scale`. A mirroring scale (odd number of negative factors) reverses the winding
// so that triangles stay counter-clockwise seen from outside.
class MeshBuilder {
 public:
  MeshBuilder(const Eigen::Isometry3d& to_link, const Eigen::Vector3d& scale)
      : to_link_(to_link), scale_(scale) {
    normal_map_ = to_link.linear() * scale.cwiseInverse().asDiagonal();
    flip_ = scale.prod() < 0.0;
  }

  std::uint32_t add_vertex(const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
    mesh_.vertices.push_back((to_link_ * scale_.cwiseProduct(p)).cast<float>());
    Eigen::Vector3d nl = normal_map_ * n;
    const double len = nl.norm();
    if (len > 0.0) nl /= len;
    mesh_.normals.push_back(nl.cast<float>());
    return static_cast<std::uint32_t>(mesh_.vertices.size() - 1);
  }

  void add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    mesh_.indices.insert(mesh_.indices.end(), {a, flip_ ? c : b, flip_ ? b : c});
  }

  TriangleMesh take() { return std::move(mesh_); }

 private:
  Eigen::Isometry3d to_link_;
  Eigen::Vector3d scale_;
  Eigen::Matrix3d normal_map_;  // inverse transpose of (rotation * scale), up to normalisation
  bool flip_ = false;
  TriangleMesh mesh_;
};

TriangleMesh load_mesh_file(const std::string& source, const std::string& path,
                            const Eigen::Isometry3d& to_link, const Eigen::Vector3d& scale) {
  if (!fs::is_regular_file(path)) fail(source, "mesh file not found: " + path);
  // Bounded before assimp reads it: a robot's meshes are a few MB (the PERA's: 0.3 MB).
  std::error_code ec;
  if (fs::file_size(path, ec) > kMaxMeshFileBytes) {
    fail(source,
         "mesh " + path + " is larger than " + std::to_string(kMaxMeshFileBytes >> 20) + " MB");
  }
  Assimp::Importer importer;
  // PreTransformVertices bakes the file's node transforms (and unit scale) into the vertices;
  // GenNormals only adds normals where the file has none (STL has face normals, so flat facets
  // stay flat); JoinIdenticalVertices shares a vertex only where position and normal agree.
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_PreTransformVertices | aiProcess_GenNormals |
                aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr) {
    fail(source, "cannot read mesh " + path + ": " + importer.GetErrorString());
  }
  MeshBuilder builder(to_link, scale);
  std::size_t triangles = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;  // points and lines
    if (triangles + mesh->mNumFaces > kMaxMeshTriangles) {
      fail(source,
           "mesh " + path + " has more than " + std::to_string(kMaxMeshTriangles) + " triangles");
    }
    std::vector<std::uint32_t> index(mesh->mNumVertices);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        fail(source, "mesh " + path + " has a vertex that is not finite");
      }
      const aiVector3D n = mesh->HasNormals() ? mesh->mNormals[v] : aiVector3D(0, 0, 0);
      index[v] = builder.add_vertex({p.x, p.y, p.z}, {n.x, n.y, n.z});
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      builder.add_triangle(index[face.mIndices[0]], index[face.mIndices[1]],
                           index[face.mIndices[2]]);
      ++triangles;
    }
  }
  if (triangles == 0) fail(source, "mesh has no triangles: " + path);
  return builder.take();
}

// Primitive shapes are tessellated, so that every geometry is a triangle mesh for the
// renderer and the colliders alike. Cylinders lie along z, centred, as URDF defines them.
constexpr int kSegments = 32;

TriangleMesh box_mesh(const Eigen::Vector3d& size, const Eigen::Isometry3d& to_link) {
  MeshBuilder b(to_link, 0.5 * size);
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {-1.0, 1.0}) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n(axis) = sign;
      const Eigen::Vector3d u = Eigen::Vector3d::Unit((axis + 1) % 3);
      const Eigen::Vector3d v = n.cross(u);  // (u, v, n) right-handed: CCW seen from outside
      std::uint32_t i[4];
      int k = 0;
      for (const auto& [su, sv] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
        i[k++] = b.add_vertex(n + su * u + sv * v, n);
      }
      b.add_triangle(i[0], i[1], i[2]);
      b.add_triangle(i[0], i[2], i[3]);
    }
  }
  return b.take();
}

TriangleMesh cylinder_mesh(double radius, double length, const Eigen::Isometry3d& to_link) {
  MeshBuilder b(to_link, Eigen::Vector3d(radius, radius, 0.5 * length));
  const double step = 2.0 * std::numbers::pi / kSegments;
  for (double zs : {-1.0, 1.0}) {  // caps
    const Eigen::Vector3d n(0, 0, zs);
    const std::uint32_t centre = b.add_vertex(n, n);
    std::uint32_t first = 0, prev = 0;
    for (int s = 0; s <= kSegments; ++s) {
      const std::uint32_t i =
          s == kSegments ? first : b.add_vertex({std::cos(s * step), std::sin(s * step), zs}, n);
      if (s == 0) first = i;
      if (s > 0) zs > 0 ? b.add_triangle(centre, prev, i) : b.add_triangle(centre, i, prev);
      prev = i;
    }
  }
  std::uint32_t prev_lo = 0, prev_hi = 0;
  for (int s = 0; s <= kSegments; ++s) {  // side, smooth normals (the seam vertex repeats)
    const Eigen::Vector3d n(std::cos(s * step), std::sin(s * step), 0.0);
    const std::uint32_t lo = b.add_vertex(n + Eigen::Vector3d(0, 0, -1), n);
    const std::uint32_t hi = b.add_vertex(n + Eigen::Vector3d(0, 0, 1), n);
    if (s > 0) {
      b.add_triangle(prev_lo, lo, hi);
      b.add_triangle(prev_lo, hi, prev_hi);
    }
    prev_lo = lo;
    prev_hi = hi;
  }
  return b.take();
}

TriangleMesh sphere_mesh(double radius, const Eigen::Isometry3d& to_link) {
  MeshBuilder b(to_link, Eigen::Vector3d::Constant(radius));
  const int rings = kSegments / 2;
  std::vector<std::uint32_t> grid;
  for (int r = 0; r <= rings; ++r) {
    const double theta = std::numbers::pi * r / rings;
    for (int s = 0; s <= kSegments; ++s) {
      const double phi = 2.0 * std::numbers::pi * s / kSegments;
      const Eigen::Vector3d n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              std::cos(theta));
      grid.push_back(b.add_vertex(n, n));
    }
  }
  const int w = kSegments + 1;
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < kSegments; ++s) {
      const std::uint32_t a = grid[r * w + s], c = grid[(r + 1) * w + s];
      const std::uint32_t bb = grid[r * w + s + 1], d = grid[(r + 1) * w + s + 1];
      if (r > 0) b.add_triangle(a, c, bb);
      if (r + 1 < rings) b.add_triangle(bb, c, d);
    }
  }
  return b.take();
}

TriangleMesh tessellate(const std::string& source, const Geometry& g) {
  switch (g.shape) {
    case Shape::kMesh:
      return load_mesh_file(source, g.mesh_file, g.origin, g.scale);
    case Shape::kBox:
      return box_mesh(g.box_size, g.origin);
    case Shape::kCylinder:
      return cylinder_mesh(g.radius, g.length, g.origin);
    case Shape::kSphere:
      return sphere_mesh(g.radius, g.origin);
  }
  fail(source, "unknown geometry shape");
}

}  // namespace

RobotDescription load_meshes(RobotDescription d) {
  if (d.meshes_loaded_) return d;
  for (Link& link : d.links_) {
    for (Geometry& g : link.visuals) g.mesh = tessellate(d.source_, g);
    for (Geometry& g : link.collisions) g.mesh = tessellate(d.source_, g);
  }
  d.meshes_loaded_ = true;
  return d;
}

}  // namespace pera::urdf
