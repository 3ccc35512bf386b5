#include "fault_support.hpp"

#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "bridge/lcm_url.hpp"
#include "run_helpers.hpp"
#include "scenario/scenario.hpp"
#include "swarmmsg/sim_tick_t.hpp"

namespace fs = std::filesystem;

namespace swarm::faulttest {

std::string lcmUrl(int ttl) {
  std::string url = bridge::defaultLcmUrl(kAgents);
  const std::string from = "ttl=0", to = "ttl=" + std::to_string(ttl);
  const size_t at = url.find(from);
  if (at != std::string::npos) url.replace(at, from.size(), to);
  return url;
}

int sh(const std::string& cmd) {
  std::cerr << "[sh] " << cmd << "\n";
  const std::string quoted = "'" + [&] {
    std::string q;
    for (char c : cmd) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q;
  }() + "'";
  const int rc = std::system(("bash -c " + quoted).c_str());
  if (rc == -1) return -1;
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128 + WTERMSIG(rc);
}

std::string shOutput(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  size_t n = 0;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

std::string netnsScript() { return "bash " + systest::source("tools/netfault/netns.sh"); }
std::string binary(const std::string& name) { return systest::bin(name); }

// ---------------------------------------------------------------------------

SimClock::SimClock(const std::string& url) : lcm_(std::make_unique<lcm::LCM>(url)) {
  if (!lcm_->good()) throw std::runtime_error("SimClock: LCM did not start on " + url);
  lcm_->subscribe("SWARM_TICK", &SimClock::onTick, this);
}

SimClock::~SimClock() = default;

void SimClock::onTick(const lcm::ReceiveBuffer* rbuf, const std::string&) {
  swarmmsg::sim_tick_t t;
  if (t.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) > 0) t_s_ = std::max(t_s_, t.utime * 1e-6);
}

bool SimClock::waitFor(double t_s, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (t_s_ < t_s) {
    if (std::chrono::steady_clock::now() > end) return false;
    lcm_->handleTimeout(20);
  }
  return true;
}

// ---------------------------------------------------------------------------

namespace {
std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream ls(line);
  for (std::string f; std::getline(ls, f, ',');) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}
}  // namespace

ErrorSeries ErrorSeries::read(const std::string& run_dir, const std::string& column) {
  ErrorSeries s;
  std::ifstream in(run_dir + "/tracking_error.csv");
  std::string line;
  if (!std::getline(in, line)) return s;  // header: t_s,formation_error_m,e_<id>_m...
  const std::vector<std::string> header = splitCsv(line);
  size_t col = 0;
  while (col < header.size() && header[col] != column) ++col;
  if (col == header.size()) throw std::runtime_error("tracking_error.csv has no column " + column);
  while (std::getline(in, line)) {
    const std::vector<std::string> f = splitCsv(line);
    if (f.size() <= col || f[0].empty() || f[col].empty()) continue;  // missing values are empty fields
    s.samples.emplace_back(std::stod(f[0]), std::stod(f[col]));
  }
  return s;
}

PositionTrack PositionTrack::read(const std::string& run_dir) {
  PositionTrack track;
  std::ifstream in(run_dir + "/positions.csv");
  std::string line;
  if (!std::getline(in, line)) return track;  // header: t_s,id,role,x_m,y_m,z_m,...
  while (std::getline(in, line)) {
    const std::vector<std::string> f = splitCsv(line);
    if (f.size() < 6 || f[3].empty()) continue;
    track.by_id[std::stoi(f[1])].push_back({std::stod(f[0]), {std::stod(f[3]), std::stod(f[4]), std::stod(f[5])}});
  }
  return track;
}

std::optional<Eigen::Vector3d> PositionTrack::at(int id, double t_s) const {
  const auto it = by_id.find(id);
  if (it == by_id.end()) return std::nullopt;
  for (const Sample& s : it->second)
    if (s.t_s >= t_s) return s.p_W;
  return std::nullopt;
}

std::pair<double, double> PositionTrack::closest(int a, int b, double from_s, double to_s) const {
  std::pair<double, double> best{std::numeric_limits<double>::infinity(), -1.0};
  if (!by_id.count(a) || !by_id.count(b)) return best;
  const auto& sb = by_id.at(b);
  size_t j = 0;
  for (const Sample& s : by_id.at(a)) {
    if (s.t_s < from_s || s.t_s > to_s) continue;
    while (j + 1 < sb.size() && sb[j].t_s < s.t_s) ++j;  // samples of one tick share t_s
    if (j >= sb.size() || std::abs(sb[j].t_s - s.t_s) > 1e-6) continue;
    const double d = (s.p_W - sb[j].p_W).norm();
    if (d < best.first) best = {d, s.t_s};
  }
  return best;
}

