// Changes to a URDF robot's masses that a robustness study needs: each moving body's mass
// scaled (a manufacturing or identification error), and a payload, a point mass held at a
// link (what the gripper carries). Applied to a description copy, so that the plant can be
// heavier than the model the controller was designed with.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "pera/urdf/robot_description.hpp"

namespace pera::urdf {

/// A point mass rigidly held at a link: it adds `mass` at `position` and no rotational inertia
/// about its own centre (a small, dense object; a large one adds some: model it in the URDF).
struct Payload {
  double mass = 0.0;  ///< [kg], > 0
  std::string link;   ///< a link that moves with a joint; empty: tip_link()
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< in the link's frame [m]
};

struct MassChanges {
  /// Per moving body, in q order: its mass and inertia tensor (every link it moves rigidly)
  /// times this factor (> 0). Empty: unchanged. A uniform density change keeps the COM.
  Vector mass_scale;
  std::optional<Payload> payload;

  bool empty() const { return mass_scale.size() == 0 && !payload; }
};

/// The tool frame by default: the last link listed for the tip body (the link of the last
/// moving joint and the links fixed to it, in file order; the PERA's `tool0`).
std::string tip_link(const RobotDescription& description);

/// The description with the masses changed: scales first, then the payload (so a payload is
/// never scaled). Throws DescriptionError for a mass_scale of the wrong size or not positive
/// and finite, a payload link that does not exist or does not move (fixed to the base: it
/// would change nothing), a payload mass not positive and finite or a position not finite.
RobotDescription with_mass_changes(RobotDescription description, const MassChanges& changes);

}  // namespace pera::urdf
