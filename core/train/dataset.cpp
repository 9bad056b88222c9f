#include "core/train/dataset.h"

#include <algorithm>
#include <cstdio>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <cstdlib>
#include <set>
#include <sstream>

namespace motionstyle {
namespace {

namespace fs = std::filesystem;

uint64_t fnv1a(std::string_view text, uint64_t hash = 1469598103934665603ull) {
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return hash;
}

void finish_index(DatasetIndex* index) {
  std::sort(index->clips.begin(), index->clips.end(),
            [](const ClipEntry& a, const ClipEntry& b) { return a.name < b.name; });
  std::set<std::string> styles, contents;
  for (const ClipEntry& clip : index->clips) {
    styles.insert(clip.style);
    contents.insert(clip.content);
  }
  index->styles.assign(styles.begin(), styles.end());
  index->contents.assign(contents.begin(), contents.end());
}

// Splits one CSV line; quotes allow commas inside a field.
std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '"') {
      if (quoted && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else {
        quoted = !quoted;
      }
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  for (std::string& f : fields) {
    const size_t begin = f.find_first_not_of(" \t");
    const size_t end = f.find_last_not_of(" \t");
    f = begin == std::string::npos ? "" : f.substr(begin, end - begin + 1);
  }
  return fields;
}

}  // namespace

int DatasetIndex::style_index(const std::string& style) const {
  const auto it = std::lower_bound(styles.begin(), styles.end(), style);
  return it != styles.end() && *it == style ? static_cast<int>(it - styles.begin()) : -1;
}

int DatasetIndex::content_index(const std::string& content) const {
  const auto it = std::lower_bound(contents.begin(), contents.end(), content);
  return it != contents.end() && *it == content ? static_cast<int>(it - contents.begin()) : -1;
}

Result<DatasetIndex> index_bandai_namco(const std::string& root) {
  const fs::path data = fs::path(root) / "data";
  std::error_code error;
  if (!fs::is_directory(data, error)) {
    return Status::Error(data.string() + " is not a folder (expected the Bandai-Namco layout)");
  }
  DatasetIndex index;
  for (const auto& entry : fs::directory_iterator(data, error)) {
    if (entry.path().extension() != ".bvh") continue;
    const std::string name = entry.path().stem().string();
    // dataset-2_{content}_{style}_{id}: contents and styles use hyphens, never underscores.
    std::vector<std::string> parts;
    std::stringstream stream(name);
    for (std::string part; std::getline(stream, part, '_');) parts.push_back(part);
    if (parts.size() != 4) {
      return Status::Error(entry.path().string() +
                           ": name is not dataset-2_{content}_{style}_{id}.bvh");
    }
    index.clips.push_back({entry.path().string(), name, parts[2], parts[1]});
  }
  if (error) return Status::Error("cannot list " + data.string() + ": " + error.message());
  if (index.clips.empty()) return Status::Error("no .bvh files in " + data.string());
  finish_index(&index);
  return index;
}

Result<DatasetIndex> index_manifest(const std::string& csv_path) {
  std::ifstream file(csv_path);
  if (!file) return Status::Error("cannot open " + csv_path);
  std::string line;
  if (!std::getline(file, line)) return Status::Error(csv_path + ": empty manifest");
  const std::vector<std::string> header = split_csv_line(line);
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  };
  const int path_column = column("path"), style_column = column("style"),
            content_column = column("content");
  if (path_column < 0 || style_column < 0 || content_column < 0) {
    return Status::Error(csv_path + ": line 1: the header must name the columns path, style and "
                         "content");
  }
  const fs::path folder = fs::path(csv_path).parent_path();
  DatasetIndex index;
  std::set<std::string> names;
  for (int line_number = 2; std::getline(file, line); ++line_number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::vector<std::string> fields = split_csv_line(line);
    const auto field = [&](int c) { return c < static_cast<int>(fields.size()) ? fields[c] : ""; };
    const std::string where = csv_path + ": line " + std::to_string(line_number) + ": ";
    ClipEntry clip{field(path_column), "", field(style_column), field(content_column)};
    if (clip.path.empty() || clip.style.empty() || clip.content.empty()) {
      return Status::Error(where + "path, style and content must all be given");
    }
    fs::path path(clip.path);
    if (path.is_relative()) path = folder / path;
    clip.path = path.lexically_normal().string();
    clip.name = path.stem().string();
    if (!names.insert(clip.name).second) {
      return Status::Error(where + "a clip named " + clip.name + " is listed twice");
    }
    index.clips.push_back(std::move(clip));
  }
  if (index.clips.empty()) return Status::Error(csv_path + ": the manifest lists no clips");
  finish_index(&index);
  return index;
}

