#include "core/motion/text_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace motionstyle {
namespace {
constexpr const char* kPartialMarker = ".partial-";
}  // namespace

Result<std::string> read_text_file(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return Status::Error("cannot open " + path);
  file.seekg(0, std::ios::end);
  std::string text(static_cast<size_t>(file.tellg()), '\0');
  file.seekg(0);
  file.read(text.data(), static_cast<std::streamsize>(text.size()));
  return text;
}

Status write_file_atomically(const std::string& path, const std::string& text, bool create_folders) {
  namespace fs = std::filesystem;
  static std::atomic<unsigned> counter{0};
  const fs::path final_path(path);
  std::error_code error;
  if (create_folders && final_path.has_parent_path()) fs::create_directories(final_path.parent_path(), error);
  if (error) return Status::Error(path + ": cannot create its folder: " + error.message());
  const fs::path temp = final_path.parent_path() / ("." + final_path.filename().string() + kPartialMarker +
                                                    std::to_string(getpid()) + "-" + std::to_string(counter++));
  const int fd = open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return Status::Error(path + ": cannot be written");
  size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = write(fd, text.data() + written, text.size() - written);
    if (n <= 0) break;
    written += static_cast<size_t>(n);
  }
  // fsync before rename: after a power cut the final name holds the whole file or nothing.
  const bool ok = written == text.size() && fsync(fd) == 0;
  close(fd);
  if (!ok || std::rename(temp.c_str(), final_path.c_str()) != 0) {
    fs::remove(temp, error);
    return Status::Error(path + ": cannot be written");
  }
  return Status::Ok();
}

bool is_partial_output(const std::string& file_name) {
  return !file_name.empty() && file_name[0] == '.' && file_name.find(kPartialMarker) != std::string::npos;
}

}  // namespace motionstyle
