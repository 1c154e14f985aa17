#include "pera/urdf/robot_description.hpp"
#include "pera/urdf/robot_meshes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

namespace pera::urdf {
namespace {

const std::string kRepo = PERA_SOURCE_DIR;
const std::string kPeraUrdf = kRepo + "/assets/pera/pera.urdf";
const std::string kData = kRepo + "/tests/data/urdf/";

// geometry.urdf names its meshes package://pera/...: the package search path of
// docs/robot_files.md, pointed at the assets folder as a user's ROS_PACKAGE_PATH would be.
const bool kPackagePathSet = [] {
  setenv("ROS_PACKAGE_PATH", (kRepo + "/assets").c_str(), 1);
  return true;
}();

Eigen::Matrix3d ry(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).matrix(); }
Eigen::Matrix3d rz(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).matrix(); }

// Signed volume enclosed by a triangle mesh (divergence theorem): positive exactly when the
// triangles are counter-clockwise seen from outside.
double enclosed_volume(const TriangleMesh& m) {
  double v = 0.0;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const Eigen::Vector3d a = m.vertices[m.indices[t]].cast<double>();
    const Eigen::Vector3d b = m.vertices[m.indices[t + 1]].cast<double>();
    const Eigen::Vector3d c = m.vertices[m.indices[t + 2]].cast<double>();
    v += a.dot(b.cross(c)) / 6.0;
  }
  return v;
}

// Every vertex normal of a triangle points to the side its winding says is outside.
void expect_normals_follow_winding(const TriangleMesh& m) {
  ASSERT_EQ(m.vertices.size(), m.normals.size());
  ASSERT_EQ(m.indices.size() % 3, 0u);
  int wrong = 0;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const Eigen::Vector3f a = m.vertices[m.indices[t]];
    const Eigen::Vector3f face =
        (m.vertices[m.indices[t + 1]] - a).cross(m.vertices[m.indices[t + 2]] - a);
    for (int k = 0; k < 3; ++k) wrong += face.dot(m.normals[m.indices[t + k]]) <= 0.0f;
  }
  EXPECT_EQ(wrong, 0);
}

TEST(RobotDescription, LoadsThePeraChain) {
  const RobotDescription d = load_meshes(RobotDescription::load(kPeraUrdf));
  EXPECT_EQ(d.name(), "pera");
  ASSERT_EQ(d.dof(), 3);
  const char* names[] = {"shoulder_pitch", "shoulder_yaw", "elbow_pitch"};
  for (int i = 0; i < 3; ++i) {
    const Joint& j =
        d.joints()[static_cast<std::size_t>(d.moving_joints()[static_cast<std::size_t>(i)])];
    EXPECT_EQ(j.name, names[i]);
    EXPECT_EQ(j.dof_index, i);
    EXPECT_EQ(j.type, JointType::kRevolute);
  }
  // The PERA's motor limits (docs/control_law.md) as written in the URDF.
  EXPECT_EQ(d.effort_limits(), Vector((Vector(3) << 18.77, 3.32, 7.72).finished()));
  const Link& forearm = d.links()[static_cast<std::size_t>(d.link_index("forearm"))];
  ASSERT_TRUE(forearm.inertial.has_value());
  EXPECT_EQ(forearm.inertial->mass, 1.0);
  EXPECT_EQ(forearm.inertial->com, Eigen::Vector3d(0, 0, -0.16));
  EXPECT_EQ(forearm.inertial->inertia(0, 0), 0.028084610107910104);
  ASSERT_EQ(forearm.visuals.size(), 1u);
  ASSERT_EQ(forearm.collisions.size(), 1u);
  EXPECT_TRUE(std::filesystem::path(forearm.visuals[0].mesh_file).is_absolute());
  // 832 triangles (assets/pera/README.md), closed and outward: positive volume.
  EXPECT_EQ(forearm.visuals[0].mesh.indices.size(), 3u * 832u);
  EXPECT_GT(enclosed_volume(forearm.visuals[0].mesh), 0.0);
  expect_normals_follow_winding(forearm.visuals[0].mesh);
  EXPECT_FALSE(d.links()[static_cast<std::size_t>(d.link_index("tool0"))].inertial.has_value());
  EXPECT_EQ(d.link_index("no_such_link"), -1);
}

