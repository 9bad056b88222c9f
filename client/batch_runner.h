// `motionstyle batch`: the jobs of a manifest spread over one or several servers by a pool of
// client threads. Resumable: a job whose output exists is skipped, and outputs are written to a
// temporary file and renamed, so a killed run never leaves a half-written BVH under its name.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "client/batch_manifest.h"
#include "client/motion_files.h"
#include "client/server_pool.h"

namespace motionstyle {

enum class ProgressStyle { kBar, kLines, kNone };

struct BatchOptions {
  std::vector<std::string> servers;  // Base URLs; jobs go round-robin.
  std::string api_key;
  MotionFileOptions motion;  // --up-axis, --rig, --channels, --joint-map: sent with every clip.
  std::string out_dir;
  int concurrency = 4;  // Requests in flight at once.
  int first_row = 1;    // --range, both included.
  int last_row = 1 << 30;
  RetryPolicy retry;
  double timeout_seconds = 600;  // Per request.
  ProgressStyle progress = ProgressStyle::kLines;
};

struct JobOutcome {
  int row = 0;
  std::string output;
  std::string state;  // "done", "skipped" (its output was there) or "failed".
  std::string error;  // Why it failed.
  double seconds = 0;
  int attempts = 0;
};

struct BatchSummary {
  std::vector<JobOutcome> jobs;  // In manifest order.
  double seconds = 0;
  int count(const std::string& state) const;
  // {"jobs", "done", "skipped", "failed", "seconds", "jobs_per_second", "servers", "failures": [...]}.
  nlohmann::json to_json(const BatchOptions& options) const;
};

// Runs the jobs of `jobs` in the options' range; progress goes to stderr.
BatchSummary run_batch_jobs(const std::vector<BatchJob>& jobs, const BatchOptions& options);

// The command: `motionstyle batch MANIFEST --out-dir DIR ...`; the exit code (1 if a job failed).
int run_batch(const std::vector<std::string>& args);

}  // namespace motionstyle
