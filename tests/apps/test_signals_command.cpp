// End-to-end checks of `scarab signals` through the built program.
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli.hpp"

namespace {

using scarab::testing::make_temp_dir;
using scarab::testing::run_scarab;
using scarab::testing::read_file;
using scarab::testing::write_file;
using scarab::testing::count_lines;
using scarab::testing::CommandResult;



std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
  return cells;
}

TEST(SignalsCommand, WritesOneRowPerStepWithNamedColumns) {
  const auto dir = make_temp_dir();
  const auto csv = (dir / "s.csv").string();
  const CommandResult r = run_scarab("signals --steps 120 --roll -15 --pitch 3 --out " + csv, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::stringstream in(read_file(csv));
  std::string header;
  std::getline(in, header);
  const auto cols = split(header);
  ASSERT_GE(cols.size(), 1u + 18u + 12u);
  EXPECT_EQ(cols[0], "step");
  for (const char* c : {"L1.BC", "L1.CF", "R3.FT", "L1.cpg0", "R3.cpg1", "L2.P12", "m_L", "m_R",
                        "sf_F", "sf_B", "roll_inhibition"}) {
    EXPECT_NE(std::find(cols.begin(), cols.end(), c), cols.end()) << c;
  }
  int rows = 0;
  std::size_t m_l = std::find(cols.begin(), cols.end(), "m_L") - cols.begin();
  std::string last;
  for (std::string line; std::getline(in, line); ++rows) {
    EXPECT_EQ(split(line).size(), cols.size());
    last = line;
  }
  EXPECT_EQ(rows, 120);
  // Constant -15 degrees roll (left side low): the filtered error settles at
  // 15, m_L = 5 (Eq. 3).
  EXPECT_NEAR(std::stod(split(last)[m_l]), 5.0, 1e-6);
}

TEST(SignalsCommand, SineProfileAndConfigFileAreAccepted) {
  const auto dir = make_temp_dir();
  write_file(dir / "c.yaml", "controller:\n  variant: lcpg\n");
  const CommandResult r = run_scarab("signals --steps 30 --roll 20 --profile sine --profile-period-s 0.5 --controller-config " +
                                  (dir / "c.yaml").string() + " --out " + (dir / "s.csv").string(),
                              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The roll follows 20 sin(2 pi t / 0.5 s) over one whole period (as
  // written: 9 significant digits), and the
  // file's LCPG has no ROC: m_L and m_R stay 0 (the default LCPG+ROC
  // drives m_R to 2.8 on this profile).
  std::stringstream in(read_file((dir / "s.csv").string()));
  std::string header;
  std::getline(in, header);
  const auto cols = split(header);
  const auto column = [&](const char* name) {
    return static_cast<std::size_t>(std::find(cols.begin(), cols.end(), name) - cols.begin());
  };
  const std::size_t step = column("step"), roll = column("roll_deg"), m_l = column("m_L"), m_r = column("m_R");
  ASSERT_LT(std::max({step, roll, m_l, m_r}), cols.size());  // every column there
  double lowest = 0.0, highest = 0.0;
  int rows = 0;
  for (std::string line; std::getline(in, line); ++rows) {
    const auto cells = split(line);
    const double t = std::stod(cells[step]) / 60.0, phi = std::stod(cells[roll]);  // the 60 Hz control step
    EXPECT_NEAR(phi, 20.0 * std::sin(2.0 * std::acos(-1.0) * t / 0.5), 1e-6) << t;  // within the digits written
    lowest = std::min(lowest, phi);
    highest = std::max(highest, phi);
    EXPECT_EQ(std::stod(cells[m_l]), 0.0) << t;
    EXPECT_EQ(std::stod(cells[m_r]), 0.0) << t;
  }
  EXPECT_EQ(rows, 30);
  EXPECT_GT(highest, 19.0);
  EXPECT_LT(lowest, -19.0);
}

TEST(SignalsCommand, BadInputGivesOneLineAndExitCodeTwo) {
  const auto dir = make_temp_dir();
  const std::string out = " --out " + (dir / "s.csv").string();
  write_file(dir / "bad.yaml", "controller:\n  roc:\n    pitch_alpha: 2\n");
  const struct {
    std::string args;
    std::string expected;
  } cases[] = {
      {"signals --steps 10 --bogus" + out, "--bogus"},
      {"signals --steps ten" + out, "--steps"},
      {"signals --steps 10 --profile zigzag" + out, "--profile"},
      {"signals --steps 10 --controller-config " + (dir / "none.yaml").string() + out, "none.yaml"},
      {"signals --steps 10 --controller-config " + (dir / "bad.yaml").string() + out,
       "controller.roc.pitch_alpha: value 2 is out of range (allowed: [0.0001, 1])"},
      {"signals --steps 10 --out /nonexistent/dir/s.csv", "/nonexistent/dir/s.csv"},
      {"launch", "launch"},
  };
  for (const auto& c : cases) {
    const CommandResult r = run_scarab(c.args, dir);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.args << "\n" << r.err;
  }
}

}  // namespace
