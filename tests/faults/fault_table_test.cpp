// swarm-faults' table (tools/faults/fault_table.hpp): rows read from a folder
// in test order, unreadable rows shown as failures, cells escaped for markdown.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "fault_table.hpp"

namespace fs = std::filesystem;
using swarm::faults::cell;
using swarm::faults::markdownTable;
using swarm::faults::readRows;
using swarm::faults::resultCell;

namespace {

std::string tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("swarm_fault_table_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

TEST(FaultTable, RowsInTestOrderWithBrokenFilesShownAsFailures) {
  const std::string dir = tempDir("order");
  std::ofstream(dir + "/b.json") << R"({"test": "Z.Last", "fault": "late", "passed": true})";
  std::ofstream(dir + "/a.json") << R"({"test": "A.First", "fault": "early", "collisions": 0, "passed": true})";
  std::ofstream(dir + "/M.broken.json") << "{ not json";  // ordered by its file name: between A and Z
  std::ofstream(dir + "/notes.txt") << "ignored";
  const auto rows = readRows(dir);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0]["fault"], "early");
  EXPECT_EQ(rows[2]["fault"], "late");
  EXPECT_FALSE(rows[1]["passed"].get<bool>());
  EXPECT_NE(rows[1]["fault"].get<std::string>().find("broken.json"), std::string::npos);
  fs::remove_all(dir);
}

TEST(FaultTable, CellsAreEscapedAndMissingValuesDashed) {
  const nlohmann::json r = {{"fault", "a|b\nc"}, {"x", nullptr}, {"e", 0.123456}, {"n", 7}, {"ok", true}};
  EXPECT_EQ(cell(r, "fault"), "a\\|b c");
  EXPECT_EQ(cell(r, "x"), "-");
  EXPECT_EQ(cell(r, "missing"), "-");
  EXPECT_EQ(cell(r, "e", 3), "0.123");
  EXPECT_EQ(cell(r, "n", 3), "7");
  EXPECT_EQ(cell(r, "ok"), "yes");
}

TEST(FaultTable, MarkdownHasTheColumnsAndOneLinePerRow) {
  const std::vector<nlohmann::json> rows = {
      {{"fault", "loss"}, {"injected", "5%"}, {"behaviour", "converged"}, {"collisions", 0}, {"messages_rejected", 12},
       {"passed", true}},
      {{"fault", "kill"}, {"passed", false}}};
  const std::string md = markdownTable(rows);
  EXPECT_NE(md.find("| fault | injected | what the swarm did | collisions | messages rejected |"), std::string::npos);
  EXPECT_NE(md.find("| loss | 5% | converged | 0 | 12 |"), std::string::npos);
  EXPECT_NE(md.find("| kill | - | - | - | - |"), std::string::npos);
  EXPECT_NE(md.find("| messages lost | messages late | messages duplicate | publish failures |"), std::string::npos);
  EXPECT_NE(md.find("FAIL"), std::string::npos);
  EXPECT_EQ(std::count(md.begin(), md.end(), '\n'), 4);
}

}  // namespace

namespace {

// The 20% loss and 50 ms delay rows pass on safety alone: the table must not call them a plain pass.
TEST(FaultTable, APassedFlightThatNeverConvergedSaysSo) {
  const nlohmann::json converged = {{"fault", "loss 5%"}, {"convergence_time_s", 4.2}, {"passed", true}};
  const nlohmann::json unconverged = {{"fault", "loss 20%"}, {"convergence_time_s", nullptr}, {"passed", true}};
  const nlohmann::json failed = {{"fault", "loss 20%"}, {"convergence_time_s", nullptr}, {"passed", false}};
  const nlohmann::json no_flight = {{"fault", "garbage run_info"}, {"passed", true}};
  EXPECT_EQ(resultCell(converged), "pass");
  EXPECT_EQ(resultCell(unconverged), "converged: no");
  EXPECT_EQ(resultCell(failed), "FAIL");
  EXPECT_EQ(resultCell(no_flight), "pass");
  const std::string md = markdownTable({converged, unconverged});
  EXPECT_NE(md.find("| converged: no |"), std::string::npos);
  EXPECT_NE(md.find("| pass |"), std::string::npos);
}

}  // namespace
