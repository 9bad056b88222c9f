// The glTF reader. It reads the file's own JSON (nlohmann) and only the parts an animation needs:
// nodes, skins, animations, and the accessors, buffer views and buffers those use. A general
// loader (tinygltf) validates every mesh and buffer as it loads, so a mesh compressed with
// KHR_draco_mesh_compression (accessors without buffer views) or EXT_meshopt_compression (a
// fallback buffer without data) failed the whole read although the animation never touches it.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <set>

#include "core/motion/base64.h"
#include "core/motion/gltf_document.h"
#include "core/motion/message_text.h"
#include "core/motion/rig_presets.h"
#include "core/motion/rotation.h"

namespace motionstyle {
namespace {

using nlohmann::json;

constexpr uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr uint32_t kJsonChunk = 0x4E4F534A;
constexpr uint32_t kBinChunk = 0x004E4942;

uint32_t read_u32(std::string_view bytes, size_t at) {
  uint32_t v = 0;
  std::memcpy(&v, bytes.data() + at, 4);
  return v;
}

// The JSON text and BIN chunk of a GLB.
Status split_glb(std::string_view bytes, std::string* json_text, std::string* binary) {
  if (bytes.size() < 20 || read_u32(bytes, 4) != 2) return Status::Error("not a glTF 2.0 binary file");
  size_t at = 12;
  const size_t end = std::min<size_t>(bytes.size(), read_u32(bytes, 8));
  while (at + 8 <= end) {
    const uint32_t length = read_u32(bytes, at), type = read_u32(bytes, at + 4);
    if (length > end - at - 8) return Status::Error("a chunk of the GLB runs past its end");
    if (type == kJsonChunk && json_text->empty()) json_text->assign(bytes.substr(at + 8, length));
    if (type == kBinChunk && binary->empty()) binary->assign(bytes.substr(at + 8, length));
    at += 8 + length;
  }
  if (json_text->empty()) return Status::Error("the GLB has no JSON chunk");
  return Status::Ok();
}

// ---- Fields of the document, checked as they are read (a wrong type is an error, not a default).

// A whole number field (an index, count or offset) of `object`: false when it is there but not a
// whole number in [0, 2^31); `*out` is left as it was when the field is absent.
bool whole_field(const json& object, const char* key, long long* out) {
  const auto it = object.find(key);
  if (it == object.end()) return true;
  if (!it->is_number_integer()) return false;
  const long long v = it->is_number_unsigned() ? static_cast<long long>(std::min<uint64_t>(it->get<uint64_t>(), 1ull << 40))
                                               : it->get<long long>();
  if (v < 0 || v >= (1ll << 31)) return false;
  *out = v;
  return true;
}

// A list of `count` numbers: false when the field is there but is not one.
bool numbers_field(const json& object, const char* key, size_t count, std::vector<double>* out) {
  const auto it = object.find(key);
  if (it == object.end()) return true;
  if (!it->is_array() || it->size() != count) return false;
  out->clear();
  for (const json& v : *it) {
    if (!v.is_number()) return false;
    out->push_back(v.get<double>());
  }
  return true;
}

std::string string_field(const json& object, const char* key) {
  const auto it = object.find(key);
  return it != object.end() && it->is_string() ? it->get<std::string>() : std::string();
}

// The document's list `key` (null when absent).
const json& list_of(const json& document, const char* key) {
  static const json kNone;
  const auto it = document.find(key);
  return it == document.end() ? kNone : *it;
}

size_t list_size(const json& document, const char* key) {
  const json& list = list_of(document, key);
  return list.is_array() ? list.size() : 0;
}

// ---- Buffers and accessors: only those the rig and its animation use are decoded.

class BufferData {
 public:
  BufferData(const json& document, std::string_view bin_chunk, bool glb)
      : document_(document), bin_chunk_(bin_chunk), glb_(glb) {}

  // The bytes of buffer `index`, decoded on first use; the reason when there are none.
  Result<std::string_view> bytes(long long index) {
    const json& buffers = list_of(document_, "buffers");
    if (index < 0 || !buffers.is_array() || index >= static_cast<long long>(buffers.size()) || !buffers[index].is_object()) {
      return Status::Error("buffer " + std::to_string(index) + " does not exist");
    }
    const auto known = decoded_.find(index);
    if (known != decoded_.end()) return std::string_view(known->second);
    const json& buffer = buffers[index];
    if (!buffer.contains("uri")) {
      if (glb_ && index == 0) return bin_chunk_;
      return Status::Error("buffer " + std::to_string(index) + " holds no data (no \"uri\", and not the GLB's BIN chunk)");
    }
    const std::string uri = string_field(buffer, "uri");
    const size_t comma = uri.find(',');
    if (uri.rfind("data:", 0) != 0 || comma == std::string::npos) {
      return Status::Error("external file '" + quoted_prefix(uri) + "': send a .glb, or a .gltf with its data embedded as data URIs");
    }
    const std::string_view header = std::string_view(uri).substr(0, comma);
    auto data = header.size() >= 12 && header.substr(header.size() - 7) == ";base64"
                    ? base64_decode(std::string_view(uri).substr(comma + 1))
                    : std::nullopt;
    if (!data) return Status::Error("buffer " + std::to_string(index) + ": its data URI is not base64");
    return std::string_view(decoded_.emplace(index, std::move(*data)).first->second);
  }

