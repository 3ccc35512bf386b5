// The child-process helper against real processes: exit codes and signals,
// output files, environment, working folder, timeouts and stopping, start-up
// failures reported by name, and children that die with their parent.
#include "child_process.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "temp_files.hpp"

namespace fs = std::filesystem;
using namespace swarm::process;

namespace {

using swarm::process::testing::readFile;

std::string tempDir(const std::string& tag) { return swarm::process::testing::freshTempDir("child-process-" + tag); }

bool alive(pid_t pid) { return kill(pid, 0) == 0; }

}  // namespace

TEST(ChildProcess, ExitCodeAndSignalAreReportedAsAShellWould) {
  const auto code = run({"sh", "-c", "exit 3"}, {}, 10.0);
  ASSERT_TRUE(code);
  EXPECT_FALSE(code->signaled);
  EXPECT_EQ(code->shellCode(), 3);
  const auto killed = run({"sh", "-c", "kill -9 $$"}, {}, 10.0);
  ASSERT_TRUE(killed);
  EXPECT_TRUE(killed->signaled);
  EXPECT_EQ(killed->code, SIGKILL);
  EXPECT_EQ(killed->shellCode(), 128 + SIGKILL);
  EXPECT_NE(killed->describe().find("signal 9"), std::string::npos);
}

TEST(ChildProcess, OutputGoesToTheFileTruncatedOrAppended) {
  const std::string dir = tempDir("output");
  SpawnOptions opt;
  opt.output_path = dir + "/out.txt";
  ASSERT_TRUE(run({"sh", "-c", "echo one; echo two >&2"}, opt, 10.0));
  EXPECT_EQ(readFile(opt.output_path), "one\ntwo\n");
  ASSERT_TRUE(run({"sh", "-c", "echo three"}, opt, 10.0));
  EXPECT_EQ(readFile(opt.output_path), "three\n");  // truncated
  opt.append_output = true;
  ASSERT_TRUE(run({"sh", "-c", "echo four"}, opt, 10.0));
  EXPECT_EQ(readFile(opt.output_path), "three\nfour\n");
  opt.append_output = false;
  opt.stderr_path = dir + "/err.txt";
  ASSERT_TRUE(run({"sh", "-c", "echo out; echo err >&2"}, opt, 10.0));
  EXPECT_EQ(readFile(opt.output_path), "out\n");
  EXPECT_EQ(readFile(opt.stderr_path), "err\n");
  fs::remove_all(dir);
}

TEST(ChildProcess, EnvironmentAndWorkingFolderAreTheChildsOnly) {
  const std::string dir = tempDir("env");
  setenv("SWARM_CHILD_PROCESS_TEST_GONE", "parent", 1);
  SpawnOptions opt;
  opt.env = {{"SWARM_CHILD_PROCESS_TEST_SET", "child value"}, {"HOME", "/nowhere"}};
  opt.unset_env = {"SWARM_CHILD_PROCESS_TEST_GONE"};
  opt.working_dir = dir;
  Exit e;
  const std::string out = runCapturing(
      {"sh", "-c", "echo \"$SWARM_CHILD_PROCESS_TEST_SET|${SWARM_CHILD_PROCESS_TEST_GONE-unset}|$HOME|$(pwd)\""}, opt, &e);
  EXPECT_EQ(e.shellCode(), 0);
  EXPECT_EQ(out, "child value|unset|/nowhere|" + fs::canonical(dir).string() + "\n");
  EXPECT_STREQ(std::getenv("SWARM_CHILD_PROCESS_TEST_GONE"), "parent");  // the parent's is untouched
  EXPECT_EQ(std::getenv("SWARM_CHILD_PROCESS_TEST_SET"), nullptr);
  unsetenv("SWARM_CHILD_PROCESS_TEST_GONE");
  fs::remove_all(dir);
}

