#include "server/connection_probe.h"

#include <arpa/inet.h>
#include <dirent.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>

#include <cstdlib>

namespace motionstyle::server {
namespace {

int port_of(const sockaddr_storage& address) {
  if (address.ss_family == AF_INET) return ntohs(reinterpret_cast<const sockaddr_in&>(address).sin_port);
  if (address.ss_family == AF_INET6) return ntohs(reinterpret_cast<const sockaddr_in6&>(address).sin6_port);
  return -1;
}

// The numeric host of a socket address, as httplib writes it.
std::string host_of(const sockaddr_storage& address, socklen_t length) {
  char host[NI_MAXHOST];
  if (getnameinfo(reinterpret_cast<const sockaddr*>(&address), length, host, sizeof host, nullptr, 0, NI_NUMERICHOST) != 0) {
    return "";
  }
  return host;
}

// Ports are compared first, straight from the addresses: the name lookup only runs for the one
// candidate, since this runs on a worker right before compute.
int find_connection(int local_port, const std::string& remote_addr, int remote_port) {
  DIR* fds = opendir("/proc/self/fd");
  if (!fds) return -1;
  int found = -1;
  while (dirent* entry = readdir(fds)) {
    if (entry->d_name[0] == '.') continue;
    const int fd = std::atoi(entry->d_name);
    sockaddr_storage peer{}, local{};
    socklen_t peer_length = sizeof peer, local_length = sizeof local;
    if (getpeername(fd, reinterpret_cast<sockaddr*>(&peer), &peer_length) != 0 || port_of(peer) != remote_port) continue;
    if (getsockname(fd, reinterpret_cast<sockaddr*>(&local), &local_length) != 0 || port_of(local) != local_port) continue;
    if (host_of(peer, peer_length) == remote_addr) {
      found = fd;
      break;
    }
  }
  closedir(fds);
  return found;
}

}  // namespace

std::function<bool()> client_gone_probe(int local_port, const std::string& remote_addr, int remote_port) {
  return [=] {
    const int fd = find_connection(local_port, remote_addr, remote_port);
    if (fd < 0) return false;  // Not found: assume the client is there rather than drop its work.
    pollfd p{fd, POLLRDHUP, 0};
    // A peer that closed its end shows as RDHUP (FIN) or HUP/ERR (reset); data it sent next
    // on a kept-alive connection (a pipelined request) is not a close.
    return poll(&p, 1, 0) > 0 && (p.revents & (POLLRDHUP | POLLHUP | POLLERR)) != 0;
  };
}

}  // namespace motionstyle::server
