#include "channel_audit.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <set>

#include "bridge/channels.hpp"
#include "bridge/publish_report.hpp"
#include "log_drain.hpp"
#include "log_tail.hpp"
#include "run_timeline.hpp"

namespace swarm::logio {
namespace {

bool simOwned(const std::string& kind) {
  return kind == "SENSE" || kind == "TICK" || kind == "EVENT" || kind == "SIM_STATUS" || kind == "RUN_INFO";
}

// Whether `process` ("sim", "agent-3") owns `channel` (see the header).
bool owns(const std::string& process, const std::string& channel) {
  const std::string kind = bridge::channelKind(channel);
  if (process == "sim") return simOwned(kind);
  if (process.rfind("agent-", 0) != 0 || simOwned(kind)) return false;
  if (kind == "AFFINE") return true;
  const auto id = bridge::channelId(channel);
  return id && process == "agent-" + std::to_string(*id);
}

std::string fmtCount(int64_t n) { return std::to_string(n); }

}  // namespace

ChannelAudit auditChannels(const std::string& log_path, const std::vector<ExpectedReport>& expected) {
  ChannelAudit a;
  std::map<std::string, int> starts;  // process -> reports expected (a restarted agent has several)
  std::set<std::string> silent;       // processes with at least one missing report
  for (const ExpectedReport& e : expected) {
    const int start = ++starts[e.process];
    if (!std::filesystem::exists(e.path)) {
      a.unreported.push_back(e.process + " (start " + std::to_string(start) + ")");
      silent.insert(e.process);
      continue;
    }
    try {
      for (const auto& [ch, n] : bridge::readPublishReport(e.path).channels) {
        ChannelTally& t = a.channels[ch];
        t.published += n.sent;
        t.publish_failed += n.failed;
      }
    } catch (const std::exception& ex) {
      a.report_errors.push_back(ex.what());
    }
  }

  // Sequences restart with a restarted process: duplicate/late are only
  // meaningful for channels whose owner ran once.
  std::set<std::string> restarted;
  for (const auto& [p, n] : starts)
    if (n > 1) restarted.insert(p);

  // Duplicate and late by the timeline's one rule (sequence_tracker.hpp),
  // per stream, summed per channel. Other programs' channels are not decoded.
  RunTimeline timeline;
  const LogPass pass = timeline.read(log_path, {}, [](const std::string& ch) { return bridge::channelKind(ch).empty(); });
  a.log_error = pass.open_error;
  a.log_damage = pass.damage;
  for (const auto& [ch, size] : timeline.channelSizes()) {
    if (bridge::channelKind(ch).empty())
      a.other_messages += size.events;
    else
      a.channels[ch].logged += size.events;
  }
  for (const auto& [key, stream] : timeline.sequences()) {
    ChannelTally& t = a.channels[stream.channel];
    t.sequenced = true;
    t.duplicate += stream.tracker.counts().duplicate;
    t.late += stream.tracker.counts().late;
  }

  for (auto& [ch, t] : a.channels) {
    for (const std::string& p : silent)
      if (owns(p, ch)) t.verified = false;
    bool seq_restarted = false;
    for (const std::string& p : restarted) seq_restarted |= owns(p, ch);
    if (seq_restarted) {
      t.sequenced = false;
      t.duplicate = t.late = 0;
    }
    if (!t.verified) {
      ++a.unverified_channels;
      continue;
    }
    a.published += t.published;
    a.publish_failed += t.publish_failed;
    a.logged += t.logged;
    a.missing += t.missing();
    a.duplicate += t.duplicate;
    a.late += t.late;
    a.unexpected += t.unexpected();
  }
  return a;
}

ChannelAudit auditWhenRecorded(const std::string& log_path, const std::vector<ExpectedReport>& expected,
                               double quiet_s, double max_s) {
  // First wait cheaply: count the log's events per channel from their headers
  // as the file grows, until each channel holds what its publishers report
  // (a duplicate counts too, so the full pass below has the last word).
  std::map<std::string, int64_t> published;
  for (const ExpectedReport& e : expected) {
    try {
      for (const auto& [ch, n] : bridge::readPublishReport(e.path).channels) published[ch] += n.sent;
    } catch (const std::exception&) {
      // missing or unreadable: the full audit names it
    }
  }
  LogTail tail(log_path);
  const auto all_counted = [&] {
    if (!tail.update()) return true;  // not followable: the full audit reports the damage
    for (const auto& [ch, n] : published)
      if (tail.count(ch) < n) return false;
    return true;
  };
  const auto started = std::chrono::steady_clock::now();
  LogWait w = waitOnLog(log_path, quiet_s, max_s, all_counted, 0.02);
  ChannelAudit a = auditChannels(log_path, expected);
  if (w == LogWait::kDone && a.missing > 0 && a.log_error.empty()) {
    // Counted but not all there (duplicates stood in for the missing): wait as before.
    const double left_s = max_s - std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const auto recorded = [&] {
      a = auditChannels(log_path, expected);
      return a.missing == 0 || !a.log_error.empty();
    };
    w = waitOnLog(log_path, quiet_s, std::max(0.0, left_s), recorded, 0.1);
  }
  if (w == LogWait::kTimedOut) a.recorder_still_writing = true;
  return a;
}

std::string ChannelAudit::status() const {
  if (!complete()) return "incomplete";
  if (unverified_channels > 0) return "complete (" + std::to_string(unverified_channels) + " channels unverified)";
  return "complete";
}

std::string ChannelAudit::summary() const {
  std::string s = "log " + status() + ": ";
  if (!log_error.empty()) return s + "cannot read it: " + log_error;
  s += fmtCount(logged) + " logged of " + fmtCount(published) + " published on " +
       fmtCount(static_cast<int64_t>(channels.size()) - unverified_channels) + " channels, " + fmtCount(missing) +
       " missing, " + fmtCount(duplicate) + " duplicate, " + fmtCount(late) + " late";
  if (publish_failed > 0) s += ", " + fmtCount(publish_failed) + " publishes failed in their process (never sent)";
  if (unexpected > 0) s += ", " + fmtCount(unexpected) + " unexpected (not published by the run's processes)";
  if (!unreported.empty()) {
    s += "; no publish report from";
    for (const auto& u : unreported) s += " " + u;
  }
  for (const auto& e : report_errors) s += "; unreadable report " + e;
  if (!log_damage.empty()) s += "; damaged log: " + log_damage;
  if (recorder_still_writing) s += "; the recorder was still writing when it was stopped";
  if (missing > 0) {
    std::vector<std::pair<int64_t, std::string>> worst;
    for (const auto& [ch, t] : channels)
      if (t.missing() > 0) worst.emplace_back(t.missing(), ch);
    std::sort(worst.rbegin(), worst.rend());
    s += "; most missing:";
    for (size_t i = 0; i < worst.size() && i < 5; ++i) {
      const ChannelTally& t = channels.at(worst[i].second);
      s += " " + worst[i].second + " " + fmtCount(t.logged - t.duplicate) + "/" + fmtCount(t.published);
    }
  }
  return s;
}

nlohmann::json ChannelAudit::toJson() const {
  nlohmann::json per = nlohmann::json::object();
  for (const auto& [ch, t] : channels) {
    nlohmann::json c{{"published", t.published}, {"publish_failed", t.publish_failed}, {"logged", t.logged},
                     {"verified", t.verified}};
    c["missing"] = t.verified ? nlohmann::json(t.missing()) : nlohmann::json(nullptr);
    c["duplicate"] = t.sequenced ? nlohmann::json(t.duplicate) : nlohmann::json(nullptr);
    c["late"] = t.sequenced ? nlohmann::json(t.late) : nlohmann::json(nullptr);
    c["unexpected"] = t.unexpected();
    per[ch] = c;
  }
  return {{"status", status()},
          {"complete", complete()},
          {"published", published},
          {"publish_failed", publish_failed},
          {"logged", logged},
          {"missing", missing},
          {"duplicate", duplicate},
          {"late", late},
          {"unexpected", unexpected},
          {"other_messages", other_messages},
          {"unverified_channels", unverified_channels},
          {"unreported_processes", unreported},
          {"report_errors", report_errors},
          {"log_damage", log_damage},
          {"log_error", log_error},
          {"recorder_still_writing", recorder_still_writing},
          {"channels", per}};
}

}  // namespace swarm::logio
