// The files of the page that tries the service in a browser (web/, built into web/dist by
// scripts/setup.sh), read once at start-up and served from memory. Absent, the server serves
// the API alone.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "core/motion/status.h"

namespace motionstyle::server {

class StaticSite {
 public:
  struct File {
    std::string content;
    std::string content_type;
  };

  // Every regular file under `directory` (links are not followed), at most `max_bytes` in all.
  static Result<std::shared_ptr<const StaticSite>> Load(const std::string& directory, size_t max_bytes = 64u << 20);

  // The file a GET of `path` names ("/" is /index.html), or null.
  const File* find(const std::string& path) const;

 private:
  std::map<std::string, File> files_;  // By URL path, "/index.html".
};

}  // namespace motionstyle::server
