// Base64 (RFC 4648, with padding): glTF files inside JSON bodies and data URIs.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace motionstyle {

std::string base64_encode(std::string_view bytes);
// Empty optional when `text` is not base64 (whitespace between groups is allowed).
std::optional<std::string> base64_decode(std::string_view text);

}  // namespace motionstyle
