#include "core/train/feature_cache.h"

#include <atomic>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>
#include <thread>

#include "core/motion/analysis.h"
#include "core/motion/bvh.h"

namespace motionstyle {
namespace {

constexpr char kMagic[8] = {'M', 'S', 'F', 'E', 'A', 'T', '\0', '\n'};
constexpr uint32_t kMaxStringLength = 1 << 16;
constexpr uint32_t kMaxCount = 1 << 24;

class Writer {
 public:
  explicit Writer(std::ofstream& out) : out_(out) {}
  template <typename T>
  void pod(const T& v) { out_.write(reinterpret_cast<const char*>(&v), sizeof v); }
  void string(const std::string& s) {
    pod(static_cast<uint32_t>(s.size()));
    out_.write(s.data(), static_cast<std::streamsize>(s.size()));
  }
  template <typename T>
  void vector(const std::vector<T>& v) {
    pod(static_cast<uint64_t>(v.size()));
    out_.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
  }

 private:
  std::ofstream& out_;
};

class Reader {
 public:
  explicit Reader(std::ifstream& in) : in_(in) {}
  bool ok() const { return ok_; }

  template <typename T>
  T pod() {
    T v{};
    if (ok_) ok_ = static_cast<bool>(in_.read(reinterpret_cast<char*>(&v), sizeof v));
    return v;
  }
  std::string string() {
    const uint32_t n = pod<uint32_t>();
    if (!ok_ || n > kMaxStringLength) { ok_ = false; return {}; }
    std::string s(n, '\0');
    ok_ = static_cast<bool>(in_.read(s.data(), n));
    return s;
  }
  template <typename T>
  std::vector<T> vector(uint64_t expected) {
    const uint64_t n = pod<uint64_t>();
    if (!ok_ || n != expected) { ok_ = false; return {}; }
    std::vector<T> v(n);
    ok_ = static_cast<bool>(in_.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T))));
    return v;
  }

 private:
  std::ifstream& in_;
  bool ok_ = true;
};

Result<CachedClip> analyse_entry(const ClipEntry& entry, const DatasetIndex& index,
                                 FeatureMirror* out_mirror) {
  auto clip = read_bvh_file(entry.path);
  if (!clip.ok()) return clip.status();
  auto analysis = analyse_clip(clip.value());
  if (!analysis.ok()) return Status::Error(entry.path + ": " + analysis.message());
  const ClipAnalysis& a = analysis.value();
  if (out_mirror) {
    const auto joints = resolve_joints(*a.clip.skeleton, feature_joint_names()).value();
    *out_mirror = FeatureMirror::FromPlan(plan_mirror(*a.clip.skeleton, decode_poses(a.clip)),
                                          joints);
  }
  CachedClip out;
  out.name = entry.name;
  out.style = index.style_index(entry.style);
  out.content = index.content_index(entry.content);
  out.split = split_of(entry.name);
  out.frames = a.features.frames;
  out.features = a.features.values;
  out.hip.resize(static_cast<size_t>(out.frames) * 4);
  out.contacts.resize(static_cast<size_t>(out.frames) * 2);
  for (int f = 0; f < out.frames; ++f) {
    out.hip[f * 4 + 0] = static_cast<float>(a.hip.velocity[f].x);
    out.hip[f * 4 + 1] = static_cast<float>(a.hip.velocity[f].y);
    out.hip[f * 4 + 2] = static_cast<float>(a.hip.velocity[f].z);
    out.hip[f * 4 + 3] = static_cast<float>(a.hip.yaw_rate[f]);
    out.contacts[f * 2 + 0] = a.contacts[f][0];
    out.contacts[f * 2 + 1] = a.contacts[f][1];
  }
  return out;
}

}  // namespace

long FeatureCache::total_frames() const {
  long n = 0;
  for (const CachedClip& clip : clips) n += clip.frames;
  return n;
}

