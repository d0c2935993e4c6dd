// What the default condition does with the lab's ALPHA (its makers' 1:1
// model), the real robot's controller and the honest physics. The paper's
// outcome (the ball rolled 3 m at 10-20 cm/s in 5 of 5 trials) is NOT
// reproduced: on development seeds 5-24 no trial succeeds, and on most the
// robot loses the ball within 2-10 s (docs/results/figure2-fresh-seeds.md,
// "2026-12-17"). These
// tests pin the mechanism we measure instead, so that a change to it is
// seen: the front feet carry most of the weight, the body does not lean on
// the ball, the middle and hind feet touch the ball on its flanks, well
// below its top (the lab's hips are 90-116 mm apart across the body, the
// ball 600 mm wide), and the ball rolls away faster than the paper's band
// until the robot falls off it. Development seeds 1-4, the calibration's
// own; nothing here is tuned per condition.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "trial/results.hpp"
#include "core/units.hpp"
#include "trial/trial.hpp"
#include "support/alpha_legs.hpp"

namespace scarab::experiments {
namespace {
using namespace scarab::alpha;  // ALPHA's legs by name

struct ContactSummary {
  double body_on_ball_share = 0.0;
  /// The front feet's share of the feet's vertical load (ground and ball).
  double front_load_share = 0.0;
  /// Mean angle of the middle and hind feet on the ball from its top, deg.
  double ball_contact_from_top_deg = 0.0;
  /// Share of the samples with any middle or hind foot on the ball.
  double feet_on_ball_share = 0.0;
  /// Mean |component across the robot's heading| of the direction from the
  /// ball's centre to those feet: 0 in the vertical plane along the heading
  /// through the centre, 1 on the ball's side.
  double ball_contact_across = 0.0;
};

ContactSummary summarise(const TrialOutcome& o, double ball_radius_m) {
  ContactSummary c;
  double front = 0.0, all = 0.0, angle_sum = 0.0, across_sum = 0.0;
  long on_ball = 0;
  const double n = static_cast<double>(o.samples.size());
  for (const TrialSample& s : o.samples) {
    c.body_on_ball_share += s.body_on_ball / n;
    c.feet_on_ball_share += robot_on_ball(s.contacts, alpha::layout()) / n;
    for (Leg leg : kAllLegs) {
      const std::size_t l = index(leg);
      const double load = s.ball_load_n[l] + s.ground_load_n[l];
      all += load;
      if (leg == Leg::L1 || leg == Leg::R1) front += load;
      if (leg == Leg::L1 || leg == Leg::R1 || s.contacts[l] != sim::FootContact::Ball) continue;
      const double up = (s.feet[l].z - s.ball.z) / ball_radius_m;
      angle_sum += std::acos(std::clamp(up, -1.0, 1.0)) * kDegPerRad;
      const double dx = s.feet[l].x - s.ball.x, dy = s.feet[l].y - s.ball.y, dz = s.feet[l].z - s.ball.z;
      const double yaw = deg_to_rad(s.yaw_deg);
      across_sum += std::fabs(-dx * std::sin(yaw) + dy * std::cos(yaw)) / std::sqrt(dx * dx + dy * dy + dz * dz);
      ++on_ball;
    }
  }
  c.front_load_share = front / all;
  c.ball_contact_from_top_deg = on_ball > 0 ? angle_sum / static_cast<double>(on_ball) : 0.0;
  c.ball_contact_across = on_ball > 0 ? across_sum / static_cast<double>(on_ball) : 0.0;
  return c;
}

TEST(Outcomes, TheLabsAlphaCarriesItsWeightOnItsFrontFeetAndTouchesTheBallOnItsFlanks) {
  for (long seed = 1; seed <= 4; ++seed) {
    Scenario s = default_scenario();  // soft ball, flat, FL, LCPG+ROC
    s.seed = seed;
    const TrialOutcome o = run_trial(s);
    const ContactSummary c = summarise(o, 0.5 * s.world.ball.diameter_m);
    const std::string json = result_to_json(o).dump();
    std::printf("seed %ld: %s, %.2f m at %.3f m/s in %.1f s; front share %.2f, body on ball %.3f, feet on ball %.2f, "
                "from top %.1f deg, across %.2f\n",
                seed, o.result.success ? "success" : std::string(kFailureNames[static_cast<std::size_t>(o.result.failure)]).c_str(),
                o.result.ball_distance_m, o.result.mean_speed_mps, o.result.duration_s, c.front_load_share,
                c.body_on_ball_share, c.feet_on_ball_share, c.ball_contact_from_top_deg, c.ball_contact_across);
    // Measured on seeds 1-4: front share 0.60-0.84, the body never on the
    // ball, the middle and hind feet 70-80 degrees from the ball's top and
    // on its sides (0.85-0.88 of the contact's direction across the
    // heading, 2026-12-18 at the Phidget's mount): the ball between them.
    // A characterisation of the mechanism of the failures (docs/results):
    // a model that reaches the paper's posture should fail it, and then
    // this test is rewritten with the new record, not loosened.
    EXPECT_GT(c.front_load_share, 0.55) << json;
    EXPECT_LT(c.body_on_ball_share, 0.05) << json;
    EXPECT_GT(c.ball_contact_from_top_deg, 60.0) << json;  // on the flanks
    EXPECT_LT(c.ball_contact_from_top_deg, 90.0) << json;  // still its upper half
    EXPECT_GT(c.ball_contact_across, 0.7) << json;        // on its sides, not behind the robot
    EXPECT_GT(o.result.ball_distance_m, 0.1) << json;      // the robot moves the ball
  }
}

TEST(Outcomes, TheSummaryNamesTheRolledObjectInTheLabelsColumn) {
  Scenario s = default_scenario();
  apply_override(s, "trial.time_limit_s=0.3");
  EXPECT_NE(trial_summary(run_trial(s)).find("\nball:      rolled "), std::string::npos);
  set_robot_file(s, SCARAB_SOURCE_DIR "/configs/robots/alpha-quadruped.yaml");
  apply_override(s, "world.object=cylinder");
  const std::string summary = trial_summary(run_trial(s));
  EXPECT_NE(summary.find("\ncylinder:  rolled "), std::string::npos) << summary;
  EXPECT_EQ(summary.find("feet:"), std::string::npos) << summary;  // strokes only against a ball
  EXPECT_EQ(summary.rfind("condition: cylinder", 0), 0u) << summary;
}

}  // namespace
}  // namespace scarab::experiments
