#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>

#include "core/motion/gltf_document.h"
#include "core/motion/message_text.h"
#include "core/motion/rotation.h"

namespace motionstyle {
namespace {

constexpr uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr uint32_t kJsonChunk = 0x4E4F534A;
constexpr uint32_t kBinChunk = 0x004E4942;

uint32_t read_u32(std::string_view bytes, size_t at) {
  uint32_t v = 0;
  std::memcpy(&v, bytes.data() + at, 4);
  return v;
}

// The JSON text and BIN chunk of a GLB, for writing an answer into its copy.
Status split_glb(std::string_view bytes, std::string* json, std::string* binary) {
  if (bytes.size() < 20 || read_u32(bytes, 4) != 2) return Status::Error("not a glTF 2.0 binary file");
  size_t at = 12;
  const size_t end = std::min<size_t>(bytes.size(), read_u32(bytes, 8));
  while (at + 8 <= end) {
    const uint32_t length = read_u32(bytes, at), type = read_u32(bytes, at + 4);
    if (length > end - at - 8) return Status::Error("a chunk of the GLB runs past its end");
    if (type == kJsonChunk && json->empty()) json->assign(bytes.substr(at + 8, length));
    if (type == kBinChunk && binary->empty()) binary->assign(bytes.substr(at + 8, length));
    at += 8 + length;
  }
  if (json->empty()) return Status::Error("the GLB has no JSON chunk");
  return Status::Ok();
}

// Only what the request carries is read: a .gltf naming external files is refused.
bool refuse_file(std::vector<unsigned char>*, std::string* error, const std::string& path, void*) {
  *error = "external file '" + quoted_prefix(path) + "': send a .glb, or a .gltf with its data embedded as data URIs";
  return false;
}
// Every path "exists", so that the read is attempted and refused with the reason above.
bool any_file_exists(const std::string&, void*) { return true; }
std::string same_path(const std::string& path, void*) { return path; }
bool no_writes(std::string*, const std::string&, const std::vector<unsigned char>&, void*) { return false; }
// Textures are neither decoded nor needed: they stay in the file as they are.
bool keep_image_undecoded(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                          void*) {
  return true;
}

NodeTransform node_transform(const tinygltf::Node& node) {
  NodeTransform t;
  if (node.matrix.size() == 16) {
    const std::vector<double>& m = node.matrix;  // Column-major.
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
  if (node.translation.size() == 3) t.translation = {node.translation[0], node.translation[1], node.translation[2]};
  if (node.rotation.size() == 4) {
    const Quat q{node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]};
    // A zero quaternion stays unnormalised (NaN-free), and usable() refuses it.
    t.rotation = dot(q, q) > 1e-12 ? normalized(q) : q;
  }
  if (node.scale.size() == 3) t.scale = (node.scale[0] + node.scale[1] + node.scale[2]) / 3;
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

// An accessor's values as floats, checked against its buffer (tinygltf does not check all).
Result<std::vector<float>> accessor_floats(const tinygltf::Model& model, int index, int components) {
  if (index < 0 || index >= static_cast<int>(model.accessors.size())) return Status::Error("an accessor index is out of range");
  const tinygltf::Accessor& a = model.accessors[index];
  if (a.bufferView < 0 || a.bufferView >= static_cast<int>(model.bufferViews.size())) {
    return Status::Error("accessor " + std::to_string(index) + " has no buffer view (sparse accessors are not read)");
  }
  const tinygltf::BufferView& view = model.bufferViews[a.bufferView];
  if (view.buffer < 0 || view.buffer >= static_cast<int>(model.buffers.size())) return Status::Error("a buffer index is out of range");
  const std::vector<unsigned char>& data = model.buffers[view.buffer].data;
  const int type_components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
  if (type_components != components) {
    return Status::Error("accessor " + std::to_string(index) + " has " + std::to_string(type_components) +
                         " components, animation needs " + std::to_string(components));
  }
  const int size = a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ? 4
                   : a.componentType == TINYGLTF_COMPONENT_TYPE_SHORT || a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                   : a.componentType == TINYGLTF_COMPONENT_TYPE_BYTE || a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ? 1
                                                                                                                          : 0;
  if (size == 0 || (size != 4 && !a.normalized)) {
    return Status::Error("accessor " + std::to_string(index) + ": animation data must be floats or normalised integers");
  }
  const size_t element = static_cast<size_t>(size) * components;
  const size_t stride = view.byteStride ? view.byteStride : element;
  const size_t start = view.byteOffset + a.byteOffset;
  if (a.count == 0 || stride < element || view.byteOffset + view.byteLength > data.size() ||
      a.byteOffset + (a.count - 1) * stride + element > view.byteLength) {
    return Status::Error("accessor " + std::to_string(index) + " runs past its buffer");
  }
  std::vector<float> out(a.count * components);
  for (size_t i = 0; i < a.count; ++i) {
    const unsigned char* p = data.data() + start + i * stride;
    for (int c = 0; c < components; ++c) {
      float v = 0;
      switch (a.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: std::memcpy(&v, p + 4 * c, 4); break;
        case TINYGLTF_COMPONENT_TYPE_SHORT: { int16_t s; std::memcpy(&s, p + 2 * c, 2); v = std::max(s / 32767.0f, -1.0f); break; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t s; std::memcpy(&s, p + 2 * c, 2); v = s / 65535.0f; break; }
        case TINYGLTF_COMPONENT_TYPE_BYTE: v = std::max(static_cast<int8_t>(p[c]) / 127.0f, -1.0f); break;
        default: v = p[c] / 255.0f; break;
      }
      if (!std::isfinite(v) || std::fabs(v) > kBvhMaxMagnitude) {
        return Status::Error("accessor " + std::to_string(index) + " holds a value that is not a finite number of magnitude at most 1e6");
      }
      out[i * components + c] = v;
    }
  }
  return out;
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

Result<Track> read_track(const tinygltf::Model& model, const tinygltf::AnimationSampler& sampler, int components) {
  Track track;
  track.components = components;
  track.interpolation = sampler.interpolation.empty() ? "LINEAR" : sampler.interpolation;
  if (track.interpolation != "LINEAR" && track.interpolation != "STEP" && track.interpolation != "CUBICSPLINE") {
    return Status::Error("unknown interpolation '" + quoted_prefix(track.interpolation) + "'");
  }
  auto times = accessor_floats(model, sampler.input, 1);
  if (!times.ok()) return times.status();
  auto values = accessor_floats(model, sampler.output, components);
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

// The key rate: from the spacing of the most-keyed track, snapped to a common rate.
double key_rate(const std::vector<const Track*>& tracks) {
  const Track* longest = nullptr;
  for (const Track* t : tracks) {
    if (!longest || t->times.size() > longest->times.size()) longest = t;
  }
  if (!longest || longest->times.size() < 2) return 30.0;
  std::vector<double> gaps;
  for (size_t i = 1; i < longest->times.size(); ++i) gaps.push_back(longest->times[i] - longest->times[i - 1]);
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  const double gap = gaps[gaps.size() / 2];
  if (!(gap > 0)) return 30.0;
  const double rate = std::clamp(1.0 / gap, 1.0, 240.0);
  for (const double common : {24.0, 25.0, 30.0, 48.0, 50.0, 60.0, 90.0, 120.0}) {
    if (std::fabs(rate - common) < 0.01 * common) return common;
  }
  return rate;
}

// Unique, non-empty joint names for the clip.
std::vector<std::string> joint_names(const tinygltf::Model& model, const std::vector<int>& nodes) {
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (const int node : nodes) {
    std::string name = model.nodes[node].name.empty() ? "node_" + std::to_string(node) : model.nodes[node].name;
    if (seen.count(name)) name += "_" + std::to_string(node);
    seen.insert(name);
    names.push_back(name);
  }
  return names;
}

}  // namespace

bool is_glb(std::string_view bytes) { return bytes.size() >= 4 && read_u32(bytes, 0) == kGlbMagic; }

bool source_is_binary(const GltfSource& source) { return source.glb; }

Result<GltfClip> parse_gltf(std::string_view bytes, const BvhLimits& limits) {
  auto source = std::make_shared<GltfSource>();
  source->glb = is_glb(bytes);
  std::string json_text;
  if (source->glb) {
    if (Status s = split_glb(bytes, &json_text, &source->binary); !s.ok()) return s;
  } else {
    json_text.assign(bytes);
  }
  source->document = nlohmann::json::parse(json_text, nullptr, false);
  if (!source->document.is_object()) return Status::Error("the glTF's JSON cannot be parsed");

  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({any_file_exists, same_path, refuse_file, no_writes, nullptr});
  loader.SetImageLoader(keep_image_undecoded, nullptr);
  tinygltf::Model model;
  std::string error, warning;
  const bool loaded =
      source->glb ? loader.LoadBinaryFromMemory(&model, &error, &warning, reinterpret_cast<const unsigned char*>(bytes.data()),
                                                static_cast<unsigned>(bytes.size()), "")
                  : loader.LoadASCIIFromString(&model, &error, &warning, bytes.data(), static_cast<unsigned>(bytes.size()), "");
  if (!loaded) {
    while (!error.empty() && (error.back() == '\n' || error.back() == ' ')) error.pop_back();
    return Status::Error("the glTF cannot be read: " + (error.empty() ? std::string("not glTF 2.0") : error.substr(0, 300)));
  }
  if (model.skins.empty()) return Status::Error("the glTF has no skin (no mesh bound to a skeleton): there is no rig to restyle");
  const tinygltf::Skin& skin = model.skins[0];
  const int node_count = static_cast<int>(model.nodes.size());
  if (skin.joints.empty() || static_cast<int>(skin.joints.size()) > limits.max_joints) {
    return Status::Error("the glTF's skin must have 1 to " + std::to_string(limits.max_joints) + " joints");
  }
  std::vector<int> parent(node_count, -1);
  for (int n = 0; n < node_count; ++n) {
    for (const int child : model.nodes[n].children) {
      if (child < 0 || child >= node_count || parent[child] != -1) return Status::Error("the glTF's node tree is malformed");
      parent[child] = n;
    }
  }
  std::map<int, int> joint_of_node;
  for (size_t i = 0; i < skin.joints.size(); ++i) {
    const int node = skin.joints[i];
    if (node < 0 || node >= node_count || joint_of_node.count(node)) return Status::Error("the glTF's skin lists a bad joint");
    joint_of_node[node] = static_cast<int>(i);
  }
  // Static world transforms at rest, through every ancestor (a cycle was ruled out above: each
  // node has one parent, and a chain longer than the node count would repeat one).
  for (int n = 0; n < node_count; ++n) {
    if (!usable(node_transform(model.nodes[n]))) {
      return Status::Error("node " + std::to_string(n) + " has a transform that is not finite, not invertible or too large");
    }
  }
  std::vector<NodeTransform> rest_world(node_count);
  for (int n = 0; n < node_count; ++n) {
    std::vector<int> chain;
    for (int p = n; p != -1; p = parent[p]) {
      chain.push_back(p);
      if (static_cast<int>(chain.size()) > node_count) return Status::Error("the glTF's node tree has a cycle");
    }
    NodeTransform world;
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) world = world * node_transform(model.nodes[*it]);
    if (!usable(world)) return Status::Error("node " + std::to_string(n) + " is placed beyond 1e6 or scaled past 1000x");
    rest_world[n] = world;
  }

  // The skeleton: each joint's parent is its nearest ancestor that is a joint.
  const std::vector<std::string> names = joint_names(model, skin.joints);
  RawSkeleton raw;
  std::vector<GltfJoint> joints(skin.joints.size());
  for (size_t i = 0; i < skin.joints.size(); ++i) {
    const int node = skin.joints[i];
    GltfJoint& joint = joints[i];
    joint.node = node;
    joint.rest_local = node_transform(model.nodes[node]);
    joint.rest_world = rest_world[node];
    int anchor = parent[node];
    NodeTransform between;
    while (anchor != -1 && !joint_of_node.count(anchor)) {
      between = node_transform(model.nodes[anchor]) * between;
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

  // The animation: the first that moves one of the joints.
  std::vector<std::map<std::string, Track>> tracks(joints.size());
  for (size_t a = 0; a < model.animations.size() && source->animation < 0; ++a) {
    for (const tinygltf::AnimationChannel& channel : model.animations[a].channels) {
      const auto joint = joint_of_node.find(channel.target_node);
      if (joint == joint_of_node.end() || (channel.target_path != "rotation" && channel.target_path != "translation")) continue;
      if (channel.sampler < 0 || channel.sampler >= static_cast<int>(model.animations[a].samplers.size())) {
        return Status::Error("an animation channel names a sampler that does not exist");
      }
      auto track = read_track(model, model.animations[a].samplers[channel.sampler], channel.target_path == "rotation" ? 4 : 3);
      if (!track.ok()) return Status::Error("animation " + std::to_string(a) + ": " + track.message());
      tracks[joint->second][channel.target_path] = std::move(track).value();
      source->animation = static_cast<int>(a);
    }
  }
  if (source->animation < 0) return Status::Error("the glTF has no animation of its skin's joints");
  std::vector<const Track*> all;
  double start = 1e300, end = -1e300;
  for (const auto& by_path : tracks) {
    for (const auto& [path, track] : by_path) {
      all.push_back(&track);
      start = std::min<double>(start, track.times.front());
      end = std::max<double>(end, track.times.back());
    }
  }
  const double rate = key_rate(all);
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
}

}  // namespace motionstyle