 private:
  const json& document_;
  std::string_view bin_chunk_;
  bool glb_;
  std::map<long long, std::string> decoded_;
};

int components_of(const std::string& type) {
  static const std::map<std::string, int> kComponents = {{"SCALAR", 1}, {"VEC2", 2},  {"VEC3", 3},  {"VEC4", 4},
                                                         {"MAT2", 4},   {"MAT3", 9}, {"MAT4", 16}};
  const auto it = kComponents.find(type);
  return it == kComponents.end() ? 0 : it->second;
}

// An accessor's values as floats, checked against its buffer.
Result<std::vector<float>> accessor_floats(const json& document, BufferData* buffers, long long index, int components) {
  const std::string name = "accessor " + std::to_string(index);
  const json& accessors = list_of(document, "accessors");
  if (index < 0 || !accessors.is_array() || index >= static_cast<long long>(accessors.size()) || !accessors[index].is_object()) {
    return Status::Error("an accessor index is out of range");
  }
  const json& a = accessors[index];
  long long view_index = -1, component_type = 0, count = 0, offset = 0;
  if (!whole_field(a, "bufferView", &view_index) || !whole_field(a, "componentType", &component_type) ||
      !whole_field(a, "count", &count) || !whole_field(a, "byteOffset", &offset)) {
    return Status::Error(name + " is malformed");
  }
  if (view_index < 0) return Status::Error(name + " has no buffer view (sparse or compressed accessors are not read)");
  const json& views = list_of(document, "bufferViews");
  if (!views.is_array() || view_index >= static_cast<long long>(views.size()) || !views[view_index].is_object()) {
    return Status::Error(name + " names a buffer view that does not exist");
  }
  const json& view = views[view_index];
  long long buffer = -1, view_offset = 0, view_length = -1, stride = 0;
  if (!whole_field(view, "buffer", &buffer) || !whole_field(view, "byteOffset", &view_offset) ||
      !whole_field(view, "byteLength", &view_length) || !whole_field(view, "byteStride", &stride) || view_length < 0) {
    return Status::Error("buffer view " + std::to_string(view_index) + " is malformed");
  }
  auto data = buffers->bytes(buffer);
  if (!data.ok()) {
    // EXT_meshopt_compression (gltfpack) keeps the compressed data elsewhere; the view's own
    // buffer is a fallback that may hold nothing.
    const json& extensions = view.value("extensions", json::object());
    for (const char* meshopt : {"EXT_meshopt_compression", "KHR_meshopt_compression"}) {
      if (extensions.is_object() && extensions.contains(meshopt)) {
        return Status::Error(name + " is compressed with " + std::string(meshopt) + ", which is not read (" + data.message() + ")");
      }
    }
    return Status::Error(name + ": " + data.message());
  }
  const int type_components = components_of(string_field(a, "type"));
  if (type_components != components) {
    return Status::Error(name + " has " + std::to_string(type_components) + " components, animation needs " + std::to_string(components));
  }
  const int size = component_type == 5126 ? 4 : component_type == 5122 || component_type == 5123 ? 2
                                           : component_type == 5120 || component_type == 5121 ? 1 : 0;
  const bool normalized = a.value("normalized", false) == true;
  if (size == 0 || (size != 4 && !normalized)) return Status::Error(name + ": animation data must be floats or normalised integers");
  const long long element = static_cast<long long>(size) * components;
  const long long step = stride ? stride : element;
  const std::string_view bytes = data.value();
  if (count == 0 || step < element || view_offset + view_length > static_cast<long long>(bytes.size()) ||
      offset + (count - 1) * step + element > view_length) {
    return Status::Error(name + " runs past its buffer");
  }
  std::vector<float> out(static_cast<size_t>(count) * components);
  const unsigned char* base = reinterpret_cast<const unsigned char*>(bytes.data()) + view_offset + offset;
  for (long long i = 0; i < count; ++i) {
    const unsigned char* p = base + i * step;
    for (int c = 0; c < components; ++c) {
      float v = 0;
      switch (component_type) {
        case 5126: std::memcpy(&v, p + 4 * c, 4); break;
        case 5122: { int16_t s; std::memcpy(&s, p + 2 * c, 2); v = std::max(s / 32767.0f, -1.0f); break; }
        case 5123: { uint16_t s; std::memcpy(&s, p + 2 * c, 2); v = s / 65535.0f; break; }
        case 5120: v = std::max(static_cast<int8_t>(p[c]) / 127.0f, -1.0f); break;
        default: v = p[c] / 255.0f; break;
      }
      if (!std::isfinite(v) || std::fabs(v) > kBvhMaxMagnitude) {
        return Status::Error(name + " holds a value that is not a finite number of magnitude at most 1e6");
      }
      out[static_cast<size_t>(i) * components + c] = v;
    }
  }
  return out;
}

// ---- Nodes.

struct Node {
  std::string name;
  std::vector<int> children;
  NodeTransform rest;  // Its own TRS (or matrix).
};

Result<NodeTransform> node_transform(const json& node, const std::string& name) {
  NodeTransform t;
  std::vector<double> m, translation, rotation, scale;
  if (!numbers_field(node, "matrix", 16, &m) || !numbers_field(node, "translation", 3, &translation) ||
      !numbers_field(node, "rotation", 4, &rotation) || !numbers_field(node, "scale", 3, &scale)) {
    return Status::Error(name + ": a transform of the wrong size or not of numbers");
  }
  if (m.size() == 16) {  // Column-major.
    const Vec3 x{m[0], m[1], m[2]}, y{m[4], m[5], m[6]}, z{m[8], m[9], m[10]};
    t.scale = (length(x) + length(y) + length(z)) / 3;
    Mat3 r;
    for (int row = 0; row < 3; ++row) {
      r(row, 0) = m[row] / length(x);
      r(row, 1) = m[4 + row] / length(y);
      r(row, 2) = m[8 + row] / length(z);
    }
    t.rotation = normalized(quat_from_matrix(r));
    t.translation = {m[12], m[13], m[14]};
    return t;
  }
  if (translation.size() == 3) t.translation = {translation[0], translation[1], translation[2]};
  if (rotation.size() == 4) {
    const Quat q{rotation[3], rotation[0], rotation[1], rotation[2]};
    // A zero quaternion stays unnormalised (NaN-free), and usable() refuses it.
    t.rotation = dot(q, q) > 1e-12 ? normalized(q) : q;
  }
  if (scale.size() == 3) t.scale = (scale[0] + scale[1] + scale[2]) / 3;
  return t;
}

// A node transform the maths can take: finite, within the BVH reader's bounds, a scale that can
// be inverted, a rotation that is one.
bool usable(const NodeTransform& t) {
  const double values[] = {t.translation.x, t.translation.y, t.translation.z, t.rotation.w, t.rotation.x,
                           t.rotation.y,    t.rotation.z,    t.scale};
  for (const double v : values) {
    if (!std::isfinite(v) || std::fabs(v) > kBvhMaxMagnitude) return false;
  }
  // Scales of 0.01 (a rig in centimetres under a scene in metres) and 100 are common; far past
  // them the inverse transforms an answer needs leave the numbers' range.
  return t.scale >= 1e-3 && t.scale <= 1e3 && std::fabs(dot(t.rotation, t.rotation) - 1.0) < 1e-6;
}

Result<std::vector<Node>> read_nodes(const json& document) {
  const json& list = list_of(document, "nodes");
  if (!list.is_null() && !list.is_array()) return Status::Error("the glTF's \"nodes\" is not a list");
  std::vector<Node> nodes;
  for (size_t n = 0; n < list_size(document, "nodes"); ++n) {
    const std::string name = "node " + std::to_string(n);
    if (!list[n].is_object()) return Status::Error(name + " is not an object");
    Node node;
    node.name = string_field(list[n], "name");
    const json& children = list[n].value("children", json::array());
    if (!children.is_array()) return Status::Error(name + ": \"children\" is not a list");
    for (const json& c : children) {
      if (!c.is_number_integer() || c.get<long long>() < 0 || c.get<long long>() >= static_cast<long long>(list.size())) {
        return Status::Error("the glTF's node tree is malformed");
      }
      node.children.push_back(c.get<int>());
    }
    auto rest = node_transform(list[n], name);
    if (!rest.ok()) return rest.status();
    if (!usable(rest.value())) return Status::Error(name + " has a transform that is not finite, not invertible or too large");
    node.rest = rest.value();
    nodes.push_back(std::move(node));
  }
  return nodes;
}

// ---- Animations.

struct Sampler {
  long long input = -1, output = -1;
  std::string interpolation = "LINEAR";
};

struct AnimationChannel {
  long long sampler = -1, node = -1;
  std::string path;
};

struct Animation {
  std::vector<Sampler> samplers;
  std::vector<AnimationChannel> channels;  // Those that target a node (not KHR_animation_pointer's).
};

// The channels of animation `index` that target nodes, without checking their samplers: for
// choosing the animation and the rig, where an animation that is not read may be broken.
std::vector<AnimationChannel> channel_targets(const json& document, size_t index) {
  std::vector<AnimationChannel> out;
  const json& animation = list_of(document, "animations")[index];
  if (!animation.is_object()) return out;
  const json& channels = animation.value("channels", json());
  if (!channels.is_array()) return out;
  for (const json& c : channels) {
    if (!c.is_object() || !c.contains("target") || !c["target"].is_object()) continue;
    AnimationChannel channel;
    if (!whole_field(c["target"], "node", &channel.node) || !whole_field(c, "sampler", &channel.sampler)) continue;
    channel.path = string_field(c["target"], "path");
    if (channel.node >= 0) out.push_back(channel);
  }
  return out;
}

Result<Animation> read_animation(const json& document, size_t index) {
  const json& a = list_of(document, "animations")[index];
  if (!a.is_object()) return Status::Error("it is not an object");
  Animation animation;
  const json& samplers = a.value("samplers", json::array());
  const json& channels = a.value("channels", json::array());
  if (!samplers.is_array() || !channels.is_array()) return Status::Error("its samplers or channels are not lists");
  for (const json& s : samplers) {
    Sampler sampler;
    if (!s.is_object() || !whole_field(s, "input", &sampler.input) || !whole_field(s, "output", &sampler.output)) {
      return Status::Error("a sampler is malformed");
    }
    if (s.contains("interpolation")) {
      if (!s["interpolation"].is_string()) return Status::Error("a sampler's interpolation is not a string");
      sampler.interpolation = s["interpolation"].get<std::string>();
    }
    animation.samplers.push_back(sampler);
  }
  for (const json& c : channels) {
    AnimationChannel channel;
    if (!c.is_object() || !c.contains("target") || !c["target"].is_object() || !whole_field(c, "sampler", &channel.sampler) ||
        !whole_field(c["target"], "node", &channel.node)) {
      return Status::Error("a channel is malformed");
    }
    if (channel.node < 0) continue;  // KHR_animation_pointer: not a node's TRS.
    if (channel.sampler < 0 || channel.sampler >= static_cast<long long>(animation.samplers.size())) {
      return Status::Error("a channel names a sampler that does not exist");
    }
    channel.path = string_field(c["target"], "path");
    animation.channels.push_back(channel);
  }
  return animation;
}

// Seconds from the first key of animation `index` to its last, from the accessors' min and max
// (required on animation inputs) or, failing those, their data; -1 when neither can be read.
double animation_duration(const json& document, BufferData* buffers, size_t index) {
  const json& a = list_of(document, "animations")[index];
  const json& samplers = a.is_object() ? a.value("samplers", json()) : json();
  if (!samplers.is_array()) return -1;
  const json& accessors = list_of(document, "accessors");
  double first = 1e300, last = -1e300;
  for (const json& s : samplers) {
    long long input = -1;
    if (!s.is_object() || !whole_field(s, "input", &input) || input < 0) continue;
    if (accessors.is_array() && input < static_cast<long long>(accessors.size()) && accessors[input].is_object()) {
      const json& accessor = accessors[input];
      std::vector<double> low, high;
      if (numbers_field(accessor, "min", 1, &low) && numbers_field(accessor, "max", 1, &high) && low.size() == 1 && high.size() == 1) {
        first = std::min(first, low[0]);
        last = std::max(last, high[0]);
        continue;
      }
    }
    auto times = accessor_floats(document, buffers, input, 1);
    if (!times.ok()) continue;
    first = std::min<double>(first, *std::min_element(times.value().begin(), times.value().end()));
    last = std::max<double>(last, *std::max_element(times.value().begin(), times.value().end()));
  }
  return last >= first ? last - first : -1;
}

// One animated property of one node, sampled at any time.
struct Track {
  std::vector<float> times, values;
  int components = 0;
  std::string interpolation;

