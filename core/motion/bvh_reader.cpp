// BVH parsing. The hierarchy is read token by token; the motion section line by line, since
// BVH stores one frame per line and errors should point at the frame's line.
#include <charconv>
#include <cmath>
#include <string>

#include "core/motion/bvh.h"
#include "core/motion/message_text.h"
#include "core/motion/text_file.h"

namespace motionstyle {
namespace {

// Walks text token by token, counting lines.
class Cursor {
 public:
  explicit Cursor(std::string_view text) : text_(text) {}

  // The next whitespace-separated token, or empty at the end.
  std::string_view next() {
    skip_space();
    const size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    token_line_ = line_;
    return text_.substr(start, pos_ - start);
  }
  // The line of the token last returned by next().
  int token_line() const { return token_line_; }
  int line() const { return line_; }

  // The rest of the current line (after the last token), then moves to the next line.
  bool next_line(std::string_view* out_line, int* out_line_number) {
    if (pos_ >= text_.size()) return false;
    const size_t end = text_.find('\n', pos_);
    const size_t stop = end == std::string_view::npos ? text_.size() : end;
    *out_line = text_.substr(pos_, stop - pos_);
    *out_line_number = line_;
    pos_ = end == std::string_view::npos ? text_.size() : end + 1;
    if (end != std::string_view::npos) ++line_;
    return true;
  }
  // Moves past the end of the current line (used after the header values).
  void finish_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') {
      if (!is_space(text_[pos_])) return;
      ++pos_;
    }
    if (pos_ < text_.size()) { ++pos_; ++line_; }
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }

  std::string_view text_;
  size_t pos_ = 0;
  int line_ = 1;
  int token_line_ = 1;
};


Status error_at(int line, const std::string& reason) {
  return Status::Error("line " + std::to_string(line) + ": " + reason);
}

std::string quoted(std::string_view token) {
  if (token.empty()) return "the end of the file";
  return "'" + quoted_prefix(token) + "'";
}

// Parses a whole token as a finite number.
Status parse_number(std::string_view token, int line, double* out) {
  const char* begin = token.data();
  const char* end = begin + token.size();
  if (!token.empty() && *begin == '+') ++begin;  // from_chars rejects a leading plus.
  const auto [ptr, ec] = std::from_chars(begin, end, *out);
  if (token.empty() || ec != std::errc() || ptr != end) {
    return error_at(line, quoted(token) + " is not a number");
  }
  if (!std::isfinite(*out)) return error_at(line, quoted(token) + " is not a finite number");
  // A kilometre or a million degrees is no pose; such values would overflow kinematics.
  if (std::fabs(*out) > kBvhMaxMagnitude) return error_at(line, quoted(token) + " is out of range");
  return Status::Ok();
}

Status expect(Cursor& cursor, std::string_view wanted) {
  const std::string_view token = cursor.next();
  if (token != wanted) {
    return error_at(cursor.token_line(),
                    "expected '" + std::string(wanted) + "', found " + quoted(token));
  }
  return Status::Ok();
}

Status parse_vec3(Cursor& cursor, Vec3* out) {
  double v[3];
  for (double& x : v) {
    const std::string_view token = cursor.next();
    if (Status s = parse_number(token, cursor.token_line(), &x); !s.ok()) return s;
  }
  *out = {v[0], v[1], v[2]};
  return Status::Ok();
}

Status parse_channels(Cursor& cursor, RawJoint* joint) {
  const std::string_view count_token = cursor.next();
  const int line = cursor.token_line();
  double count = 0;
  if (Status s = parse_number(count_token, line, &count); !s.ok()) return s;
  if (count < 0 || count > 6 || count != std::floor(count)) {
    return error_at(line, "joint " + joint->name + " declares " + std::string(count_token) +
                              " channels; expected 0 to 6");
  }
  for (int i = 0; i < static_cast<int>(count); ++i) {
    const std::string_view name = cursor.next();
    const auto channel = channel_from_name(name);
    if (!channel) return error_at(cursor.token_line(), quoted(name) + " is not a channel name");
    joint->channels.push_back(*channel);
  }
  return Status::Ok();
}