namespace {

Result<DatasetIndex> index_one(const std::string& path) {
  if (fs::path(path).extension() == ".csv") return index_manifest(path);
  return index_bandai_namco(path);
}

// What names a source when its styles must be told apart from another's: a Bandai-Namco
// folder by its clips' "dataset-N" prefix ("d1"), a manifest by its file name.
std::string source_tag(const std::string& path, const DatasetIndex& index) {
  const std::string& first = index.clips.front().name;
  if (first.rfind("dataset-", 0) == 0) return "d" + first.substr(8, first.find('_') - 8);
  return fs::path(path).stem().string();
}

}  // namespace

Result<DatasetIndex> index_dataset(const std::string& paths) {
  std::vector<std::string> sources;
  std::stringstream stream(paths);
  for (std::string source; std::getline(stream, source, ',');) {
    // The shell expands a ~ only at the list's start: `~/d2,~/d1` would leave the second.
    const char* home = std::getenv("HOME");
    if (source.rfind("~/", 0) == 0 && home) source = home + source.substr(1);
    if (!source.empty()) sources.push_back(source);
  }
  if (sources.empty()) return Status::Error("no data source given");
  DatasetIndex merged;
  std::set<std::string> names, earlier_styles;
  for (const std::string& source : sources) {
    auto index = index_one(source);
    if (!index.ok()) return index.status();
    const std::string tag = source_tag(source, index.value());
    for (ClipEntry& clip : index.value().clips) {
      if (!names.insert(clip.name).second) {
        return Status::Error(source + ": a clip named " + clip.name + " is in two sources");
      }
      // Two capture sets' performances of one style name are different people acting it:
      // kept as styles of their own.
      if (earlier_styles.count(clip.style)) clip.style += "-" + tag;
      merged.clips.push_back(std::move(clip));
    }
    earlier_styles.insert(index.value().styles.begin(), index.value().styles.end());
  }
  finish_index(&merged);
  return merged;
}

Result<DatasetIndex> without_styles(DatasetIndex index, const std::vector<std::string>& styles) {
  for (const std::string& style : styles) {
    if (index.style_index(style) < 0) return Status::Error("the data has no style named " + style);
  }
  const std::set<std::string> left_out(styles.begin(), styles.end());
  index.clips.erase(std::remove_if(index.clips.begin(), index.clips.end(),
                                   [&](const ClipEntry& clip) { return left_out.count(clip.style) > 0; }),
                    index.clips.end());
  if (index.clips.empty()) return Status::Error("leaving out those styles leaves no clips");
  finish_index(&index);
  return index;
}

Split split_of(const std::string& clip_name) {
  // Dataset 1 has about one take per (content, style): a tenth by hash would leave most of its
  // styles with no validation clip. Each style keeps one of its locomotion takes back instead,
  // which one picked by the style's name.
  static const std::string kDataset1 = "dataset-1_";
  if (clip_name.rfind(kDataset1, 0) == 0) {
    static const char* kLocomotion[] = {"dash", "run", "walk", "walk-back", "walk-left"};
    std::vector<std::string> parts;
    std::stringstream stream(clip_name);
    for (std::string part; std::getline(stream, part, '_');) parts.push_back(part);
    if (parts.size() == 4) {
      const std::string& held_out = kLocomotion[fnv1a(parts[2]) % 5];
      return parts[1] == held_out ? Split::kValidation : Split::kTrain;
    }
  }
  return fnv1a(clip_name) % 10 == 3 ? Split::kValidation : Split::kTrain;
}

std::string dataset_hash(const DatasetIndex& index) {
  uint64_t hash = fnv1a("motionstyle-dataset");
  for (const ClipEntry& clip : index.clips) {
    std::error_code error;
    const auto size = fs::file_size(clip.path, error);
    hash = fnv1a(clip.name + "|" + clip.style + "|" + clip.content + "|" +
                     std::to_string(error ? 0 : size) + "\n",
                 hash);
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

}  // namespace motionstyle