  // Values at time t (seconds): held before the first key and after the last.
  std::vector<double> at(double t) const {
    const size_t keys = times.size();
    const bool cubic = interpolation == "CUBICSPLINE";
    const auto value = [&](size_t k, int c) { return values[(cubic ? 3 * k + 1 : k) * components + c]; };
    std::vector<double> out(components);
    size_t k = std::upper_bound(times.begin(), times.end(), static_cast<float>(t)) - times.begin();
    if (k == 0 || k == keys || interpolation == "STEP") {
      const size_t key = k == 0 ? 0 : k - 1;
      for (int c = 0; c < components; ++c) out[c] = value(key, c);
      return out;
    }
    const size_t k0 = k - 1;
    const double dt = times[k] - times[k0];
    const double u = dt > 0 ? (t - times[k0]) / dt : 0;
    for (int c = 0; c < components; ++c) {
      if (cubic) {  // Hermite with the keys' out- and in-tangents (glTF 2.0, Appendix C).
        const double p0 = value(k0, c), p1 = value(k, c);
        const double m0 = values[(3 * k0 + 2) * components + c] * dt, m1 = values[(3 * k) * components + c] * dt;
        const double u2 = u * u, u3 = u2 * u;
        out[c] = (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 + (u3 - u2) * m1;
      } else {
        out[c] = value(k0, c) + (value(k, c) - value(k0, c)) * u;
      }
    }
    if (components == 4 && !cubic) {  // Rotations: slerp rather than a straight line.
      const Quat a{value(k0, 3), value(k0, 0), value(k0, 1), value(k0, 2)};
      const Quat b{value(k, 3), value(k, 0), value(k, 1), value(k, 2)};
      const Quat q = slerp(normalized(a), normalized(b), u);
      out = {q.x, q.y, q.z, q.w};
    }
    return out;
  }
};

Result<Track> read_track(const json& document, BufferData* buffers, const Sampler& sampler, int components) {
  Track track;
  track.components = components;
  track.interpolation = sampler.interpolation;
  if (track.interpolation != "LINEAR" && track.interpolation != "STEP" && track.interpolation != "CUBICSPLINE") {
    return Status::Error("unknown interpolation '" + quoted_prefix(track.interpolation) + "'");
  }
  auto times = accessor_floats(document, buffers, sampler.input, 1);
  if (!times.ok()) return times.status();
  auto values = accessor_floats(document, buffers, sampler.output, components);
  if (!values.ok()) return values.status();
  track.times = std::move(times).value();
  track.values = std::move(values).value();
  const size_t per_key = track.interpolation == "CUBICSPLINE" ? 3 : 1;
  if (track.values.size() != track.times.size() * per_key * components) {
    return Status::Error("an animation sampler has " + std::to_string(track.times.size()) + " keys and " +
                         std::to_string(track.values.size() / components) + " values");
  }
  if (!std::is_sorted(track.times.begin(), track.times.end())) return Status::Error("an animation's key times go backwards");
  return track;
}

constexpr double kCommonRates[] = {24.0, 25.0, 30.0, 48.0, 50.0, 60.0, 90.0, 120.0};

// Whether every key of every track, counted from `start`, falls on a frame of `rate`.
bool keys_on_frames(const std::vector<const Track*>& tracks, double start, double rate) {
  for (const Track* t : tracks) {
    for (const float time : t->times) {
      const double frame = (time - start) * rate;
      if (std::fabs(frame - std::round(frame)) > 0.02) return false;
    }
  }
  return true;
}

// The key rate: the lowest common frame rate whose frames hold every key (Babylon.js writes a
// 30 fps clip's keys every 0.1 s, and its last at 31/30 s: read at 10 fps, the loop's last frame
// would be lost), else the spacing of the most-keyed track's keys, snapped to a common rate.
double key_rate(const std::vector<const Track*>& tracks, double start) {
  const Track* longest = nullptr;
  for (const Track* t : tracks) {
    if (!longest || t->times.size() > longest->times.size()) longest = t;
  }
  if (!longest || longest->times.size() < 2) return 30.0;
  for (const double common : kCommonRates) {
    if (keys_on_frames(tracks, start, common)) return common;
  }
  std::vector<double> gaps;
  for (size_t i = 1; i < longest->times.size(); ++i) gaps.push_back(longest->times[i] - longest->times[i - 1]);
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  const double gap = gaps[gaps.size() / 2];
  if (!(gap > 0)) return 30.0;
  const double rate = std::clamp(1.0 / gap, 1.0, 240.0);
  for (const double common : kCommonRates) {
    if (std::fabs(rate - common) < 0.01 * common) return common;
  }
  return rate;
}

// ---- The rig.

// The nodes of the tree under `root`, parents first (depth first, as a BVH lists its joints).
std::vector<int> subtree(const std::vector<Node>& nodes, int root) {
  std::vector<int> out, stack = {root};
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    out.push_back(n);
    for (auto c = nodes[n].children.rbegin(); c != nodes[n].children.rend(); ++c) stack.push_back(*c);
  }
  return out;
}

// The joints of a file without a skin: the node named as the hips under the rig preset that names
// the most nodes, and everything under its top-most animated ancestor (an armature node that the
// animation keys, as Babylon.js writes Mixamo's); the static nodes above it (scene wrappers, an
// armature object) are not joints but place the rig. Without any hips by name, the tree of the
// top-most animated node that holds the most animated nodes, so that the rig's names are then
// checked, and reported, as any rig's are.
Result<std::vector<int>> node_tree_joints(const std::vector<Node>& nodes, const std::vector<int>& parent,
                                          const std::vector<bool>& animated, std::string* out_root_name) {
  const int count = static_cast<int>(nodes.size());
  std::vector<std::string> bare(count);
  for (int n = 0; n < count; ++n) bare[n] = bare_name(nodes[n].name);
  std::set<std::string> best_names;
  std::string hips;
  for (const RigPreset& preset : rig_presets()) {
    std::set<std::string> names, found;
    std::string preset_hips;
    for (const auto& [model, rig] : preset.model_to_rig) {
      names.insert(bare_name(rig));
      if (model == "Hips") preset_hips = bare_name(rig);
    }
    for (int n = 0; n < count; ++n) {
      if (names.count(bare[n])) found.insert(bare[n]);
    }
    if (found.count(preset_hips) && found.size() > best_names.size()) {
      best_names = names;
      hips = preset_hips;
    }
  }
  // The hips: of the nodes so named, the one whose tree holds the most of the preset's names.
  int hips_node = -1;
  size_t hips_score = 0;
  for (int n = 0; n < count && !hips.empty(); ++n) {
    if (bare[n] != hips) continue;
    size_t score = 0;
    for (const int d : subtree(nodes, n)) score += best_names.count(bare[d]);
    if (hips_node < 0 || score > hips_score) {
      hips_node = n;
      hips_score = score;
    }
  }
  int root = -1;
  if (hips_node >= 0) {
    root = hips_node;
    for (int p = parent[hips_node]; p != -1; p = parent[p]) {
      if (animated[p]) root = p;
    }
  } else {
    size_t most = 0;
    for (int n = 0; n < count; ++n) {
      bool top = animated[n];
      for (int p = parent[n]; p != -1 && top; p = parent[p]) top = !animated[p];
      if (!top) continue;
      size_t moved = 0;
      for (const int d : subtree(nodes, n)) moved += animated[d];
      if (moved > most) {
        root = n;
        most = moved;
      }
    }
  }
  if (root < 0) {
    return Status::Error("the glTF has no skin, and no node named as a rig's hips (Hips, pelvis, ...) nor any animated node: "
                         "there is no rig to restyle");
  }
  *out_root_name = nodes[root].name.empty() ? "node " + std::to_string(root) : nodes[root].name;
  return subtree(nodes, root);
}

// Unique, non-empty joint names for the clip.
std::vector<std::string> joint_names(const std::vector<Node>& nodes, const std::vector<int>& joints) {
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (const int node : joints) {
    std::string name = nodes[node].name.empty() ? "node_" + std::to_string(node) : nodes[node].name;
    if (seen.count(name)) name += "_" + std::to_string(node);
    seen.insert(name);
    names.push_back(name);
  }
  return names;
}

// The animation `choice` names, or the reason (naming the file's animations) it is not there.
Result<int> chosen_animation(const GltfAnimationChoice& choice, const std::vector<GltfAnimationSummary>& animations) {
  const int count = static_cast<int>(animations.size());
  int index = choice.index;
  if (index < 0) {
    for (const GltfAnimationSummary& a : animations) {
      if (a.name == choice.name) return a.index;
    }
    const bool digits = !choice.name.empty() && choice.name.size() <= 9 &&
                        std::all_of(choice.name.begin(), choice.name.end(), [](unsigned char c) { return std::isdigit(c); });
    if (digits) index = std::stoi(choice.name);
  }
  if (index >= 0 && index < count) return index;
  const std::string asked = index >= 0 ? "animation " + std::to_string(index) : "animation \"" + quoted_prefix(choice.name) + "\"";
  if (count == 0) return Status::Error("the glTF has no " + asked + ": it has no animations");
  return Status::Error("the glTF has no " + asked + "; its animations: " + animation_list_text(animations));
}

std::string shown_name(const GltfAnimationSummary& a) {
  return "animation " + std::to_string(a.index) + (a.name.empty() ? "" : " \"" + quoted_prefix(a.name) + "\"");
}

}  // namespace

bool is_glb(std::string_view bytes) { return bytes.size() >= 4 && read_u32(bytes, 0) == kGlbMagic; }

bool source_is_binary(const GltfSource& source) { return source.glb; }

const GltfContents& source_contents(const GltfSource& source) { return source.contents; }

std::string animation_list_text(const std::vector<GltfAnimationSummary>& animations) {
  constexpr size_t kShown = 20;
  std::string out;
  for (size_t i = 0; i < animations.size() && i < kShown; ++i) {
    const GltfAnimationSummary& a = animations[i];
    char seconds[32] = "";
    if (a.duration >= 0) std::snprintf(seconds, sizeof seconds, " (%.2f s)", a.duration);
    out += (i ? ", " : "") + std::to_string(a.index) + " \"" + quoted_prefix(a.name) + "\"" + seconds;
  }
  if (animations.size() > kShown) out += " and " + std::to_string(animations.size() - kShown) + " more";
  return out;
}

Result<GltfClip> parse_gltf(std::string_view bytes, const BvhLimits& limits, const GltfAnimationChoice& choice) try {
  auto source = std::make_shared<GltfSource>();
  source->glb = is_glb(bytes);
  std::string json_text;
  if (source->glb) {
    if (Status s = split_glb(bytes, &json_text, &source->binary); !s.ok()) return s;
  } else {
    json_text.assign(bytes);
  }
  source->document = json::parse(json_text, nullptr, false);
  const json& document = source->document;
  if (!document.is_object()) return Status::Error("the glTF's JSON cannot be parsed");
  const json& asset = list_of(document, "asset");
  if (!asset.is_object() || string_field(asset, "version").rfind("2.", 0) != 0) {
    return Status::Error("the glTF cannot be read: not glTF 2.0 (its asset.version must be \"2.x\")");
  }
  for (const char* list : {"nodes", "skins", "animations", "accessors", "bufferViews", "buffers"}) {
    if (!list_of(document, list).is_null() && !list_of(document, list).is_array()) {
      return Status::Error("the glTF's \"" + std::string(list) + "\" is not a list");
    }
  }
  BufferData buffers(document, source->binary, source->glb);

  auto read = read_nodes(document);
  if (!read.ok()) return read.status();
  const std::vector<Node> nodes = std::move(read).value();
  const int node_count = static_cast<int>(nodes.size());
  std::vector<int> parent(node_count, -1);
  for (int n = 0; n < node_count; ++n) {
    for (const int child : nodes[n].children) {
      if (parent[child] != -1 || child == n) return Status::Error("the glTF's node tree is malformed");
      parent[child] = n;
    }
  }
  // Static world transforms at rest, through every ancestor (each node has one parent, and a
  // chain longer than the node count would repeat one: a cycle).
  std::vector<NodeTransform> rest_world(node_count);
  for (int n = 0; n < node_count; ++n) {
    std::vector<int> chain;
    for (int p = n; p != -1; p = parent[p]) {
      chain.push_back(p);
      if (static_cast<int>(chain.size()) > node_count) return Status::Error("the glTF's node tree has a cycle");
    }
    NodeTransform world;
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) world = world * nodes[*it].rest;
    if (!usable(world)) return Status::Error("node " + std::to_string(n) + " is placed beyond 1e6 or scaled past 1000x");
    rest_world[n] = world;
  }

