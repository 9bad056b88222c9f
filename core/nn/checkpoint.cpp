#include "core/nn/checkpoint.h"

#include <torch/torch.h>

#include <cstring>
#include <fstream>
#include <map>
#include <stdexcept>
#include <nlohmann/json.hpp>
#include <sstream>

namespace motionstyle::nn {
namespace {

constexpr char kMagic[8] = {'M', 'S', 'M', 'O', 'D', 'E', 'L', '\n'};
constexpr uint64_t kMaxHeader = 64ull << 20;
constexpr uint64_t kMaxWeights = 1ull << 30;

uint64_t fnv1a(const std::string& bytes, uint64_t hash = 1469598103934665603ull) {
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return hash;
}

std::string header_json(const CheckpointInfo& info) {
  nlohmann::json j;
  j["tag"] = info.tag;
  j["format_version"] = info.format_version;
  j["hyper_parameters"] = nlohmann::json::parse(info.hyper_parameters.empty() ? "{}" : info.hyper_parameters);
  j["normalization"] = {{"feature_mean", info.features.mean()},
                        {"feature_std", info.features.std()},
                        {"hip_scale", info.hip_scale}};
  j["joints"] = info.joints;
  j["styles"] = info.styles;
  j["data_hash"] = info.data_hash;
  j["steps"] = info.steps;
  j["window"] = info.window;
  j["training"] = nlohmann::json::parse(info.training.empty() ? "{}" : info.training);
  return j.dump();
}

Result<CheckpointInfo> parse_header(const std::string& text, const std::string& path) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) return Status::Error(path + ": the header is not JSON");
  try {
    CheckpointInfo info;
    info.tag = j.at("tag").get<std::string>();
    info.format_version = j.at("format_version").get<uint32_t>();
    info.hyper_parameters = j.at("hyper_parameters").dump();
    const auto& n = j.at("normalization");
    info.features = NormalizationStats(n.at("feature_mean").get<std::vector<float>>(),
                                       n.at("feature_std").get<std::vector<float>>());
    info.hip_scale = n.at("hip_scale").get<std::vector<float>>();
    info.joints = j.at("joints").get<std::vector<std::string>>();
    info.styles = j.at("styles").get<std::vector<std::string>>();
    info.data_hash = j.at("data_hash").get<std::string>();
    info.steps = j.at("steps").get<int64_t>();
    info.window = j.at("window").get<int>();
    info.training = j.at("training").dump();
    return info;
  } catch (const nlohmann::json::exception& e) {
    return Status::Error(path + ": the header lacks a field or has one of the wrong type (" +
                         std::string(e.what()) + ")");
  }
}

// The whole file, split into header and weights, with every length and the checksum checked.
Status read_parts(const std::string& path, std::string* out_header, std::string* out_weights) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::Error("cannot open model file " + path);
  char magic[sizeof kMagic];
  if (!in.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof kMagic) != 0) {
    return Status::Error(path + " is not a motionstyle model file");
  }
  uint32_t version = 0;
  uint64_t header_size = 0, weights_size = 0, checksum = 0;
  in.read(reinterpret_cast<char*>(&version), sizeof version);
  if (!in) return Status::Error(path + " is truncated (no version)");
  if (version != kCheckpointFormatVersion) {
    return Status::Error(path + " is model format version " + std::to_string(version) +
                         "; this build reads version " + std::to_string(kCheckpointFormatVersion));
  }
  in.read(reinterpret_cast<char*>(&header_size), sizeof header_size);
  if (!in || header_size > kMaxHeader) return Status::Error(path + " is truncated or corrupt (header size)");
  out_header->resize(header_size);
  in.read(out_header->data(), static_cast<std::streamsize>(header_size));
  in.read(reinterpret_cast<char*>(&weights_size), sizeof weights_size);
  if (!in || weights_size > kMaxWeights) return Status::Error(path + " is truncated or corrupt (weights size)");
  out_weights->resize(weights_size);
  in.read(out_weights->data(), static_cast<std::streamsize>(weights_size));
  in.read(reinterpret_cast<char*>(&checksum), sizeof checksum);
  if (!in) return Status::Error(path + " is truncated");
  if (in.peek() != std::char_traits<char>::eof()) return Status::Error(path + " has trailing bytes");
  if (checksum != fnv1a(*out_weights, fnv1a(*out_header))) {
    return Status::Error(path + " is corrupt (checksum mismatch)");
  }
  return Status::Ok();
}

}  // namespace

Status save_checkpoint(const std::string& path, const CheckpointInfo& info,
                       const torch::nn::Module& module) {
  std::string header, weights;
  try {
    header = header_json(info);
    torch::serialize::OutputArchive archive;
    module.save(archive);
    std::ostringstream stream;
    archive.save_to(stream);
    weights = stream.str();
  } catch (const std::exception& e) {
    return Status::Error("cannot serialise the model for " + path + ": " + e.what());
  }
  const std::string temporary = path + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) return Status::Error("cannot write " + temporary);
    const uint32_t version = info.format_version;
    const uint64_t header_size = header.size(), weights_size = weights.size();
    const uint64_t checksum = fnv1a(weights, fnv1a(header));
    out.write(kMagic, sizeof kMagic);
    out.write(reinterpret_cast<const char*>(&version), sizeof version);
    out.write(reinterpret_cast<const char*>(&header_size), sizeof header_size);
    out.write(header.data(), static_cast<std::streamsize>(header.size()));
    out.write(reinterpret_cast<const char*>(&weights_size), sizeof weights_size);
    out.write(weights.data(), static_cast<std::streamsize>(weights.size()));
    out.write(reinterpret_cast<const char*>(&checksum), sizeof checksum);
    if (!out) return Status::Error("cannot write " + temporary);
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    return Status::Error("cannot rename " + temporary + " to " + path);
  }
  return Status::Ok();
}

