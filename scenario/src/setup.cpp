#include "pera/scenario/setup.hpp"

#include <chrono>
#include <cstdio>
#include <iterator>
#include <map>
#include <mutex>
#include <stdexcept>

#include "pera/common/number_text.hpp"
#include "pera/model/paper_model.hpp"
#include "pera/model/rigid_chain_model.hpp"
#include "pera/planning/approach_trajectory.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "pera/scenario/scenario_setup.hpp"
#include "pera/sim/true_velocity_controller.hpp"

namespace pera::scenario {

BuildCounts& build_counts() {
  static BuildCounts counts;
  return counts;
}

// What Setups share when their inputs are equal: each part's key (the exact bits of every input
// it depends on) and the lazily computed certificate.
struct Setup::Parts {
  std::string controller_model_key, plant_model_key, target_key, trajectory_key, design_key,
      certificate_key;
  std::optional<analysis::StartingGains> design;

  struct Certificate {
    std::mutex mutex;
    std::shared_ptr<const analysis::TorqueCertificate> radii;  ///< without bounds
    std::shared_ptr<const analysis::TorqueCertificate> full;   ///< with bounds
    double full_seconds = 0.0;
  };
  std::shared_ptr<Certificate> certificate = std::make_shared<Certificate>();
};

Setup::Setup(Scenario scenario)
    : scenario_(std::move(scenario)), joint_names_(scenario::joint_names(scenario_)) {}
Setup::~Setup() = default;

namespace {

// budget.certificate_boxes as the count the certificate takes (the loader keeps it in
// [1000, 1e15]: a long holds it).
long certificate_boxes(const Scenario& s) {
  static_assert(BudgetSpec{}.certificate_boxes ==
                static_cast<double>(analysis::kDefaultCertificateBoxes));
  return static_cast<long>(s.budget.certificate_boxes);
}

// Exact text of a double (hexadecimal: two keys are equal only for the same bits).
std::string exact(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%a", x);
  return buf;
}

std::string exact(const Vector& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += exact(v(i)) + ",";
  return s + "]";
}

// A name in a key: its length first, so that no name can pass for the text that follows it.
std::string exact(const std::string& name) {
  std::string s = std::to_string(name.size());  // built in place: GCC 12's false -Wrestrict
  s += ':';
  s += name;
  return s;
}

template <typename MatrixLike>
std::string exact_matrix(const MatrixLike& m) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < m.size(); ++i) s += exact(m.data()[i]) + ",";
  return s + "]";
}

// A model's identity: every parameter its V, M, kinematics and limits depend on.
std::string model_key(const model::RobotModel& m) {
  if (const auto* p = dynamic_cast<const model::PaperModel*>(&m)) {
    const model::PaperModelParameters& q = p->parameters();
    return "paper " + exact(q.g) + exact(q.L1) + exact(q.L2) + exact(q.m1) + exact(q.m2) +
           exact(q.I1) + exact(q.I2) + exact(q.I3);
  }
  if (const auto* c = dynamic_cast<const model::RigidChainModel*>(&m)) {
    const model::RigidChainParameters& q = c->parameters();
    std::string s = "chain " + exact(q.name) + exact_matrix(q.gravity);
    for (const model::RigidBody& b : q.bodies) {
      s += exact_matrix(b.joint_rotation);
      s += exact_matrix(b.joint_translation);
      s += exact_matrix(b.axis);
      s += exact(b.mass);
      s += exact_matrix(b.com);
      s += exact_matrix(b.inertia);
    }
    return s + exact(q.limits.lower) + exact(q.limits.upper) + exact(q.limits.effort);
  }
  // An unknown kind is never taken for another: its own address (no sharing).
  char buf[40];
  std::snprintf(buf, sizeof buf, "%p", static_cast<const void*>(&m));
  return std::string("model ") + buf;
}

