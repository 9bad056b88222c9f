// One HTTP request and its response, as the handlers see them. Plain data: the connection
// layer (http_server.h) fills a request and writes the response; handlers never see sockets.
#pragma once

#include <atomic>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace motionstyle::server {

// Header names compare without regard to case (RFC 9110 section 5.1).
struct CaseInsensitiveLess {
  bool operator()(const std::string& a, const std::string& b) const;
};

struct HttpRequest {
  std::string method;   // "GET", "POST", ...
  std::string target;   // As sent: path and query.
  std::string path;     // Percent-decoded path, without the query.
  std::string version;  // "HTTP/1.1" or "HTTP/1.0".
  std::multimap<std::string, std::string, CaseInsensitiveLess> headers;
  // The query string's parameters, percent-decoded. The bytes may be any: whoever reads a
  // parameter checks that it is the text it expects (UTF-8, a number).
  std::multimap<std::string, std::string> params;
  std::string body;  // The whole body, chunked encoding removed.
  std::string remote_addr;
  int remote_port = 0;
  int local_port = 0;
  // Set by the connection layer once the peer has closed its side while the request is being
  // handled: nobody will read the answer. Owned jointly with the connection.
  std::shared_ptr<const std::atomic<bool>> peer_closed;

  // The first value of header `name`, or "" when absent.
  std::string get_header_value(const std::string& name) const;
  bool has_header(const std::string& name) const { return headers.count(name) > 0; }
};

struct HttpResponse {
  int status = 200;
  std::vector<std::pair<std::string, std::string>> headers;  // In order; Content-Length is added on writing.
  std::string body;

  // Replaces any header of that name.
  void set_header(const std::string& name, const std::string& value);
  void set_content(std::string content, const std::string& content_type);
};

// "OK", "Not Found", ... for a status code.
const char* reason_phrase(int status);

// The status line and headers of `response` on the wire, with Content-Length (of its body)
// and Connection; the body follows them.
std::string response_head(const HttpResponse& response, bool keep_alive);

}  // namespace motionstyle::server
