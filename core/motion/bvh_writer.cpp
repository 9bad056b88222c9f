#include <charconv>
#include <cstdio>
#include <functional>

#include "core/motion/text_file.h"
#include "core/motion/bvh.h"

namespace motionstyle {
namespace {

// Offsets keep nine significant digits so they survive a round trip unchanged.
void append_offset(std::string& out, const Vec3& v) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "OFFSET %.9g %.9g %.9g\n", v.x, v.y, v.z);
  out += buffer;
}

void append_value(std::string& out, double v, int decimals) {
  char buffer[64];
  // Fixed decimals: with six, channel values come back within 5e-7 of what was written. Huge
  // magnitudes (which the reader refuses anyway) would not fit fixed notation, so they go out
  // in full.
  auto result = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed, decimals);
  if (result.ec != std::errc()) {
    result = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 17);
  }
  out.append(buffer, result.ptr);
}

}  // namespace

std::string format_bvh(const Clip& clip, int decimals) {
  const Skeleton& skeleton = *clip.skeleton;
  std::string out = "HIERARCHY\n";
  std::function<void(int, int)> write_joint = [&](int j, int depth) {
    const Skeleton::Joint& joint = skeleton.joint(j);
    const std::string indent(depth, '\t');
    out += indent + (joint.parent == -1 ? "ROOT " : "JOINT ") + joint.name + "\n";
    out += indent + "{\n";
    out += indent + "\t";
    append_offset(out, joint.offset);
    out += indent + "\tCHANNELS " + std::to_string(joint.channels.size());
    for (Channel c : joint.channels) {
      out += ' ';
      out += channel_name(c);
    }
    out += '\n';
    for (int child : skeleton.children(j)) write_joint(child, depth + 1);
    if (joint.end_site) {
      out += indent + "\tEnd Site\n" + indent + "\t{\n" + indent + "\t\t";
      append_offset(out, *joint.end_site);
      out += indent + "\t}\n";
    }
    out += indent + "}\n";
  };
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    if (skeleton.joint(j).parent == -1) write_joint(j, 0);
  }
  char header[96];
  std::snprintf(header, sizeof header, "MOTION\nFrames: %d\nFrame Time: %.9g\n", clip.frames,
                clip.frame_time);
  out += header;
  out.reserve(out.size() + static_cast<size_t>(clip.frames) * clip.stride() * 12);
  for (int f = 0; f < clip.frames; ++f) {
    const double* row = clip.frame(f);
    for (int c = 0; c < clip.stride(); ++c) {
      if (c) out += ' ';
      append_value(out, row[c], decimals);
    }
    out += '\n';
  }
  return out;
}

Status write_bvh_file(const std::string& path, const Clip& clip, int decimals) {
  return write_file_atomically(path, format_bvh(clip, decimals));
}

}  // namespace motionstyle