// Parses from after "ROOT"/"JOINT" to the joint's closing brace, children included.
Status parse_hierarchy(Cursor& cursor, RawSkeleton* raw, const BvhLimits& limits) {
  // Stack of open joints; -2 marks an End Site block.
  std::vector<int> open;
  std::string_view keyword = "ROOT";
  while (true) {
    if (keyword == "ROOT" || keyword == "JOINT") {
      const std::string_view name = cursor.next();
      if (name.empty() || name == "{") {
        return error_at(cursor.token_line(), "expected a joint name, found " + quoted(name));
      }
      if (static_cast<int>(raw->joints.size()) >= limits.max_joints) {
        return error_at(cursor.token_line(), "more than " + std::to_string(limits.max_joints) +
                                                 " joints");
      }
      RawJoint joint;
      joint.name = std::string(name);
      joint.parent = open.empty() ? -1 : open.back();
      if (Status s = expect(cursor, "{"); !s.ok()) return s;
      if (Status s = expect(cursor, "OFFSET"); !s.ok()) return s;
      if (Status s = parse_vec3(cursor, &joint.offset); !s.ok()) return s;
      if (Status s = expect(cursor, "CHANNELS"); !s.ok()) return s;
      if (Status s = parse_channels(cursor, &joint); !s.ok()) return s;
      raw->joints.push_back(std::move(joint));
      open.push_back(static_cast<int>(raw->joints.size()) - 1);
    } else if (keyword == "End") {
      if (Status s = expect(cursor, "Site"); !s.ok()) return s;
      if (open.empty() || open.back() < 0) {
        return error_at(cursor.token_line(), "End Site outside a joint");
      }
      if (Status s = expect(cursor, "{"); !s.ok()) return s;
      if (Status s = expect(cursor, "OFFSET"); !s.ok()) return s;
      Vec3 offset;
      if (Status s = parse_vec3(cursor, &offset); !s.ok()) return s;
      if (Status s = expect(cursor, "}"); !s.ok()) return s;
      raw->joints[open.back()].end_site = offset;
    } else if (keyword == "}") {
      open.pop_back();
      if (open.empty()) return Status::Ok();
    } else {
      return error_at(cursor.token_line(),
                      "expected JOINT, End Site or '}', found " + quoted(keyword));
    }
    keyword = cursor.next();
  }
}

// Parses the numbers of one frame line into `out`; `expected` values exactly.
Status parse_frame_line(std::string_view line, int line_number, int frame, int expected,
                        double* out) {
  int count = 0;
  size_t pos = 0;
  while (true) {
    while (pos < line.size() && (line[pos] == ' ' || line[pos] == '\t' || line[pos] == '\r')) ++pos;
    if (pos >= line.size()) break;
    size_t end = pos;
    while (end < line.size() && line[end] != ' ' && line[end] != '\t' && line[end] != '\r') ++end;
    if (count >= expected) {
      // Count the rest so the message says how many there were.
      int total = count;
      for (size_t p = pos; p < line.size();) {
        while (p < line.size() && (line[p] == ' ' || line[p] == '\t' || line[p] == '\r')) ++p;
        if (p >= line.size()) break;
        ++total;
        while (p < line.size() && line[p] != ' ' && line[p] != '\t' && line[p] != '\r') ++p;
      }
      return error_at(line_number, "frame " + std::to_string(frame) + " has " +
                                       std::to_string(total) + " values, expected " +
                                       std::to_string(expected));
    }
    if (Status s = parse_number(line.substr(pos, end - pos), line_number, &out[count]); !s.ok()) {
      return s;
    }
    ++count;
    pos = end;
  }
  if (count != expected) {
    return error_at(line_number, "frame " + std::to_string(frame) + " has " +
                                     std::to_string(count) + " values, expected " +
                                     std::to_string(expected));
  }
  return Status::Ok();
}

