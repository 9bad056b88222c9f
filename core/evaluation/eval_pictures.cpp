#include "core/evaluation/eval_pictures.h"

#include <filesystem>
#include <fstream>
#include <utility>

#include "core/evaluation/filmstrip.h"

namespace motionstyle {
namespace {

// (content, target style): the styles a reader asks about most, on a walk and on a gesture.
const std::pair<const char*, const char*> kDrawn[] = {{"walk", "elderly"},   {"walk", "active"},
                                                      {"walk", "exhausted"}, {"walk", "feminine"},
                                                      {"wave-both-hands", "feminine"}, {"raise-up-both-hands", "active"}};

const PictureClip* find_clip(const std::vector<PictureClip>& clips, const std::string& content,
                             const std::string& style, bool other_style) {
  for (const PictureClip& c : clips) {
    if (c.content == content && (other_style ? c.style != style : c.style == style)) return &c;
  }
  return nullptr;
}

}  // namespace

Result<std::vector<std::string>> write_transfer_pictures(const Stylizer& stylizer, const std::vector<PictureClip>& clips,
                                                         const std::string& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) return Status::Error(dir + ": " + error.message());
  std::vector<std::string> written;
  for (const auto& [content, style] : kDrawn) {
    const PictureClip* source = find_clip(clips, content, "normal", false);
    if (!source || std::string(style) == "normal") source = find_clip(clips, content, style, true);
    const PictureClip* real = find_clip(clips, content, style, false);
    if (!source || !real) continue;
    const MotionInput content_input{*source->clip, {}};
    // The style comes from a different clip than the one drawn as "real" where there is one,
    // so the picture does not show the transfer copying the clip it is compared with.
    const PictureClip* style_clip = real;
    for (const PictureClip& c : clips) {
      if (c.style == style && c.content != content && c.content.find("walk") != std::string::npos) style_clip = &c;
    }
    auto out = stylizer.transfer({content_input, {MotionInput{*style_clip->clip, {}}, ""}, std::nullopt, std::nullopt, {1, 0, 0}, 1});
    if (!out.ok()) return Status::Error(std::string("picture ") + content + "-" + style + ": " + out.message());
    auto drawn = analyse_clip(out.value().clip);
    if (!drawn.ok()) return drawn.status();
    const std::string name = std::string(content) + "-" + style + ".svg";
    std::ofstream file(std::filesystem::path(dir) / name);
    file << filmstrip_svg(std::string(content) + " restyled as " + style,
                          {{"content (" + source->style + ")", source->analysis},
                           {"output (" + std::string(style) + ")", &drawn.value()},
                           {"real " + std::string(style), real->analysis}});
    if (!file) return Status::Error(dir + "/" + name + ": cannot write");
    written.push_back(name);
  }
  return written;
}

}  // namespace motionstyle