  // The animations, and which nodes any of them moves.
  const size_t animation_count = list_size(document, "animations");
  std::vector<std::vector<AnimationChannel>> targets(animation_count);
  std::vector<bool> animated(node_count, false);
  for (size_t a = 0; a < animation_count; ++a) {
    targets[a] = channel_targets(document, a);
    for (const AnimationChannel& c : targets[a]) {
      if (c.node < node_count && (c.path == "rotation" || c.path == "translation")) animated[c.node] = true;
    }
    GltfAnimationSummary summary;
    summary.index = static_cast<int>(a);
    const json& animation = list_of(document, "animations")[a];
    if (animation.is_object()) summary.name = string_field(animation, "name");
    summary.duration = animation_duration(document, &buffers, a);
    source->contents.animations.push_back(std::move(summary));
  }

  // The rig: the first skin's joints, else the animated node tree of a rig's hips.
  std::vector<int> rig;
  const json& skins = list_of(document, "skins");
  if (skins.is_array() && !skins.empty()) {
    const json& joints = skins[0].is_object() ? skins[0].value("joints", json()) : json();
    if (!joints.is_array()) return Status::Error("the glTF's skin has no list of joints");
    for (const json& j : joints) {
      if (!j.is_number_integer() || j.get<long long>() < 0 || j.get<long long>() >= node_count) {
        return Status::Error("the glTF's skin lists a bad joint");
      }
      rig.push_back(j.get<int>());
    }
    const std::string skin_name = string_field(skins[0], "name");
    source->contents.skeleton = skin_name.empty() ? "the skin 0" : "the skin \"" + quoted_prefix(skin_name) + "\"";
  } else {
    std::string root_name;
    auto tree = node_tree_joints(nodes, parent, animated, &root_name);
    if (!tree.ok()) return tree.status();
    rig = std::move(tree).value();
    source->contents.skeleton = "the node tree \"" + quoted_prefix(root_name) + "\" (no skin)";
  }
  const char* rig_words = skins.is_array() && !skins.empty() ? "its skin's joints" : "its rig's nodes";
  if (rig.empty() || static_cast<int>(rig.size()) > limits.max_joints) {
    return Status::Error("the glTF's rig (" + source->contents.skeleton + ") must have 1 to " + std::to_string(limits.max_joints) +
                         " joints, not " + std::to_string(rig.size()));
  }
  std::map<int, int> joint_of_node;
  for (size_t i = 0; i < rig.size(); ++i) {
    if (joint_of_node.count(rig[i])) return Status::Error("the glTF's skin lists a bad joint");
    joint_of_node[rig[i]] = static_cast<int>(i);
  }