// Parsing alone reads no triangles (a model-only user links no assimp); load_meshes does, once.
TEST(RobotDescription, ParsesWithoutMeshesAndLoadsThemOnDemand) {
  const RobotDescription parsed = RobotDescription::load(kPeraUrdf);
  EXPECT_FALSE(parsed.meshes_loaded());
  for (const Link& l : parsed.links()) {
    for (const Geometry& g : l.visuals) EXPECT_TRUE(g.mesh.vertices.empty());
  }
  const RobotDescription meshed = load_meshes(parsed);
  EXPECT_TRUE(meshed.meshes_loaded());
  const Link& forearm = meshed.links()[static_cast<std::size_t>(meshed.link_index("forearm"))];
  EXPECT_EQ(forearm.visuals[0].mesh.indices.size(), 3u * 832u);
}

TEST(RobotDescription, LinkPosesFollowTheDesignKinematics) {
  // docs/pera_models.md: R1 = Ry(q1), R2 = R1 Rz(q2), R3 = R2 Ry(q3); elbow = R2 (0,0,-L1),
  // tip = elbow + R3 (0,0,-L2).
  const RobotDescription d = RobotDescription::load(kPeraUrdf);
  const Vector q = (Vector(3) << 0.3, -1.2, 2.1).finished();
  const auto poses = d.link_poses(q);
  const Eigen::Matrix3d r2 = ry(q(0)) * rz(q(1));
  const Eigen::Matrix3d r3 = r2 * ry(q(2));
  const Eigen::Vector3d elbow = r2 * Eigen::Vector3d(0, 0, -0.32);
  const Eigen::Vector3d tip = elbow + r3 * Eigen::Vector3d(0, 0, -0.48);
  const auto& tool = poses[static_cast<std::size_t>(d.link_index("tool0"))];
  const auto& fore = poses[static_cast<std::size_t>(d.link_index("forearm"))];
  // Round-off of a few products of rotations of unit size.
  EXPECT_LT((tool.translation() - tip).norm(), 1e-15 * 10);
  EXPECT_LT((fore.translation() - elbow).norm(), 1e-15 * 10);
  EXPECT_LT((tool.linear() - r3).norm(), 1e-14);
  EXPECT_THROW(d.link_poses(Vector::Zero(2)), std::invalid_argument);
}

TEST(RobotDescription, AppliesMeshOriginAndScale) {
  const RobotDescription pera = load_meshes(RobotDescription::load(kPeraUrdf));
  const TriangleMesh& plain =
      pera.links()[static_cast<std::size_t>(pera.link_index("forearm"))].visuals[0].mesh;
  const RobotDescription d = load_meshes(RobotDescription::load(kData + "geometry.urdf"));
  const Link& body = d.links()[static_cast<std::size_t>(d.link_index("body"))];
  ASSERT_EQ(body.visuals.size(), 2u);
  const TriangleMesh& scaled = body.visuals[0].mesh;
  ASSERT_EQ(scaled.vertices.size(), plain.vertices.size());
  // URDF rpy is extrinsic x-y-z: R = Rz(yaw) Ry(pitch) Rx(roll).
  const Eigen::Matrix3d r =
      rz(-0.7) * ry(0.1) * Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()).matrix();
  const Eigen::Vector3d t(0.1, -0.2, 0.3), s(2.0, 0.5, 1.5);
  double worst = 0.0;
  for (std::size_t i = 0; i < plain.vertices.size(); ++i) {
    const Eigen::Vector3d expected = r * s.cwiseProduct(plain.vertices[i].cast<double>()) + t;
    worst = std::max(worst, (scaled.vertices[i].cast<double>() - expected).norm());
  }
  // Vertices are stored as float: half an ulp of float at |x| < 1 m is 6e-8 m.
  EXPECT_LT(worst, 1.2e-7);
  // Volume scales with det(scale) = 1.5; float vertices give relative round-off ~1e-6.
  EXPECT_NEAR(enclosed_volume(scaled) / enclosed_volume(plain), 1.5, 1e-5);
  expect_normals_follow_winding(scaled);
  EXPECT_EQ(body.visuals[0].rgba, Eigen::Vector4f(1, 0, 0, 1));
  EXPECT_TRUE(std::filesystem::exists(body.visuals[0].mesh_file));

  // A mirroring scale must keep the triangles counter-clockwise seen from outside.
  const TriangleMesh& mirrored = body.visuals[1].mesh;
  EXPECT_NEAR(enclosed_volume(mirrored) / enclosed_volume(plain), 1.0, 1e-5);
  expect_normals_follow_winding(mirrored);
}

