// Input quoted in error messages: cut to a short prefix and made printable, so that a message
// never grows with a hostile input and is always valid UTF-8 (JSON bodies and logs carry it).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace motionstyle {

// `text` with bytes outside printable ASCII written as \xHH, cut after `max_bytes` input
// bytes with "..." appended.
std::string quoted_prefix(std::string_view text, size_t max_bytes = 40);

// True when `text` is well-formed UTF-8 (no overlong forms, no surrogates).
bool is_valid_utf8(std::string_view text);

}  // namespace motionstyle
