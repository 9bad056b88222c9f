#include "server/cors.h"

#include <algorithm>
#include <cctype>
#include <sstream>

#include "core/motion/message_text.h"

namespace motionstyle::server {
namespace {

constexpr const char* kAllowedHeaders = "Content-Type, Authorization, X-API-Key, X-Request-Id, X-Request-Timeout-Ms";
constexpr const char* kExposedHeaders = "X-Request-Id, X-Motion-Frames, X-Motion-Rig, X-Motion-Up-Axis, Retry-After";
constexpr const char* kMaxAgeSeconds = "600";

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// scheme://host[:port], lower case, without a path: the form browsers send in Origin.
bool well_formed_origin(const std::string& origin) {
  const size_t scheme_end = origin.find("://");
  if (scheme_end == std::string::npos || scheme_end == 0) return false;
  const std::string scheme = origin.substr(0, scheme_end);
  if (scheme != "http" && scheme != "https") return false;
  const std::string authority = origin.substr(scheme_end + 3);
  return !authority.empty() && authority.find('/') == std::string::npos &&
         std::all_of(authority.begin(), authority.end(), [](unsigned char c) { return c > 0x20 && c < 0x7f; });
}

}  // namespace

Result<CorsPolicy> CorsPolicy::Parse(const std::string& setting) {
  CorsPolicy policy;
  std::stringstream in(setting);
  std::string item;
  while (std::getline(in, item, ',')) {
    item.erase(0, item.find_first_not_of(' '));
    item.erase(item.find_last_not_of(' ') + 1);
    if (item.empty()) continue;
    if (item == "*") {
      policy.any_ = true;
      continue;
    }
    while (!item.empty() && item.back() == '/') item.pop_back();
    item = lower(item);
    if (!well_formed_origin(item)) {
      return Status::Error(ErrorCode::kInvalidArgument, "--cors-origins",
                           "--cors-origins: '" + quoted_prefix(item) + "' is not an origin (scheme://host[:port]) or *");
    }
    policy.origins_.push_back(item);
  }
  return policy;
}

bool CorsPolicy::allowed_origin(const std::string& origin) const {
  return any_ || std::find(origins_.begin(), origins_.end(), lower(origin)) != origins_.end();
}

bool CorsPolicy::allows(const HttpRequest& request) const {
  const std::string origin = request.get_header_value("Origin");
  if (origin.empty()) return true;
  const std::string host = request.get_header_value("Host");
  const std::string own = lower(origin);
  if (!host.empty() && (own == "http://" + lower(host) || own == "https://" + lower(host))) return true;
  return allowed_origin(origin);
}

void CorsPolicy::add_response_headers(const HttpRequest& request, HttpResponse& response) const {
  const std::string origin = request.get_header_value("Origin");
  if (!enabled() || origin.empty() || !allowed_origin(origin)) return;
  response.set_header("Access-Control-Allow-Origin", origin);
  response.set_header("Access-Control-Expose-Headers", kExposedHeaders);
  response.set_header("Vary", "Origin");
}

void CorsPolicy::answer_preflight(const HttpRequest& request, const std::string& methods, HttpResponse& response) const {
  response.status = 204;
  response.set_header("Access-Control-Allow-Methods", methods + ", OPTIONS");
  response.set_header("Access-Control-Allow-Headers", kAllowedHeaders);
  response.set_header("Access-Control-Max-Age", kMaxAgeSeconds);
  add_response_headers(request, response);
}

bool is_preflight(const HttpRequest& request) {
  return request.method == "OPTIONS" && request.has_header("Access-Control-Request-Method");
}

}  // namespace motionstyle::server