TEST(RobotDescription, TessellatesPrimitives) {
  const RobotDescription d = load_meshes(RobotDescription::load(kData + "geometry.urdf"));
  const Link& body = d.links()[static_cast<std::size_t>(d.link_index("body"))];
  ASSERT_EQ(body.collisions.size(), 3u);
  const TriangleMesh& box = body.collisions[0].mesh;
  EXPECT_TRUE(body.collisions[0].mesh_file.empty());
  // Box volumes are exact up to float round-off of the corners.
  EXPECT_NEAR(enclosed_volume(box), 0.1 * 0.2 * 0.4, 1e-9);
  float zmin = 1e9f, zmax = -1e9f;
  for (const auto& v : box.vertices) {
    zmin = std::min(zmin, v.z());
    zmax = std::max(zmax, v.z());
  }
  EXPECT_FLOAT_EQ(zmin, 0.3f);
  EXPECT_FLOAT_EQ(zmax, 0.7f);
  expect_normals_follow_winding(box);
  // A 32-gon prism: area (n/2) sin(2 pi/n) r^2 times the length.
  const double polygon = 16.0 * std::sin(2.0 * std::numbers::pi / 32.0) * 0.05 * 0.05;
  EXPECT_NEAR(enclosed_volume(body.collisions[1].mesh), polygon * 0.3, 1e-9);
  expect_normals_follow_winding(body.collisions[1].mesh);
  // The tessellated sphere lies inside the true one, within a few percent of its volume.
  const double ball = 4.0 / 3.0 * std::numbers::pi * std::pow(0.07, 3);
  const double sphere = enclosed_volume(body.collisions[2].mesh);
  EXPECT_LT(sphere, ball);
  EXPECT_GT(sphere, 0.95 * ball);
}

TEST(RobotDescription, KeepsInertiaInLinkAxes) {
  const RobotDescription d = RobotDescription::load(kData + "geometry.urdf");
  const Inertial& in = *d.links()[static_cast<std::size_t>(d.link_index("body"))].inertial;
  const Eigen::Matrix3d r =
      rz(0.5) * ry(-0.2) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).matrix();
  const Eigen::Matrix3d expected =
      r * Eigen::Vector3d(0.03, 0.02, 0.015).asDiagonal() * r.transpose();
  EXPECT_LT((in.inertia - expected).norm(), 1e-16 * 10);  // round-off of two rotations
  EXPECT_EQ(in.com, Eigen::Vector3d(0.01, 0.02, 0.03));
  EXPECT_EQ(in.mass, 2.0);
}

