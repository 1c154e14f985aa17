// What the two physics-engine plants (Bullet, MuJoCo) do alike at the start of a step: how many
// physics steps a control period is, and the torque clamp. One copy, so that the engines keep
// integrating the same forces over the same steps (docs/engines.md).
#pragma once

#include <string>

#include "pera/model/types.hpp"

namespace pera::plant {

/// The number of physics steps of `physics_step` in a control period `dt`. A period that is not
/// a whole number of steps would make the plant run slower or faster than the clock: it is
/// refused (std::invalid_argument naming `plant`, e.g. "bullet plant"), not rounded silently.
int whole_physics_steps(double dt, double physics_step, const std::string& plant);

/// `applied` = `u` clamped to +-`limits` entry by entry; true if any entry was clamped.
bool clamp_torque(const Vector& u, const Vector& limits, Vector& applied);

}  // namespace pera::plant
