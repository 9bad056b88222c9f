// Which clips make up a training set: the Bandai-Namco layout or a studio's CSV manifest, and
// the fixed train/validation split.
#pragma once

#include <string>
#include <vector>

#include "core/motion/status.h"

namespace motionstyle {

struct ClipEntry {
  std::string path;     // BVH file.
  std::string name;     // File name without folder and extension; the split is keyed on it.
  std::string style;    // e.g. "elderly".
  std::string content;  // e.g. "walk".
};

struct DatasetIndex {
  std::vector<ClipEntry> clips;     // Sorted by name, so every run sees the same order.
  std::vector<std::string> styles;  // Sorted label names; a clip's style index is its position.
  std::vector<std::string> contents;

  int style_index(const std::string& style) const;
  int content_index(const std::string& content) const;
};

// Reads `root`/data/dataset-N_{content}_{style}_{id}.bvh (the layout of a Bandai-Namco
// dataset folder: docs/design.md §3.5, the README's "Training data").
Result<DatasetIndex> index_bandai_namco(const std::string& root);

// Reads a CSV manifest with a header naming the columns path, style and content (any order,
// other columns ignored). Relative paths are relative to the manifest's folder.
Result<DatasetIndex> index_manifest(const std::string& csv_path);

// Either of the above: a .csv file is a manifest, a folder is the Bandai-Namco layout. Several
// sources, comma-separated, make one index; a style name that an earlier source has too is
// labelled NAME-TAG in the later one (TAG "d1" for dataset 1's clips, else the manifest's file
// name), so that each capture set's styles stay its own. A source starting `~/` is under $HOME.
Result<DatasetIndex> index_dataset(const std::string& paths);

// `index` less every clip of the styles named (as the index labels them: "sad", "active-d1"):
// a training set that leaves those styles out, so that their clips judge how a model does on
// styles it never saw. Names it does not have are an error.
Result<DatasetIndex> without_styles(DatasetIndex index, const std::vector<std::string>& styles);

enum class Split { kTrain, kValidation };

// Fixed by clip name alone, so that the split never changes when clips are added or the order
// differs: a hash keeps about one clip in ten for validation; of dataset 1's clips
// (dataset-1_*), each style's take of one locomotion content, picked by the style's name.
Split split_of(const std::string& clip_name);

// A short hex digest of the clips' names, labels and file sizes: recorded in checkpoints so a
// model says which data it was trained on.
std::string dataset_hash(const DatasetIndex& index);

}  // namespace motionstyle
