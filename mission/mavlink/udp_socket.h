// The UDP transport of the MAVLink link (POSIX sockets, IPv4, non-blocking).
// Endpoints are written as ground stations and autopilots write them:
//   udpin://HOST:PORT   listen on HOST:PORT (QGroundControl listens on
//                       0.0.0.0:14550); replies go to whoever sent last
//   udpout://HOST:PORT  send to HOST:PORT (an autopilot or router listening)
//   udp://HOST:PORT     the role's default: a ground station listens, the
//                       simulated vehicle sends (so the two meet on one URL)
//   udp://:PORT         listen on every interface
#pragma once

#include <netinet/in.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/common/expected.h"

namespace nadir::mavlink {

enum class UdpMode { Listen, Connect };

struct UdpEndpoint {
  UdpMode mode = UdpMode::Listen;
  std::string host;  // empty: every interface (listen only)
  int port = 0;
  std::string url;  // as given
};

// "udp://127.0.0.1:14550" with the role's default mode; a clear one-line
// error for anything else.
Expected<UdpEndpoint> parse_udp_url(std::string_view url, UdpMode default_mode);

class UdpSocket {
 public:
  static Expected<UdpSocket> open(const UdpEndpoint& endpoint);
  UdpSocket(UdpSocket&& other) noexcept;
  UdpSocket& operator=(UdpSocket&& other) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;
  ~UdpSocket();

  // Waits at most timeout_ms for a datagram to arrive (reads nothing).
  bool wait_readable(int timeout_ms) const;
  // Waits at most timeout_ms (0: just looks) for one datagram. Not to be
  // called while another thread sends (it learns the peer).
  bool receive(std::vector<std::uint8_t>& datagram, int timeout_ms);
  // To the peer: the endpoint (connect), or the last sender (listen). False
  // when there is no peer yet or the datagram could not go out; never blocks.
  bool send(const std::uint8_t* data, std::size_t size);
  bool has_peer() const { return has_peer_; }
  std::string peer_text() const;
  int local_port() const;

 private:
  UdpSocket() = default;
  int fd_ = -1;
  bool connect_mode_ = false;
  bool has_peer_ = false;
  sockaddr_in peer_{};
};

}  // namespace nadir::mavlink