// The target trajectory's inputs beyond the controller model: the spec's values for its type
// (a csv file's rows as read: the file may change between runs). The tool frame's kinematics
// come from the URDF, whose link poses are part of the model key only through the bodies: the
// frame's name and the description's source are added for the Cartesian types.
std::string target_key(const TrajectorySpec& t, const ModelSpec& model) {
  std::string key = word_of(t.kind);
  if (t.kind == TrajectoryKind::kHold) {
    key += exact(t.hold_q);
  } else if (t.kind == TrajectoryKind::kWaypoints || t.kind == TrajectoryKind::kCsv) {
    for (std::size_t i = 0; i < t.times.size(); ++i) {
      key += exact(t.times[i]) + exact(t.waypoints[i]);
    }
    if (t.velocities) {
      for (const Vector& v : *t.velocities) key += exact(v);
    }
  } else if (t.kind == TrajectoryKind::kCartesianWaypoints ||
             t.kind == TrajectoryKind::kCartesianCircle) {
    if (t.kind == TrajectoryKind::kCartesianWaypoints) {
      for (std::size_t i = 0; i < t.times.size(); ++i) {
        key += exact(t.times[i]) + exact_matrix(t.points[i]);
      }
    } else {
      key += exact(t.radius) + exact(t.period) + exact_matrix(t.center) + exact_matrix(t.normal) +
             exact(t.start_angle);
    }
    key += ' ';
    key += exact(t.tool_frame);
    key += exact(t.posture);
    key += " axes " + t.task_axes.text();
    // Frames on the last body (a tool0 on a fixed joint) are not bodies of the chain model; the
    // tool frame is found by name, so its link's index is part of what the path depends on.
    if (model.kind == ModelKind::kUrdf) {
      key += " tool ";
      key += std::to_string(model.description->link_index(t.tool_frame));
      for (const Eigen::Isometry3d& pose :
           model.description->link_poses(Vector::Zero(model.description->dof()))) {
        key += exact_matrix(pose.matrix());
      }
    }
  } else {
    key += exact(t.radius) + exact(t.period) + exact(forearm_length(model));
  }
  return key;
}

// Blames `path` for a failure found while compiling, where the loader would have.
[[noreturn]] void fail_at(const Scenario& s, const std::string& path, const std::string& message) {
  if (s.locations) s.locations->fail_at(path, message);
  throw ScenarioError(s.source, path, message);
}

// The robot model of the controller or the plant; `previous`'s (with its key as compiled) when
// the new one's key equals it.
std::shared_ptr<const model::RobotModel> model_of(
    const Scenario& s, bool controller, const std::shared_ptr<const model::RobotModel>& previous,
    const std::string& previous_key, std::string& key) {
  const ModelSpec& spec = controller ? s.controller.model : s.plant.model;
  std::shared_ptr<const model::RobotModel> m;
  try {
    m = make_robot_model(spec);
  } catch (const std::exception& e) {
    fail_at(s, controller ? "controller" : "plant", std::string("its robot model: ") + e.what());
  }
  key = model_key(*m);
  return previous && previous_key == key ? previous : m;
}

// initial_state.q_offset_from_desired: the start is the offset from the target's first sample,
// which must be within the plant's URDF joint limits like a written initial_state.q.
void resolve_offset_start(Scenario& s, const planning::Trajectory& target) {
  if (!s.q_offset) return;
  s.q0 = *s.q_offset + target.sample(0.0).q;
  if (const auto v = joint_limit_violation(s.plant.model, s.q0)) {
    fail_at(s, "initial_state.q_offset_from_desired[" + std::to_string(v->joint) + "]",
            "starts " + v->text);
  }
}

// gains: auto: the design from the controller's model along the trajectory (approach included),
// the limits and the period; the gains the file gives stay, and beta keeps the design's
// stiffness alpha beta when alpha is given.
void resolve_auto_gains(Scenario& s, const analysis::StartingGains& design) {
  ControllerSpec& c = s.controller;
  c.starting_gains = design;
  // The compiled scenario's gains are all given: compiled again (edited, say), it keeps them
  // rather than redesigning on top of them; starting_gains stays as the record of the design.
  c.auto_gains = false;
  control::PassivityGains& g = c.gains;
  if (g.alpha.size() == 0) g.alpha = design.gains.alpha;
  if (g.beta.size() == 0) g.beta = analysis::beta_keeping_stiffness(design, g.alpha);
  if (g.k_c.size() == 0) g.k_c = design.gains.k_c;
  if (g.r_c.size() == 0) g.r_c = design.gains.r_c;
}

