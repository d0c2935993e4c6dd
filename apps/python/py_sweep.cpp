// Sweeps and the report from Python: an experiment (a file, or a list of
// scenarios) run by the sweep `scarab sweep` runs, over threads, resumable,
// its records back as dicts and as numpy columns; `scarab report`.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "apps/commands.hpp"
#include "apps/python/module.hpp"
#include "apps/report_replay.hpp"
#include "batch/sweep.hpp"
#include "config/yaml_io.hpp"
#include "trial/record.hpp"

namespace scarab::python {
namespace {

using Json = nlohmann::json;

/// One column of the records' table: its cells (null where a record lacks
/// the key) and the one JSON type they share (discarded: mixed).
struct Column {
  Json::value_t type = Json::value_t::null;
  std::vector<const Json*> cells;
};

struct Columns {
  std::vector<std::string> keys;  // first-seen order
  std::map<std::string, Column> by_key;
};

/// Every scalar of a record under its dotted key; lists are left out.
void collect(const Json& node, const std::string& key, std::size_t row, std::size_t rows, Columns& out) {
  if (node.is_object()) {
    for (const auto& [name, child] : node.items()) collect(child, key.empty() ? name : key + "." + name, row, rows, out);
    return;
  }
  if (node.is_array()) return;
  auto [it, added] = out.by_key.try_emplace(key);
  if (added) out.keys.push_back(key);
  Column& c = it->second;
  c.cells.resize(rows, nullptr);
  c.cells[row] = &node;
  const Json::value_t type = node.is_number() ? Json::value_t::number_float : node.type();
  if (type == Json::value_t::null) return;
  if (c.type == Json::value_t::null) c.type = type;
  else if (c.type != type) c.type = Json::value_t::discarded;
}

/// A column as a numpy array: float64 (null: NaN), bool where every record
/// has the flag, str, or Python objects where the types are mixed.
py::object column_array(const Column& c) {
  py::object array = py::module_::import("numpy").attr("array");
  const bool everywhere = std::all_of(c.cells.begin(), c.cells.end(), [](const Json* j) { return j && !j->is_null(); });
  py::list values;
  if (c.type == Json::value_t::boolean && everywhere) {
    for (const Json* j : c.cells) values.append(py::bool_(j->get<bool>()));
    return array(values, py::arg("dtype") = "bool");
  }
  if (c.type == Json::value_t::number_float || c.type == Json::value_t::null || c.type == Json::value_t::boolean) {
    for (const Json* j : c.cells) {
      const bool absent = !j || j->is_null();
      values.append(absent ? std::nan("") : j->is_boolean() ? (j->get<bool>() ? 1.0 : 0.0) : j->get<double>());
    }
    return array(values, py::arg("dtype") = "float64");
  }
  if (c.type == Json::value_t::string) {
    for (const Json* j : c.cells) values.append(j && j->is_string() ? j->get<std::string>() : std::string());
    return array(values, py::arg("dtype") = "str");
  }
  for (const Json* j : c.cells) values.append(j ? from_json(*j) : py::none());
  return array(values, py::arg("dtype") = "object");
}

/// Records as columns by dotted key ("condition.ball", "duty_factor.L1").
py::dict records_table(const std::vector<Json>& records) {
  Columns columns;
  for (std::size_t row = 0; row < records.size(); ++row) collect(records[row], "", row, records.size(), columns);
  py::dict table;
  for (const std::string& key : columns.keys) {
    Column& c = columns.by_key[key];
    c.cells.resize(records.size(), nullptr);
    table[py::str(key)] = column_array(c);
  }
  return table;
}

py::dict records_table_of_dicts(const py::list& records) {
  std::vector<Json> parsed;
  for (std::size_t k = 0; k < records.size(); ++k) {
    if (!py::isinstance<py::dict>(records[k])) throw py::type_error("records_table: a list of records (dicts)");
    parsed.push_back(to_json(records[k], "records[" + std::to_string(k) + "]"));
  }
  return records_table(parsed);
}

/// A sweep's directory as it stands: its records (trials.jsonl, file
/// order), the same as columns, its per-condition summary.
struct Sweep {
  std::string out;
  py::list records;
  py::dict table;
  py::dict summary;
  int planned = 0, skipped = 0, ran = 0;
  std::vector<int> damaged_lines;
};

/// The sweep's planned records, each once (as the summary counts them), its
/// summary and the damaged lines of its log.
Sweep sweep_of(const std::string& out, const std::vector<ex::TrialRecord>& planned,
               const ex::TrialLog::Contents& contents, const Json& summary) {
  Sweep s;
  s.out = out;
  std::vector<Json> records;
  for (const ex::TrialRecord& r : planned) {
    records.push_back(ex::record_to_json(r));
    s.records.append(from_json(records.back()));
  }
  s.table = records_table(records);
  s.summary = from_json(summary);
  s.damaged_lines = contents.damaged_lines;
  return s;
}

constexpr auto kSignalPollPeriod = std::chrono::milliseconds(100);

/// run_sweep on a worker thread while this one, holding the GIL only to
/// look, polls Python's signals: Ctrl-C stops the sweep (the trials under
/// way finish and are kept, so it resumes) and raises KeyboardInterrupt
/// once they have. Only the main thread sees Ctrl-C (Python's rule).
ex::SweepReport interruptible_sweep(const ex::Experiment& e, const std::string& out, ex::SweepOptions options) {
  std::atomic<bool> stop{false}, done{false};
  options.stop = &stop;
  ex::SweepReport report;
  std::exception_ptr error;
  std::thread worker;
  {
    py::gil_scoped_release free_python;
    worker = std::thread([&] {
      try {
        report = ex::run_sweep(e, out, options);
      } catch (...) {
        error = std::current_exception();
      }
      done = true;
    });
  }
  std::unique_ptr<py::error_already_set> interrupt;  // KeyboardInterrupt, taken off Python's indicator
  while (!done) {
    {
      py::gil_scoped_release free_python;
      std::this_thread::sleep_for(kSignalPollPeriod);
    }
    if (!interrupt && !done && PyErr_CheckSignals() != 0) {
      interrupt = std::make_unique<py::error_already_set>();
      stop = true;
      py::print("scarab.sweep: stopping once the trials under way are done (they are kept; it resumes)",
                py::arg("file") = py::module_::import("sys").attr("stderr"));
    }
  }
  {
    py::gil_scoped_release free_python;
    worker.join();
    if (!error) ex::write_summary(e, out);  // also after a stop: summary.json is the directory's as it stands
  }
  if (error) std::rethrow_exception(error);  // the sweep's own error says more than the interrupt
  if (interrupt) throw *interrupt;
  return report;
}

/// `scarab sweep`: this process's unfinished trials of the experiment into
/// out (trials.jsonl, experiment.yaml, summary.json) on `jobs` threads (0:
/// every core); what is already there is kept and not run again.
Sweep run_sweep(const ex::Experiment& e, const std::string& out, const py::handle& jobs_argument, bool progress) {
  // 0: every core.
  const auto jobs = static_cast<int>(int_argument(jobs_argument, "jobs", 0, ex::kMaxSweepJobs));
  ex::SweepOptions options;
  options.jobs = jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  options.progress = progress;
  const ex::Experiment fixed = e;  // the caller's object may change in another thread meanwhile
  const ex::SweepReport report = interruptible_sweep(fixed, out, options);
  ex::TrialLog::Contents contents;
  Json summary;
  std::vector<ex::TrialRecord> planned;
  {
    py::gil_scoped_release free_python;
    contents = ex::TrialLog(out + "/trials.jsonl").read();
    summary = ex::summarize(fixed, contents.records);
    planned = ex::planned_records(fixed, contents.records);
  }
  Sweep s = sweep_of(out, planned, contents, summary);
  s.planned = report.planned;
  s.skipped = report.skipped;
  s.ran = report.ran;
  return s;
}

/// A sweep's directory read back (nothing runs, nothing is written).
Sweep load_sweep(const std::string& out) {
  const std::string path = out + "/experiment.yaml";
  const ex::Experiment e = ex::experiment_from_yaml(scarab::config::read_text_file(path, "a sweep's experiment.yaml"), path);
  ex::TrialLog::Contents contents;
  Json summary;
  std::vector<ex::TrialRecord> planned;
  {
    py::gil_scoped_release free_python;  // a long log takes a while to read
    contents = ex::TrialLog(out + "/trials.jsonl").read();
    summary = ex::summarize(e, contents.records);
    planned = ex::planned_records(e, contents.records);
  }
  return sweep_of(out, planned, contents, summary);
}

ex::Scenario condition_scenario(const ex::Experiment& e, const std::string& condition, const py::handle& seed) {
  const long checked = static_cast<long>(int_argument(seed, "seed", 0, ex::kMaxSeed));
  for (std::size_t c = 0; c < e.conditions.size(); ++c) {
    if (e.conditions[c].name == condition) return ex::scenario_for(e, {c, checked});
  }
  throw py::key_error("no condition '" + condition + "' (Experiment.conditions lists them)");
}

ex::Experiment experiment_of(const std::vector<ex::Scenario>& scenarios, const std::vector<std::string>& names,
                             const py::handle& trials, const py::handle& first_seed, const std::string& name) {
  return ex::experiment_of_scenarios(scenarios, names,
                                     static_cast<int>(int_argument(trials, "trials", 1, ex::kMaxTrialsPerCondition)),
                                     static_cast<long>(int_argument(first_seed, "first_seed", 0, ex::kMaxSeed)), name);
}

std::vector<std::string> condition_names(const ex::Experiment& e) {
  std::vector<std::string> names;
  for (const auto& c : e.conditions) names.push_back(c.name);
  return names;
}

void bind_experiment(py::module_& m) {
  py::class_<ex::Experiment>(m, "Experiment",
                             "A matrix of conditions x seeds, as `scarab sweep` runs it: from an experiment file "
                             "(configs/experiments/*.yaml) or from scenarios (Experiment.of).")
      .def(py::init(&ex::load_experiment), py::arg("file"),
           "Reads an experiment file; every condition is resolved at once (ConfigError naming the file and key).")
      .def_static("of", &experiment_of, py::arg("scenarios"), py::arg("names") = std::vector<std::string>{},
                  py::arg("trials") = 1, py::arg("first_seed") = 1, py::arg("name") = "python",
                  "One condition per scenario (named by names, default scenario-1, ...), each run at seeds "
                  "first_seed .. first_seed + trials - 1 (the scenarios' own seeds are not used).")
      .def_readonly("name", &ex::Experiment::name)
      .def_property(
          "trials", [](const ex::Experiment& e) { return e.trials; },
          [](ex::Experiment& e, const py::handle& value) {
            const auto trials = static_cast<int>(int_argument(value, "trials", 1, ex::kMaxTrialsPerCondition));
            ex::check_trial_seeds(trials, e.first_seed, "experiment " + e.name);
            e.trials = trials;
          },
          "Trials per condition (seeds first_seed ...); more may be added to a sweep that ran.")
      .def_readonly("first_seed", &ex::Experiment::first_seed)
      .def_property_readonly("conditions", &condition_names, "The conditions' names, in the experiment's order.")
      .def("scenario", &condition_scenario, py::arg("condition"), py::arg("seed"),
           "The scenario of one trial of the experiment.")
      .def("to_yaml", &ex::experiment_to_yaml, "The resolved experiment (the sweep's experiment.yaml).");
}

}  // namespace

void bind_sweep(py::module_& m) {
  bind_experiment(m);
  py::class_<Sweep>(m, "Sweep", "A sweep's directory: its records, their columns and its summary.")
      .def_readonly("out", &Sweep::out, "The directory (trials.jsonl, experiment.yaml, summary.json).")
      .def_readonly("records", &Sweep::records, "Every finished trial's record (trials.jsonl's dicts, file order).")
      .def_readonly("table", &Sweep::table,
                    "The records as numpy columns by dotted key ('id', 'condition.ball', 'success', "
                    "'duty_factor.L1'): numbers float64 (NaN where absent), flags bool, names str.")
      .def_readonly("summary", &Sweep::summary, "summary.json: per condition, successes and their interval, speeds.")
      .def_readonly("planned", &Sweep::planned, "Trials of this run's share (0 when read back).")
      .def_readonly("skipped", &Sweep::skipped, "Trials already in the directory, not run again.")
      .def_readonly("ran", &Sweep::ran, "Trials this call ran.")
      .def_readonly("damaged_lines", &Sweep::damaged_lines, "trials.jsonl's lines that were not whole records.");
  m.def("sweep", &run_sweep, py::arg("experiment"), py::arg("out"), py::arg("jobs") = py::int_(0),
        py::arg("progress") = false,
        "Runs the experiment's unfinished trials into out on jobs threads (0: every core), as `scarab sweep "
        "FILE --out DIR --jobs N` does: an interrupted sweep resumes (Ctrl-C lets the trials under way finish and "
        "raises KeyboardInterrupt), a directory of another experiment is refused (ConfigError).");
  m.def("load_sweep", &load_sweep, py::arg("out"), "A sweep's directory read back: nothing runs, nothing is written.");
  m.def("records_table", &records_table_of_dicts, py::arg("records"),
        "Records (dicts as Sweep.records or Trial.record) as numpy columns by dotted key.");
  m.def(
      "report",
      [](const std::string& dir, const std::string& trial) {
        py::gil_scoped_release free_python;
        return scarab::app::write_report(dir, trial);
      },
      py::arg("dir"), py::arg("trial") = "",
      "`scarab report DIR [--trial ID]`: dir/report/ (index.html, report.md, figures) beside the paper's numbers; "
      "returns the replayed trial's id.");
}

}  // namespace scarab::python
