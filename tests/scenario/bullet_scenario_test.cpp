// Scenario wiring of the URDF robots: torque limits from <limit effort>, lowered ones reaching
// the plant's actuators, description errors surfacing as one-line scenario errors.
#include <gtest/gtest.h>

#include <string>

#include "pera/plant/bullet_plant.hpp"
#include "pera/plant/model_plant.hpp"
#include "pera/plant/sensed_plant.hpp"
#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "pera/scenario/scenario_setup.hpp"

namespace pera::tests {
namespace {

const std::string kBulletPaper = std::string(PERA_SOURCE_DIR) + "/configs/bullet_paper_model.yaml";

Vector v3(double a, double b, double c) { return (Vector(3) << a, b, c).finished(); }

TEST(BulletScenario, TorqueLimitsComeFromTheUrdf) {
  const scenario::Scenario s = scenario::load_scenario(kBulletPaper);
  EXPECT_EQ(s.torque_limits, v3(18.77, 3.32, 7.72));
  ASSERT_TRUE(s.plant.model.description);
  EXPECT_EQ(s.plant.model.description->name(), "pera");
  auto plant = scenario::compile(s)->make_plant();
  auto* bullet = dynamic_cast<plant::BulletPlant*>(plant.get());
  ASSERT_NE(bullet, nullptr);
  EXPECT_EQ(bullet->effort_limits(), v3(18.77, 3.32, 7.72));
}

// Lowered limits reach both the controller's clamp and the plant's actuators.
TEST(BulletScenario, LoweredLimitsReachThePlant) {
  const scenario::Scenario s =
      scenario::load_scenario(kBulletPaper, {{"torque_limits=[10, 3, 7]"}});
  EXPECT_EQ(s.torque_limits, v3(10, 3, 7));
  auto plant = scenario::compile(s)->make_plant();
  EXPECT_EQ(dynamic_cast<plant::BulletPlant&>(*plant).effort_limits(), v3(10, 3, 7));
}

TEST(BulletScenario, RaisedLimitIsAnErrorNamingTheKey) {
  try {
    scenario::load_scenario(kBulletPaper, {{"torque_limits=[18.77, 3.32, 8]"}});
    FAIL() << "no error";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_EQ(e.key_path(), "torque_limits[2]");
    EXPECT_NE(std::string(e.what()).find("elbow_pitch"), std::string::npos) << e.what();
  }
}

// A bad URDF is reported at the key that named it, with the description's own reason.
TEST(BulletScenario, DescriptionErrorsNameTheUrdfKey) {
  try {
    scenario::load_scenario(kBulletPaper, {{"plant.urdf=tests/data/urdf/prismatic_joint.urdf"}});
    FAIL() << "no error";
  } catch (const scenario::ScenarioError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.key_path(), "plant.urdf");
    EXPECT_NE(what.find("--set plant.urdf=tests/data/urdf/prismatic_joint.urdf"), std::string::npos)
        << what;
    EXPECT_NE(what.find("joint 'slide': type prismatic is not supported"), std::string::npos)
        << what;
    EXPECT_EQ(what.find('\n'), std::string::npos);
  }
}

TEST(BulletScenario, SensorsWrapAnyPlant) {
  const scenario::Scenario s = scenario::load_scenario(
      kBulletPaper,
      {{"plant.sensors.delay_ticks=1"}, {"plant.sensors.counts_per_revolution=4096"}});
  auto plant = scenario::compile(s)->make_plant();
  auto* sensed = dynamic_cast<plant::SensedPlant*>(plant.get());
  ASSERT_NE(sensed, nullptr);
  EXPECT_NE(dynamic_cast<plant::BulletPlant*>(&sensed->inner()), nullptr);
  const scenario::Scenario model =
      scenario::load_scenario(std::string(PERA_SOURCE_DIR) + "/configs/paper_simulation.yaml",
                              {{"plant.sensors.noise_std=[1e-4, 1e-4, 1e-4]"}});
  EXPECT_NE(dynamic_cast<plant::SensedPlant*>(scenario::compile(model)->make_plant().get()),
            nullptr);
  // Without sensor effects the plant is not wrapped at all.
  EXPECT_EQ(dynamic_cast<plant::SensedPlant*>(
                scenario::compile(scenario::load_scenario(kBulletPaper))->make_plant().get()),
            nullptr);
}

// The ModelPlant can integrate the URDF's rigid-body model too (plant.type model, model urdf):
// then the URDF's limits apply, and paper_simulation's [18.77, 3.32, 7.72] equal them.
TEST(BulletScenario, ModelPlantOnTheUrdfModel) {
  const scenario::Scenario s =
      scenario::load_scenario(std::string(PERA_SOURCE_DIR) + "/configs/paper_simulation.yaml",
                              {{"plant.model=urdf"}, {"duration=1"}, {"metrics.settle_time=0"}});
  EXPECT_EQ(s.plant.model.kind, scenario::ModelKind::kUrdf);
  EXPECT_NE(dynamic_cast<plant::ModelPlant*>(scenario::compile(s)->make_plant().get()), nullptr);
  const sim::Result r = scenario::run_scenario(s);
  EXPECT_TRUE(r.status.completed) << r.status.message;
  EXPECT_THROW(
      scenario::load_scenario(std::string(PERA_SOURCE_DIR) + "/configs/paper_simulation.yaml",
                              {{"plant.model=urdf"}, {"torque_limits=[18.77, 3.4, 7.72]"}}),
      scenario::ScenarioError);
}

}  // namespace
}  // namespace pera::tests

namespace pera::tests {
namespace {

// plant.joint_limits reaches both URDF plants (on by default) and the summary reports the
// contacts; the paper's analytic model has no limits to enforce.
TEST(BulletScenario, JointLimitsReachThePlants) {
  const std::string bullet = std::string(PERA_SOURCE_DIR) + "/configs/bullet_urdf_model.yaml";
  const scenario::Scenario on = scenario::load_scenario(bullet);
  EXPECT_TRUE(on.plant.joint_limits);
  EXPECT_TRUE(dynamic_cast<plant::BulletPlant&>(*scenario::compile(on)->make_plant())
                  .options()
                  .joint_limits);
  const scenario::Scenario off = scenario::load_scenario(bullet, {{"plant.joint_limits=false"}});
  EXPECT_FALSE(dynamic_cast<plant::BulletPlant&>(*scenario::compile(off)->make_plant())
                   .options()
                   .joint_limits);

  const std::string paper = std::string(PERA_SOURCE_DIR) + "/configs/paper_simulation.yaml";
  const scenario::Scenario urdf_model = scenario::load_scenario(paper, {{"plant.model=urdf"}});
  EXPECT_TRUE(dynamic_cast<plant::ModelPlant&>(*scenario::compile(urdf_model)->make_plant())
                  .joint_stops()
                  .has_value());
  EXPECT_FALSE(scenario::load_scenario(paper).plant.joint_limits);
  EXPECT_THROW(scenario::load_scenario(paper, {{"plant.joint_limits=true"}}),
               scenario::ScenarioError);

  // 0.2 s of the circle stays far from the PERA's limits: contacts are counted, and zero.
  const sim::Result r = scenario::run_scenario(
      scenario::load_scenario(bullet, {{"duration=0.2"}, {"metrics.settle_time=0"}}));
  ASSERT_EQ(r.limit_contacts.steps.size(), 3u);
  for (long c : r.limit_contacts.steps) EXPECT_EQ(c, 0);
}

}  // namespace
}  // namespace pera::tests
