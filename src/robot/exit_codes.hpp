#pragma once
// The exit codes of `scarab robot` and of the sessions behind it.
namespace scarab::experiments {

inline constexpr int kExitOk = 0;
/// Bad configuration or options, or a device that does not answer at the
/// start (a servo the robot file names, an IMU, a bus with no servo); nothing
/// moved. Also a gait refused in the posture (a tilted robot or IMU mount).
inline constexpr int kExitBadInput = 2;
/// A hardware fault (a servo that stops answering or reports an error, the
/// IMU lost, a joint far outside its limits at start): the robot left safe.
inline constexpr int kExitHardwareFault = 3;

}  // namespace scarab::experiments
