// swarm-netfault: a seeded fault-injecting relay for LCM multicast between
// network namespaces (this kernel has no netem). Every member namespace has
// only its loopback; the relay is the one path between them and applies, per
// directed link, seeded loss, delay with jitter, duplication and reordering
// (fault_model.hpp). Links to or from a --clean-ns member (the recorder) are
// never faulted. Counters go to --stats as JSON.
//
//   swarm-netfault --lcm-url URL --ns sim --ns host-0 ... --clean-ns self
//       --seed 7 --loss 0.1 --delay-ms 20 --jitter-ms 5 --stats relay.json
//
// Namespaces are made with tools/netfault/netns.sh (star). Needs root.
#include <CLI/CLI.hpp>

#include <iostream>

#include "relay.hpp"
#include "guarded_main.hpp"

namespace {

int doMain(int argc, char** argv) {
  swarm::netfault::RelayOptions opt;
  std::string url;
  std::vector<std::string> faulty, clean;
  double delay_ms = 0, jitter_ms = 0, reorder_gap_ms = opt.faults.reorder_gap_s * 1e3;
  CLI::App app{"swarm-netfault: seeded loss/delay/jitter/duplication/reordering relay for LCM between namespaces."};
  app.add_option("--lcm-url", url, "LCM URL whose group and port range are relayed (udpm:// or mpudpm://)")->required();
  app.add_option("--ns", faulty, "member namespace (name under /run/netns, or 'self'); links between members are faulted")
      ->required();
  app.add_option("--clean-ns", clean, "member namespace whose links are never faulted (the recorder)");
  app.add_option("--seed", opt.seed, "seed of every link's random stream");
  app.add_option("--loss", opt.faults.loss, "drop probability per packet and link [0, 1]");
  app.add_option("--delay-ms", delay_ms, "one-way delay [ms]");
  app.add_option("--jitter-ms", jitter_ms, "uniform jitter half-width [ms] (order kept per link)");
  app.add_option("--duplicate", opt.faults.duplicate, "probability of an extra copy [0, 1]");
  app.add_option("--reorder", opt.faults.reorder, "probability a packet is held back so later ones overtake it [0, 1]");
  app.add_option("--reorder-gap-ms", reorder_gap_ms, "how long a reordered packet is held [ms]");
  app.add_option("--stats", opt.stats_path, "write the counters here as JSON (every second and at exit)");
  app.add_option("--ready-file", opt.ready_path, "write the relay's pid here once every socket is open");
  CLI11_PARSE(app, argc, argv);
  opt.faults.delay_s = delay_ms * 1e-3;
  opt.faults.jitter_s = jitter_ms * 1e-3;
  opt.faults.reorder_gap_s = reorder_gap_ms * 1e-3;
  opt.group = swarm::netfault::parseLcmUrl(url);
  for (const auto& n : faulty) opt.members.push_back({n, false});
  for (const auto& n : clean) opt.members.push_back({n, true});
  swarm::netfault::Relay relay(opt);
  std::cerr << "swarm-netfault: " << opt.members.size() << " namespaces, " << opt.group.nports << " port(s) from "
            << opt.group.base_port << ", faults: " << opt.faults.describe() << ", seed " << opt.seed << "\n";
  const int rc = relay.run();
  std::cerr << "swarm-netfault: stopped\n";
  return rc;
}

}  // namespace

int main(int argc, char** argv) { return swarm::process::guardedMain("swarm-netfault", 2, doMain, argc, argv); }
