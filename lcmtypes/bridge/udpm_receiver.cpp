#include "bridge/udpm_receiver.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/epoll.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "bridge/runtime.hpp"

namespace swarm::bridge {
namespace {

constexpr uint32_t kMagicShort = 0x4c433032;  // "LC02"
constexpr uint32_t kMagicLong = 0x4c433033;   // "LC03"
constexpr size_t kShortHeader = 8;            // magic, seqno
constexpr size_t kLongHeader = 20;            // magic, seqno, size, offset, fragment no, fragment count
constexpr size_t kMaxChannel = 63;            // LCM_MAX_CHANNEL_NAME_LENGTH
constexpr uint32_t kMaxMessageBytes = 16u << 20;
constexpr size_t kMaxPartialMessages = 8;

uint32_t be32(const uint8_t* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | uint32_t{p[3]};
}
uint16_t be16(const uint8_t* p) { return static_cast<uint16_t>((p[0] << 8) | p[1]); }

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error("direct LCM receive: " + what + ": " + std::strerror(errno));
}

// Length of the NUL-terminated channel at p (at most `avail` bytes), or
// npos when there is no terminator within LCM's channel limit.
size_t channelLength(const uint8_t* p, size_t avail) {
  const void* nul = std::memchr(p, 0, std::min(avail, kMaxChannel + 1));
  if (nul == nullptr) return std::string::npos;
  return static_cast<size_t>(static_cast<const uint8_t*>(nul) - p);
}

bool sameSender(const sockaddr_in& a, const sockaddr_in& b) {
  return a.sin_addr.s_addr == b.sin_addr.s_addr && a.sin_port == b.sin_port;
}

}  // namespace

// recvmmsg wants its headers in one array; each points at its own slot of
// the slab and its own control buffer (for the kernel's receive stamp).
struct UdpmReceiver::Batch {
  mmsghdr hdr[kSlots]{};
  iovec iov[kSlots]{};
  sockaddr_in from[kSlots]{};
  alignas(cmsghdr) uint8_t control[kSlots][CMSG_SPACE(sizeof(timespec)) + CMSG_SPACE(sizeof(uint32_t))]{};
  // Not value-initialised: the pages stay unmapped until a datagram lands in
  // them (1 MiB of zeros would be resident in every process).
  std::unique_ptr<uint8_t[]> slab{new uint8_t[kSlots * kSlotBytes]};

  void reset() {
    for (int i = 0; i < kSlots; ++i) {
      iov[i].iov_base = slab.get() + static_cast<size_t>(i) * kSlotBytes;
      iov[i].iov_len = kSlotBytes;
      msghdr& m = hdr[i].msg_hdr;
      m.msg_name = &from[i];
      m.msg_namelen = sizeof from[i];
      m.msg_iov = &iov[i];
      m.msg_iovlen = 1;
      m.msg_control = control[i];
      m.msg_controllen = sizeof control[i];
      m.msg_flags = 0;
      hdr[i].msg_len = 0;
    }
  }
  const uint8_t* data(int i) const { return slab.get() + static_cast<size_t>(i) * kSlotBytes; }
  int64_t recvUtime(int i) {
    for (cmsghdr* c = CMSG_FIRSTHDR(&hdr[i].msg_hdr); c != nullptr; c = CMSG_NXTHDR(&hdr[i].msg_hdr, c)) {
      if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
        timespec ts{};
        std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
        return static_cast<int64_t>(ts.tv_sec) * 1000000LL + ts.tv_nsec / 1000;
      }
    }
    return wallNowUs();
  }
  // The socket's count of datagrams the kernel dropped for want of buffer
  // space (SO_RXQ_OVFL), as of datagram i; -1 when not attached.
  int64_t kernelDrops(int i) {
    for (cmsghdr* c = CMSG_FIRSTHDR(&hdr[i].msg_hdr); c != nullptr; c = CMSG_NXTHDR(&hdr[i].msg_hdr, c)) {
      if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_RXQ_OVFL) {
        uint32_t n = 0;
        std::memcpy(&n, CMSG_DATA(c), sizeof n);
        return n;
      }
    }
    return -1;
  }
};

