#include <gtest/gtest.h>

#include <cstring>

#include "config/controller_yaml.hpp"
#include "config/yaml_io.hpp"
#include "core/units.hpp"
#include "support/temp_dir.hpp"

namespace scarab::config {
namespace {

using scarab::testing::make_temp_dir;
using scarab::testing::write_file;

std::string error_of(const std::string& path) {
  try {
    load_controller_params(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ControllerYaml, DefaultFileHoldsTheDefaults) {
  const ControllerParams from_file =
      load_controller_params(std::string(SCARAB_SOURCE_DIR) + "/configs/controller/default.yaml");
  EXPECT_EQ(controller_params_to_yaml(from_file), controller_params_to_yaml(ControllerParams{}));
}

TEST(ControllerYaml, DefaultIsTheRealRobotsAndTheSimulationFileTheAuthorsSimulations) {
  const std::string dir = std::string(SCARAB_SOURCE_DIR) + "/configs/controller/";
  // The default: the authors' real-robot rolling commands (the ramps
  // straight into the PSN; middle and hind BC 0.6 without the 0.5; the
  // middle and hind CF and the hind FT negated; the rolling pose without the
  // walking pose's hind "grab"; 0.1 rad per degree on CF and FT).
  const ControllerParams real = load_controller_params(dir + "default.yaml");
  EXPECT_EQ(real.pfn.psn_input, PsnInput::Ramps);
  EXPECT_DOUBLE_EQ(real.motor.overall_amplitude_rad, 1.0);
  const LegGroupParams& front = real.motor.groups[index(LegGroup::Front)];
  const LegGroupParams& middle = real.motor.groups[index(LegGroup::Middle)];
  const LegGroupParams& hind = real.motor.groups[index(LegGroup::Hind)];
  EXPECT_DOUBLE_EQ(front.cf_bias_rad, -1.1);
  EXPECT_DOUBLE_EQ(front.cf_amplitude, 0.5);
  EXPECT_DOUBLE_EQ(middle.cf_amplitude, -0.2);
  EXPECT_DOUBLE_EQ(middle.ft_amplitude, 0.3);
  EXPECT_DOUBLE_EQ(hind.bc_amplitude, 0.6);
  EXPECT_DOUBLE_EQ(hind.bc_bias_rad, 0.0);
  EXPECT_DOUBLE_EQ(hind.ft_amplitude, -0.3);
  EXPECT_DOUBLE_EQ(real.roc.k_ft_rad_per_deg, 0.1);
  EXPECT_FALSE(real.roc.inhibition_always);
  // Their simulation's: the VRN, overall 0.5, front CF bias -75 degrees,
  // twice the roll gain on FT, the slow IMU filter.
  const ControllerParams sim = load_controller_params(dir + "authors_simulation.yaml");
  EXPECT_EQ(validate(sim), "");
  EXPECT_EQ(sim.pfn.psn_input, PsnInput::Vrn);
  EXPECT_DOUBLE_EQ(sim.motor.overall_amplitude_rad, 0.5);
  EXPECT_NEAR(rad_to_deg(sim.motor.groups[index(LegGroup::Front)].cf_bias_rad), -75.0, 1e-4);
  EXPECT_DOUBLE_EQ(sim.motor.groups[index(LegGroup::Middle)].ft_amplitude, 0.7);
  EXPECT_DOUBLE_EQ(sim.roc.k_ft_rad_per_deg, 0.2);
  EXPECT_DOUBLE_EQ(sim.roc.imu_filter_alpha, 0.05);
  // Everything else is the default's.
  ControllerParams sim_parts = real;
  sim_parts.motor = sim.motor;
  sim_parts.pfn.psn_input = sim.pfn.psn_input;
  sim_parts.roc.k_ft_rad_per_deg = sim.roc.k_ft_rad_per_deg;
  sim_parts.roc.imu_filter_alpha = sim.roc.imu_filter_alpha;
  EXPECT_EQ(controller_params_to_yaml(sim_parts), controller_params_to_yaml(sim));
}

TEST(ControllerYaml, WrittenFileReadsBackBitForBit) {
  const auto dir = make_temp_dir();
  ControllerParams p;
  p.variant = ControllerVariant::LcpgPitch;
  p.cpg.modulatory_input = 0.1 / 3.0;
  p.roc.pitch_reference_deg = 23.456789012345678;
  p.motor.groups[2].ft_amplitude = 1.0 / 7.0;
  p.motor.groups[2].ft_bias_rad = 0.0;
  p.tripod_delay_steps = 68;
  write_file(dir / "c.yaml", controller_params_to_yaml(p));
  const ControllerParams q = load_controller_params((dir / "c.yaml").string());
  EXPECT_EQ(q.variant, ControllerVariant::LcpgPitch);
  EXPECT_EQ(0, std::memcmp(&q.cpg.modulatory_input, &p.cpg.modulatory_input, sizeof(double)));
  EXPECT_EQ(q.roc.pitch_reference_deg, p.roc.pitch_reference_deg);
  EXPECT_EQ(q.motor.groups[2].ft_amplitude, p.motor.groups[2].ft_amplitude);
  EXPECT_EQ(q.tripod_delay_steps, 68);
  EXPECT_EQ(controller_params_to_yaml(q), controller_params_to_yaml(p));
}

TEST(ControllerYaml, PartialFileKeepsTheOtherDefaults) {
  const auto dir = make_temp_dir();
  write_file(dir / "c.yaml", "controller:\n  cpg:\n    modulatory_input: 0.15\n");
  const ControllerParams q = load_controller_params((dir / "c.yaml").string());
  EXPECT_EQ(q.cpg.modulatory_input, 0.15);
  EXPECT_EQ(q.tripod_delay_steps, ControllerParams{}.tripod_delay_steps);
}

TEST(ControllerYaml, UnknownKeyIsRejectedWithItsPath) {
  const auto dir = make_temp_dir();
  const auto file = (dir / "c.yaml").string();
  write_file(file, "controller:\n  cpg:\n    modulatory_inptu: 0.1\n");
  const std::string err = error_of(file);
  EXPECT_NE(err.find(file), std::string::npos) << err;
  EXPECT_NE(err.find("controller.cpg.modulatory_inptu"), std::string::npos) << err;
  EXPECT_NE(err.find("unknown key"), std::string::npos) << err;
  write_file(file, "controler:\n  variant: lcpg\n");
  EXPECT_NE(error_of(file).find("controler: unknown key"), std::string::npos) << error_of(file);
}

TEST(ControllerYaml, AnEarlierVersionsImuMappingIsToldWhereItWent) {
  const auto dir = make_temp_dir();
  const auto file = (dir / "c.yaml").string();
  write_file(file, "controller:\n  imu:\n    roll_from: pitch\n");
  const std::string err = error_of(file);
  EXPECT_NE(err.find(file + ": controller.imu: unknown key"), std::string::npos) << err;
  EXPECT_NE(err.find("robot.imu.mount_yaw_deg"), std::string::npos) << err;
  EXPECT_EQ(err.find('\n'), std::string::npos) << err;  // one line
}

TEST(ControllerYaml, WrongTypeNamesKeyAndRange) {
  const auto dir = make_temp_dir();
  const auto file = (dir / "c.yaml").string();
  write_file(file, "controller:\n  cpg:\n    modulatory_input: fast\n");
  const std::string err = error_of(file);
  EXPECT_NE(err.find("controller.cpg.modulatory_input"), std::string::npos) << err;
  EXPECT_NE(err.find("[0, 0.5]"), std::string::npos) << err;
  write_file(file, "controller:\n  tripod_delay_steps: 7.5\n");
  EXPECT_NE(error_of(file).find("expected an integer"), std::string::npos);
  write_file(file, "controller:\n  motor:\n    front:\n      walk_backward: maybe\n");
  EXPECT_NE(error_of(file).find("expected true or false"), std::string::npos);
  write_file(file, "controller:\n  cpg: 3\n");
  EXPECT_NE(error_of(file).find("controller.cpg: expected a mapping"), std::string::npos);
}

TEST(ControllerYaml, OutOfRangeAndNonFiniteValuesAreRejected) {
  const auto dir = make_temp_dir();
  const auto file = (dir / "c.yaml").string();
  for (const char* bad : {"0.9", "-0.1", ".nan", ".inf"}) {
    write_file(file, std::string("controller:\n  cpg:\n    modulatory_input: ") + bad + "\n");
    const std::string err = error_of(file);
    EXPECT_NE(err.find("out of range (allowed: [0, 0.5])"), std::string::npos) << bad << ": " << err;
  }
  write_file(file, "controller:\n  variant: lcpg+magic\n");
  EXPECT_NE(error_of(file).find("allowed: lcpg, lcpg+roc, lcpg+roll, lcpg+pitch"),
            std::string::npos);
}

TEST(ControllerYaml, InconsistentValuesAreRejected) {
  const auto dir = make_temp_dir();
  const auto file = (dir / "c.yaml").string();
  write_file(file, "controller:\n  pfn:\n    pc2_threshold: 0.85\n");
  EXPECT_NE(error_of(file).find("controller.pfn.pc2_threshold"), std::string::npos);
  // Each value within its own range, but o0 never reaches the pair.
  write_file(file, "controller:\n  pfn:\n    pc1_threshold: 0.99\n    pc2_threshold: 0.98\n");
  EXPECT_NE(error_of(file).find("controller.pfn: pc2_threshold 0.98 and pc1_threshold 0.99 must lie within the CPG's "
                                "output o0"),
            std::string::npos)
      << error_of(file);
  write_file(file, "controller:\n  pfn:\n    pc1_threshold: -0.98\n    pc2_threshold: -0.99\n");
  EXPECT_NE(error_of(file).find("must lie within the CPG's output o0"), std::string::npos) << error_of(file);
}

TEST(ControllerYaml, MissingAndMalformedFilesAreReported) {
  const auto dir = make_temp_dir();
  EXPECT_NE(error_of((dir / "absent.yaml").string()).find("cannot open"), std::string::npos);
  const auto file = (dir / "c.yaml").string();
  write_file(file, "controller:\n  cpg: {modulatory_input: 0.1\n");
  const std::string err = error_of(file);
  EXPECT_NE(err.find("malformed YAML"), std::string::npos) << err;
  EXPECT_EQ(err.find('\n'), std::string::npos) << "one line: " << err;
  write_file(file, "- a\n- b\n");
  EXPECT_NE(error_of(file).find("must hold a mapping"), std::string::npos);
}

}  // namespace
}  // namespace scarab::config
