#include "core/train/style_takes.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "core/motion/bvh.h"

namespace motionstyle {
namespace {

// The middle `seconds` of `clip` (all of it where shorter).
Clip middle_of(const Clip& clip, double seconds) {
  const int frames = std::min(clip.frames, std::max(1, static_cast<int>(std::lround(seconds / clip.frame_time))));
  const int first = (clip.frames - frames) / 2;
  Clip cut = clip;
  cut.frames = frames;
  cut.values.assign(clip.frame(first), clip.frame(first) + static_cast<size_t>(frames) * clip.stride());
  return cut;
}

}  // namespace

Result<std::vector<WrittenTake>> write_style_takes(const DatasetIndex& index, const std::vector<std::string>& styles,
                                                   const std::vector<std::string>& skip, const std::string& out,
                                                   const StyleTakeOptions& options) {
  std::vector<WrittenTake> written;
  for (const std::string& style : styles) {
    if (index.style_index(style) < 0) return Status::Error("the data has no style '" + style + "'");
    const std::filesystem::path folder = std::filesystem::path(out) / style;
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    if (error) return Status::Error("cannot create " + folder.string() + ": " + error.message());
    std::set<std::string> contents;
    for (const ClipEntry& entry : index.clips) {
      if (entry.style != style || split_of(entry.name) != Split::kTrain) continue;
      if (std::count(skip.begin(), skip.end(), entry.name) || contents.count(entry.content)) continue;
      auto clip = read_bvh_file(entry.path);
      if (!clip.ok()) return Status::Error(entry.path + ": " + clip.message());
      if (clip.value().frames * clip.value().frame_time < options.min_seconds) continue;
      contents.insert(entry.content);
      const Clip cut = middle_of(clip.value(), options.seconds);
      const std::string path = (folder / (entry.content + ".bvh")).string();
      if (Status s = write_bvh_file(path, cut, options.decimals); !s.ok()) return s;
      written.push_back({style, entry.name, path, cut.frames});
    }
  }
  return written;
}

}  // namespace motionstyle
