#include "server/static_site.h"

#include <filesystem>

#include "core/motion/text_file.h"

namespace motionstyle::server {
namespace {

namespace fs = std::filesystem;

std::string content_type_of(const fs::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json" || ext == ".map") return "application/json";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".png") return "image/png";
  if (ext == ".bvh" || ext == ".txt" || ext == ".md") return "text/plain; charset=utf-8";
  if (ext == ".yaml") return "application/yaml";
  if (ext == ".wasm") return "application/wasm";  // The page's Draco decoder.
  return "application/octet-stream";
}

}  // namespace

Result<std::shared_ptr<const StaticSite>> StaticSite::Load(const std::string& directory, size_t max_bytes) {
  std::error_code error;
  if (!fs::is_directory(directory, error)) return Status::Error(directory + " is not a folder");
  auto site = std::make_shared<StaticSite>();
  size_t total = 0;
  for (auto it = fs::recursive_directory_iterator(directory, error); !error && it != fs::recursive_directory_iterator();
       it.increment(error)) {
    if (!it->is_regular_file() || it->is_symlink()) continue;
    auto text = read_text_file(it->path().string());
    if (!text.ok()) return text.status();
    total += text.value().size();
    if (total > max_bytes) return Status::Error(directory + " holds more than " + std::to_string(max_bytes >> 20) + " MiB");
    const std::string url = "/" + fs::relative(it->path(), directory).generic_string();
    site->files_[url] = {std::move(text.value()), content_type_of(it->path())};
  }
  if (error) return Status::Error(directory + ": " + error.message());
  return std::shared_ptr<const StaticSite>(std::move(site));
}

const StaticSite::File* StaticSite::find(const std::string& path) const {
  const auto it = files_.find(path == "/" ? "/index.html" : path);
  return it == files_.end() ? nullptr : &it->second;
}

}  // namespace motionstyle::server