double PositionTrack::farthestHorizontal(int id, const Eigen::Vector3d& from_W, double from_s, double to_s) const {
  double far = 0;
  if (!by_id.count(id)) return far;
  for (const Sample& s : by_id.at(id))
    if (s.t_s >= from_s && s.t_s <= to_s) far = std::max(far, (s.p_W - from_W).head<2>().norm());
  return far;
}

double ErrorSeries::settledAfter(double after_s, double tol_m, double hold_s, double min_tail_s) const {
  double candidate = -1;
  for (const auto& [t, e] : samples) {
    if (t < after_s) continue;
    if (e >= tol_m) {
      candidate = -1;
      continue;
    }
    if (candidate < 0) candidate = t;
    if (t - candidate >= hold_s) return candidate;
  }
  if (candidate >= 0 && !samples.empty() && samples.back().first - candidate >= min_tail_s) return candidate;
  return -1;
}

double ErrorSeries::maxIn(double from_s, double to_s) const {
  double m = -1;
  for (const auto& [t, e] : samples)
    if (t >= from_s && t <= to_s) m = std::max(m, e);
  return m;
}

// ---------------------------------------------------------------------------

std::vector<nlohmann::json> launchEvents(const std::string& run_dir) {
  std::vector<nlohmann::json> out;
  std::ifstream in(run_dir + "/launch_events.jsonl");
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    try {
      out.push_back(nlohmann::json::parse(line));
    } catch (const std::exception&) {
      ADD_FAILURE() << "launch_events.jsonl: not JSON: " << line;
    }
  }
  return out;
}

std::vector<nlohmann::json> eventsOfKind(const std::vector<nlohmann::json>& events, const std::string& kind,
                                         int agent_id) {
  std::vector<nlohmann::json> out;
  for (const nlohmann::json& e : events)
    if (e.value("kind", "") == kind && (agent_id <= 0 || e.value("agent_id", 0) == agent_id)) out.push_back(e);
  return out;
}

// ---------------------------------------------------------------------------

std::string resultsDir() {
  const char* env = std::getenv("SWARM_FAULT_RESULTS_DIR");
  return env && *env ? std::string(env) : std::string(SWARM_FAULT_RESULTS_DEFAULT);
}

void FaultTest::SetUp() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  row_ = nlohmann::json::object();
  row_["test"] = std::string(info->test_suite_name()) + "." + info->name();
  row_["behaviour"] = "";
}

void FaultTest::describe(const std::string& fault, const std::string& injected) {
  row_["fault"] = fault;
  row_["injected"] = injected;
}

void FaultTest::behaviour(const std::string& sentence) {
  std::string b = row_["behaviour"].get<std::string>();
  b += (b.empty() ? "" : " ") + sentence;
  row_["behaviour"] = b;
}

void FaultTest::expectUnharmed(const nlohmann::json& m, int64_t rejected) {
  takeMetrics(m);
  row_["messages_rejected"] = rejected;
  EXPECT_EQ(m["collisions"].get<int>(), 0);
  EXPECT_LT(m["formation_error_final_m"].get<double>(), 0.2);
}

void FaultTest::takeMetrics(const nlohmann::json& m) {
  auto num = [&](const char* key) { return m.contains(key) && !m[key].is_null() ? m[key] : nlohmann::json(nullptr); };
  row_["collisions"] = num("collisions");
  row_["messages_rejected"] = num("messages_rejected");
  row_["messages_dropped"] = num("messages_dropped");
  row_["messages_late"] = num("messages_late");
  row_["messages_duplicate"] = num("messages_duplicate");
  row_["publish_failed"] = num("publish_failed");
  row_["formation_error_final_m"] = num("formation_error_final_m");
  row_["min_interdrone_distance_m"] = num("min_interdrone_distance_m");
  row_["convergence_time_s"] = num("convergence_time_s");
  row_["failsafe_events"] = num("failsafe_events");
  row_["duration_s"] = num("duration_s");
}

void FaultTest::TearDown() {
  if (!row_.contains("fault")) return;  // nothing was described: not a fault row
  for (const char* k : {"collisions", "messages_rejected", "messages_dropped", "messages_late", "messages_duplicate",
                        "publish_failed", "formation_error_final_m", "min_interdrone_distance_m"})
    if (!row_.contains(k)) row_[k] = nullptr;
  row_["passed"] = !HasFailure();
  const std::string dir = resultsDir();
  fs::create_directories(dir);
  std::string file = row_["test"].get<std::string>();
  for (char& c : file)
    if (c == '/' || c == ' ') c = '_';
  std::ofstream(dir + "/" + file + ".json") << row_.dump(2) << "\n";
  std::cerr << "fault row: " << row_.dump() << "\n";
}

std::string fmt(double v, int digits) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << v;
  return o.str();
}

}  // namespace swarm::faulttest
