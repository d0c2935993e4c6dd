#!/usr/bin/python3
"""The hardware path in dry-run mode, without a robot: the bus emulator
(`scarab robot emulate`) serves the robot file's servos on a
pseudo-terminal, a thread plays the IMU (UDP, "ROLL_DEG PITCH_DEG" lines at
100 Hz), and scarab.robot_run does what `scarab robot run --dry-run` does
on a real ALPHA: it checks and reads every servo, computes every goal of
the posture ramp, the pitch reference and the 60 Hz gait, and suppresses
every write to the servos. On the robot: port="/dev/ttyUSB0", your IMU.

    PYTHONPATH=build/python /usr/bin/python3 examples/robot_dry_run.py [--seconds 2] [--log dry_run]
"""
import argparse
import socket
import threading
import time

import scarab

IMU_PERIOD_S = 0.01  # 100 Hz, faster than the 60 Hz loop
# A pseudo-terminal answers later than a U2D2 on a real bus: the robot
# file's reply timeout is for the wire.
EMULATOR_REPLY_TIMEOUT_MS = 50


def free_udp_port():
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def play_imu(port, stop, roll_deg, pitch_deg):
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as out:
        while not stop.is_set():
            out.sendto(f"{roll_deg} {pitch_deg}\n".encode(), ("127.0.0.1", port))
            time.sleep(IMU_PERIOD_S)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=2.0, help="seconds of gait")
    parser.add_argument("--log", default="dry_run", help="directory for result.json, config.yaml, timeseries.csv")
    parser.add_argument("--robot", default="", help="robot file (default: ALPHA's)")
    args = parser.parse_args()
    s = scarab.Scenario(robot=args.robot)
    s.robot.reply_timeout_ms = EMULATOR_REPLY_TIMEOUT_MS
    port = free_udp_port()
    stop = threading.Event()
    imu = threading.Thread(target=play_imu, args=(port, stop, 0.0, 0.0), daemon=True)
    imu.start()
    try:
        with scarab.BusEmulator(s) as bus:
            report = scarab.robot_run(s, port=bus.device, imu=f"udp:{port}", duration_s=args.seconds,
                                      log_dir=args.log, dry_run=True)
    finally:
        stop.set()
        imu.join()
    print("phases: " + " -> ".join(report["phases"]))
    print(report["summary"], end="")
    print(f"dry run: {report['gait_steps']} gait steps, {report['writes_suppressed']} writes to the servos suppressed, "
          f"exit code {report['exit_code']}")
    print(f"log: {args.log}/result.json (task {report['record']['task']}, robot {report['record']['robot']})")
    return report["exit_code"]


if __name__ == "__main__":
    raise SystemExit(main())