  // The animation: the one asked for, else the first that moves one of the joints.
  const auto moves_rig = [&](size_t a) {
    return std::any_of(targets[a].begin(), targets[a].end(), [&](const AnimationChannel& c) {
      return joint_of_node.count(static_cast<int>(c.node)) && (c.path == "rotation" || c.path == "translation");
    });
  };
  if (choice.chosen()) {
    auto index = chosen_animation(choice, source->contents.animations);
    if (!index.ok()) return index.status();
    source->animation = index.value();
    if (!moves_rig(source->animation)) {
      return Status::Error("the glTF's " + shown_name(source->contents.animations[source->animation]) + " does not move " + rig_words);
    }
  } else {
    for (size_t a = 0; a < animation_count && source->animation < 0; ++a) {
      if (moves_rig(a)) source->animation = static_cast<int>(a);
    }
    if (source->animation < 0) return Status::Error(std::string("the glTF has no animation of ") + rig_words);
  }
  source->contents.animation = source->animation;
  const std::string animation_name = shown_name(source->contents.animations[source->animation]);
  auto animation = read_animation(document, source->animation);
  if (!animation.ok()) return Status::Error(animation_name + ": " + animation.message());

  // The skeleton: each joint's parent is its nearest ancestor that is a joint.
  const std::vector<std::string> names = joint_names(nodes, rig);
  RawSkeleton raw;
  std::vector<GltfJoint> joints(rig.size());
  for (size_t i = 0; i < rig.size(); ++i) {
    const int node = rig[i];
    GltfJoint& joint = joints[i];
    joint.node = node;
    joint.rest_local = nodes[node].rest;
    joint.rest_world = rest_world[node];
    int anchor = parent[node];
    NodeTransform between;
    while (anchor != -1 && !joint_of_node.count(anchor)) {
      between = nodes[anchor].rest * between;
      anchor = parent[anchor];
    }
    joint.root = anchor == -1;
    joint.anchor_to_parent = joint.root ? (parent[node] == -1 ? NodeTransform{} : rest_world[parent[node]]) : between;
    RawJoint r;
    r.name = names[i];
    r.parent = joint.root ? -1 : joint_of_node[anchor];
    const Vec3 parent_place = joint.root ? Vec3{} : rest_world[anchor].translation;
    r.offset = joint.rest_world.translation - parent_place;
    raw.joints.push_back(r);
  }

