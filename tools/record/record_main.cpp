// swarm-record: the run's recorder. Writes every message on the bus to a log
// in LCM's own format (lcm::LogFile, the format of the stock lcm-logger, read
// by lcm-logplayer, lcm-spy and PyPI's lcm.EventLog), from the liblcm the
// project links, whatever else is installed.
//
// With --barrier (lockstep runs) it also answers the simulator's barrier:
// after writing everything queued it publishes on SWARM_RECORDER what the log
// holds of the tick (answer_ledger.hpp), and the simulator does not start the
// next tick before the log holds this one. A lockstep log is then complete by
// design, not by buffer sizes and priorities.
//
// Why "everything queued": an agent publishes its pose (and the pilot its
// affine parameters) before its command; once the command is written, the
// messages its sender published before it are in this process's queue or
// already written, so draining the queue before each acknowledgement writes
// them too.
//
// Its own acknowledgements are not written: they are transport for the
// barrier, not part of the run.
//
// --scans-every N writes the range beams of every N-th tick only
// (scan_thinning.hpp): a smaller log of the same flight.
#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "answer_ledger.hpp"
#include "bridge/bus.hpp"
#include "bridge/channels.hpp"
#include "bridge/load_scenario.hpp"
#include "warmup_channel.hpp"
#include "bridge/process_cli.hpp"
#include "bridge/runtime.hpp"
#include "swarmmsg/agent_pose_t.hpp"
#include "swarmmsg/command_t.hpp"
#include "swarmmsg/recorder_ack_t.hpp"
#include "swarmmsg/signed_envelope_t.hpp"
#include "swarmmsg/sim_tick_t.hpp"
#include "scan_thinning.hpp"
#include "tick_decode.hpp"
#include "guarded_main.hpp"

namespace {

namespace b = swarm::bridge;

constexpr int64_t kFlushEveryNs = 1'000'000'000;  // readers of a growing log see at most 1 s behind
constexpr int64_t kHeartbeatNs = 200'000'000;     // an idle recorder still says what it holds

int doMain(int argc, char** argv) {
  b::ScenarioArgs args;
  std::string out_path;
  bool barrier = false, quiet = false;
  int64_t scans_every = 1;
  CLI::App app{"swarm-record: writes every message of a run to an LCM log; in lockstep, answers the simulator's "
               "barrier so that the log holds every tick before the next one starts."};
  b::addScenarioOptions(app, args);
  app.add_option("--out", out_path, "the log file to write (LCM log format)")->required();
  app.add_flag("--barrier", barrier, "publish on SWARM_RECORDER what the log holds (the simulator's --recorder-barrier)");
  app.add_flag("-q,--quiet", quiet, "print only problems and the totals");
  app.add_option("--scans-every", scans_every,
                 "write the range beams of every N-th tick only (the state and the message count are kept): a "
                 "smaller log")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  b::installStopHandlers();
  b::dieWithParent();
  const swarm::scenario::ScenarioSpec spec = swarm::bridge::loadScenario(args.path, args.overrides);
  auto log = std::make_unique<lcm::LogFile>(out_path, "w");
  if (!log->good()) {
    std::cerr << "swarm-record: cannot write " << out_path << "\n";
    return 2;
  }
  std::vector<int> virtual_ids;
  for (int id : spec.allIds())
    if (!spec.isPhysical(id)) virtual_ids.push_back(id);
  swarm::record::AnswerLedger ledger(spec.physicalIds(), virtual_ids);

  b::Bus bus(spec.lcm_url, b::ReceivePath::kLcm);
  int64_t written = 0, write_failed = 0;
  bool advanced = false;
  bus.subscribeRaw(
      ".*",
      [&](const lcm::ReceiveBuffer& rbuf, const std::string& channel) {
        // Its own acknowledgements, and the launcher's warm-up messages, which
        // only open the ports: the log holds the run's typed messages only.
        if (channel == b::kRecorderChannel || swarm::logio::isLoggerWarmupChannel(channel)) return;
        lcm::LogEvent ev{};
        ev.timestamp = rbuf.recv_utime;
        ev.channel = channel;
        ev.datalen = static_cast<int32_t>(rbuf.data_size);
        ev.data = rbuf.data;
        std::optional<std::vector<uint8_t>> thinned;
        if (scans_every > 1 && b::channelKind(channel) == "SENSE")
          thinned = swarm::record::thinnedSense(static_cast<const uint8_t*>(rbuf.data), rbuf.data_size, scans_every);
        if (thinned) {
          ev.datalen = static_cast<int32_t>(thinned->size());
          ev.data = thinned->data();
        }
        if (log->writeEvent(&ev) != 0) {
          ++write_failed;
          return;
        }
        ++written;
        if (!barrier) return;
        const std::optional<std::string> kind = ledger.answerKind(channel);
        if (!kind) return;
        const std::optional<int64_t> tick =
            swarm::record::decodeTick(*kind, static_cast<const uint8_t*>(rbuf.data), rbuf.data_size);
        if (tick && ledger.written(channel, *tick)) advanced = true;
      },
      /*queue_capacity=*/0 /*unlimited: the log bounds nothing, the barrier bounds the lag*/);

  swarmmsg::recorder_ack_t ack{};
  int64_t last_ack_ns = 0;
  auto acknowledge = [&] {
    last_ack_ns = b::monoNowNs();
    ack.wall_utime = b::wallNowUs();
    ack.sim_tick = ledger.simTick();
    ack.messages_written = written;
    ack.agent_id.clear();
    ack.answered_tick.clear();
    for (const auto& [id, tick] : ledger.answered()) {
      ack.agent_id.push_back(id);
      ack.answered_tick.push_back(tick);
    }
    ack.num_agents = static_cast<int32_t>(ack.agent_id.size());
    bus.publish(b::kRecorderChannel, ack);
  };
  if (!quiet)
    std::cerr << "swarm-record: " << out_path << (barrier ? ", answering the lockstep barrier" : "") << "\n";
  int64_t next_flush = b::monoNowNs() + kFlushEveryNs;
  if (barrier) acknowledge();  // tells the simulator the recorder is listening
  while (!b::stopRequested()) {
    const int handled =
        bus.handleUntil(std::min(next_flush, b::monoNowNs() + kHeartbeatNs), [&] { return advanced || b::stopRequested(); });
    if (advanced) {
      bus.drain();
      advanced = false;
      acknowledge();
    } else if (barrier && b::monoNowNs() - last_ack_ns >= kHeartbeatNs) {
      acknowledge();  // a simulator that starts later hears the recorder too
    }
    // Idle (the run is between bursts or over), or a second since the last
    // flush: what is written is in the file for the launcher's audit.
    if (handled == 0 || b::monoNowNs() >= next_flush) {
      std::fflush(log->getFilePtr());
      next_flush = b::monoNowNs() + kFlushEveryNs;
    }
  }
  // Stopped: write what is still queued, then close.
  bus.drain();
  log.reset();  // flushes and closes
  std::cerr << "swarm-record: " << written << " messages written" << (write_failed ? ", " : "")
            << (write_failed ? std::to_string(write_failed) + " FAILED to write" : "") << "\n";
  std::fflush(nullptr);
  // As swarm-sim: leave without LCM 1.3.1's mpudpm teardown (a spurious
  // "Bad file descriptor" on stderr).
  _exit(write_failed ? 1 : 0);
}

}  // namespace

int main(int argc, char** argv) { return swarm::process::guardedMain("swarm-record", 2, doMain, argc, argv); }