TEST(ChildProcess, WhatCannotStartIsAnErrorNamingIt) {
  try {
    spawn({"/nonexistent/swarm-no-such-program", "--flag"});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/swarm-no-such-program"), std::string::npos) << e.what();
  }
  SpawnOptions bad_output;
  bad_output.output_path = "/nonexistent-folder/out.txt";
  EXPECT_THROW(spawn({"true"}, bad_output), std::runtime_error);
  SpawnOptions bad_dir;
  bad_dir.working_dir = "/nonexistent-folder";
  EXPECT_THROW(spawn({"true"}, bad_dir), std::runtime_error);
  SpawnOptions bad_ns;
  bad_ns.netns = "swarm-no-such-namespace";
  try {
    spawn({"true"}, bad_ns);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("network namespace swarm-no-such-namespace"), std::string::npos) << e.what();
  }
  EXPECT_THROW(spawn({}), std::runtime_error);
}

TEST(ChildProcess, TimeoutsAndStoppingEndTheChild) {
  const pid_t sleeper = spawn({"sleep", "100"});
  EXPECT_FALSE(waitFor(sleeper, 0.1));
  EXPECT_FALSE(poll(sleeper));
  const Exit stopped = stop(sleeper, SIGTERM, 5.0);
  EXPECT_TRUE(stopped.signaled);
  EXPECT_EQ(stopped.code, SIGTERM);
  // A child that ignores the stop signal is killed after the grace period.
  const pid_t stubborn = spawn({"sh", "-c", "trap '' TERM; while :; do sleep 0.05; done"});
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the trap is set
  const auto t0 = std::chrono::steady_clock::now();
  const Exit killed = stop(stubborn, SIGTERM, 0.3);
  EXPECT_TRUE(killed.signaled);
  EXPECT_EQ(killed.code, SIGKILL);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  // run() kills what overruns its timeout.
  EXPECT_FALSE(run({"sleep", "100"}, {}, 0.2));
}

TEST(ChildProcess, WaitAnyReturnsEachChildOnceThenNothing) {
  const pid_t a = spawn({"sh", "-c", "exit 1"});
  const pid_t b = spawn({"sh", "-c", "exit 2"});
  std::map<pid_t, int> codes;
  for (int i = 0; i < 2; ++i) {
    const auto done = waitAny();
    ASSERT_TRUE(done);
    codes[done->first] = done->second.code;
  }
  EXPECT_EQ(codes[a], 1);
  EXPECT_EQ(codes[b], 2);
  EXPECT_FALSE(waitAny());
}

TEST(ChildProcess, ChildDiesWithItsParent) {
  // An intermediate process starts a long sleep through the helper and dies
  // at once: the sleep must not outlive it.
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const pid_t parent = fork();
  ASSERT_GE(parent, 0);
  if (parent == 0) {
    close(fds[0]);
    pid_t grandchild = -1;
    try {
      grandchild = spawn({"sleep", "100"});
    } catch (...) {
    }
    if (write(fds[1], &grandchild, sizeof grandchild) < 0) {
    }
    _exit(0);
  }
  close(fds[1]);
  pid_t grandchild = -1;
  ASSERT_EQ(read(fds[0], &grandchild, sizeof grandchild), static_cast<ssize_t>(sizeof grandchild));
  close(fds[0]);
  ASSERT_GT(grandchild, 0);
  wait(parent);
  // The orphan is reparented (to init or a subreaper) and killed by the
  // kernel; it may linger as a zombie until reaped, so read its state.
  bool gone = false;
  for (int i = 0; i < 200 && !gone; ++i) {
    std::ifstream stat("/proc/" + std::to_string(grandchild) + "/stat");
    std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    const auto close_paren = text.rfind(')');
    gone = !stat || close_paren == std::string::npos || text.compare(close_paren + 2, 1, "Z") == 0;
    if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(gone) << "sleep " << grandchild << " outlived its parent";
  if (!gone && alive(grandchild)) kill(grandchild, SIGKILL);
}
