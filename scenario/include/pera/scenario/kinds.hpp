// The kinds a scenario chooses between (plant.type, plant.model and controller.model,
// trajectory.type, controller.type, metrics.certificate, output.format), as enums, with the one
// table per kind of the words a scenario file writes for them. The loader reads a word through the
// table, messages and outputs write it back through it, so that the code compares enums and a word
// is spelt in one place.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace pera::scenario {

/// plant.type: what integrates the arm's motion.
enum class PlantKind {
  kModel,   ///< "model": a robot model's equations of motion, integrated with RK4
  kBullet,  ///< "bullet": the Bullet multibody of a URDF robot
  kMuJoCo,  ///< "mujoco": MuJoCo's model of a URDF robot (docs/engines.md)
};

/// plant.model, controller.model: which robot model.
enum class ModelKind {
  kPaper,  ///< "paper": the paper's analytic PERA model
  kUrdf,   ///< "urdf": the rigid-body model of a URDF robot
};

/// trajectory.type: the desired motion (docs/trajectories.md).
enum class TrajectoryKind {
  kCircle,              ///< "circle": the PERA's joint-space circle
  kHold,                ///< "hold": one configuration
  kWaypoints,           ///< "waypoints": joint positions at times, a cubic spline
  kCsv,                 ///< "csv": waypoints read from a file
  kCartesianCircle,     ///< "cartesian_circle": a circle of the tool frame, any arm
  kCartesianWaypoints,  ///< "cartesian_waypoints": tool-frame points at times
};

/// controller.type: the control law.
enum class LawKind {
  kSaturated,          ///< "saturated": the paper's Proposition 3 (tanh-bounded torques)
  kUnsaturated,        ///< "unsaturated": the paper's Proposition 1
  kPdGravity,          ///< "pd_gravity": PD plus gravity compensation (a baseline)
  kPdGravityFiltered,  ///< "pd_gravity_filtered": the same on filtered velocity (a baseline)
  kComputedTorque,     ///< "computed_torque": inverse dynamics plus PD (a baseline)
};

/// metrics.certificate: what a run computes of the torque certificate (docs/torque_certificate.md).
enum class CertificateMode {
  kOff,     ///< "off": none (the summary's certificate figures are null)
  kRadius,  ///< "radius": the tube radius the summary reports (decisions only)
  kFull,    ///< "full": with the global bounds too, written to the run folder's certificate.yaml
};

/// output.format: the file the recorded rows go to (docs/run_outputs.md).
enum class TrajectoryFormat {
  kCsv,  ///< "csv": trajectory.csv, shortest round-trip text
  kNpy,  ///< "npy": trajectory.npy, a NumPy structured array of float64
};

/// The words of a kind, in the order messages list them: KindWords<Kind>::table.
template <class Kind>
struct KindWords;

template <>
struct KindWords<PlantKind> {
  static constexpr std::array<std::pair<PlantKind, const char*>, 3> table{
      {{PlantKind::kModel, "model"},
       {PlantKind::kBullet, "bullet"},
       {PlantKind::kMuJoCo, "mujoco"}}};
};

template <>
struct KindWords<ModelKind> {
  static constexpr std::array<std::pair<ModelKind, const char*>, 2> table{
      {{ModelKind::kPaper, "paper"}, {ModelKind::kUrdf, "urdf"}}};
};

template <>
struct KindWords<TrajectoryKind> {
  static constexpr std::array<std::pair<TrajectoryKind, const char*>, 6> table{
      {{TrajectoryKind::kCircle, "circle"},
       {TrajectoryKind::kHold, "hold"},
       {TrajectoryKind::kWaypoints, "waypoints"},
       {TrajectoryKind::kCsv, "csv"},
       {TrajectoryKind::kCartesianCircle, "cartesian_circle"},
       {TrajectoryKind::kCartesianWaypoints, "cartesian_waypoints"}}};
};

template <>
struct KindWords<LawKind> {
  static constexpr std::array<std::pair<LawKind, const char*>, 5> table{
      {{LawKind::kSaturated, "saturated"},
       {LawKind::kUnsaturated, "unsaturated"},
       {LawKind::kPdGravity, "pd_gravity"},
       {LawKind::kPdGravityFiltered, "pd_gravity_filtered"},
       {LawKind::kComputedTorque, "computed_torque"}}};
};

template <>
struct KindWords<CertificateMode> {
  static constexpr std::array<std::pair<CertificateMode, const char*>, 3> table{
      {{CertificateMode::kOff, "off"},
       {CertificateMode::kRadius, "radius"},
       {CertificateMode::kFull, "full"}}};
};

template <>
struct KindWords<TrajectoryFormat> {
  static constexpr std::array<std::pair<TrajectoryFormat, const char*>, 2> table{
      {{TrajectoryFormat::kCsv, "csv"}, {TrajectoryFormat::kNpy, "npy"}}};
};

/// The word a scenario file writes for `kind`.
template <class Kind>
constexpr const char* word_of(Kind kind) {
  for (const auto& [k, word] : KindWords<Kind>::table) {
    if (k == kind) return word;
  }
  return "?";  // unreachable for a valid enum value
}

/// The kind a word names, if it names one.
template <class Kind>
constexpr std::optional<Kind> kind_of(std::string_view word) {
  for (const auto& [k, w] : KindWords<Kind>::table) {
    if (word == w) return k;
  }
  return std::nullopt;
}

/// The words of a kind joined with ", " (for messages and the key listing).
template <class Kind>
std::string kind_words() {
  std::string out;
  for (const auto& entry : KindWords<Kind>::table) {
    if (!out.empty()) out += ", ";
    out += entry.second;
  }
  return out;
}

/// The physics engines (Bullet, MuJoCo): a URDF robot stepped at plant.physics_step, with the
/// same keys (physics_step, integrator, collision_shapes, friction), as against the model plant.
constexpr bool is_physics_engine(PlantKind kind) {
  return kind == PlantKind::kBullet || kind == PlantKind::kMuJoCo;
}

/// The baselines (baseline_controllers.hpp), as against the paper's two laws.
constexpr bool is_baseline(LawKind law) {
  return law == LawKind::kPdGravity || law == LawKind::kPdGravityFiltered ||
         law == LawKind::kComputedTorque;
}

/// The Cartesian trajectories, whose joint path inverse kinematics solves.
constexpr bool is_cartesian(TrajectoryKind kind) {
  return kind == TrajectoryKind::kCartesianCircle || kind == TrajectoryKind::kCartesianWaypoints;
}

}  // namespace pera::scenario
