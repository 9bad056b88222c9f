#include "server/connection_probe.h"

#include <dirent.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>

#include <cstdlib>

namespace motionstyle::server {
namespace {

// The numeric host and the port of a socket address, as httplib writes them.
bool address_of(const sockaddr_storage& address, socklen_t length, std::string* host, int* port) {
  char host_text[NI_MAXHOST], port_text[NI_MAXSERV];
  if (getnameinfo(reinterpret_cast<const sockaddr*>(&address), length, host_text, sizeof host_text, port_text,
                  sizeof port_text, NI_NUMERICHOST | NI_NUMERICSERV) != 0) {
    return false;
  }
  *host = host_text;
  *port = std::atoi(port_text);
  return true;
}

int find_connection(int local_port, const std::string& remote_addr, int remote_port) {
  DIR* fds = opendir("/proc/self/fd");
  if (!fds) return -1;
  int found = -1;
  while (dirent* entry = readdir(fds)) {
    const int fd = std::atoi(entry->d_name);
    struct stat info;
    if (entry->d_name[0] == '.' || fstat(fd, &info) != 0 || !S_ISSOCK(info.st_mode)) continue;
    sockaddr_storage local{}, peer{};
    socklen_t local_length = sizeof local, peer_length = sizeof peer;
    if (getsockname(fd, reinterpret_cast<sockaddr*>(&local), &local_length) != 0 ||
        getpeername(fd, reinterpret_cast<sockaddr*>(&peer), &peer_length) != 0) {
      continue;
    }
    std::string local_host, peer_host;
    int local_p = 0, peer_p = 0;
    if (address_of(local, local_length, &local_host, &local_p) && address_of(peer, peer_length, &peer_host, &peer_p) &&
        local_p == local_port && peer_p == remote_port && peer_host == remote_addr) {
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
