// `scarab sweep` and `scarab merge`: threads, MPI ranks and shards give the
// same trials; an interrupted sweep resumes without losing or repeating
// trials; a damaged record is reported.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "analysis/claims.hpp"
#include "support/cli.hpp"

namespace {

using scarab::testing::make_temp_dir;
using scarab::testing::read_file;
using scarab::testing::shell;

const std::string kExperiment = std::string(SCARAB_SOURCE_DIR) + "/tests/data/small_experiment.yaml";
std::string scarab() { return scarab::testing::scarab_path(); }

/// id -> record without wall time; fails the test on a duplicate id.
std::map<std::string, nlohmann::json> records(const std::filesystem::path& dir) {
  std::map<std::string, nlohmann::json> out;
  std::istringstream in(read_file(dir / "trials.jsonl"));
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(line);
    } catch (...) {
      continue;  // damaged lines are checked by the tests that make them
    }
    j.erase("wall_time_s");
    const std::string id = j["id"];
    EXPECT_FALSE(out.count(id)) << "duplicate " << id << " in " << dir;
    out[id] = j;
  }
  return out;
}

int count_lines(const std::filesystem::path& file) {
  std::istringstream in(read_file(file));
  int n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty();
  return n;
}

#if !SCARAB_HAVE_MPI
TEST(SweepCommand, WithoutMpiSeveralLaunchedProcessesAreRefused) {
  const auto dir = make_temp_dir();
  const std::string log = (dir / "log.txt").string();
  EXPECT_EQ(shell("OMPI_COMM_WORLD_SIZE=2 " + scarab() + " sweep " + kExperiment + " --out " + (dir / "a").string() +
                  " >" + log + " 2>&1"),
            2);
  EXPECT_NE(read_file(log).find("built without MPI"), std::string::npos) << read_file(log);
  EXPECT_EQ(shell("OMPI_COMM_WORLD_SIZE=1 " + scarab() + " sweep " + kExperiment + " --out " + (dir / "b").string() +
                  " >/dev/null 2>&1"),
            0);
}
#endif

TEST(SweepCommand, ThreadsRanksAndShardsGiveTheSameTrials) {
  const auto dir = make_temp_dir();
  const auto one = dir / "one", two = dir / "two", mpi = dir / "mpi", s0 = dir / "s0", s1 = dir / "s1",
             merged = dir / "merged";
  const std::string quiet = " >/dev/null 2>&1";
  ASSERT_EQ(shell(scarab() + " sweep " + kExperiment + " --jobs 1 --out " + one.string() + quiet), 0);
  ASSERT_EQ(shell(scarab() + " sweep " + kExperiment + " --jobs 2 --out " + two.string() + quiet), 0);
#if SCARAB_HAVE_MPI
  ASSERT_EQ(shell("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np 2 " +
                  scarab() + " sweep " + kExperiment + " --out " + mpi.string() + quiet),
            0);
#endif
  ASSERT_EQ(shell(scarab() + " sweep " + kExperiment + " --shard 0/2 --out " + s0.string() + quiet), 0);
  ASSERT_EQ(shell(scarab() + " sweep " + kExperiment + " --shard 1/2 --out " + s1.string() + quiet), 0);
  EXPECT_EQ(count_lines(s0 / "trials.jsonl"), 2);
  EXPECT_EQ(count_lines(s1 / "trials.jsonl"), 2);
  ASSERT_EQ(shell(scarab() + " merge --out " + merged.string() + " " + s0.string() + " " + s1.string() + quiet), 0);

  const auto reference = records(one);
  ASSERT_EQ(reference.size(), 4u);
  EXPECT_EQ(records(two), reference);
#if SCARAB_HAVE_MPI
  EXPECT_EQ(records(mpi), reference);
#endif
  EXPECT_EQ(records(merged), reference);
  // The summaries do not depend on how the trials were run.
  const std::string summary = read_file(one / "summary.json");
  EXPECT_EQ(read_file(two / "summary.json"), summary);
#if SCARAB_HAVE_MPI
  EXPECT_EQ(read_file(mpi / "summary.json"), summary);
#endif
  EXPECT_EQ(read_file(merged / "summary.json"), summary);
  const auto s = nlohmann::json::parse(summary);
  EXPECT_EQ(s["trials_done"], 4);
  EXPECT_EQ(s["conditions"].size(), 2u);
  EXPECT_EQ(s["conditions"][0]["name"], "FL/LCPG");
}