Result<FeatureCache> build_feature_cache(const DatasetIndex& index, int threads,
                                         const std::function<void(int, int)>& progress) {
  const int total = static_cast<int>(index.clips.size());
  std::vector<std::optional<CachedClip>> results(total);
  std::atomic<int> next{0}, done{0};
  std::mutex error_mutex;
  std::string first_error;
  FeatureMirror mirror;
  const auto work = [&] {
    for (int i = next++; i < total; i = next++) {
      auto clip = analyse_entry(index.clips[i], index, i == 0 ? &mirror : nullptr);
      if (!clip.ok()) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (first_error.empty()) first_error = clip.message();
        next = total;  // Stop the other threads early.
        return;
      }
      results[i] = std::move(clip).value();
      const int finished = ++done;
      if (progress) progress(finished, total);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (!first_error.empty()) return Status::Error(first_error);

  FeatureCache cache;
  cache.data_hash = dataset_hash(index);
  cache.styles = index.styles;
  cache.contents = index.contents;
  cache.mirror = mirror;
  cache.feature_dimension = static_cast<int>(feature_joint_names().size()) * kFeaturesPerJoint;
  cache.clips.reserve(total);
  for (auto& clip : results) cache.clips.push_back(std::move(*clip));
  return cache;
}

Status save_feature_cache(const FeatureCache& cache, const std::string& path) {
  const std::string temporary = path + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) return Status::Error("cannot write " + temporary);
    Writer w(out);
    out.write(kMagic, sizeof kMagic);
    w.pod(FeatureCache::kFormatVersion);
    w.string(cache.data_hash);
    w.pod(static_cast<int32_t>(cache.feature_dimension));
    for (const auto* labels : {&cache.styles, &cache.contents}) {
      w.pod(static_cast<uint32_t>(labels->size()));
      for (const std::string& s : *labels) w.string(s);
    }
    w.pod(static_cast<uint32_t>(cache.mirror.partner.size()));
    for (size_t k = 0; k < cache.mirror.partner.size(); ++k) {
      w.pod(static_cast<int32_t>(cache.mirror.partner[k]));
      w.pod(cache.mirror.reflection[k]);
    }
    w.pod(static_cast<uint32_t>(cache.clips.size()));
    for (const CachedClip& clip : cache.clips) {
      w.string(clip.name);
      w.pod(static_cast<int32_t>(clip.style));
      w.pod(static_cast<int32_t>(clip.content));
      w.pod(static_cast<uint8_t>(clip.split == Split::kValidation));
      w.pod(static_cast<int32_t>(clip.frames));
      w.vector(clip.features);
      w.vector(clip.hip);
      w.vector(clip.contacts);
    }
    if (!out) return Status::Error("cannot write " + temporary);
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    return Status::Error("cannot rename " + temporary + " to " + path);
  }
  return Status::Ok();
}

Result<FeatureCache> load_feature_cache(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::Error("cannot open feature cache " + path);
  char magic[sizeof kMagic];
  if (!in.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof kMagic) != 0) {
    return Status::Error(path + " is not a motionstyle feature cache");
  }
  Reader r(in);
  const uint32_t version = r.pod<uint32_t>();
  if (r.ok() && version != FeatureCache::kFormatVersion) {
    return Status::Error(path + " is feature cache format version " + std::to_string(version) +
                         "; this build reads version " +
                         std::to_string(FeatureCache::kFormatVersion) + " (rebuild the cache)");
  }
  FeatureCache cache;
  cache.data_hash = r.string();
  cache.feature_dimension = r.pod<int32_t>();
  for (auto* labels : {&cache.styles, &cache.contents}) {
    const uint32_t n = r.pod<uint32_t>();
    if (!r.ok() || n > kMaxCount) break;
    for (uint32_t i = 0; i < n && r.ok(); ++i) labels->push_back(r.string());
  }
  const uint32_t mirror_joints = r.pod<uint32_t>();
  for (uint32_t k = 0; r.ok() && k < mirror_joints && k < kMaxCount; ++k) {
    cache.mirror.partner.push_back(r.pod<int32_t>());
    cache.mirror.reflection.push_back(r.pod<Vec3>());
  }
  const uint32_t clips = r.pod<uint32_t>();
  const auto bad = [&](const std::string& what) {
    return Status::Error(path + " is truncated or corrupt (" + what + ")");
  };
  if (!r.ok() || cache.feature_dimension <= 0 || clips > kMaxCount) return bad("header");
  for (int k : cache.mirror.partner) {
    if (k < 0 || k >= static_cast<int>(mirror_joints)) return bad("mirror table");
  }
  cache.clips.reserve(clips);
  for (uint32_t i = 0; i < clips; ++i) {
    CachedClip clip;
    clip.name = r.string();
    clip.style = r.pod<int32_t>();
    clip.content = r.pod<int32_t>();
    clip.split = r.pod<uint8_t>() ? Split::kValidation : Split::kTrain;
    clip.frames = r.pod<int32_t>();
    if (!r.ok() || clip.frames <= 0 || clip.frames > 100'000 || clip.style < 0 ||
        clip.style >= static_cast<int>(cache.styles.size()) || clip.content < 0 ||
        clip.content >= static_cast<int>(cache.contents.size())) {
      return bad("clip " + std::to_string(i));
    }
    clip.features = r.vector<float>(static_cast<uint64_t>(clip.frames) * cache.feature_dimension);
    clip.hip = r.vector<float>(static_cast<uint64_t>(clip.frames) * 4);
    clip.contacts = r.vector<uint8_t>(static_cast<uint64_t>(clip.frames) * 2);
    if (!r.ok()) return bad("clip " + std::to_string(i));
    cache.clips.push_back(std::move(clip));
  }
  return cache;
}

}  // namespace motionstyle