  std::vector<std::map<std::string, Track>> tracks(joints.size());
  for (const AnimationChannel& channel : animation.value().channels) {
    const auto joint = joint_of_node.find(static_cast<int>(channel.node));
    if (joint == joint_of_node.end() || (channel.path != "rotation" && channel.path != "translation")) continue;
    auto track = read_track(document, &buffers, animation.value().samplers[channel.sampler], channel.path == "rotation" ? 4 : 3);
    if (!track.ok()) return Status::Error(animation_name + ": " + track.message());
    tracks[joint->second][channel.path] = std::move(track).value();
  }
  std::vector<const Track*> all;
  double start = 1e300, end = -1e300;
  for (const auto& by_path : tracks) {
    for (const auto& [path, track] : by_path) {
      all.push_back(&track);
      start = std::min<double>(start, track.times.front());
      end = std::max<double>(end, track.times.back());
    }
  }
  const double rate = key_rate(all, start);
  const double frames_needed = std::round((end - start) * rate) + 1;
  if (!(frames_needed >= 1) || frames_needed > limits.max_frames ||
      frames_needed * (6 + 6 * static_cast<double>(joints.size())) > static_cast<double>(limits.max_values)) {
    return Status::Error("the glTF's animation is too long: at most " + std::to_string(limits.max_frames) + " frames");
  }
  const int frames = static_cast<int>(frames_needed);
  source->start_time = start;

