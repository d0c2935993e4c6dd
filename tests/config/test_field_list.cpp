// The field list (config/field_list.hpp) the Python module documents: each
// field's unit from its key's suffix, the project's naming rule.
#include "config/field_list.hpp"

#include <gtest/gtest.h>

namespace scarab::config {
namespace {

TEST(UnitOfField, FollowsTheKeysSuffix) {
  EXPECT_EQ(unit_of_field("world.ball_params.mass_kg"), "kg");
  EXPECT_EQ(unit_of_field("trial.time_limit_s"), "s");
  EXPECT_EQ(unit_of_field("world.feet.tarsus_stiffness_nm_per_rad"), "N m/rad");
  EXPECT_EQ(unit_of_field("world.feet.tarsus_damping_nms_per_rad"), "N m s/rad");
  EXPECT_EQ(unit_of_field("controller.roc.k_cf_rad_per_deg"), "rad/deg");
  EXPECT_EQ(unit_of_field("robot.bodies.base_link.inertia_kgm2"), "kg m^2");
  EXPECT_EQ(unit_of_field("robot.actuator.no_load_speed_radps"), "rad/s");
  EXPECT_EQ(unit_of_field("trial.max_ball_speed_mps"), "m/s");
  EXPECT_EQ(unit_of_field("world.gravity_mps2"), "m/s^2");
  EXPECT_EQ(unit_of_field("robot.reply_timeout_ms"), "ms");
  EXPECT_EQ(unit_of_field("trial.faults.push_force_n"), "N");
  EXPECT_EQ(unit_of_field("robot.safety.temperature_limit_c"), "degC");
  EXPECT_EQ(unit_of_field("controller.pfn.psn_input_weight"), "");
  EXPECT_EQ(unit_of_field("robot.servo_settings.profile_velocity"), "");
  EXPECT_EQ(unit_of_field("_m"), "");  // a suffix alone is no unit
}

struct Sample {
  double length_m = 1.0;
  int cells = 4;
};
template <class V>
void visit_fields(V& v, Sample& s) {
  v.section("sample", [&] {
    v.number("length_m", s.length_m, 0.0, 2.0);
    v.integer("cells", s.cells, 1, 8);
  });
}

TEST(ListFields, GivesKeyKindRangeAndUnit) {
  Sample s;
  const auto fields = list_fields(s);
  ASSERT_EQ(fields.size(), 2u);
  EXPECT_EQ(fields[0].key, "sample.length_m");
  EXPECT_EQ(fields[0].kind, "number");
  EXPECT_EQ(fields[0].max, 2.0);
  EXPECT_EQ(fields[0].unit, "m");
  EXPECT_EQ(fields[1].kind, "integer");
  EXPECT_EQ(fields[1].unit, "");
}

}  // namespace
}  // namespace scarab::config
