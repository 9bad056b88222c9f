// The bodies of the server's fuzz targets, shared by the libFuzzer programs (under ASan and
// UBSan) and by the test that replays their committed corpora. Each takes any bytes and must
// never crash, hang, throw anything but ApiError, or break the invariants it checks (a broken
// invariant traps, so the fuzzer keeps the input).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/motion/gltf.h"
#include "server/http_parser.h"
#include "server/json_fields.h"
#include "server/request_headers.h"
#include "server/request_parsing.h"

namespace motionstyle::fuzz {

inline void check(bool condition) {
  if (!condition) __builtin_trap();
}

// An error must be short whatever the input (its message quotes input only in part).
inline void check_error(const server::ApiError& e) {
  check(std::string_view(e.what()).size() < 4096 && e.field.size() < 4096);
}

// The glTF reader (a .glb or a .gltf): every refusal says why, and what it reads writes back
// into the file (or is refused, saying why) and reads again on the same skeleton.
inline void fuzz_gltf(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  // Small limits keep each run fast; the code paths are the same as with the defaults.
  BvhLimits limits;
  limits.max_frames = 2000;
  limits.max_values = 200000;
  auto clip = parse_gltf(bytes, limits);
  if (!clip.ok()) return check(!clip.message().empty());
  const Clip& c = clip.value().clip;
  check(c.values.size() == static_cast<size_t>(c.frames) * c.stride());
  auto answer = write_gltf_answer(*clip.value().source, c);
  if (!answer.ok()) return check(!answer.message().empty());
  auto again = parse_gltf(answer.value(), limits);
  check(again.ok() && again.value().clip.skeleton->joint_count() == c.skeleton->joint_count());
}

// The HTTP request parser, fed in pieces whose sizes the first bytes choose.
inline void fuzz_http_request(const uint8_t* data, size_t size) {
  if (size < 1) return;
  server::HttpLimits limits;
  limits.max_header_bytes = 2048;
  limits.max_body_bytes = 4096;
  limits.max_header_count = 20;
  server::HttpRequestParser parser(limits);
  const size_t piece = 1 + data[0] % 64;
  std::string_view rest(reinterpret_cast<const char*>(data + 1), size - 1);
  int requests = 0;
  while (!rest.empty() && !parser.failed()) {
    const std::string_view part = rest.substr(0, piece);
    const size_t used = parser.feed(part);
    check(used <= part.size());
    check(parser.request().body.size() <= limits.max_body_bytes);
    if (parser.done()) {
      const server::HttpRequest r = parser.take();
      check(!r.method.empty() && !r.version.empty());
      ++requests;
    } else if (!parser.failed()) {
      check(used == part.size());  // Short of a whole request, it takes all it is given.
    }
    rest.remove_prefix(used);
  }
  check(requests <= static_cast<int>(size));
}

// A JSON request body for the endpoint the first byte picks, read as the service reads it.
inline void fuzz_request_body(const uint8_t* data, size_t size) {
  if (size < 1) return;
  const std::string body(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    const nlohmann::json j = server::parse_body(body);
    switch (data[0] % 5) {
      case 0: server::parse_transfer(j); break;
      case 1: server::parse_project(j); break;
      case 2: server::parse_interpolate(j); break;
      case 3: server::parse_edit_contacts(j); break;
      default: server::parse_metrics(j, {"elderly", "normal"}); break;
    }
  } catch (const server::ApiError& e) {
    check_error(e);
  }
}

// A query string (and the two headers the service reads) as a BVH-body request carries them.
inline void fuzz_query_and_headers(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const size_t newline = text.find('\n');
  const std::string query(text.substr(0, newline));
  const std::string header(newline == std::string_view::npos ? "" : text.substr(newline + 1));
  server::QueryParams params;
  if (!server::parse_query(query, params)) return;
  for (auto build : {&server::transfer_body_from_query, &server::project_body_from_query}) {
    try {
      const nlohmann::json body = build(params, "HIERARCHY\n", false);
      try {
        build == &server::transfer_body_from_query ? (void)server::parse_transfer(body) : (void)server::parse_project(body);
      } catch (const server::ApiError& e) {
        check_error(e);
      }
    } catch (const server::ApiError& e) {
      check_error(e);
    }
  }
  try {
    const int ms = server::request_timeout_ms(header, 60000);
    check(ms > 0 && ms <= 60000);
  } catch (const server::ApiError& e) {
    check_error(e);
  }
  if (server::usable_request_id(header)) check(header.size() <= 128);
}

}  // namespace motionstyle::fuzz