// All of joint space for the paper's model; a URDF robot's joint-limit box.
analysis::JointBox global_region(const model::RobotModel& m) {
  if (const auto* c = dynamic_cast<const model::RigidChainModel*>(&m)) {
    const model::JointLimits& l = c->parameters().limits;
    if (l.lower.size() == m.dof() && l.upper.size() == m.dof()) {
      return analysis::JointBox::revolute_limits(l.lower, l.upper);
    }
  }
  return analysis::JointBox::torus(m.dof());
}

// Certificates by their inputs' key, alive while a Setup holds them: Setups compiled apart (the
// runs of a sweep over two gains, a tune's variations) share one computation when their
// certificate's inputs are equal, as `previous` cannot see.
std::shared_ptr<Setup::Parts::Certificate> shared_certificate(const std::string& key) {
  static std::mutex mutex;
  static std::map<std::string, std::weak_ptr<Setup::Parts::Certificate>> live;
  const std::lock_guard<std::mutex> lock(mutex);
  for (auto it = live.begin(); it != live.end();) {
    it = it->second.expired() ? live.erase(it) : std::next(it);
  }
  std::weak_ptr<Setup::Parts::Certificate>& slot = live[key];
  std::shared_ptr<Setup::Parts::Certificate> certificate = slot.lock();
  if (!certificate) {
    certificate = std::make_shared<Setup::Parts::Certificate>();
    slot = certificate;
  }
  return certificate;
}

}  // namespace

namespace {

// The target: its inverse kinematics (Cartesian types) solved here, once; the previous one when
// its key is the same.
std::shared_ptr<const planning::Trajectory> target_of(const Scenario& s, const Setup* previous,
                                                      const Setup::Parts* before,
                                                      const std::string& key) {
  if (before && previous->target() && before->target_key == key) return previous->target();
  try {
    return make_target_trajectory(s.trajectory, s.controller.model);
  } catch (const ScenarioError&) {
    throw;
  } catch (const std::exception& e) {
    fail_at(s, "trajectory", e.what());
  }
}

// The run's trajectory: the target, after the approach from q0 at rest when asked for.
std::shared_ptr<const planning::Trajectory> trajectory_of(
    const Scenario& s, const std::shared_ptr<const planning::Trajectory>& target,
    const Setup* previous, const Setup::Parts* before, const std::string& key) {
  if (before && before->trajectory_key == key) return previous->trajectory();
  if (!(s.trajectory.approach_duration > 0.0)) return target;
  try {
    return std::make_shared<planning::ApproachTrajectory>(s.q0, target,
                                                          s.trajectory.approach_duration);
  } catch (const std::exception& e) {
    fail_at(s, "trajectory.approach_duration", e.what());
  }
}

// gains: auto, designed along the run's trajectory (or the previous design, same inputs).
void compile_auto_gains(Scenario& s, const Setup& setup, const Setup::Parts* before,
                        Setup::Parts& parts) {
  const ControllerSpec& c = s.controller;
  parts.design_key = parts.trajectory_key + " limits " + exact(s.torque_limits) + " period " +
                     exact(s.control_period) + " duration " + exact(s.duration) + " bandwidth " +
                     exact(c.bandwidth);
  if (before && before->design && before->design_key == parts.design_key) {
    parts.design = before->design;
  } else {
    try {
      parts.design = design_starting_gains(s, *setup.controller_model(), *setup.trajectory());
    } catch (const std::exception& e) {
      fail_at(s, "controller.gains", e.what());
    }
  }
  resolve_auto_gains(s, *parts.design);
}

}  // namespace

