// The server's settings: flags, each also settable as a MOTIONSTYLE_* environment variable
// (the flag wins), e.g. --max-batch or MOTIONSTYLE_MAX_BATCH.
#pragma once

#include <string>
#include <vector>

#include "core/motion/status.h"
#include "core/nn/precision.h"
#include "server/batcher.h"
#include "server/service.h"

namespace motionstyle::server {

struct ServerConfig {
  std::string host = "127.0.0.1";
  int port = 8080;  // 0: any free port (printed on start).
  std::string models = "models/default";
  int intra_op_threads = 1;  // Per worker: workers x threads should fit the cores.
  // The networks' arithmetic; auto takes bf16 where the CPU multiplies it natively.
  nn::Precision precision = nn::Precision::kFp32;
  // Adam steps fitting a transfer's posture to its style clip, where the style is a clip of the
  // same kind of motion (core/stylize/posture_refinement.h); 0: the network's answer alone.
  int refine_steps = kDefaultRefineSteps;
  std::string api_key_file;
  std::string web_dir = "web/dist";  // The page at GET /, when it is built there.
  BatcherOptions batcher;
  ServiceOptions service;
};

extern const char* kServerUsage;

// Fails on an unknown flag or a bad value, naming it; "--help" gives the usage as the error.
Result<ServerConfig> parse_server_config(const std::vector<std::string>& args);

}  // namespace motionstyle::server
