#include "bridge/bus.hpp"

#include <poll.h>
#include <time.h>

#include <algorithm>
#include <cerrno>

#include "bridge/channels.hpp"
#include "bridge/runtime.hpp"

namespace swarm::bridge {
namespace {

// Waits until one of `fds` (`n` of them) is readable or the timeout [ns]
// passes. Returns >0 readable, 0 timeout or signal, <0 error.
int waitAny(pollfd* fds, size_t n, int64_t timeout_ns) {
  timespec ts{static_cast<time_t>(timeout_ns / 1000000000LL), static_cast<long>(timeout_ns % 1000000000LL)};
  const int r = ppoll(fds, n, &ts, nullptr);
  if (r < 0 && errno == EINTR) return 0;
  return r;
}

// The same for one descriptor (LCM's wake-up pipe).
int waitReadable(int fd, int64_t timeout_ns) {
  pollfd pfd{fd, POLLIN, 0};
  return waitAny(&pfd, 1, timeout_ns);
}

}  // namespace

Bus::Bus(const std::string& url, ReceivePath path) : url_(url), lcm_(url) {
  if (!lcm_.good())
    throw std::runtime_error("LCM could not start on '" + url +
                             "' (bad URL, or no multicast route: `ip link set lo multicast on; "
                             "ip route add 224.0.0.0/4 dev lo`)");
  if (path == ReceivePath::kDirect && isMulticastUrl(url)) direct_ = std::make_unique<UdpmReceiver>(url);
}

Bus::~Bus() {
  // LCM 1.3.1's mpudpm provider unsubscribes during its own teardown after it
  // has closed its wake-up pipe (and complains "Bad file descriptor");
  // unsubscribing first, while its reader thread still runs, avoids that.
  for (lcm::Subscription* s : subscriptions_) lcm_.unsubscribe(s);
}

void Bus::enableAuth(std::shared_ptr<Authenticator> auth, std::set<std::string> kinds) {
  auth_ = std::move(auth);
  signed_kinds_ = std::move(kinds);
}

bool Bus::channelSigned(const std::string& channel) const {
  return auth_ && signed_kinds_.count(channelKind(channel)) > 0;
}

void Bus::Handler::onMessage(const lcm::ReceiveBuffer* rbuf, const std::string& ch) { fn(*rbuf, ch); }

void Bus::addHandler(const std::string& channel,
                     std::function<void(const lcm::ReceiveBuffer&, const std::string&)> fn, int queue_capacity,
                     bool exact_channel) {
  handlers_.push_back(std::make_unique<Handler>(Handler{this, channel, std::move(fn)}));
  if (direct_ && exact_channel) {
    // The kernel socket buffer is the queue here (recv_buf_size= of the URL).
    direct_->add(channel);
    direct_handlers_[channel].push_back(handlers_.back().get());
    return;
  }
  lcm::Subscription* sub = lcm_.subscribe(channel, &Handler::onMessage, handlers_.back().get());
  if (sub == nullptr) throw std::runtime_error("LCM refused the subscription to '" + channel + "'");
  sub->setQueueCapacity(queue_capacity);
  subscriptions_.push_back(sub);
}

void Bus::subscribeRaw(const std::string& channel_regex,
                       std::function<void(const lcm::ReceiveBuffer&, const std::string&)> handler,
                       int queue_capacity) {
  addHandler(channel_regex, std::move(handler), queue_capacity, /*exact_channel=*/false);
}

void Bus::dispatchDirect(const std::string& channel, const uint8_t* data, size_t size, int64_t recv_utime) {
  const auto it = direct_handlers_.find(channel);
  if (it == direct_handlers_.end()) return;
  lcm::ReceiveBuffer rbuf{const_cast<uint8_t*>(data), static_cast<uint32_t>(size), recv_utime};
  for (Handler* h : it->second) h->fn(rbuf, channel);
}

int Bus::drainDirect() {
  return direct_->drain([this](const std::string& ch, const uint8_t* data, size_t size, int64_t utime) {
    dispatchDirect(ch, data, size, utime);
  });
}

bool Bus::unwrap(const lcm::ReceiveBuffer& rbuf, const std::string& channel, const uint8_t** payload,
                 size_t* size) {
  *payload = static_cast<const uint8_t*>(rbuf.data);
  *size = rbuf.data_size;
  if (!channelSigned(channel)) return true;
  static thread_local std::vector<uint8_t> inner;
  const AuthResult r = auth_->verify(channel, *payload, *size, wallNowUs(), &inner);
  if (r != AuthResult::kOk) {
    ++counters_.auth_failed;
    return false;
  }
  *payload = inner.data();
  *size = inner.size();
  return true;
}

bool Bus::publishBytes(const std::string& channel, const void* data, size_t size) {
  int status;
  if (channelSigned(channel)) {
    const std::vector<uint8_t> env = auth_->sign(channel, static_cast<const uint8_t*>(data), size, wallNowUs());
    status = lcm_.publish(channel, env.data(), static_cast<unsigned>(env.size()));
  } else {
    status = lcm_.publish(channel, data, static_cast<unsigned>(size));
  }
  ChannelPublishCount& per = per_channel_[channel];
  if (status != 0) {
    ++counters_.publish_failed;
    ++per.failed;
    return false;
  }
  ++counters_.sent;
  ++per.sent;
  return true;
}

void Bus::announce(const std::vector<std::string>& channels) {
  struct Nop {
    void onMessage(const lcm::ReceiveBuffer*, const std::string&) {}
  } nop;
  for (const auto& ch : channels) {
    lcm::Subscription* s = lcm_.subscribe(ch, &Nop::onMessage, &nop);
    if (s) lcm_.unsubscribe(s);
  }
}

int Bus::handleUntil(int64_t deadline_mono_ns, const std::function<bool()>& stop) {
  if (direct_) {
    int handled = 0;
    const bool use_lcm = !subscriptions_.empty();
    wait_fds_.assign(1, pollfd{direct_->readyFd(), POLLIN, 0});
    if (use_lcm) wait_fds_.push_back(pollfd{lcm_.getFileno(), POLLIN, 0});
    while (true) {
      if (stop && stop()) return handled;
      const int64_t remaining = deadline_mono_ns - monoNowNs();
      if (remaining <= 0) return handled;
      const int r = waitAny(wait_fds_.data(), wait_fds_.size(), remaining);
      if (r < 0) return handled;
      if (r == 0) continue;
      handled += drainDirect();
      if (use_lcm && (wait_fds_.back().revents & POLLIN) && !(stop && stop()) && lcm_.handle() == 0) ++handled;
    }
  }
  int handled = 0;
  const int fd = lcm_.getFileno();
  while (true) {
    if (stop && stop()) return handled;
    const int64_t remaining = deadline_mono_ns - monoNowNs();
    if (remaining <= 0) return handled;
    const int r = waitReadable(fd, remaining);
    if (r < 0) return handled;
    if (r == 0) continue;
    if (lcm_.handle() == 0) ++handled;
  }
}

int Bus::handleUntilAny(int64_t deadline_mono_ns, const std::vector<std::string>& wake_channels,
                        const std::function<bool()>& stop) {
  if (!direct_ || !subscriptions_.empty()) return handleUntil(deadline_mono_ns, stop);
  const std::vector<pollfd>& sockets = direct_->pollFds();
  wait_fds_.clear();
  for (const std::string& ch : wake_channels) {
    const int s = direct_->socketOf(ch);
    if (s < 0) throw std::logic_error("handleUntilAny: not subscribed to " + ch);
    const bool dup = std::any_of(wait_fds_.begin(), wait_fds_.end(), [&](const pollfd& p) { return p.fd == sockets[s].fd; });
    if (!dup) wait_fds_.push_back(pollfd{sockets[s].fd, POLLIN, 0});
  }
  int handled = 0;
  while (true) {
    if (stop && stop()) return handled;
    const int64_t remaining = deadline_mono_ns - monoNowNs();
    if (remaining <= 0) return handled + drainDirect();
    const int r = waitAny(wait_fds_.data(), wait_fds_.size(), remaining);
    if (r < 0) return handled;
    if (r > 0) handled += drainDirect();
  }
}

int Bus::drain() {
  int handled = 0;
  if (direct_) {
    handled += drainDirect();
    if (subscriptions_.empty()) return handled;
  }
  const int fd = lcm_.getFileno();
  while (waitReadable(fd, 0) > 0) {
    if (lcm_.handle() != 0) break;
    ++handled;
  }
  return handled;
}

}  // namespace swarm::bridge
