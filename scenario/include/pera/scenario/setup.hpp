// Spec, compile, run (as MuJoCo's mjSpec -> mjModel/mjData): the loader turns a scenario file
// into a validated spec (Scenario, plain data, nothing built); compile() turns the spec once
// into an immutable Setup that holds everything a run reads and nothing a run changes: the
// robot models, the desired trajectory with its inverse kinematics solved, the resolved initial
// state and gains (`gains: auto` designed), and the torque certificate, computed when first
// asked for and then kept. A run is a Setup plus per-run state (the plant, the controller, the
// recording) made from it. `pera run`, `check`, `sweep`, `tune` and the Python module all read
// Setups; nothing rebuilds what a Setup holds.
//
// A Setup is shared (std::shared_ptr<const Setup>) and thread-safe: sweeps run many threads on
// setups that share parts. compile(spec, previous) reuses each part of `previous` whose inputs
// are equal bit for bit (a sweep over controller.beta solves the inverse kinematics once).
#pragma once

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pera/analysis/starting_gains.hpp"
#include "pera/analysis/torque_certificate.hpp"
#include "pera/control/controller.hpp"
#include "pera/model/robot_model.hpp"
#include "pera/planning/trajectory.hpp"
#include "pera/plant/plant.hpp"
#include "pera/scenario/scenario.hpp"

namespace pera::scenario {

/// The objects of one run, made from a Setup: its per-run state.
struct RunParts {
  std::unique_ptr<plant::Plant> plant;
  std::unique_ptr<control::Controller> controller;
};

class Setup;

/// Compiles a validated spec (the loader's Scenario) into a Setup: builds the robot models and
/// the desired trajectory (inverse kinematics for the Cartesian types), resolves
/// initial_state.q_offset_from_desired and `controller.gains: auto`. Parts of `previous` whose
/// inputs are bit-identical are shared instead of rebuilt (the models, the trajectory, the gain
/// design, the certificate). Throws ScenarioError naming the key for what cannot be built (an
/// unreachable Cartesian path, a design that fails, an offset start outside the URDF limits).
std::shared_ptr<const Setup> compile(const Scenario& spec, const Setup* previous = nullptr);

class Setup {
 public:
  /// The scenario as compiled: the spec with q0 and the gains resolved.
  const Scenario& scenario() const { return scenario_; }
  int dof() const { return scenario_.dof(); }
  /// The robot's joint names in q order (joint_names(scenario()), scenario_setup.hpp): the
  /// URDF's moving joints, or the PERA's for the paper model; what summary.yaml's joint_names
  /// and runs.csv's joint_names[i] columns hold.
  const std::vector<std::string>& joint_names() const { return joint_names_; }

  /// The controller's robot model; the plant's for a model plant (null for Bullet).
  const std::shared_ptr<const model::RobotModel>& controller_model() const {
    return controller_model_;
  }
  const std::shared_ptr<const model::RobotModel>& plant_model() const { return plant_model_; }
  /// The desired trajectory of the run: the target preceded by the approach when asked for.
  const std::shared_ptr<const planning::Trajectory>& trajectory() const { return trajectory_; }
  /// The target alone (the circle, the path, the held configuration).
  const std::shared_ptr<const planning::Trajectory>& target() const { return target_; }

  /// Per-run state: a fresh plant and controller, wired (a state-feedback baseline reads the
  /// plant's true velocity). Throws what a constructor rejects.
  RunParts make_parts() const;
  std::unique_ptr<plant::Plant> make_plant() const;
  std::unique_ptr<control::Controller> make_controller() const;

  /// Whether the law has a torque certificate (the saturated law; the unsaturated one and the
  /// baselines have none).
  bool has_certificate() const;
  /// The torque certificate of the saturated law (docs/torque_certificate.md), computed on first
  /// use and kept. `bounds`: with the sups of the gravity torques (seconds; the table and the
  /// YAML of `pera check --certificate`); without, the radii and decisions only (what a run's
  /// summary needs). The two are computed and kept apart (with its sups, the one with bounds
  /// can certify a joint the radii's capped decision leaves open). Thread-safe: two
  /// threads asking at once compute it once (the second waits for the first, without reading
  /// its own stop flag meanwhile). `stop`: read while computing (analysis::
  /// TorqueCertificateSettings::stop); once it is set the result is marked interrupted and is
  /// not kept, so that a later call computes the certificate anew; one already kept is returned
  /// whatever the flag. Its work is budget.certificate_boxes; `progress`, when given, counts the
  /// boxes evaluated (analysis::TorqueCertificateSettings::progress). Throws
  /// std::invalid_argument without a certificate, and what analysis::certify_torque_limits
  /// throws.
  std::shared_ptr<const analysis::TorqueCertificate> certificate(
      bool bounds, const std::atomic<bool>* stop = nullptr,
      std::atomic<long>* progress = nullptr) const;
  /// How long the certificate with bounds took to compute [s] (0 until it is), for the table.
  double certificate_seconds() const;

  struct Parts;  // what compile() shares between Setups (setup.cpp)
  explicit Setup(Scenario scenario);
  ~Setup();

 private:
  friend std::shared_ptr<const Setup> compile(const Scenario&, const Setup*);
  Scenario scenario_;
  std::vector<std::string> joint_names_;
  std::shared_ptr<const model::RobotModel> controller_model_, plant_model_;
  std::shared_ptr<const planning::Trajectory> target_, trajectory_;
  std::shared_ptr<Parts> parts_;
};

/// Counts of the expensive builds in this process (all threads), for the tests that hold
/// compile-once to its word, and for anyone profiling: each counter goes up by one per build.
struct BuildCounts {
  std::atomic<long> robot_models{0};         ///< RobotModel objects built from a ModelSpec
  std::atomic<long> target_trajectories{0};  ///< target trajectories built
  std::atomic<long> inverse_kinematics{0};   ///< of which Cartesian ones (a whole path's IK)
  std::atomic<long> gain_designs{0};         ///< `gains: auto` designs
  std::atomic<long> certificates{0};         ///< torque certificates computed (any kind)
};
BuildCounts& build_counts();

}  // namespace pera::scenario