struct UdpmReceiver::Fragmented {
  sockaddr_in from{};
  uint32_t seqno = 0;
  std::string channel;  // known once fragment 0 is in
  std::vector<uint8_t> data;
  std::vector<bool> have;
  int received = 0;
  int64_t recv_utime = 0;  // of the first fragment to arrive
};

UdpmReceiver::UdpmReceiver(const std::string& url) : group_(parseLcmUrl(url)), batch_(new Batch) {
  epoll_fd_ = epoll_create1(EPOLL_CLOEXEC);
  if (epoll_fd_ < 0) fail("epoll_create1");
}

UdpmReceiver::~UdpmReceiver() {
  for (const pollfd& p : pollfds_) close(p.fd);
  close(epoll_fd_);
}

void UdpmReceiver::add(const std::string& channel) {
  channels_.insert(channel);
  const int port = portForChannel(group_, channel);
  if (socket_of_port_.count(port)) return;
  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) fail("socket");
  const int one = 1;
  // LCM binds its receive sockets with SO_REUSEADDR: so must we, to share the port.
  setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  setsockopt(fd, SOL_SOCKET, SO_TIMESTAMPNS, &one, sizeof one);
  setsockopt(fd, SOL_SOCKET, SO_RXQ_OVFL, &one, sizeof one);
  if (group_.recv_buf_bytes > 0) setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &group_.recv_buf_bytes, sizeof(int));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  inet_aton(group_.address.c_str(), &addr.sin_addr);
  addr.sin_port = htons(static_cast<uint16_t>(port));
  if (bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    close(fd);
    fail("bind " + group_.address + ":" + std::to_string(port));
  }
  ip_mreq mreq{};
  mreq.imr_multiaddr = addr.sin_addr;
  mreq.imr_interface.s_addr = htonl(INADDR_ANY);
  if (setsockopt(fd, IPPROTO_IP, IP_ADD_MEMBERSHIP, &mreq, sizeof mreq) != 0) {
    close(fd);
    fail("IP_ADD_MEMBERSHIP " + group_.address +
         " (no multicast route? `ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo`)");
  }
  epoll_event ev{};
  ev.events = EPOLLIN;
  ev.data.u64 = pollfds_.size();
  if (epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, fd, &ev) != 0) {
    close(fd);
    fail("epoll_ctl");
  }
  socket_of_port_[port] = pollfds_.size();
  pollfds_.push_back(pollfd{fd, POLLIN, 0});
  ready_.resize(pollfds_.size());
  kernel_drops_seen_.push_back(0);
}

int UdpmReceiver::socketOf(const std::string& channel) const {
  if (!channels_.count(channel)) return -1;
  const auto it = socket_of_port_.find(portForChannel(group_, channel));
  return it == socket_of_port_.end() ? -1 : static_cast<int>(it->second);
}

