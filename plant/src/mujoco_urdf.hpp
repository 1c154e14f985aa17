// The text of a URDF as the MuJoCo plant hands it to MuJoCo's URDF compiler (mujoco_plant.hpp):
// comments and any <mujoco> element of the file removed, the plant's own
//   <mujoco><compiler fusestatic="false" discardvisual="true" inertiafromgeom="false"/></mujoco>
// inserted right after <robot ...>, and, unless the collision shapes are kept, every
// <collision> element removed. Why each setting: fusestatic (true by default) would merge the
// links on fixed joints into their parents, so `tool0` and its frame would disappear; visuals
// draw nothing in a simulation and would need their mesh files; inertiafromgeom may give a
// link without <inertial> a mass from its geometry, which the description does not have; and a
// <collision> mesh must be found and be of a format MuJoCo reads, which a plant without
// colliders does not need. The file's own <mujoco> element is dropped because its compiler
// settings (fusestatic, say) could make MuJoCo compile another chain than the description's.
#pragma once

#include <string>

namespace pera::plant::detail {

/// Throws std::invalid_argument (the message without the file name, which the caller adds)
/// when there is no <robot> element or an element to remove is not closed.
std::string mujoco_urdf_text(std::string text, bool keep_collisions);

}  // namespace pera::plant::detail
