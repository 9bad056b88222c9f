// The request headers the service reads, parsed strictly: a malformed value is a 400 that
// names the header, never a silent default. Pure, for the fuzz targets as well.
#pragma once

#include <string>

#include "server/api_error.h"

namespace motionstyle::server {

// An id the client chose may be echoed only if it is 1 to 128 visible ASCII characters.
bool usable_request_id(const std::string& id);

// The request's deadline in ms from X-Request-Timeout-Ms ("" when absent): the header can only
// lower `server_default_ms`. Throws ApiError (400) for a value that is not a positive integer.
int request_timeout_ms(const std::string& header, int server_default_ms);

}  // namespace motionstyle::server
