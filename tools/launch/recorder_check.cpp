#include "recorder_check.hpp"

#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "child_process.hpp"

namespace fs = std::filesystem;

namespace swarm::launch {
namespace {

std::string realPath(const std::string& p) {
  std::error_code ec;
  const fs::path r = fs::canonical(p, ec);
  return ec ? std::string() : r.string();
}

// Output of the dynamic linker's trace of `exe` ("" when it cannot run).
std::string traceLoadedObjects(const std::string& exe) {
  process::SpawnOptions opt;
  opt.env = {{"LD_TRACE_LOADED_OBJECTS", "1"}};
  opt.unset_env = {"LD_PRELOAD"};
  try {
    return process::runCapturing({exe}, opt);
  } catch (const std::runtime_error&) {
    return "";
  }
}

// The liblcm the dynamic linker resolves for `exe` (real path, "" if none).
std::string loadedLiblcm(const std::string& exe) {
  std::istringstream lines(traceLoadedObjects(exe));
  for (std::string line; std::getline(lines, line);) {
    // "\tliblcm.so.1 => /lib/x86_64-linux-gnu/liblcm.so.1 (0x...)"
    const auto name = line.find("liblcm.so");
    const auto arrow = line.find("=> ");
    if (name == std::string::npos || arrow == std::string::npos || name > arrow) continue;
    const auto end = line.find(" (", arrow);
    return realPath(line.substr(arrow + 3, end == std::string::npos ? std::string::npos : end - arrow - 3));
  }
  return "";
}

// "" when `exe` is an absolute path to an executable, else why not.
std::string notExecutable(const std::string& exe, const std::string& how_to_fix) {
  if (exe.empty() || exe[0] != '/')
    return "recorder '" + exe + "' is not an absolute path (LCM's tools are never taken from PATH)";
  if (access(exe.c_str(), X_OK) != 0) return "recorder " + exe + " is missing or not executable (" + how_to_fix + ")";
  return "";
}

}  // namespace

RecorderCheck checkRecorder(const std::string& recorder, const std::string& liblcm, const std::string& shim) {
  RecorderCheck c;
  c.problem = notExecutable(recorder, "install liblcm-bin, or reconfigure the build");
  if (!c.problem.empty()) return c;
  if (!fs::exists(shim)) {
    c.problem = "queue shim " + shim + " is missing (build the target swarm_lcm_queue_shim): without it the recorder "
                "keeps LCM's 30-message queues and drops bursts";
    return c;
  }
  const std::string want = realPath(liblcm);
  c.liblcm_loaded = loadedLiblcm(recorder);
  if (c.liblcm_loaded.empty())
    c.problem = "recorder " + recorder + " does not load " + liblcm +
                " through the dynamic linker (a script, a static build or another LCM): the queue shim cannot "
                "reach it and it would drop bursts from the log";
  else if (c.liblcm_loaded != want)
    c.problem = "recorder " + recorder + " loads " + c.liblcm_loaded + ", not " + want +
                " (the liblcm the project and the queue shim link): the shim cannot reach it";
  return c;
}

RecorderCheck checkProjectRecorder(const std::string& recorder, const std::string& liblcm) {
  RecorderCheck c;
  c.problem = notExecutable(recorder, "build the target swarm-record");
  if (!c.problem.empty()) return c;
  c.liblcm_loaded = loadedLiblcm(recorder);
  if (c.liblcm_loaded != realPath(liblcm))
    c.problem = "recorder " + recorder + " loads '" + c.liblcm_loaded + "', not " + realPath(liblcm) +
                " (the liblcm the project links): rebuild it";
  return c;
}

}  // namespace swarm::launch