TEST(RobotDescription, ContinuousJointWithoutLimits) {
  const RobotDescription d = RobotDescription::load(kData + "geometry.urdf");
  ASSERT_EQ(d.dof(), 1);
  const Joint& j = d.joints()[static_cast<std::size_t>(d.moving_joints()[0])];
  EXPECT_EQ(j.type, JointType::kContinuous);
  EXPECT_TRUE(std::isinf(j.effort_limit));
  EXPECT_EQ(j.axis, Eigen::Vector3d::UnitZ());  // normalised from (0 0 2)
  const auto poses = d.link_poses((Vector(1) << 0.25).finished());
  const auto& body = poses[static_cast<std::size_t>(d.link_index("body"))];
  EXPECT_LT((body.linear() - rz(std::numbers::pi / 2 + 0.25)).norm(), 1e-15 * 10);
  EXPECT_EQ(body.translation(), Eigen::Vector3d(0.1, 0, 0));
}

// A bad description gives one line that names the file and the problem.
void expect_error(const std::string& file, const std::string& fragment) {
  try {
    load_meshes(RobotDescription::load(file));
    ADD_FAILURE() << "no error for " << file;
  } catch (const DescriptionError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST(RobotDescription, RejectsBadFiles) {
  expect_error(kData + "no_such_file.urdf", "URDF file not found");
  expect_error(kData + "prismatic_joint.urdf", "joint 'slide': type prismatic is not supported");
  expect_error(kData + "no_inertial.urdf",
               "link 'arm' is moved by joint 'hinge' but has no <inertial>");
  expect_error(kData + "missing_mesh.urdf", "mesh file not found: ");
  expect_error(kData + "missing_mesh.urdf", "does_not_exist.stl");
  expect_error(kData + "floating_base.urdf", "joint 'free': type floating is not supported");
  expect_error(kData + "branched_chain.urdf", "do not form a single serial chain");
  // Not a URDF at all: urdfdom's own reason, on one line.
  expect_error(kRepo + "/assets/pera/README.md", "cannot parse the URDF");
  // Nonsense that used to be accepted, and a tree walk that used to loop forever.
  expect_error(kData + "limits_reversed.urdf", "joint 'hinge': lower limit 1 is not below");
  expect_error(kData + "negative_damping.urdf", "damping and friction must be finite and not");
  expect_error(kData + "two_parents.urdf", "link 'arm' has two parent joints");
  // urdfdom reads "nan" as 0 (mass, size) or drops it for a default (a scale of 1): the text is
  // checked first. Primitives of no or negative size are not bodies.
  expect_error(kData + "mass_nan.urdf", "line 13: value=\"nan\": 'nan' is not a finite number");
  expect_error(kData + "mesh_scale_nan.urdf",
               "line 14: scale=\"nan 1 1\": 'nan' is not a finite number");
  expect_error(kData + "box_size_nan.urdf", "size=\"nan 0.1 0.1\": 'nan' is not a finite");
  expect_error(kData + "cylinder_negative.urdf",
               "link 'arm': a cylinder's radius and length must be positive (not -0.1, 0.2)");
  // A robot description reads its own files only.
  expect_error(kData + "mesh_outside_folder.urdf", "is outside the robot's folder");
  expect_error(kData + "mesh_file_url.urdf", "only paths relative to the URDF and package://");
  expect_error(kData + "mesh_unknown_package.urdf", "package 'no_such_package' not found");
}

// The XML parser recurses once per nesting level: 50 000 levels crashed it (stack overflow).
// The depth is checked on the text before parsing, whatever the size of the stack.
TEST(RobotDescription, RejectsDeepNestingBeforeParsing) {
  const std::string path = ::testing::TempDir() + "deep.urdf";
  {
    std::ofstream out(path);
    out << "<robot name=\"deep\">";
    for (int i = 0; i < 50000; ++i) out << "<a>";
    for (int i = 0; i < 50000; ++i) out << "</a>";
    out << "</robot>\n";
  }
  expect_error(path, "XML elements nested 50001 deep, more than 256");
  // The limit is the caller's to raise on purpose; the file then fails for what it is.
  RobotDescription::Limits shallow;
  shallow.max_xml_depth = 1;
  EXPECT_THROW(RobotDescription::load(kPeraUrdf, shallow), DescriptionError);
}

// Reading is bounded: an endless file (/dev/zero) stops one byte past the limit, and the limit
// is the caller's to lower or raise.
TEST(RobotDescription, ReadsAtMostTheFileLimit) {
  expect_error("/dev/zero", "is not a regular file");
  const std::string big = ::testing::TempDir() + "big.urdf";
  std::ofstream(big) << "<robot name=\"big\">";
  std::filesystem::resize_file(big, (std::size_t{16} << 20) + 1);  // sparse: no 16 MB written
  expect_error(big, "larger than 16 MB (RobotDescription::Limits::max_file_bytes)");
  const auto size = static_cast<std::size_t>(std::filesystem::file_size(kPeraUrdf));
  RobotDescription::Limits exact;
  exact.max_file_bytes = size;  // a file of exactly the limit is read
  EXPECT_EQ(RobotDescription::load(kPeraUrdf, exact).dof(), 3);
  exact.max_file_bytes = size - 1;
  EXPECT_THROW(RobotDescription::load(kPeraUrdf, exact), DescriptionError);
}

}  // namespace
}  // namespace pera::urdf

