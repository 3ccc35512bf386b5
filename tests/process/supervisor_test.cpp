// swarm-launch's supervisor against real short-lived processes: a child that
// cannot start is an error naming it, exits are reaped with their codes, a
// stop uses the child's own signal and SIGKILLs what ignores it, and
// stopAll stops the named children last (the recorder after the processes
// whose messages it records).
#include "supervisor.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "temp_files.hpp"

namespace fs = std::filesystem;
using swarm::launch::ChildSpec;
using swarm::launch::ExitInfo;
using swarm::launch::Supervisor;

namespace {

using swarm::process::testing::readFile;

std::string tempDir(const std::string& tag) { return swarm::process::testing::freshTempDir("supervisor-" + tag); }

// Reaps until `name` has exited or timeout_s passes.
std::optional<ExitInfo> reapOne(Supervisor& sup, const std::string& name, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    for (const ExitInfo& e : sup.reap())
      if (e.name == name) return e;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return std::nullopt;
}

}  // namespace

TEST(Supervisor, AChildThatCannotStartIsAnErrorNamingIt) {
  Supervisor sup;
  try {
    sup.start(ChildSpec{"agent-9", {"/nonexistent/swarm-agent", "--id", "9"}});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("agent-9"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("/nonexistent/swarm-agent"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(sup.running("agent-9"));
  EXPECT_THROW(sup.start(ChildSpec{"empty", {}}), std::runtime_error);
}

TEST(Supervisor, ExitsAreReapedWithTheirCodesAndOutputIsAppended) {
  const std::string dir = tempDir("reap");
  Supervisor sup;
  ChildSpec a{"sim", {"sh", "-c", "echo sim says; exit 4"}};
  a.stdout_path = dir + "/sim.log";
  std::ofstream(a.stdout_path) << "before\n";
  const pid_t pid = sup.start(a);
  EXPECT_TRUE(sup.running("sim"));
  EXPECT_EQ(sup.pidOf("sim"), pid);
  const auto e = reapOne(sup, "sim", 10.0);
  ASSERT_TRUE(e);
  EXPECT_FALSE(e->signaled);
  EXPECT_EQ(e->code, 4);
  EXPECT_EQ(e->pid, pid);
  EXPECT_NE(e->describe().find("exited with code 4"), std::string::npos) << e->describe();
  EXPECT_FALSE(sup.running("sim"));
  EXPECT_EQ(readFile(a.stdout_path), "before\nsim says\n");  // appended: a restarted agent keeps its earlier lines
  fs::remove_all(dir);
}

TEST(Supervisor, StopUsesTheChildsSignalAndKillsWhatIgnoresIt) {
  Supervisor sup;
  ChildSpec logger{"logger", {"sleep", "100"}};
  logger.stop_signal = SIGINT;
  sup.start(logger);
  const auto e = sup.stop("logger", 5.0);
  ASSERT_TRUE(e);
  EXPECT_TRUE(e->signaled);
  EXPECT_EQ(e->code, SIGINT);
  EXPECT_FALSE(sup.stop("logger", 1.0)) << "no longer running";

  sup.start(ChildSpec{"stubborn", {"sh", "-c", "trap '' TERM; while :; do sleep 0.05; done"}});
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the trap is set
  const auto k = sup.stop("stubborn", 0.3);
  ASSERT_TRUE(k);
  EXPECT_TRUE(k->signaled);
  EXPECT_EQ(k->code, SIGKILL);
}

TEST(Supervisor, StopAllStopsTheNamedChildrenLast) {
  const std::string dir = tempDir("order");
  const std::string order = dir + "/order.txt";
  Supervisor sup;
  // Each child appends its name when it is asked to stop, then exits.
  for (const std::string name : {"agent-1", "agent-2", "sim", "logger"}) {
    ChildSpec c{name, {"sh", "-c", "trap 'echo " + name + " >> " + order + "; exit 0' TERM; while :; do sleep 0.02; done"}};
    sup.start(c);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // every trap is set
  const std::vector<ExitInfo> exits = sup.stopAll(5.0, {"sim", "logger"});
  ASSERT_EQ(exits.size(), 4u);
  for (const ExitInfo& e : exits) EXPECT_EQ(e.code, 0) << e.describe();
  std::istringstream lines(readFile(order));
  std::vector<std::string> got;
  for (std::string l; std::getline(lines, l);) got.push_back(l);
  ASSERT_EQ(got.size(), 4u);
  EXPECT_EQ(got[2], "sim");
  EXPECT_EQ(got[3], "logger");
  EXPECT_TRUE(sup.names().empty());
  fs::remove_all(dir);
}