std::shared_ptr<const Setup> compile(const Scenario& spec, const Setup* previous) {
  auto setup = std::make_shared<Setup>(spec);
  Scenario& s = setup->scenario_;
  auto parts = std::make_shared<Setup::Parts>();
  const Setup::Parts* before = previous ? previous->parts_.get() : nullptr;

  // The previous models are compared by the keys they were compiled with (not made again).
  static const std::string kNone;
  setup->controller_model_ =
      model_of(s, /*controller=*/true, previous ? previous->controller_model_ : nullptr,
               before ? before->controller_model_key : kNone, parts->controller_model_key);
  if (s.plant.kind == PlantKind::kModel) {
    setup->plant_model_ =
        model_of(s, /*controller=*/false, previous ? previous->plant_model_ : nullptr,
                 before ? before->plant_model_key : kNone, parts->plant_model_key);
  }

  parts->target_key =
      parts->controller_model_key + " target " + target_key(s.trajectory, s.controller.model);
  setup->target_ = target_of(s, previous, before, parts->target_key);
  resolve_offset_start(s, *setup->target_);

  parts->trajectory_key = parts->target_key + " start ";
  if (s.trajectory.approach_duration > 0.0) {
    parts->trajectory_key += exact(s.trajectory.approach_duration) + exact(s.q0);
  }
  setup->trajectory_ = trajectory_of(s, setup->target_, previous, before, parts->trajectory_key);

  const ControllerSpec& c = s.controller;
  if (c.auto_gains) compile_auto_gains(s, *setup, before, *parts);

  // As before the Setup existed (the outputs are held to their bytes): a baseline keeps the
  // default shaping, so it is asked for a certificate, which fails on its empty alpha.
  if (c.gains.shaping == control::PotentialShaping::kSaturated) {
    parts->certificate_key = parts->trajectory_key + " alpha " + exact(c.gains.alpha) + " limits " +
                             exact(s.torque_limits) + " ticks " + exact(s.control_period) + " " +
                             std::to_string(s.periods()) + " boxes " +
                             std::to_string(certificate_boxes(s));
    parts->certificate = before && before->certificate_key == parts->certificate_key
                             ? before->certificate
                             : shared_certificate(parts->certificate_key);
  }
  setup->parts_ = std::move(parts);
  return setup;
}

std::unique_ptr<plant::Plant> Setup::make_plant() const {
  return scenario::make_plant(scenario_, plant_model_);
}

std::unique_ptr<control::Controller> Setup::make_controller() const {
  return scenario::make_controller(scenario_, controller_model_, trajectory_);
}

RunParts Setup::make_parts() const {
  RunParts parts;
  parts.plant = make_plant();
  parts.controller = make_controller();
  // A state-feedback baseline reads the plant's true velocity (the simulation's privilege).
  if (auto* adapter = dynamic_cast<sim::TrueVelocityController*>(parts.controller.get())) {
    adapter->read_velocities_of(parts.plant.get());
  }
  return parts;
}

bool Setup::has_certificate() const { return !parts_->certificate_key.empty(); }

std::shared_ptr<const analysis::TorqueCertificate> Setup::certificate(
    bool bounds, const std::atomic<bool>* stop, std::atomic<long>* progress) const {
  if (!has_certificate()) {
    throw std::invalid_argument(
        "the unsaturated law (Proposition 1, K_I z) has no torque bound: its feedback grows with "
        "the error");
  }
  Parts::Certificate& slot = *parts_->certificate;
  // Held while computing (a fraction of a second to seconds): a second thread waits for the
  // first's result instead of computing it again.
  const std::lock_guard<std::mutex> lock(slot.mutex);
  // The two are kept apart: with its sups, the certificate with bounds can decide a joint that
  // the radii's capped decision leaves open, so its radius may be larger. A run's summary always
  // reads the radii, whatever else the process computed.
  if (bounds && slot.full) return slot.full;
  if (!bounds && slot.radii) return slot.radii;
  analysis::TorqueCertificateSettings settings;
  settings.alpha = scenario_.controller.gains.alpha;
  settings.torque_limit = scenario_.torque_limits;
  settings.control_period = scenario_.control_period;
  settings.periods = scenario_.periods();
  settings.box_budget = certificate_boxes(scenario_);
  settings.bounds = bounds;
  settings.stop = stop;
  settings.progress = progress;
  ++build_counts().certificates;
  const auto start = std::chrono::steady_clock::now();
  auto certificate =
      std::make_shared<const analysis::TorqueCertificate>(analysis::certify_torque_limits(
          *controller_model_, *trajectory_, global_region(*controller_model_), settings));
  // A stopped one is no result: returned to say so, never kept (a later caller, or another
  // Setup sharing this slot, would read it as the certificate).
  if (certificate->interrupted) return certificate;
  if (bounds) {
    slot.full_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  (bounds ? slot.full : slot.radii) = certificate;
  return certificate;
}

double Setup::certificate_seconds() const {
  const std::lock_guard<std::mutex> lock(parts_->certificate->mutex);
  return parts_->certificate->full_seconds;
}

}  // namespace pera::scenario