namespace pera::urdf {
namespace {

TEST(RobotDescription, LumpsFixedLinksIntoChainBodies) {
  const RobotDescription d = RobotDescription::load(kData + "lumped.urdf");
  ASSERT_EQ(d.dof(), 2);
  const std::vector<ChainBody> bodies = d.chain_bodies();
  ASSERT_EQ(bodies.size(), 2u);
  const auto index = [&](const char* name) { return static_cast<std::size_t>(d.link_index(name)); };
  EXPECT_EQ(bodies[0].links,
            (std::vector<int>{d.link_index("a"), d.link_index("b"), d.link_index("tool")}));
  EXPECT_EQ(bodies[1].links, std::vector<int>{d.link_index("c")});

  // Frames from the link poses at q = 0 (an independent path through the tree).
  const auto poses = d.link_poses(Vector::Zero(2));
  const Eigen::Isometry3d origin1 = poses[index("a")].inverse() * poses[index("c")];
  EXPECT_LT((bodies[1].joint_origin.matrix() - origin1.matrix()).norm(), 1e-15 * 10);
  EXPECT_LT((bodies[0].joint_origin.matrix() - poses[index("a")].matrix()).norm(), 1e-15 * 10);
  EXPECT_EQ(bodies[1].axis, Eigen::Vector3d::UnitX());

  // Mass and first moment add up; the second moment about the body origin is the sum of the
  // links' (I + m (|p|^2 - p p^T)), which the lumped tensor about the COM must reproduce.
  double mass = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (const char* name : {"a", "b"}) {
    const Inertial& in = *d.links()[index(name)].inertial;
    const Eigen::Isometry3d t = poses[index("a")].inverse() * poses[index(name)];
    const Eigen::Vector3d p = t * in.com;
    mass += in.mass;
    moment += in.mass * p;
    second += t.linear() * in.inertia * t.linear().transpose() +
              in.mass * (p.squaredNorm() * Eigen::Matrix3d::Identity() - p * p.transpose());
  }
  const Inertial& lumped = bodies[0].inertial;
  EXPECT_DOUBLE_EQ(lumped.mass, mass);
  EXPECT_LT((lumped.mass * lumped.com - moment).norm(), 1e-16 * 10);
  const Eigen::Vector3d c = lumped.com;
  const Eigen::Matrix3d about_origin =
      lumped.inertia +
      lumped.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  EXPECT_LT((about_origin - second).norm(), 1e-16 * 10);  // round-off on entries ~0.05
  EXPECT_EQ(bodies[1].inertial.com, Eigen::Vector3d(0, 0, -0.15));
}

}  // namespace
}  // namespace pera::urdf
