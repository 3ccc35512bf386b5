#include "answer_ledger.hpp"

#include "bridge/channels.hpp"

namespace swarm::record {

AnswerLedger::AnswerLedger(const std::vector<int>& physical_ids, const std::vector<int>& virtual_ids) {
  for (int id : physical_ids) {
    cmd_channels_[bridge::commandChannel(id)] = id;
    answered_[id] = -1;
  }
  for (int id : virtual_ids) {
    pose_channels_[bridge::poseChannel(id)] = id;
    answered_[id] = -1;
  }
}

std::optional<std::string> AnswerLedger::answerKind(const std::string& channel) const {
  if (channel == bridge::kTickChannel) return "TICK";
  if (cmd_channels_.count(channel)) return "CMD";
  if (pose_channels_.count(channel)) return "POSE";
  return std::nullopt;
}

bool AnswerLedger::written(const std::string& channel, int64_t tick) {
  int64_t* newest = nullptr;
  if (channel == bridge::kTickChannel) {
    newest = &sim_tick_;
  } else if (tick > sim_tick_ + 1) {
    // The simulator publishes tick k+1 only once the log holds tick k, so no
    // true answer is more than one tick ahead of the newest tick written: a
    // forged or garbage message claiming a later tick must not stand for one.
    return false;
  } else if (auto it = cmd_channels_.find(channel); it != cmd_channels_.end()) {
    newest = &answered_[it->second];
  } else if (auto jt = pose_channels_.find(channel); jt != pose_channels_.end()) {
    newest = &answered_[jt->second];
  }
  if (newest == nullptr || tick <= *newest) return false;
  *newest = tick;
  return true;
}

}  // namespace swarm::record