Result<CheckpointFile> read_checkpoint(const std::string& path) {
  CheckpointFile file;
  file.path = path;
  std::string header;
  if (Status s = read_parts(path, &header, &file.weights); !s.ok()) return s;
  auto info = parse_header(header, path);
  if (!info.ok()) return info.status();
  file.info = std::move(info.value());
  return file;
}

Result<CheckpointInfo> read_checkpoint_info(const std::string& path) {
  auto file = read_checkpoint(path);
  if (!file.ok()) return file.status();
  return std::move(file.value().info);
}

Status load_checkpoint_weights(const std::string& path, const std::string& expected_tag,
                               torch::nn::Module& module) {
  auto file = read_checkpoint(path);
  if (!file.ok()) return file.status();
  return load_checkpoint_weights(file.value(), expected_tag, module);
}

Status load_checkpoint_weights(const CheckpointFile& file, const std::string& expected_tag,
                               torch::nn::Module& module) {
  const std::string& path = file.path;
  if (file.info.tag != expected_tag) {
    return Status::Error(path + " holds a " + file.info.tag + " model, not a " + expected_tag);
  }
  // libtorch's Module::load replaces tensors whatever their shape, so check the shapes here.
  std::map<std::string, std::vector<int64_t>> expected;
  for (const auto& p : module.named_parameters()) expected[p.key()] = p.value().sizes().vec();
  for (const auto& b : module.named_buffers()) expected[b.key()] = b.value().sizes().vec();
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(file.weights.data(), file.weights.size());
    module.load(archive);
    const auto check = [&](const std::string& name, const torch::Tensor& t) {
      if (t.sizes().vec() != expected[name]) {
        throw std::runtime_error(name + " has shape " + c10::str(t.sizes()) + " in the file, " +
                                 c10::str(c10::IntArrayRef(expected[name])) + " in the model");
      }
    };
    for (const auto& p : module.named_parameters()) check(p.key(), p.value());
    for (const auto& b : module.named_buffers()) check(b.key(), b.value());
  } catch (const std::exception& e) {
    // Keep the first line: libtorch appends a long backtrace.
    std::string reason = e.what();
    reason = reason.substr(0, reason.find('\n'));
    return Status::Error(path + ": the weights do not fit the model (" + reason + ")");
  }
  return Status::Ok();
}

namespace {

// Module::load with the tensors and submodules `archive` lacks left as they are. Returns how
// many tensors were read.
size_t load_present(torch::nn::Module& module, torch::serialize::InputArchive& archive,
                    const std::string& prefix, std::vector<std::string>* missing) {
  size_t read = 0;
  const auto read_tensor = [&](const std::string& name, torch::Tensor& tensor, bool is_buffer) {
    const std::vector<int64_t> shape = tensor.sizes().vec();
    torch::Tensor stored;
    if (!archive.try_read(name, stored, is_buffer)) {
      missing->push_back(prefix + name);
      return;
    }
    if (stored.sizes().vec() != shape) {
      throw std::runtime_error(prefix + name + " has shape " + c10::str(stored.sizes()) + " in the file, " +
                               c10::str(c10::IntArrayRef(shape)) + " in the model");
    }
    torch::NoGradGuard no_grad;
    tensor.copy_(stored);
    ++read;
  };
  for (auto& p : module.named_parameters(/*recurse=*/false)) read_tensor(p.key(), p.value(), false);
  for (auto& b : module.named_buffers(/*recurse=*/false)) read_tensor(b.key(), b.value(), true);
  for (const auto& child : module.named_children()) {
    torch::serialize::InputArchive child_archive;
    if (!archive.try_read(child.key(), child_archive)) {
      for (const auto& p : child.value()->named_parameters()) missing->push_back(prefix + child.key() + "." + p.key());
      continue;
    }
    read += load_present(*child.value(), child_archive, prefix + child.key() + ".", missing);
  }
  // A file with tensors the model lacks is another model, not a smaller one of this kind.
  for (const std::string& key : archive.keys()) {
    bool known = false;
    for (const auto& p : module.named_parameters(false)) known = known || p.key() == key;
    for (const auto& b : module.named_buffers(false)) known = known || b.key() == key;
    for (const auto& c : module.named_children()) known = known || c.key() == key;
    if (!known) throw std::runtime_error(prefix + key + " is in the file but not in the model");
  }
  return read;
}

}  // namespace

Result<std::vector<std::string>> load_checkpoint_weights_into_larger(const std::string& path,
                                                                      const std::string& expected_tag,
                                                                      torch::nn::Module& module) {
  auto file = read_checkpoint(path);
  if (!file.ok()) return file.status();
  if (file.value().info.tag != expected_tag) {
    return Status::Error(path + " holds a " + file.value().info.tag + " model, not a " + expected_tag);
  }
  std::vector<std::string> missing;
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(file.value().weights.data(), file.value().weights.size());
    load_present(module, archive, "", &missing);
  } catch (const std::exception& e) {
    std::string reason = e.what();
    reason = reason.substr(0, reason.find('\n'));
    return Status::Error(path + ": the weights do not fit the model (" + reason + ")");
  }
  return missing;
}

}  // namespace motionstyle::nn
