// The triangles of a robot description's visual and collision geometry: mesh files read with
// assimp, primitives (box, cylinder, sphere) tessellated, all in their link's frame. A library of
// its own (pera_urdf_meshes) so that the URDF model needs no assimp: the renderer and the
// Bullet plant's colliders link it, a model-only user does not.
#pragma once

#include "pera/urdf/robot_description.hpp"

namespace pera::urdf {

/// The description with every Geometry::mesh filled in. Throws DescriptionError for a mesh file
/// that cannot be read or has no triangles.
RobotDescription load_meshes(RobotDescription description);

}  // namespace pera::urdf
