// How long start-up took, phase by phase, from the moment the process was created (so the
// shared libraries' loading and static initialisers before main count too): logged at ready,
// so that an operator sees where a slow start went.
#pragma once

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace motionstyle::server {

class StartupTimeline {
 public:
  // Starts at the process's creation, read from /proc/self/stat (to 10 ms); where that cannot
  // be read, at this call.
  StartupTimeline();

  // Closes the phase that ran since the last mark (or since main began, for the first).
  void mark(const std::string& phase);

  // Seconds from the process's creation to now.
  double total_seconds() const;

  // {"before_main_s": ..., "<phase>_s": ..., ..., "total_s": ...}, rounded to milliseconds.
  std::string json() const;

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point process_start_, main_start_, last_;
  std::vector<std::pair<std::string, double>> phases_;
};

}  // namespace motionstyle::server