  // World transforms of every joint at every frame, then the BVH-like local ones: world rotations
  // relative to the rest pose, so that joint axes at rest are the world's, as in a BVH file.
  const size_t count = joints.size();
  std::vector<size_t> parents_first;  // Skin order need not put parents first.
  std::vector<bool> placed(count, false);
  while (parents_first.size() < count) {
    for (size_t j = 0; j < count; ++j) {
      const int p = raw.joints[j].parent;
      if (!placed[j] && (p < 0 || placed[p])) {
        placed[j] = true;
        parents_first.push_back(j);
      }
    }
  }
  std::vector<NodeTransform> world(static_cast<size_t>(frames) * count);
  std::vector<bool> moves(count, false);
  for (int f = 0; f < frames; ++f) {
    const double t = start + f / rate;
    for (const size_t j : parents_first) {
      NodeTransform local = joints[j].rest_local;
      if (const auto it = tracks[j].find("rotation"); it != tracks[j].end()) {
        const std::vector<double> q = it->second.at(t);
        local.rotation = normalized(Quat{q[3], q[0], q[1], q[2]});
      }
      if (const auto it = tracks[j].find("translation"); it != tracks[j].end()) {
        const std::vector<double> v = it->second.at(t);
        local.translation = {v[0], v[1], v[2]};
      }
      const NodeTransform anchor =
          joints[j].root ? joints[j].anchor_to_parent
                         : world[static_cast<size_t>(f) * count + raw.joints[j].parent] * joints[j].anchor_to_parent;
      world[static_cast<size_t>(f) * count + j] = anchor * local;
      if (!joints[j].root && length(local.translation - joints[j].rest_local.translation) > 1e-4 * (1 + length(joints[j].rest_local.translation))) {
        moves[j] = true;
      }
    }
  }
  const std::vector<Channel> rotations = {Channel::kZrotation, Channel::kXrotation, Channel::kYrotation};
  const std::vector<Channel> positions = {Channel::kXposition, Channel::kYposition, Channel::kZposition};
  for (size_t j = 0; j < count; ++j) {
    raw.joints[j].channels = rotations;
    if (joints[j].root || moves[j]) raw.joints[j].channels.insert(raw.joints[j].channels.begin(), positions.begin(), positions.end());
  }
  auto built = Skeleton::Build(raw);
  if (!built.ok()) return Status::Error("the glTF's skeleton: " + built.message());
  auto skeleton = std::make_shared<const Skeleton>(std::move(built).value());
  std::vector<int> source_index(count);
  for (size_t j = 0; j < count; ++j) source_index[skeleton->find(raw.joints[j].name)] = static_cast<int>(j);

