// Cross-origin access for web tools calling the API from a page on another origin (CORS,
// https://fetch.spec.whatwg.org/#http-cors-protocol). Off unless configured: then a request
// carrying an Origin other than the server's own is refused (403) before anything runs, so
// that a page elsewhere cannot make the server compute for it even where the browser would
// hide the answer.
#pragma once

#include <string>
#include <vector>

#include "core/motion/status.h"
#include "server/http_message.h"

namespace motionstyle::server {

class CorsPolicy {
 public:
  // "" (off), "*" (any origin), or a comma-separated list of origins: scheme://host[:port].
  static Result<CorsPolicy> Parse(const std::string& setting);

  bool enabled() const { return any_ || !origins_.empty(); }
  // Whether a request from `origin` may be served: its own origin (the Host it was sent to),
  // or one the policy allows. A request without Origin (not from a browser page) always may.
  bool allows(const HttpRequest& request) const;
  // Adds the headers an answer to `request` needs for the page to read it (none when the
  // request has no Origin or the policy is off).
  void add_response_headers(const HttpRequest& request, HttpResponse& response) const;
  // Fills the answer to a preflight (OPTIONS with Access-Control-Request-Method) for a route
  // that takes `methods` (e.g. "POST").
  void answer_preflight(const HttpRequest& request, const std::string& methods, HttpResponse& response) const;

 private:
  bool allowed_origin(const std::string& origin) const;
  bool any_ = false;
  std::vector<std::string> origins_;
};

// True for an OPTIONS request that is a CORS preflight.
bool is_preflight(const HttpRequest& request);

}  // namespace motionstyle::server
