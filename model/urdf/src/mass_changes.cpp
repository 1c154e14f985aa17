#include "pera/urdf/mass_changes.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace pera::urdf {

namespace {

[[noreturn]] void fail(const RobotDescription& d, const std::string& message) {
  throw DescriptionError(d.source() + ": " + message);
}

// The moving body (q index) each link rides on, -1 for the links fixed to the base.
std::vector<int> body_of_links(const RobotDescription& d) {
  std::vector<int> body(d.links().size(), -1);
  const std::vector<ChainBody> bodies = d.chain_bodies();
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    for (int l : bodies[b].links) body[static_cast<std::size_t>(l)] = static_cast<int>(b);
  }
  return body;
}

// Parallel-axis theorem: the tensor of a point mass m at offset d from the reference point.
Eigen::Matrix3d point_inertia(double m, const Eigen::Vector3d& d) {
  return m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

}  // namespace

std::string tip_link(const RobotDescription& description) {
  const std::vector<ChainBody> bodies = description.chain_bodies();
  if (bodies.empty() || bodies.back().links.empty()) return {};
  return description.links()[static_cast<std::size_t>(bodies.back().links.back())].name;
}

RobotDescription with_mass_changes(RobotDescription d, const MassChanges& changes) {
  const std::vector<int> body = body_of_links(d);
  if (changes.mass_scale.size() > 0) {
    if (changes.mass_scale.size() != d.dof()) {
      fail(d, "mass_scale has " + std::to_string(changes.mass_scale.size()) +
                  " entries, the robot " + std::to_string(d.dof()) + " moving joints");
    }
    for (int i = 0; i < d.dof(); ++i) {
      const double s = changes.mass_scale(i);
      if (!(std::isfinite(s) && s > 0.0)) fail(d, "mass_scale entries must be positive");
    }
    for (std::size_t l = 0; l < d.links_.size(); ++l) {
      auto& in = d.links_[l].inertial;
      if (body[l] < 0 || !in) continue;
      const double s = changes.mass_scale(body[l]);
      in->mass *= s;
      in->inertia *= s;
    }
  }
  if (changes.payload) {
    const Payload& p = *changes.payload;
    const std::string name = p.link.empty() ? tip_link(d) : p.link;
    const int l = d.link_index(name);
    if (l < 0) fail(d, "the payload's link '" + name + "' is not in the robot");
    if (body[static_cast<std::size_t>(l)] < 0) {
      fail(d, "the payload's link '" + name +
                  "' is fixed to the base: a mass there changes nothing the joints feel");
    }
    if (!(std::isfinite(p.mass) && p.mass > 0.0)) fail(d, "the payload's mass must be positive");
    if (!p.position.allFinite()) fail(d, "the payload's position must be finite");
    auto& in = d.links_[static_cast<std::size_t>(l)].inertial;
    if (!in) {
      in = Inertial{p.mass, p.position, Eigen::Matrix3d::Zero()};
    } else {
      // The link's own inertial and the point, about their common COM.
      const double total = in->mass + p.mass;
      const Eigen::Vector3d com = (in->mass * in->com + p.mass * p.position) / total;
      in->inertia +=
          point_inertia(in->mass, in->com - com) + point_inertia(p.mass, p.position - com);
      in->mass = total;
      in->com = com;
    }
  }
  return d;
}

}  // namespace pera::urdf