TEST(SweepCommand, KilledSweepResumesWithoutLossOrDuplicates) {
  const auto dir = make_temp_dir();
  const auto out = dir / "out";
  const auto log = out / "trials.jsonl";
  // Start a one-thread sweep, kill it hard once the first trial is in.
  const std::string cmd = scarab() + " sweep " + kExperiment + " --jobs 1 --out " + out.string() +
                          " >/dev/null 2>&1 & echo $! > " + (dir / "pid").string();
  ASSERT_EQ(shell(cmd), 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (count_lines(log) < 1 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const int pid = std::stoi(read_file(dir / "pid"));
  ::kill(pid, SIGKILL);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const int before = count_lines(log);
  ASSERT_GE(before, 1);
  ASSERT_EQ(shell(scarab() + " sweep " + kExperiment + " --jobs 2 --out " + out.string() + " >/dev/null 2>&1"), 0);
  EXPECT_EQ(records(out).size(), 4u);
  EXPECT_EQ(count_lines(log), 4);
  // A third run has nothing left to do.
  ASSERT_EQ(shell(scarab() + " sweep " + kExperiment + " --out " + out.string() + " > " +
                  (dir / "third.txt").string() + " 2>&1"),
            0);
  EXPECT_NE(read_file(dir / "third.txt").find("4 already done, 0 run now"), std::string::npos)
      << read_file(dir / "third.txt");
}

TEST(SweepCommand, DamagedRecordIsReportedAndItsTrialRunAgain) {
  const auto dir = make_temp_dir();
  const auto out = dir / "out";
  ASSERT_EQ(shell(scarab() + " sweep " + kExperiment + " --out " + out.string() + " >/dev/null 2>&1"), 0);
  // Cut the last record short, as a crash in the middle of a write would.
  std::string text = read_file(out / "trials.jsonl");
  text.resize(text.size() - 40);
  std::ofstream(out / "trials.jsonl") << text;
  const auto err = dir / "err.txt";
  ASSERT_EQ(shell(scarab() + " sweep " + kExperiment + " --out " + out.string() + " >/dev/null 2>" + err.string()), 0);
  EXPECT_NE(read_file(err).find("trials.jsonl:4: damaged record ignored"), std::string::npos) << read_file(err);
  EXPECT_EQ(records(out).size(), 4u);
  const auto summary = nlohmann::json::parse(read_file(out / "summary.json"));
  EXPECT_EQ(summary["trials_done"], 4);
  EXPECT_EQ(summary["damaged_lines"], nlohmann::json::array({4}));
}

TEST(SweepCommand, BadExperimentsAreRejected) {
  const auto dir = make_temp_dir();
  std::ofstream(dir / "bad.yaml") << "name: x\ntrials: 2\nfactors:\n  a:\n    one: {world.ball: glass}\n";
  std::ofstream(dir / "unknown.yaml") << "name: x\ntrails: 2\nfactors: {a: {one: {}}}\n";
  const auto err = dir / "err.txt";
  EXPECT_EQ(shell(scarab() + " sweep " + (dir / "bad.yaml").string() + " --out " + (dir / "o").string() +
                  " >/dev/null 2>" + err.string()),
            2);
  EXPECT_NE(read_file(err).find("world.ball: unknown value 'glass'"), std::string::npos) << read_file(err);
  EXPECT_EQ(shell(scarab() + " sweep " + (dir / "unknown.yaml").string() + " --out " + (dir / "o").string() +
                  " >/dev/null 2>" + err.string()),
            2);
  EXPECT_NE(read_file(err).find("trails: unknown key"), std::string::npos) << read_file(err);
  EXPECT_EQ(shell(scarab() + " sweep " + kExperiment + " --shard 2/2 --out " + (dir / "o").string() +
                  " >/dev/null 2>" + err.string()),
            2);
}

}  // namespace

namespace {

TEST(ReportCommand, WritesFiguresMarkdownAndASelfContainedPage) {
  const auto dir = scarab::testing::make_temp_dir();
  const auto out = dir / "out";
  ASSERT_EQ(shell(scarab() + " sweep " + kExperiment + " --out " + out.string() + " >/dev/null 2>&1"), 0);
  ASSERT_EQ(shell(scarab() + " report " + out.string() + " --trial 'FL/LCPG+ROC#2' >/dev/null 2>&1"), 0);
  const auto report = out / "report";
  for (const char* fig : {"success", "speed", "cost_of_transport", "support", "activation"}) {
    EXPECT_TRUE(std::filesystem::exists(report / (std::string(fig) + ".png"))) << fig;
    EXPECT_TRUE(std::filesystem::exists(report / (std::string(fig) + ".svg"))) << fig;
  }
  for (const char* fig : {"gait.png", "orientation.png"}) {
    EXPECT_TRUE(std::filesystem::exists(report / "trial" / fig)) << fig;
  }
  const std::string md = read_file(report / "report.md");
  EXPECT_NE(md.find("| FL/LCPG+ROC | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("Is the speed 10-20 cm/s?"), std::string::npos);
  const std::string html = read_file(report / "index.html");
  EXPECT_NE(html.find("<table>"), std::string::npos);
  EXPECT_NE(html.find("data:image/png;base64,"), std::string::npos);
  EXPECT_EQ(html.find("src=\"success.png\""), std::string::npos) << "figures must be inlined";
  EXPECT_EQ(shell(scarab() + " report " + out.string() + " --trial 'nope#1' >/dev/null 2>&1"), 2);
  EXPECT_EQ(shell(scarab() + " report " + (dir / "empty").string() + " >/dev/null 2>&1"), 2);
}

TEST(ReportCommand, ExplainsADisagreementFromTheConditionsOwnRecords) {
  const auto dir = scarab::testing::make_temp_dir();
  const auto out = dir / "out";
  // One condition the paper reports (soft/flat/FL/LCPG+ROC: 100 %), two short trials.
  const auto experiment = dir / "paper_condition.yaml";
  std::ofstream(experiment) << "name: paper_condition\ntrials: 2\nfirst_seed: 1\n"
                               "set: {trial.time_limit_s: 1.5}\nfactors:\n"
                               "  ball: {soft: {world.ball: soft}}\n  terrain: {flat: {world.terrain: flat}}\n"
                               "  setup: {FL/LCPG+ROC: {world.legs: FL, controller.variant: lcpg+roc}}\n";
  ASSERT_EQ(shell(scarab() + " sweep " + experiment.string() + " --out " + out.string() + " >/dev/null 2>&1"), 0);
  ASSERT_EQ(shell(scarab() + " report " + out.string() + " >/dev/null 2>&1"), 0);
  std::vector<double> durations;
  std::istringstream lines(read_file(out / "trials.jsonl"));
  for (std::string line; std::getline(lines, line);) {
    const auto j = nlohmann::json::parse(line);
    if (j["condition_name"] == "soft/flat/FL/LCPG+ROC") durations.push_back(j["duration_s"].get<double>());
  }
  ASSERT_EQ(durations.size(), 2u);
  char median[32];
  std::snprintf(median, sizeof(median), "median %.1f s", 0.5 * (durations[0] + durations[1]));
  const std::string md = read_file(out / "report" / "report.md");
  const auto at = md.find("- **soft/flat/FL/LCPG+ROC**: ours 0 of 2, the paper 5 of 5: 2 of 2 trials");
  ASSERT_NE(at, std::string::npos) << md;
  const std::string sentence = md.substr(at, md.find('\n', at) - at);
  EXPECT_NE(sentence.find(median), std::string::npos) << sentence;
  EXPECT_NE(sentence.find("front feet on the ground"), std::string::npos) << sentence;
  EXPECT_EQ(md.find("seed 1:"), std::string::npos) << "no text written for particular seeds";
}

}  // namespace

namespace {

// `scarab paper` end to end: one trial per condition of both experiments,
// each a second long, then the claims and the report.
TEST(PaperCommand, RunsEveryExperimentJudgesEveryClaimAndReports) {
  const auto dir = scarab::testing::make_temp_dir();
  const auto out = dir / "paper";
  const std::string args = " paper --out " + out.string() + " --trials 1 --first-seed 1001 --set trial.time_limit_s=1";
  ASSERT_EQ(shell(scarab() + args + " >" + (dir / "log.txt").string() + " 2>&1"), 0) << read_file(dir / "log.txt");
  const auto claims = nlohmann::json::parse(read_file(out / "claims.json"));
  EXPECT_EQ(claims["schema"], scarab::experiments::kClaimsSchema);
  EXPECT_TRUE(std::filesystem::exists(out / "claims.yaml"));
  EXPECT_EQ(claims["claims"].size(), 11u);
  for (const auto& sub : {"figure2", "wall"}) {
    EXPECT_TRUE(std::filesystem::exists(out / sub / "trials.jsonl")) << sub;
    EXPECT_TRUE(std::filesystem::exists(out / sub / "summary.json")) << sub;
  }
  EXPECT_EQ(scarab::testing::count_lines(read_file(out / "figure2" / "trials.jsonl")), 20);
  EXPECT_EQ(scarab::testing::count_lines(read_file(out / "wall" / "trials.jsonl")), 2);
  for (const char* fig : {"success", "loads", "slip", "orientation_histograms", "wall_activity"}) {
    EXPECT_TRUE(std::filesystem::exists(out / "report" / (std::string(fig) + ".png"))) << fig;
  }
  EXPECT_TRUE(std::filesystem::exists(out / "report" / "trial" / "neural.png"));
  const std::string md = read_file(out / "report" / "report.md");
  // The replayed trial's figures, drawn beside the report's, are in it.
  for (const char* fig : {"trial/gait.png", "trial/orientation.png", "trial/neural.png"}) {
    EXPECT_NE(md.find(fig), std::string::npos) << fig;
  }
  EXPECT_NE(md.find("## The paper's claims, judged"), std::string::npos);
  EXPECT_NE(md.find("Seeds 1001-1001"), std::string::npos);
  for (const auto& c : claims["claims"]) {
    EXPECT_NE(md.find("| " + std::to_string(c["number"].get<int>()) + " | " + c["statement"].get<std::string>()),
              std::string::npos)
        << c["id"];
  }
  // Run again: every trial is there, so it only judges and reports, with
  // the same claims.
  const std::string log = (dir / "again.txt").string();
  ASSERT_EQ(shell(scarab() + args + " >" + log + " 2>&1"), 0);
  EXPECT_NE(read_file(log).find("figure2: 20 of 20 trials (0 run now"), std::string::npos) << read_file(log);
  EXPECT_EQ(nlohmann::json::parse(read_file(out / "claims.json")), claims);
  // A bad --set is refused before anything runs.
  EXPECT_EQ(shell(scarab() + " paper --out " + (dir / "bad").string() + " --set trial.nope=1 >/dev/null 2>&1"), 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad" / "figure2" / "trials.jsonl"));
}

}  // namespace

namespace {

// --robustness: the faults and the sensitivity (tiny files: two faults, one
// parameter at two factors) beside the paper's experiments.
TEST(PaperCommand, RobustnessAddsFaultsAndSensitivity) {
  const auto dir = scarab::testing::make_temp_dir();
  const auto out = dir / "paper";
  const std::string data = std::string(SCARAB_SOURCE_DIR) + "/tests/data/";
  const std::string args = " paper --out " + out.string() +
                           " --trials 1 --set trial.time_limit_s=0.5 --robustness --robustness-trials 1 --faults " +
                           data + "tiny_faults.yaml --sensitivity " + data + "tiny_sensitivity.yaml";
  ASSERT_EQ(shell(scarab() + args + " >" + (dir / "log.txt").string() + " 2>&1"), 0) << read_file(dir / "log.txt");
  EXPECT_EQ(scarab::testing::count_lines(read_file(out / "faults" / "trials.jsonl")), 2);
  EXPECT_EQ(scarab::testing::count_lines(read_file(out / "sensitivity" / "trials.jsonl")), 2 * 22);
  const auto sens = nlohmann::json::parse(read_file(out / "sensitivity.json"));
  EXPECT_EQ(sens["variations"], 2);
  ASSERT_EQ(sens["claims"].size(), 11u);
  for (const auto& c : sens["claims"]) {
    EXPECT_EQ(c["variations"].size(), 2u);
    EXPECT_TRUE(c["verdict_survives_every_variation"].is_boolean());
  }
  for (const char* fig : {"faults.png", "sensitivity.png"}) EXPECT_TRUE(std::filesystem::exists(out / "report" / fig)) << fig;
  EXPECT_NE(read_file(out / "report" / "report.md").find("## How robust the verdicts are"), std::string::npos);
  // More robustness trials than paper trials cannot be compared seed for seed.
  EXPECT_EQ(shell(scarab() + " paper --out " + (dir / "more").string() +
                  " --trials 1 --robustness --robustness-trials 2 >/dev/null 2>&1"),
            2);
}

}  // namespace
