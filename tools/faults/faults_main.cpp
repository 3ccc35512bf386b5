// swarm-faults: runs the fault suite (`ctest -L faults` in the build tree:
// process, network and multi-host faults, bad input, signing) and prints the
// table of what was injected and what the swarm did, from the JSON row every
// fault test writes to $SWARM_FAULT_RESULTS_DIR; writes it as markdown too.
//
//   swarm-faults                    run the suite, print and write the table
//   swarm-faults --no-run           only tabulate the rows of the last run
//   swarm-faults -j 2 --out f.md    ctest parallelism, where the markdown goes
//
// Exit code: ctest's (0 when every fault test passed), 1 when there is no row.
#include <CLI/CLI.hpp>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "child_process.hpp"
#include "fault_table.hpp"
#include "guarded_main.hpp"

namespace fs = std::filesystem;

namespace {

std::string selfBuildDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : exe.parent_path().parent_path().string();  // <build>/bin/swarm-faults
}

int runCtest(const std::vector<std::string>& argv) {
  std::cerr << "swarm-faults:";
  for (const auto& a : argv) std::cerr << " " << a;
  std::cerr << "\n";
  try {
    const swarm::process::Exit e = swarm::process::wait(swarm::process::spawn(argv));
    return e.shellCode();
  } catch (const std::runtime_error& e) {
    std::cerr << "swarm-faults: " << e.what() << "\n";
    return 127;
  }
}

int doMain(int argc, char** argv) {
  std::string build_dir = selfBuildDir(), results, out, filter;
  int jobs = 1;
  bool no_run = false;
  CLI::App app{"swarm-faults: runs the fault suite (ctest -L faults) and prints the faults table."};
  app.add_option("--build-dir", build_dir, "the CMake build tree (default: the one this program was built in)");
  app.add_option("--results", results, "folder of the JSON rows (default <build>/fault-results)");
  app.add_option("--out", out, "markdown file to write (default <results>/faults-table.md)");
  app.add_option("-j,--jobs", jobs, "tests run in parallel (real-time runs share the CPU: 1 is the honest figure)")
      ->check(CLI::Range(1, 64));
  app.add_option("-R,--filter", filter, "only the fault tests matching this regex (ctest -R)");
  app.add_flag("--no-run", no_run, "do not run the suite, tabulate the rows already there");
  CLI11_PARSE(app, argc, argv);
  if (results.empty()) results = build_dir + "/fault-results";
  if (out.empty()) out = results + "/faults-table.md";

  int rc = 0;
  const auto t0 = std::chrono::steady_clock::now();
  if (!no_run) {
    // Rows of an earlier run must not pass for this one's.
    std::error_code ec;
    fs::create_directories(results, ec);
    for (const auto& e : fs::directory_iterator(results, ec))
      if (e.path().extension() == ".json") fs::remove(e.path(), ec);
    setenv("SWARM_FAULT_RESULTS_DIR", fs::absolute(results).c_str(), 1);
    std::vector<std::string> ctest{"ctest", "--test-dir", build_dir, "-L", "faults", "--output-on-failure",
                                   "-j", std::to_string(jobs)};
    if (!filter.empty()) {
      ctest.push_back("-R");
      ctest.push_back(filter);
    }
    rc = runCtest(ctest);
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::vector<nlohmann::json> rows = swarm::faults::readRows(results);
  if (rows.empty()) {
    std::cerr << "swarm-faults: no result rows in " << results << "\n";
    return rc != 0 ? rc : 1;
  }
  int passed = 0;
  for (const auto& r : rows) passed += r.value("passed", false);
  const std::string table = swarm::faults::markdownTable(rows);
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M", std::localtime(&now));
  std::ostringstream md;
  md << "Fault suite: `swarm-faults` (runs `ctest -L faults`), " << date << ", " << rows.size() << " rows, " << passed
     << " passed";
  if (!no_run) md << ", " << static_cast<int>(wall_s) << " s";
  md << ".\n\n" << table;
  std::cout << md.str();
  std::ofstream(out) << md.str();
  std::cerr << "swarm-faults: " << passed << "/" << rows.size() << " passed; table written to " << out << "\n";
  if (rc == 0 && passed != static_cast<int>(rows.size())) rc = 1;
  return rc;
}

}  // namespace

int main(int argc, char** argv) { return swarm::process::guardedMain("swarm-faults", 1, doMain, argc, argv); }
