#include "pera/urdf/urdf_tool_kinematics.hpp"

namespace pera::urdf {

int default_tool_link(const RobotDescription& d) {
  const std::vector<ChainBody> bodies = d.chain_bodies();
  if (bodies.empty()) return 0;
  // Links come parent first: the last of the body's links is the deepest fixed to it.
  return bodies.back().links.back();
}

std::shared_ptr<const model::ChainToolKinematics> make_urdf_tool_kinematics(
    const RobotDescription& d, const std::string& link) {
  const int tool = link.empty() ? default_tool_link(d) : d.link_index(link);
  if (tool < 0) throw DescriptionError(d.source() + ": no link named '" + link + "'");
  const std::vector<ChainBody> bodies = d.chain_bodies();
  int body = -1;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    for (int l : bodies[b].links) {
      if (l == tool) body = static_cast<int>(b);
    }
  }
  if (body < 0) {
    throw DescriptionError(d.source() + ": link '" +
                           d.links()[static_cast<std::size_t>(tool)].name +
                           "' is fixed to the base: no joint moves it");
  }
  std::vector<model::ChainJoint> joints;
  for (int b = 0; b <= body; ++b) {
    const ChainBody& c = bodies[static_cast<std::size_t>(b)];
    joints.push_back({c.joint_origin.linear(), c.joint_origin.translation(), c.axis});
  }
  // The tool's origin in its body's frame, from the poses at q = 0.
  const auto poses = d.link_poses(Vector::Zero(d.dof()));
  const Eigen::Isometry3d& frame =
      poses[static_cast<std::size_t>(bodies[static_cast<std::size_t>(body)].links.front())];
  const Eigen::Vector3d tool_point =
      frame.inverse() * poses[static_cast<std::size_t>(tool)].translation();
  return std::make_shared<const model::ChainToolKinematics>(std::move(joints), d.dof(), tool_point);
}

}  // namespace pera::urdf
