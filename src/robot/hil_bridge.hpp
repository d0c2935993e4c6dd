#pragma once
// Hardware in the loop without hardware: the bus emulator's leg servos are
// the simulated ALPHA's actuators. The robot is placed as its task's trial
// places it (the robot's loop ramps to the posture and measures theta_r);
// each SYNC_WRITE of goal positions sets the actuators' targets and
// advances the physics by one control period (sim::MujocoRobot), the
// servos then report the simulated joint angles, and an IMU sample of the
// simulated body (with the trial's noise), as the mounted sensor's getRPY
// (the robot file's mount), goes over UDP to the IMU source of `scarab
// robot run --imu udp:PORT`, which maps it back by the same mount. So `scarab robot run` drives the
// simulation through its real serial, bus, IMU and safety code.
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "trial/scenario.hpp"
#include "trial/trial.hpp"
#include "hw/bus_emulator.hpp"
#include "hw/imu_source.hpp"
#include "sim/mujoco_robot.hpp"

namespace scarab::experiments {

class HilBridge {
 public:
  /// wire_baud > 0 delays each reply by its time on a wire at that rate.
  HilBridge(const Scenario& scenario, int imu_port, long wire_baud = 0);
  ~HilBridge();
  HilBridge(const HilBridge&) = delete;
  HilBridge& operator=(const HilBridge&) = delete;

  /// The pseudo-terminal to give `scarab robot run --port`.
  const std::string& device() const;
  /// Why the emulated bus stopped answering (a MuJoCo error behind a
  /// servo, ...), empty while it serves (hw::PtyBusEmulator::failure).
  std::string failure() { return bus_->failure(); }
  /// Horizontal distance the ball has rolled since the bridge started, m.
  double ball_distance_m();
  /// Control periods simulated (SYNC_WRITEs received).
  long control_steps();
  /// Where the ball (NaN without one) and the torso were after a control
  /// period.
  struct KeptPositions {
    sim::Vec3 ball, body;
    double yaw_deg = 0.0;  ///< the torso's heading
  };
  /// Keeps the positions after these control periods (e.g. where the
  /// robot's loop begins and ends its gait), for positions_at. Call before
  /// the robot runs.
  void keep_positions_after(std::vector<long> control_steps);
  /// The positions after a kept control period, if it was reached.
  std::optional<KeptPositions> positions_at(long control_step);

 private:
  int warnings_after_placing_ = 0;  // the World's MuJoCo warnings when the bus began
  Scenario scenario_;
  std::unique_ptr<sim::World> world_;
  std::unique_ptr<sim::MujocoRobot> plant_;
  hw::UdpImuSender imu_;
  sim::Vec3 ball_start_{};
  std::vector<std::pair<long, std::optional<KeptPositions>>> kept_;
  std::unique_ptr<hw::PtyBusEmulator> bus_;

  void advance(hw::BusEmulator& bus);
  void report_joints(hw::BusEmulator& bus);
  void send_imu();
};

}  // namespace scarab::experiments