  PoseSequence poses;
  poses.frames = frames;
  poses.joints = static_cast<int>(count);
  poses.frame_time = 1.0 / rate;
  poses.rotations.resize(static_cast<size_t>(frames) * count);
  poses.translations.resize(poses.rotations.size());
  const auto relative = [&](int f, size_t j) {  // World rotation relative to rest.
    const NodeTransform& w = world[static_cast<size_t>(f) * count + j];
    return normalized(w.rotation * conjugate(joints[j].rest_world.rotation));
  };
  for (int f = 0; f < frames; ++f) {
    for (int b = 0; b < poses.joints; ++b) {
      const size_t j = source_index[b];
      const NodeTransform& w = world[static_cast<size_t>(f) * count + j];
      const int p = raw.joints[j].parent;
      if (p < 0) {
        poses.rotation(f, b) = relative(f, j);
        poses.translation(f, b) = w.translation;
      } else {
        const Quat parent_rotation = relative(f, p);
        poses.rotation(f, b) = normalized(conjugate(parent_rotation) * relative(f, j));
        poses.translation(f, b) =
            moves[j] ? rotate(conjugate(parent_rotation), w.translation - world[static_cast<size_t>(f) * count + p].translation)
                     : raw.joints[j].offset;
      }
    }
  }
  for (int b = 0; b < poses.joints; ++b) source->joints.push_back(joints[source_index[b]]);
  GltfClip out;
  out.clip = encode_poses(skeleton, poses);
  for (const double v : out.clip.values) {
    if (!std::isfinite(v) || std::fabs(v) > kBvhMaxMagnitude) {
      return Status::Error("the animation moves a joint beyond 1e6 from the origin");
    }
  }
  out.source = std::move(source);
  return out;
} catch (const json::exception& e) {  // A shape the checks above missed: refused, not thrown.
  return Status::Error(std::string("the glTF cannot be read: ") + e.what());
}

}  // namespace motionstyle
