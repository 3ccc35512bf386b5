#include "relay.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sched.h>
#include <signal.h>
#include <sys/epoll.h>
#include <sys/resource.h>
#include <sys/signalfd.h>
#include <sys/socket.h>
#include <sys/timerfd.h>
#include <time.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <queue>
#include <stdexcept>

namespace swarm::netfault {
namespace {

constexpr size_t kMaxDatagram = 65536;

double monoNow() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + ts.tv_nsec * 1e-9;
}

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw std::runtime_error(where + ": " + what + ": " + std::strerror(errno));
}

/// Enters a member's network namespace for the lifetime of the object and
/// returns to the original one after (sockets keep the namespace they were
/// created in).
class NetnsScope {
 public:
  NetnsScope(const std::string& netns, int home_fd) : home_fd_(home_fd) {
    if (netns == "self") return;
    const std::string path = "/run/netns/" + netns;
    const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) fail(netns, "open " + path);
    const int rc = setns(fd, CLONE_NEWNET);
    close(fd);
    if (rc != 0) fail(netns, "setns");
    entered_ = true;
  }
  ~NetnsScope() {
    if (entered_ && setns(home_fd_, CLONE_NEWNET) != 0) std::perror("swarm-netfault: setns back");
  }

 private:
  int home_fd_;
  bool entered_ = false;
};

void raiseFileLimit(size_t needed) {
  rlimit rl{};
  if (getrlimit(RLIMIT_NOFILE, &rl) != 0) return;
  if (rl.rlim_cur >= needed + 64) return;
  rl.rlim_cur = std::min<rlim_t>(rl.rlim_max, needed + 64);
  setrlimit(RLIMIT_NOFILE, &rl);
}

}  // namespace

struct Relay::Impl {
  struct Member {
    MemberSpec spec;
    int send_fd = -1;
    uint16_t send_port = 0;  // host order: packets from it are the relay's own
    std::vector<int> recv_fds;
    int64_t received = 0;    // packets its processes published (seen by the relay)
  };
  struct Pending {
    double due_s;
    uint64_t order;          // FIFO among equal due times
    int src, dst, port_index;
    int64_t seq;
    double offered_s;
    std::shared_ptr<const std::vector<uint8_t>> data;
    bool operator>(const Pending& o) const { return due_s != o.due_s ? due_s > o.due_s : order > o.order; }
  };

  RelayOptions opt;
  std::vector<Member> members;
  std::vector<LinkModel> links;  // src * M + dst
  int epoll_fd = -1, timer_fd = -1, signal_fd = -1, home_fd = -1;
  std::priority_queue<Pending, std::vector<Pending>, std::greater<Pending>> queue;
  uint64_t order = 0;
  int64_t send_errors = 0, foreign_packets = 0;
  double start_s = 0;
  in_addr group{};
  std::vector<Delivery> scratch;
  std::vector<uint8_t> buf = std::vector<uint8_t>(kMaxDatagram);

  explicit Impl(const RelayOptions& o) : opt(o) {
    validate(opt.faults);
    if (opt.members.size() < 2) throw std::invalid_argument("the relay needs at least two member namespaces");
    inet_aton(opt.group.address.c_str(), &group);
    raiseFileLimit(opt.members.size() * (static_cast<size_t>(opt.group.nports) + 1));
    home_fd = open("/proc/self/ns/net", O_RDONLY | O_CLOEXEC);
    if (home_fd < 0) fail("relay", "open /proc/self/ns/net");
    epoll_fd = epoll_create1(EPOLL_CLOEXEC);
    if (epoll_fd < 0) fail("relay", "epoll_create1");
    const size_t m = opt.members.size();
    for (size_t i = 0; i < m; ++i) {
      Member mb;
      mb.spec = opt.members[i];
      members.push_back(mb);
      openMember(static_cast<int>(i));
    }
    for (size_t s = 0; s < m; ++s)
      for (size_t d = 0; d < m; ++d) {
        const bool faulty = s != d && !opt.members[s].clean && !opt.members[d].clean;
        links.emplace_back(faulty ? opt.faults : FaultSpec{}, opt.seed, s * m + d);
      }
    timer_fd = timerfd_create(CLOCK_MONOTONIC, TFD_NONBLOCK | TFD_CLOEXEC);
    if (timer_fd < 0) fail("relay", "timerfd_create");
    addEpoll(timer_fd, ~0ull);
    sigset_t sigs;
    sigemptyset(&sigs);
    sigaddset(&sigs, SIGINT);
    sigaddset(&sigs, SIGTERM);
    sigprocmask(SIG_BLOCK, &sigs, nullptr);
    signal_fd = signalfd(-1, &sigs, SFD_NONBLOCK | SFD_CLOEXEC);
    if (signal_fd < 0) fail("relay", "signalfd");
    addEpoll(signal_fd, ~0ull - 1);
  }

  ~Impl() {
    for (Member& mb : members) {
      for (int fd : mb.recv_fds) close(fd);
      if (mb.send_fd >= 0) close(mb.send_fd);
    }
    for (int fd : {epoll_fd, timer_fd, signal_fd, home_fd})
      if (fd >= 0) close(fd);
  }

