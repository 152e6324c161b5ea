// Flag validation of SPEC section 7: one line naming the flag and range, exit code 2.
#include <gtest/gtest.h>

#include <vector>

#include "cli.hpp"

using namespace granular;

namespace {
struct Flags {
  double eps = 0.95, eta = 0.012;
  long n = 100;
  std::string walls = "reflective", out = "run.h5";
  std::vector<double> snapshots{0.3, 1.5};
};
void parse(std::vector<std::string> args) {
  Flags f;
  Cli cli("granular-test", "test");
  cli.real("--eps", f.eps, "restitution", restitution())
      .real("--eta", f.eta, "packing", packing())
      .integer("--n", f.n, "disks", positive())
      .word("--walls", f.walls, "walls", {"reflective", "periodic"})
      .reals("--snapshots", f.snapshots, "times", non_negative())
      .output("--out", f.out, "output");
  std::vector<char*> argv{const_cast<char*>("granular-test")};
  for (auto& a : args) argv.push_back(a.data());
  cli.parse(static_cast<int>(argv.size()), argv.data());
}
}  // namespace

TEST(CliDeathTest, RejectsOutOfRange) {
  EXPECT_EXIT(parse({"--eps", "1.5"}), testing::ExitedWithCode(2), "--eps.*0 < eps <= 1");
  // One line: the program, "error:", the message, a single newline.
  EXPECT_EXIT(parse({"--eps", "1.5"}), testing::ExitedWithCode(2), "^granular-test: error: [^\n]*\n$");
  EXPECT_EXIT(parse({"--eps", "0"}), testing::ExitedWithCode(2), "--eps");
  EXPECT_EXIT(parse({"--eta", "0.95"}), testing::ExitedWithCode(2), "--eta.*eta < 0.9069");
  EXPECT_EXIT(parse({"--n", "-3"}), testing::ExitedWithCode(2), "--n.*0 < n");
}

TEST(CliDeathTest, RejectsMalformed) {
  EXPECT_EXIT(parse({"--eps", "abc"}), testing::ExitedWithCode(2), "--eps.*not a number");
  EXPECT_EXIT(parse({"--n", "2.5"}), testing::ExitedWithCode(2), "--n.*not an integer");
  EXPECT_EXIT(parse({"--bogus", "1"}), testing::ExitedWithCode(2), "bogus");
  EXPECT_EXIT(parse({"--walls", "sticky"}), testing::ExitedWithCode(2), "--walls.*reflective, periodic");
  EXPECT_EXIT(parse({"--snapshots", "1,-2"}), testing::ExitedWithCode(2), "--snapshots.*-2");
  EXPECT_EXIT(parse({"--out", "/nonexistent/dir/run.h5"}), testing::ExitedWithCode(2), "--out.*does not exist");
}

TEST(CliDeathTest, RefusesEveryRepeatedFlag) {
  // A list flag as much as a number or a word: a second occurrence neither extends nor replaces.
  EXPECT_EXIT(parse({"--snapshots", "0.3", "--snapshots", "1.5"}), testing::ExitedWithCode(2),
              "^granular-test: error: --snapshots: given more than once\n$");
  EXPECT_EXIT(parse({"--eps", "0.9", "--eps=0.8"}), testing::ExitedWithCode(2), "--eps: given more than once");
  EXPECT_EXIT(parse({"--walls", "periodic", "--n", "5", "--walls", "periodic"}), testing::ExitedWithCode(2),
              "--walls: given more than once");
}

TEST(Cli, OutputPathIsNotAParameter) {
  // Where a file is written is not what it holds: the same run written elsewhere has the same attributes.
  Flags f;
  Cli cli("granular-test", "test");
  cli.real("--eps", f.eps, "restitution", restitution()).output("--out", f.out, "output");
  std::vector<std::string> args{"granular-test", "--eps", "1", "--out", "elsewhere.h5"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  cli.parse(static_cast<int>(argv.size()), argv.data());
  EXPECT_EQ(f.out, "elsewhere.h5");
  const auto params = cli.parameters();
  ASSERT_EQ(params.size(), 1u);
  EXPECT_EQ(params[0].first, "eps");
}

TEST(Cli, AcceptsValidAndRecordsParameters) {
  Flags f;
  Cli cli("granular-test", "test");
  cli.real("--eps", f.eps, "restitution", restitution()).reals("--snapshots", f.snapshots, "times", non_negative());
  std::vector<std::string> args{"granular-test", "--eps", "1", "--snapshots", "0.5,2"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  cli.parse(static_cast<int>(argv.size()), argv.data());
  EXPECT_EQ(f.eps, 1.0);
  ASSERT_EQ(f.snapshots.size(), 2u);
  EXPECT_EQ(f.snapshots[1], 2.0);
  const auto params = cli.parameters();
  ASSERT_EQ(params.size(), 2u);
  EXPECT_EQ(params[0].first, "eps");
  EXPECT_EQ(std::get<double>(params[0].second), 1.0);
}
