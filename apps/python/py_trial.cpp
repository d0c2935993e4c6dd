// Trials from Python: run() (the trial `scarab run` runs, its record and
// time series) and the environment Env (the same trial one control step at
// a time, with an action on top of the controller).
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "apps/python/module.hpp"
#include "hw/realtime_clock.hpp"
#include "trial/record.hpp"
#include "trial/results.hpp"
#include "trial/trial.hpp"

namespace scarab::python {
namespace {

/// A finished trial: its record (result.json's dict) and its time series
/// (timeseries.csv's columns as one samples x columns float64 array).
struct Trial {
  py::dict record;
  std::vector<std::string> columns;
  py::array_t<double> table;
  std::string summary;
  ex::Scenario resolved;
  std::shared_ptr<const ex::TrialOutcome> outcome;  // for save()
  double wall_time_s = 0.0;
};

Trial trial_of(const ex::TrialOutcome& outcome, double wall_time_s) {
  Trial t;
  t.outcome = std::make_shared<const ex::TrialOutcome>(outcome);
  t.wall_time_s = wall_time_s;
  const nlohmann::json record = ex::record_to_json(ex::make_record(outcome, wall_time_s));
  t.record = from_json(record);
  ex::TimeSeriesTable table = ex::timeseries_table(outcome);
  t.columns = table.columns;
  const auto rows = static_cast<py::ssize_t>(outcome.samples.size());
  const auto cols = static_cast<py::ssize_t>(table.columns.size());
  // The table's buffer moves into the array: no copy per sample.
  auto* values = new std::vector<double>(std::move(table.values));
  py::capsule owner(values, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  t.table = py::array_t<double>({rows, cols}, {static_cast<py::ssize_t>(cols * sizeof(double)), static_cast<py::ssize_t>(sizeof(double))},
                                values->data(), owner);
  t.table.attr("setflags")(py::arg("write") = false);  // the record's data: its views must not change it
  t.summary = ex::trial_summary(outcome);
  t.resolved = outcome.resolved;
  return t;
}

Trial run(const ex::Scenario& scenario, py::object seed) {
  ex::Scenario s = scenario;
  if (!seed.is_none()) set_seed(s, seed);
  ex::TrialOutcome outcome;
  double wall_time_s = 0.0;
  {
    py::gil_scoped_release free_python;  // a trial is seconds of C++: other Python threads run meanwhile
    const double start = scarab::hw::RealTimeClock::now_s();  // the record's wall_time_s only
    outcome = ex::run_trial(s);
    wall_time_s = scarab::hw::RealTimeClock::now_s() - start;
  }
  return trial_of(outcome, wall_time_s);
}

/// result.json, config.yaml and timeseries.csv, as `scarab run --out DIR`
/// writes them.
void save(const Trial& t, const std::string& dir) {
  py::gil_scoped_release free_python;
  ex::write_trial_outputs(dir, *t.outcome, t.wall_time_s);
}

py::array series(const Trial& t, const std::string& name) {
  for (std::size_t k = 0; k < t.columns.size(); ++k) {
    if (t.columns[k] == name) {
      // A strided view into the table: no copy.
      py::object column = t.table[py::make_tuple(py::slice(py::none(), py::none(), py::none()), py::int_(k))];
      return column.cast<py::array>();
    }
  }
  throw py::key_error("no time-series column '" + name + "' (Trial.columns lists them)");
}

/// The observation of the world as it is: orientation, joints, contacts,
/// the object and the body (simulation truth, as the record logs them), and
/// the IMU's reading as the controller got it on the last tick.
py::dict observation_of(const scarab::sim::World& w, const scarab::runtime::Tick& tick, std::size_t joint_count) {
  double roll = 0.0, pitch = 0.0;
  w.torso_roll_pitch_deg(roll, pitch);
  py::array_t<double> orientation(3), joints(static_cast<py::ssize_t>(joint_count));
  orientation.mutable_at(0) = roll;
  orientation.mutable_at(1) = pitch;
  orientation.mutable_at(2) = w.torso_yaw_deg();
  for (std::size_t k = 0; k < joint_count; ++k) {
    joints.mutable_at(static_cast<py::ssize_t>(k)) =
        w.joint_angle(k / scarab::kJointsPerLeg, scarab::kAllJoints[k % scarab::kJointsPerLeg]);
  }
  const scarab::sim::FeetReading feet = w.feet();
  py::array_t<int> contacts(static_cast<py::ssize_t>(w.leg_count()));
  for (std::size_t l = 0; l < w.leg_count(); ++l) contacts.mutable_at(static_cast<py::ssize_t>(l)) = static_cast<int>(feet.contact[l]);
  const auto vec = [](const scarab::sim::Vec3& v) {
    py::array_t<double> a(3);
    a.mutable_at(0) = v.x;
    a.mutable_at(1) = v.y;
    a.mutable_at(2) = v.z;
    return a;
  };
  py::array_t<double> imu(2);
  imu.mutable_at(0) = tick.reading.imu.roll_deg;
  imu.mutable_at(1) = tick.reading.imu.pitch_deg;
  py::dict obs;
  obs["orientation_deg"] = orientation;  // roll (right side down > 0), pitch (head up > 0), yaw
  obs["imu_deg"] = imu;                  // roll, pitch as the controller read them (the simulated IMU: noise, filter, axes)
  obs["joint_angles"] = joints;          // rad, leg-major in the robot file's order
  obs["contacts"] = contacts;            // per leg: 0 none, 1 ground, 2 the object, 3 the wall
  if (w.has_ball()) {  // the ball or the cylinder; none in walking
    obs["object_position"] = vec(w.ball_position());                        // m, world frame
    obs["object_velocity"] = vec(w.ball_velocity_mps());                    // m/s, world frame
    obs["object_angular_velocity"] = vec(w.ball_angular_velocity_radps());  // rad/s, world frame
  }
  obs["body_position"] = vec(w.torso_position());  // m, world frame
  return obs;
}

/// The trial stepped one control step at a time, with Gymnasium's
/// conventions: reset(seed) -> (observation, info); step(action) ->
/// (observation, reward, terminated, truncated, info). The action is on top
/// of the paper's controller (ControlStep's GaitAction): "offsets" to its
/// joint targets, "goals" in their place, or "none"; the safety guard
/// (limits, rate) passes every goal. Reward: the task's distance gained
/// this step, m (the ball's rolling, the body's walking).
class Env {
 public:
  Env(const ex::Scenario& scenario, const std::string& action) : scenario_(scenario) {
    if (action == "offsets") kind_ = scarab::ActionKind::TargetOffsets;
    else if (action == "goals") kind_ = scarab::ActionKind::JointGoals;
    else if (action == "none") kind_ = scarab::ActionKind::None;
    else throw py::value_error("action: '" + action + "' (allowed: offsets, goals, none)");
  }

  py::tuple reset(py::object seed) {
    ex::Scenario s = scenario_;
    if (!seed.is_none()) set_seed(s, seed);
    std::unique_ptr<ex::TrialRunner> runner;  // a throw leaves the environment as it was
    {
      py::gil_scoped_release free_python;  // the model's building and the 2.5 s settling
      runner = std::make_unique<ex::TrialRunner>(s);
    }
    scenario_ = std::move(s);
    runner_ = std::move(runner);
    last_distance_m_ = 0.0;
    return py::make_tuple(observation(), info());
  }

  py::tuple step(py::object action) {
    if (!runner_) throw py::value_error("step() before reset()");
    if (runner_->finished()) throw py::value_error("step() after the trial ended: reset() first");
    scarab::GaitAction a;
    a.kind = action.is_none() ? scarab::ActionKind::None : kind_;  // None: the controller alone this step
    if (a.kind != scarab::ActionKind::None) {
      py::array_t<double, py::array::c_style | py::array::forcecast> values;
      try {
        values = action.cast<py::array_t<double, py::array::c_style | py::array::forcecast>>();
      } catch (const py::cast_error&) {
        throw py::type_error("action: one number per joint (" + std::to_string(joint_count()) + "), not " +
                             py::str(action.get_type()).cast<std::string>());
      }
      if (values.ndim() != 1 || static_cast<std::size_t>(values.size()) != joint_count()) {
        throw py::value_error("action: " + std::to_string(values.size()) + " values (allowed: one per joint, " +
                              std::to_string(joint_count()) + ")");
      }
      for (std::size_t k = 0; k < joint_count(); ++k) {
        a.values[k] = values.at(static_cast<py::ssize_t>(k));
        if (!std::isfinite(a.values[k])) throw py::value_error("action: value " + std::to_string(k) + " is not finite");
      }
    }
    runner_->set_action(a);
    runner_->step();
    const double distance = runner_->task_distance_m();
    const double reward = distance - last_distance_m_;
    last_distance_m_ = distance;
    const bool terminated = runner_->ended_by_monitor();
    const bool truncated = !terminated && runner_->finished();
    return py::make_tuple(observation(), reward, terminated, truncated, info());
  }

  Trial outcome() const {
    if (!runner_) throw py::value_error("outcome() before reset()");
    return trial_of(runner_->outcome(), 0.0);
  }
  std::size_t joint_count() const { return scenario_.robot.leg_joint_count(); }

 private:
  py::dict observation() const { return observation_of(runner_->world(), runner_->last_tick(), joint_count()); }
  py::dict info() const {
    py::dict d;
    const auto& samples = runner_->samples();
    d["time_s"] = samples.empty() ? 0.0 : samples.back().time_s;
    d["distance_m"] = runner_->task_distance_m();
    d["ended"] = runner_->finished();  // true already at reset if the settling failed (a MuJoCo warning)
    const scarab::runtime::Tick& tick = runner_->last_tick();
    d["phase"] = std::string(scarab::runtime::name(tick.phase));
    // The action acts only in the gait with a fresh IMU: not in the ramps,
    // nor while a silent IMU holds the posture.
    d["action_applied"] = tick.phase == scarab::runtime::Phase::Gait && tick.imu == scarab::ImuStatus::Fresh;
    if (runner_->finished()) {  // the outcome once, at the end (it copies the samples)
      const ex::TrialOutcome o = runner_->outcome();
      d["success"] = o.result.success;
      d["failure"] = o.result.failure == ex::Failure::None
                         ? std::string()
                         : std::string(ex::kFailureNames[static_cast<std::size_t>(o.result.failure)]);
      d["ended_by"] = std::string(ex::kTrialEndNames[static_cast<std::size_t>(o.result.ended_by)]);
    }
    return d;
  }

  ex::Scenario scenario_;
  scarab::ActionKind kind_ = scarab::ActionKind::None;
  std::unique_ptr<ex::TrialRunner> runner_;
  double last_distance_m_ = 0.0;
};

}  // namespace

void bind_trial(py::module_& m) {
  py::class_<Trial>(m, "Trial", "A finished trial: its record and its time series.")
      .def_readonly("record", &Trial::record, "result.json's content as a dict (from Env.outcome(): wall_time_s 0).")
      .def_readonly("columns", &Trial::columns, "The time series' column names (timeseries.csv's header).")
      .def_readonly("table", &Trial::table, "The time series, samples x columns, float64 (contacts as codes: "
                                            "0 none, 1 ground, 2 ball, 3 wall).")
      .def_readonly("summary", &Trial::summary, "The lines `scarab run` prints.")
      .def_readonly("scenario", &Trial::resolved, "The resolved scenario (config.yaml's).")
      .def_readonly("wall_time_s", &Trial::wall_time_s, "Seconds the trial took (the record's wall_time_s).")
      .def("series", &series, py::arg("name"), "One column of the time series (a view, no copy).")
      .def("save", &save, py::arg("dir"),
           "Writes result.json, config.yaml and timeseries.csv into dir, as `scarab run --out DIR` does.");

  py::class_<Env>(m, "Env",
                  "The trial one control step at a time (Gymnasium's conventions): reset(seed) -> (observation, "
                  "info); step(action) -> (observation, reward, terminated, truncated, info). action='offsets' adds "
                  "its values to the controller's joint targets, 'goals' replaces them, 'none' ignores them; the "
                  "safety guard passes every goal. Reward: the task's distance gained this step, m.")
      .def(py::init<const ex::Scenario&, const std::string&>(), py::arg("scenario"), py::arg("action") = "offsets")
      .def("reset", &Env::reset, py::arg("seed") = py::none())
      .def("step", &Env::step, py::arg("action") = py::none(),
           "One control step with the action (one value per joint, rad; None: the controller alone this step).")
      .def("outcome", &Env::outcome, "The trial so far as run() gives it (record, time series).")
      .def_property_readonly("action_size", &Env::joint_count, "One value per joint (rad), leg-major.");

  m.def("run", &run, py::arg("scenario"), py::arg("seed") = py::none(),
        "Runs one trial of the scenario (at its seed, or this one): the trial `scarab run` runs.");
}

}  // namespace scarab::python