bool UdpmReceiver::parse(size_t slot, std::string* channel, const uint8_t** data, size_t* size, int64_t* recv_utime) {
  const int i = static_cast<int>(slot);
  const uint8_t* p = batch_->data(i);
  const size_t n = batch_->hdr[i].msg_len;
  if ((batch_->hdr[i].msg_hdr.msg_flags & MSG_TRUNC) != 0 || n < kShortHeader) {
    ++counters_.malformed;
    return false;
  }
  const uint32_t magic = be32(p);
  if (magic == kMagicShort) {
    const size_t len = channelLength(p + kShortHeader, n - kShortHeader);
    if (len == std::string::npos) {
      ++counters_.malformed;
      return false;
    }
    channel->assign(reinterpret_cast<const char*>(p + kShortHeader), len);
    if (!channels_.count(*channel)) {
      ++counters_.other_channels;
      return false;
    }
    *data = p + kShortHeader + len + 1;
    *size = n - kShortHeader - len - 1;
    *recv_utime = batch_->recvUtime(i);
    return true;
  }
  if (magic != kMagicLong || n < kLongHeader) {
    ++counters_.malformed;
    return false;
  }
  // A fragment of a long message.
  const uint32_t seqno = be32(p + 4), total = be32(p + 8), offset = be32(p + 12);
  const uint16_t frag_no = be16(p + 16), frag_count = be16(p + 18);
  const uint8_t* body = p + kLongHeader;
  size_t body_len = n - kLongHeader;
  std::string frag_channel;
  if (frag_no == 0) {
    const size_t len = channelLength(body, body_len);
    if (len == std::string::npos) {
      ++counters_.malformed;
      return false;
    }
    frag_channel.assign(reinterpret_cast<const char*>(body), len);
    body += len + 1;
    body_len -= len + 1;
  }
  if (total > kMaxMessageBytes || frag_count == 0 || frag_no >= frag_count || offset > total ||
      body_len > total - offset) {
    ++counters_.malformed;
    return false;
  }
  // A message is its sender and sequence number. A sender's next message
  // may be read before the rest of this one when it went to another port
  // (the sockets are read one after the other), so a partial message is not
  // given up when its sender's next one starts, only when kMaxPartialMessages
  // newer ones are waiting.
  const sockaddr_in& from = batch_->from[i];
  Fragmented* f = nullptr;
  for (const auto& g : fragments_)
    if (sameSender(g->from, from) && g->seqno == seqno) f = g.get();
  if (f != nullptr && (f->data.size() != total || f->have.size() != frag_count)) {
    ++counters_.malformed;
    return false;
  }
  if (f == nullptr) {
    if (fragments_.size() >= kMaxPartialMessages) {
      counters_.fragments_dropped += fragments_.front()->received;
      fragments_.erase(fragments_.begin());
    }
    auto g = std::make_unique<Fragmented>();
    g->from = from;
    g->seqno = seqno;
    g->data.assign(total, 0);
    g->have.assign(frag_count, false);
    g->recv_utime = batch_->recvUtime(i);
    f = g.get();
    fragments_.push_back(std::move(g));
  }
  if (frag_no == 0) f->channel = frag_channel;
  if (f->have[frag_no]) return false;  // a duplicate
  f->have[frag_no] = true;
  ++f->received;
  std::memcpy(f->data.data() + offset, body, body_len);
  if (f->received < static_cast<int>(f->have.size())) return false;
  // Complete.
  assembled_.swap(f->data);
  *channel = f->channel;
  const int64_t stamp = f->recv_utime;
  fragments_.erase(std::find_if(fragments_.begin(), fragments_.end(), [&](const auto& g) { return g.get() == f; }));
  if (!channels_.count(*channel)) {
    ++counters_.other_channels;
    return false;
  }
  *data = assembled_.data();
  *size = assembled_.size();
  *recv_utime = stamp;
  return true;
}

int UdpmReceiver::readBatch(size_t socket_index) {
  batch_->reset();
  const int n = recvmmsg(pollfds_[socket_index].fd, batch_->hdr, kSlots, MSG_DONTWAIT, nullptr);
  if (n <= 0) return 0;  // EAGAIN: nothing queued (or EINTR: the next drain reads it)
  counters_.datagrams += n;
  const int64_t drops = batch_->kernelDrops(n - 1);
  if (drops > kernel_drops_seen_[socket_index]) {
    counters_.kernel_dropped += drops - kernel_drops_seen_[socket_index];
    kernel_drops_seen_[socket_index] = drops;
  }
  return n;
}

int UdpmReceiver::drain(const Deliver& deliver) {
  int delivered = 0;
  std::string channel;
  const int nready = pollfds_.empty() ? 0 : epoll_wait(epoll_fd_, ready_.data(), static_cast<int>(ready_.size()), 0);
  ready_sockets_.clear();
  for (int r = 0; r < nready; ++r) ready_sockets_.push_back(static_cast<size_t>(ready_[r].data.u64));
  std::sort(ready_sockets_.begin(), ready_sockets_.end());
  for (const size_t s : ready_sockets_) {
    // A full batch means more may be queued: read again until a short one.
    int n;
    do {
      n = readBatch(s);
      for (int i = 0; i < n; ++i) {
        const uint8_t* data = nullptr;
        size_t size = 0;
        int64_t recv_utime = 0;
        if (!parse(static_cast<size_t>(i), &channel, &data, &size, &recv_utime)) continue;
        ++counters_.delivered;
        ++delivered;
        deliver(channel, data, size, recv_utime);
      }
    } while (n == kSlots);
  }
  return delivered;
}

}  // namespace swarm::bridge