  void addEpoll(int fd, uint64_t tag) {
    epoll_event ev{};
    ev.events = EPOLLIN;
    ev.data.u64 = tag;
    if (epoll_ctl(epoll_fd, EPOLL_CTL_ADD, fd, &ev) != 0) fail("relay", "epoll_ctl");
  }

  void openMember(int idx) {
    Member& mb = members[static_cast<size_t>(idx)];
    const std::string& ns = mb.spec.netns;
    NetnsScope scope(ns, home_fd);
    // The sending socket: ttl 0 keeps the relay's copies inside the member;
    // loopback on delivers them to the member's own processes.
    mb.send_fd = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (mb.send_fd < 0) fail(ns, "socket");
    const unsigned char ttl = 0, loop = 1;
    setsockopt(mb.send_fd, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl);
    setsockopt(mb.send_fd, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop);
    const int sndbuf = opt.recv_buf_bytes;
    setsockopt(mb.send_fd, SOL_SOCKET, SO_SNDBUF, &sndbuf, sizeof sndbuf);
    sockaddr_in any{};
    any.sin_family = AF_INET;
    any.sin_addr.s_addr = htonl(INADDR_ANY);
    if (bind(mb.send_fd, reinterpret_cast<sockaddr*>(&any), sizeof any) != 0) fail(ns, "bind send socket");
    socklen_t len = sizeof any;
    getsockname(mb.send_fd, reinterpret_cast<sockaddr*>(&any), &len);
    mb.send_port = ntohs(any.sin_port);
    for (int p = 0; p < opt.group.nports; ++p) {
      const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
      if (fd < 0) fail(ns, "socket");
      const int one = 1;
      // LCM binds its receive sockets with SO_REUSEADDR: so must we, to share the port.
      setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
      setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &opt.recv_buf_bytes, sizeof opt.recv_buf_bytes);
      sockaddr_in addr{};
      addr.sin_family = AF_INET;
      addr.sin_addr = group;
      addr.sin_port = htons(static_cast<uint16_t>(opt.group.base_port + p));
      if (bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0)
        fail(ns, "bind port " + std::to_string(opt.group.base_port + p));
      ip_mreq mreq{};
      mreq.imr_multiaddr = group;
      mreq.imr_interface.s_addr = htonl(INADDR_ANY);
      if (setsockopt(fd, IPPROTO_IP, IP_ADD_MEMBERSHIP, &mreq, sizeof mreq) != 0)
        fail(ns, "IP_ADD_MEMBERSHIP (is there a route for 224.0.0.0/4?)");
      mb.recv_fds.push_back(fd);
      addEpoll(fd, (static_cast<uint64_t>(idx) << 32) | static_cast<uint64_t>(p));
    }
  }

  double now() const { return monoNow() - start_s; }

  void armTimer() {
    itimerspec its{};
    if (!queue.empty()) {
      const double due = queue.top().due_s + start_s;
      its.it_value.tv_sec = static_cast<time_t>(due);
      its.it_value.tv_nsec = static_cast<long>((due - std::floor(due)) * 1e9);
      if (its.it_value.tv_sec == 0 && its.it_value.tv_nsec == 0) its.it_value.tv_nsec = 1;
    }
    timerfd_settime(timer_fd, TFD_TIMER_ABSTIME, &its, nullptr);
  }

  void send(int dst, int port_index, const std::vector<uint8_t>& data) {
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_addr = group;
    to.sin_port = htons(static_cast<uint16_t>(opt.group.base_port + port_index));
    const ssize_t n = sendto(members[static_cast<size_t>(dst)].send_fd, data.data(), data.size(), 0,
                             reinterpret_cast<sockaddr*>(&to), sizeof to);
    if (n != static_cast<ssize_t>(data.size())) ++send_errors;
  }

  void deliverDue() {
    const double t = now();
    while (!queue.empty() && queue.top().due_s <= t) {
      const Pending p = queue.top();
      queue.pop();
      send(p.dst, p.port_index, *p.data);
      links[static_cast<size_t>(p.src) * members.size() + static_cast<size_t>(p.dst)].delivered(p.offered_s, t,
                                                                                               p.port_index, p.seq);
    }
  }

  void onPacket(int src, int port_index, const uint8_t* data, size_t size) {
    ++members[static_cast<size_t>(src)].received;
    const double t = now();
    auto payload = std::make_shared<const std::vector<uint8_t>>(data, data + size);
    for (size_t dst = 0; dst < members.size(); ++dst) {
      if (static_cast<int>(dst) == src) continue;
      LinkModel& link = links[static_cast<size_t>(src) * members.size() + dst];
      const int64_t seq = link.nextSeq();
      if (!link.spec().any()) {
        // Clean link: at once, in order.
        link.offer(t, scratch);
        scratch.clear();
        send(static_cast<int>(dst), port_index, *payload);
        link.delivered(t, t, port_index, seq);
        continue;
      }
      scratch.clear();
      link.offer(t, scratch);
      for (const Delivery& d : scratch)
        queue.push(Pending{d.due_s, order++, src, static_cast<int>(dst), port_index, seq, t, payload});
    }
  }

  void drainSocket(int src, int port_index) {
    const int fd = members[static_cast<size_t>(src)].recv_fds[static_cast<size_t>(port_index)];
    const uint16_t own = members[static_cast<size_t>(src)].send_port;
    while (true) {
      sockaddr_in from{};
      socklen_t len = sizeof from;
      const ssize_t n = recvfrom(fd, buf.data(), buf.size(), 0, reinterpret_cast<sockaddr*>(&from), &len);
      if (n < 0) {
        if (errno == EINTR) continue;
        return;  // EAGAIN: drained
      }
      if (ntohs(from.sin_port) == own) continue;  // our own copy, looped back
      if (from.sin_family != AF_INET) {
        ++foreign_packets;
        continue;
      }
      onPacket(src, port_index, buf.data(), static_cast<size_t>(n));
    }
  }

  void writeStats() const {
    if (opt.stats_path.empty()) return;
    const std::string tmp = opt.stats_path + ".tmp";
    {
      std::ofstream out(tmp);
      out << statsJson() << "\n";
    }
    std::error_code ec;
    std::filesystem::rename(tmp, opt.stats_path, ec);
  }

  std::string statsJson() const {
    using nlohmann::json;
    auto counters = [](const LinkCounters& c) {
      json j;
      j["offered"] = c.offered;
      j["dropped"] = c.dropped;
      j["duplicated"] = c.duplicated;
      j["held_for_reorder"] = c.held;
      j["delivered"] = c.delivered;
      j["overtaken"] = c.overtaken;
      j["delay_mean_ms"] = c.delivered ? c.delay_sum_s / c.delivered * 1e3 : 0.0;
      j["delay_max_ms"] = c.delay_max_s * 1e3;
      return j;
    };
    auto add = [](LinkCounters& a, const LinkCounters& b) {
      a.offered += b.offered;
      a.dropped += b.dropped;
      a.duplicated += b.duplicated;
      a.held += b.held;
      a.delivered += b.delivered;
      a.overtaken += b.overtaken;
      a.delay_sum_s += b.delay_sum_s;
      a.delay_max_s = std::max(a.delay_max_s, b.delay_max_s);
    };
    json j;
    j["faults"] = opt.faults.describe();
    j["seed"] = opt.seed;
    j["group"] = opt.group.address + ":" + std::to_string(opt.group.base_port) + " x" + std::to_string(opt.group.nports);
    j["uptime_s"] = monoNow() - start_s;
    LinkCounters faulty, clean;
    json links_json = json::array();
    const size_t m = members.size();
    for (size_t s = 0; s < m; ++s)
      for (size_t d = 0; d < m; ++d) {
        if (s == d) continue;
        const LinkModel& l = links[s * m + d];
        add(l.spec().any() ? faulty : clean, l.counters());
        json lj = counters(l.counters());
        lj["from"] = members[s].spec.netns;
        lj["to"] = members[d].spec.netns;
        lj["faulty"] = l.spec().any();
        links_json.push_back(lj);
      }
    j["faulty_links"] = counters(faulty);
    j["clean_links"] = counters(clean);
    j["links"] = links_json;
    json mj = json::object();
    for (const Member& mb : members) mj[mb.spec.netns] = json{{"published", mb.received}, {"clean", mb.spec.clean}};
    j["members"] = mj;
    j["send_errors"] = send_errors;
    j["in_flight"] = queue.size();
    return j.dump(2);
  }

  int run() {
    start_s = monoNow();
    if (!opt.ready_path.empty()) std::ofstream(opt.ready_path) << getpid() << "\n";
    double next_stats = opt.stats_every_s;
    std::vector<epoll_event> events(64);
    bool stop = false;
    while (!stop) {
      const int n = epoll_wait(epoll_fd, events.data(), static_cast<int>(events.size()), 200);
      if (n < 0 && errno != EINTR) fail("relay", "epoll_wait");
      for (int i = 0; i < n; ++i) {
        const uint64_t tag = events[static_cast<size_t>(i)].data.u64;
        if (tag == ~0ull) {
          uint64_t expirations = 0;
          if (read(timer_fd, &expirations, sizeof expirations) < 0) {
          }
        } else if (tag == ~0ull - 1) {
          signalfd_siginfo si{};
          if (read(signal_fd, &si, sizeof si) > 0) stop = true;
        } else {
          drainSocket(static_cast<int>(tag >> 32), static_cast<int>(tag & 0xffffffffu));
        }
      }
      deliverDue();
      armTimer();
      if (now() >= next_stats) {
        writeStats();
        next_stats = now() + opt.stats_every_s;
      }
    }
    writeStats();
    return 0;
  }
};

Relay::Relay(const RelayOptions& opt) : impl_(std::make_unique<Impl>(opt)) {}
Relay::~Relay() = default;
int Relay::run() { return impl_->run(); }
std::string Relay::statsJson() const { return impl_->statsJson(); }

}  // namespace swarm::netfault
