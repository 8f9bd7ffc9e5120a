// POSIX UDP: getaddrinfo for the host, poll() for the wait, MSG_DONTWAIT
// sends. Errors name the endpoint and the system's reason.
#include "mission/mavlink/udp_socket.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>

namespace nadir::mavlink {
namespace {

Error fail(const std::string& url, const std::string& what) {
  return Error{"vehicle link " + url + ": " + what};
}

Expected<sockaddr_in> resolve(const std::string& host, int port, const std::string& url) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(std::uint16_t(port));
  if (host.empty()) {
    a.sin_addr.s_addr = htonl(INADDR_ANY);
    return a;
  }
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  if (const int rc = getaddrinfo(host.c_str(), nullptr, &hints, &found); rc != 0 || !found)
    return fail(url, "cannot resolve host '" + host + "': " + gai_strerror(rc));
  a.sin_addr = reinterpret_cast<sockaddr_in*>(found->ai_addr)->sin_addr;
  freeaddrinfo(found);
  return a;
}

}  // namespace

Expected<UdpEndpoint> parse_udp_url(std::string_view url, UdpMode default_mode) {
  UdpEndpoint e;
  e.url = std::string(url);
  const auto scheme_end = url.find("://");
  if (scheme_end == std::string_view::npos)
    return Error{"vehicle link '" + e.url + "': expected udp://HOST:PORT (or udpin://, udpout://)"};
  const std::string_view scheme = url.substr(0, scheme_end);
  if (scheme == "udp")
    e.mode = default_mode;
  else if (scheme == "udpin")
    e.mode = UdpMode::Listen;
  else if (scheme == "udpout")
    e.mode = UdpMode::Connect;
  else
    return Error{"vehicle link '" + e.url + "': unknown scheme '" + std::string(scheme) +
                 "' (udp, udpin or udpout)"};
  const std::string_view rest = url.substr(scheme_end + 3);
  const auto colon = rest.rfind(':');
  if (colon == std::string_view::npos)
    return Error{"vehicle link '" + e.url + "': no port (expected HOST:PORT)"};
  e.host = std::string(rest.substr(0, colon));
  const std::string_view port = rest.substr(colon + 1);
  const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), e.port);
  // Port 0 (listening only): any free port, as tests want it.
  const int lowest = e.mode == UdpMode::Listen ? 0 : 1;
  if (ec != std::errc() || end != port.data() + port.size() || e.port < lowest || e.port > 65535)
    return Error{"vehicle link '" + e.url + "': port '" + std::string(port) +
                 "' is not a number in " + std::to_string(lowest) + "..65535"};
  if (e.mode == UdpMode::Connect && e.host.empty())
    return Error{"vehicle link '" + e.url + "': sending needs a host"};
  return e;
}

Expected<UdpSocket> UdpSocket::open(const UdpEndpoint& endpoint) {
  UdpSocket s;
  s.fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (s.fd_ < 0) return fail(endpoint.url, std::string("socket: ") + std::strerror(errno));
  if (endpoint.mode == UdpMode::Listen) {
    auto local = resolve(endpoint.host, endpoint.port, endpoint.url);
    if (!local) return local.error();
    const int yes = 1;
    setsockopt(s.fd_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    if (bind(s.fd_, reinterpret_cast<const sockaddr*>(&*local), sizeof(sockaddr_in)) != 0)
      return fail(endpoint.url, "cannot listen on port " + std::to_string(endpoint.port) + ": " +
                                    std::strerror(errno));
  } else {
    auto remote = resolve(endpoint.host, endpoint.port, endpoint.url);
    if (!remote) return remote.error();
    s.peer_ = *remote;
    s.has_peer_ = true;
    s.connect_mode_ = true;
  }
  return s;
}

UdpSocket::UdpSocket(UdpSocket&& o) noexcept
    : fd_(o.fd_), connect_mode_(o.connect_mode_), has_peer_(o.has_peer_), peer_(o.peer_) {
  o.fd_ = -1;
}

UdpSocket& UdpSocket::operator=(UdpSocket&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) close(fd_);
    fd_ = o.fd_;
    connect_mode_ = o.connect_mode_;
    has_peer_ = o.has_peer_;
    peer_ = o.peer_;
    o.fd_ = -1;
  }
  return *this;
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) close(fd_);
}

bool UdpSocket::wait_readable(int timeout_ms) const {
  pollfd p{fd_, POLLIN, 0};
  return poll(&p, 1, timeout_ms) > 0 && (p.revents & POLLIN);
}

bool UdpSocket::receive(std::vector<std::uint8_t>& datagram, int timeout_ms) {
  if (!wait_readable(timeout_ms)) return false;
  datagram.resize(65536);
  sockaddr_in from{};
  socklen_t from_length = sizeof from;
  const ssize_t n = recvfrom(fd_, datagram.data(), datagram.size(), 0,
                             reinterpret_cast<sockaddr*>(&from), &from_length);
  if (n < 0) {
    datagram.clear();
    return false;
  }
  datagram.resize(std::size_t(n));
  // Listening: answer whoever spoke last (a vehicle that restarted comes
  // back from a new port). Sending: keep the endpoint given.
  if (!connect_mode_) {
    peer_ = from;
    has_peer_ = true;
  }
  return true;
}

bool UdpSocket::send(const std::uint8_t* data, std::size_t size) {
  if (!has_peer_ || size == 0) return false;
  const ssize_t n = sendto(fd_, data, size, MSG_DONTWAIT | MSG_NOSIGNAL,
                           reinterpret_cast<const sockaddr*>(&peer_), sizeof peer_);
  return n == ssize_t(size);
}

std::string UdpSocket::peer_text() const {
  if (!has_peer_) return "(no peer yet)";
  char address[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &peer_.sin_addr, address, sizeof address);
  return std::string(address) + ":" + std::to_string(ntohs(peer_.sin_port));
}

int UdpSocket::local_port() const {
  sockaddr_in a{};
  socklen_t length = sizeof a;
  if (getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &length) != 0) return 0;
  return ntohs(a.sin_port);
}

}  // namespace nadir::mavlink
