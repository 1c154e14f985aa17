#include "pera/model/tool_kinematics.hpp"

#include <cmath>
#include <stdexcept>

namespace pera::model {

ChainToolKinematics::ChainToolKinematics(std::vector<ChainJoint> joints, int dof,
                                         const Eigen::Vector3d& tool)
    : joints_(std::move(joints)), dof_(dof), tool_(tool) {
  if (joints_.empty() || static_cast<int>(joints_.size()) > dof_ || dof_ > kMaxDof) {
    throw std::invalid_argument("tool kinematics: the tool must ride on one of the moving bodies");
  }
  for (const ChainJoint& j : joints_) {
    if (!(std::abs(j.axis.norm() - 1.0) < 1e-9)) {
      throw std::invalid_argument("tool kinematics: joint axes must be unit vectors");
    }
  }
}

}  // namespace pera::model