bool is_blank(std::string_view line) {
  for (char c : line) {
    if (c != ' ' && c != '\t' && c != '\r') return false;
  }
  return true;
}

}  // namespace

Result<Clip> parse_bvh(std::string_view text, const BvhLimits& limits) {
  Cursor cursor(text);
  if (Status s = expect(cursor, "HIERARCHY"); !s.ok()) return s;
  if (Status s = expect(cursor, "ROOT"); !s.ok()) return s;

  RawSkeleton raw;
  std::string_view keyword = "ROOT";
  while (keyword == "ROOT") {
    if (Status s = parse_hierarchy(cursor, &raw, limits); !s.ok()) return s;
    keyword = cursor.next();
  }
  if (keyword != "MOTION") {
    return error_at(cursor.token_line(), "expected ROOT or MOTION, found " + quoted(keyword));
  }
  auto skeleton = Skeleton::Build(raw);
  if (!skeleton.ok()) return error_at(cursor.token_line(), skeleton.message());

  if (Status s = expect(cursor, "Frames:"); !s.ok()) return s;
  const std::string_view frames_token = cursor.next();
  const int frames_line = cursor.token_line();
  double frames = 0;
  if (Status s = parse_number(frames_token, frames_line, &frames); !s.ok()) return s;
  if (frames < 1 || frames != std::floor(frames)) {
    return error_at(frames_line, "frame count " + quoted(frames_token) +
                                     " is not a positive whole number");
  }
  if (frames > limits.max_frames) {
    return error_at(frames_line, std::string(frames_token) + " frames is more than the limit of " +
                                     std::to_string(limits.max_frames));
  }
  if (Status s = expect(cursor, "Frame"); !s.ok()) return s;
  if (Status s = expect(cursor, "Time:"); !s.ok()) return s;
  const std::string_view time_token = cursor.next();
  const int time_line = cursor.token_line();
  double frame_time = 0;
  if (Status s = parse_number(time_token, time_line, &frame_time); !s.ok()) return s;
  if (frame_time <= 0 || frame_time > 1.0) {
    return error_at(time_line, "frame time " + std::string(time_token) +
                                   " is not between 0 and 1 second");
  }
  cursor.finish_line();

  Clip clip;
  clip.skeleton = std::make_shared<const Skeleton>(std::move(skeleton).value());
  clip.frame_time = frame_time;
  clip.frames = static_cast<int>(frames);
  const int stride = clip.skeleton->channel_count();
  if (static_cast<long>(clip.frames) * stride > limits.max_values) {
    return error_at(frames_line, std::to_string(clip.frames) + " frames of " +
                                     std::to_string(stride) + " channels is more than " +
                                     std::to_string(limits.max_values) + " values");
  }
  clip.values.resize(static_cast<size_t>(clip.frames) * stride);

  int frame = 0;
  std::string_view line;
  int line_number = 0;
  int last_line = cursor.line();
  while (cursor.next_line(&line, &line_number)) {
    last_line = line_number;
    if (is_blank(line)) continue;
    if (frame >= clip.frames) {
      return error_at(line_number, "more frames than the " + std::to_string(clip.frames) +
                                       " declared");
    }
    if (Status s = parse_frame_line(line, line_number, frame, stride, clip.frame(frame));
        !s.ok()) {
      return s;
    }
    ++frame;
  }
  if (frame < clip.frames) {
    return error_at(last_line, "the file ends after " + std::to_string(frame) + " of " +
                                   std::to_string(clip.frames) + " frames");
  }
  return clip;
}

Result<Clip> read_bvh_file(const std::string& path, const BvhLimits& limits) {
  auto text = read_text_file(path);
  if (!text.ok()) return text.status();
  auto clip = parse_bvh(text.value(), limits);
  if (!clip.ok()) return Status::Error(path + ": " + clip.message());
  return clip;
}

}  // namespace motionstyle
