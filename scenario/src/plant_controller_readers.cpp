// The readers of the plant, controller and initial_state sections (spec_draft.hpp).
#include "spec_draft.hpp"

namespace pera::scenario::loader {

namespace {

void read_paper_parameters(MapReader& section, const Context& ctx, model::PaperModelParameters& m) {
  if (!section.has("parameters")) return;
  MapReader p(section.node()["parameters"], section.path("parameters"), ctx);
  auto param = [&](const char* key, double& value) {
    if (p.has(key)) value = read_positive(p.node()[key], p.path(key), ctx);
  };
  param("g", m.g);
  param("L1", m.L1);
  param("L2", m.L2);
  param("m1", m.m1);
  param("m2", m.m2);
  param("I1", m.I1);
  param("I2", m.I2);
  param("I3", m.I3);
  p.finish();
}

// The robot model keys of the plant or controller section: model, urdf, parameters.
void read_model(MapReader& section, const Context& ctx, ModelSpec& spec, std::string& urdf,
                const std::vector<ModelKind>& choices, bool required) {
  if (required || section.has("model")) {
    spec.kind = read_kind<ModelKind>(section.at("model"), section.path("model"), ctx, choices);
  }
  if (spec.kind == ModelKind::kUrdf) {
    section.forbid("parameters",
                   "belongs to model 'paper' (a URDF model's parameters are the file)");
    if (section.has("urdf")) {
      urdf = read_text(section.node()["urdf"], section.path("urdf"), ctx, "a file path");
    }
    return;
  }
  section.forbid("urdf", "belongs to model 'urdf'");
  read_paper_parameters(section, ctx, spec.paper);
}

plant::JointFriction read_friction(const YAML::Node& node, const Context& ctx) {
  MapReader f(node, "plant.friction", ctx);
  plant::JointFriction friction;
  if (f.has("viscous")) {
    friction.viscous = read_key_numbers(node["viscous"], f.path("viscous"), ctx);
  }
  if (f.has("coulomb")) {
    friction.coulomb = read_key_numbers(node["coulomb"], f.path("coulomb"), ctx);
  }
  if (f.has("coulomb_velocity")) {
    friction.coulomb_velocity =
        read_key_number(node["coulomb_velocity"], f.path("coulomb_velocity"), ctx);
  }
  f.finish();
  return friction;
}

plant::SensorOptions read_sensors(const YAML::Node& node, const Context& ctx) {
  MapReader r(node, "plant.sensors", ctx);
  plant::SensorOptions o;
  if (r.has("counts_per_revolution")) {
    const YAML::Node c = node["counts_per_revolution"];
    // The schema's range 1..2^40, in words that say what 0 would have meant.
    expect_in_schema(r.path("counts_per_revolution"), {ValueType::kWholeNumber});
    o.counts_per_revolution = read_integer(c, r.path("counts_per_revolution"), ctx);
    if (o.counts_per_revolution < 1 || o.counts_per_revolution > (1L << 40)) {
      ctx.fail(r.path("counts_per_revolution"), c,
               o.counts_per_revolution < 1 ? "must be at least 1 (omit it for none)"
                                           : "must be at most 2^40");
    }
  }
  if (r.has("noise_std")) {
    o.noise_std = read_key_numbers(node["noise_std"], r.path("noise_std"), ctx);
  }
  if (r.has("seed")) {
    const YAML::Node c = node["seed"];
    const long seed = read_key_whole(c, r.path("seed"), ctx);
    o.seed = static_cast<std::uint64_t>(seed);
  }
  if (r.has("delay_ticks")) {
    const YAML::Node c = node["delay_ticks"];
    const long d = read_key_whole(c, r.path("delay_ticks"), ctx);
    o.delay_ticks = static_cast<int>(d);
  }
  r.finish();
  return o;
}

urdf::Payload read_payload(const YAML::Node& node, const Context& ctx) {
  MapReader r(node, "plant.payload", ctx);
  urdf::Payload p;
  p.mass = read_key_number(r.at("mass"), r.path("mass"), ctx);
  if (r.has("link")) p.link = read_text(node["link"], r.path("link"), ctx, "a link name");
  if (r.has("position")) p.position = read_point(node["position"], r.path("position"), ctx);
  r.finish();
  return p;
}

}  // namespace

void read_plant(const YAML::Node& node, const Context& ctx, Draft& d) {
  PlantSpec& spec = d.s.plant;
  MapReader p(node, "plant", ctx);
  spec.kind = read_kind<PlantKind>(p.at("type"), "plant.type", ctx);
  if (is_physics_engine(spec.kind)) {
    // An engine simulates the physical arm: a URDF robot, never the paper's analytic model.
    spec.model.kind = ModelKind::kUrdf;
    read_model(p, ctx, spec.model, d.plant_urdf, {ModelKind::kUrdf}, /*required=*/false);
    p.forbid("substep", spec.kind == PlantKind::kBullet
                            ? "belongs to plant type 'model' (the Bullet plant has physics_step)"
                            : "belongs to plant type 'model' (the MuJoCo plant has physics_step)");
    if (p.has("physics_step")) {
      spec.bullet.physics_step =
          read_key_number(p.node()["physics_step"], "plant.physics_step", ctx);
    }
    if (p.has("integrator")) {
      spec.bullet.integrator =
          read_key_word(p.node()["integrator"], "plant.integrator", ctx) == "rk4"
              ? plant::BulletIntegrator::kRk4
              : plant::BulletIntegrator::kSemiImplicitEuler;
    }
    if (p.has("collision_shapes")) {
      spec.bullet.collision_shapes =
          read_bool(p.node()["collision_shapes"], "plant.collision_shapes", ctx);
    }
    if (p.has("friction")) spec.friction = read_friction(p.node()["friction"], ctx);
  } else {
    read_model(p, ctx, spec.model, d.plant_urdf, {}, /*required=*/true);
    if (p.has("substep")) spec.substep = read_key_number(p.node()["substep"], "plant.substep", ctx);
    for (const char* key : {"physics_step", "integrator", "collision_shapes", "friction"}) {
      p.forbid(key, "belongs to plant types 'bullet' and 'mujoco'");
    }
  }
  if (p.has("joint_limits")) {
    spec.joint_limits = read_bool(p.node()["joint_limits"], "plant.joint_limits", ctx);
    d.plant_joint_limits_written = true;
  }
  if (p.has("sensors")) spec.sensors = read_sensors(p.node()["sensors"], ctx);
  if (p.has("mass_scale")) {
    spec.masses.mass_scale = read_key_numbers(p.node()["mass_scale"], "plant.mass_scale", ctx);
  }
  if (p.has("payload")) spec.masses.payload = read_payload(p.node()["payload"], ctx);
  p.finish();
}

void read_controller(const YAML::Node& node, const Context& ctx, Draft& d) {
  ControllerSpec& spec = d.s.controller;
  MapReader c(node, "controller", ctx);
  const LawKind law = read_kind<LawKind>(c.at("type"), "controller.type", ctx);
  spec.law = law;
  read_model(c, ctx, spec.model, d.controller_urdf, {}, /*required=*/true);
  control::PassivityGains& g = spec.gains;
  if (spec.is_baseline()) {
    // The baselines: PD gains (for computed torque, the outer loop's omega^2 and 2 zeta omega).
    const std::string why = "belongs to the paper's laws (saturated, unsaturated)";
    for (const char* k : {"alpha", "beta", "K_I", "K_c", "R_c", "x_c0"}) c.forbid(k, why);
    spec.baseline.k_p = read_key_numbers(c.at("K_p"), "controller.K_p", ctx);
    spec.baseline.k_d = read_key_numbers(c.at("K_d"), "controller.K_d", ctx);
    if (law == LawKind::kPdGravityFiltered) {
      spec.baseline.velocity_cutoff =
          read_key_number(c.at("velocity_cutoff"), "controller.velocity_cutoff", ctx);
    } else {
      c.forbid("velocity_cutoff", "belongs to controller type 'pd_gravity_filtered'");
    }
    c.finish();
    return;
  }
  // gains: auto fills in what the file does not give (controller/starting_gains.hpp).
  if (law != LawKind::kSaturated) {
    c.forbid("gains", "'auto' designs the saturated law's gains (controller type 'saturated')");
    c.forbid("bandwidth", "belongs to controller.gains: auto");
  } else if (c.has("gains")) {
    read_key_word(c.node()["gains"], "controller.gains", ctx);
    spec.auto_gains = true;
    if (c.has("bandwidth")) {
      spec.bandwidth = read_key_number(c.node()["bandwidth"], "controller.bandwidth", ctx);
    }
  } else {
    c.forbid("bandwidth", "belongs to controller.gains: auto");
  }
  auto gain = [&](const char* key) {
    const std::string path = std::string("controller.") + key;
    if (spec.auto_gains && !c.has(key)) return Vector();
    return read_key_numbers(c.at(key), path, ctx);
  };
  if (law == LawKind::kSaturated) {
    g.shaping = control::PotentialShaping::kSaturated;
    g.alpha = gain("alpha");
    g.beta = gain("beta");
    c.forbid("K_I", "belongs to controller type 'unsaturated' (Proposition 1)");
  } else {
    g.shaping = control::PotentialShaping::kLinear;
    g.k_i = read_key_numbers(c.at("K_I"), "controller.K_I", ctx);
    c.forbid("alpha", "belongs to controller type 'saturated' (Proposition 3)");
    c.forbid("beta", "belongs to controller type 'saturated' (Proposition 3)");
  }
  g.k_c = gain("K_c");
  g.r_c = gain("R_c");
  if (c.has("x_c0")) spec.x_c0 = read_key_numbers(c.node()["x_c0"], "controller.x_c0", ctx);
  for (const char* k : {"K_p", "K_d", "velocity_cutoff"}) {
    c.forbid(k, "belongs to the baselines (pd_gravity, pd_gravity_filtered, computed_torque)");
  }
  c.finish();
}

void read_initial_state(const YAML::Node& node, const Context& ctx, Draft& d) {
  MapReader i(node, "initial_state", ctx);
  const bool has_q = i.has("q");
  const bool has_offset = i.has("q_offset_from_desired");
  if (has_q == has_offset) {
    ctx.fail("initial_state", i.node(), "give exactly one of q, q_offset_from_desired");
  }
  if (has_q) {
    d.q = read_key_numbers(i.node()["q"], "initial_state.q", ctx);
  } else {
    d.q_offset = read_key_numbers(i.node()["q_offset_from_desired"],
                                  "initial_state.q_offset_from_desired", ctx);
  }
  if (i.has("q_dot")) d.s.q_dot0 = read_key_numbers(i.node()["q_dot"], "initial_state.q_dot", ctx);
  i.finish();
}

}  // namespace pera::scenario::loader
