// Whether the client of a request being served has gone away. cpp-httplib (0.11) gives a
// handler no handle on its connection, so the probe finds the connection's socket among the
// process's open files by its addresses and ports; the socket stays open while the handler
// runs, so what it finds is that request's connection.
#pragma once

#include <functional>
#include <string>

namespace motionstyle::server {

// A check that is true once the peer of the connection (local_port, remote_addr:remote_port)
// has closed or reset it. Cheap to make; each call costs a scan of the open file descriptors,
// so call it once, right before the work it could save.
std::function<bool()> client_gone_probe(int local_port, const std::string& remote_addr, int remote_port);

}  // namespace motionstyle::server
