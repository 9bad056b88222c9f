#include "server/startup_timeline.h"

#include <time.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace motionstyle::server {
namespace {

// Seconds since the process was created, or a negative number where /proc cannot say. Field 22
// of /proc/self/stat is the start in clock ticks since boot, the clock CLOCK_BOOTTIME counts.
double seconds_since_process_creation() {
  std::ifstream file("/proc/self/stat");
  std::string stat((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const size_t name_end = stat.rfind(')');  // The command name may hold spaces and brackets.
  if (name_end == std::string::npos) return -1;
  std::istringstream fields(stat.substr(name_end + 1));
  std::string field;
  for (int i = 3; i <= 22 && fields >> field; ++i) {
  }
  if (!fields) return -1;
  const long ticks_per_second = sysconf(_SC_CLK_TCK);
  timespec now{};
  if (ticks_per_second <= 0 || clock_gettime(CLOCK_BOOTTIME, &now) != 0) return -1;
  const double started = std::stod(field) / static_cast<double>(ticks_per_second);
  const double elapsed = static_cast<double>(now.tv_sec) + now.tv_nsec * 1e-9 - started;
  return elapsed >= 0 ? elapsed : -1;
}

double rounded(double seconds) { return std::round(seconds * 1000.0) / 1000.0; }

}  // namespace

StartupTimeline::StartupTimeline() : main_start_(Clock::now()), last_(main_start_) {
  const double before = seconds_since_process_creation();
  process_start_ = main_start_ - std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double>(std::max(0.0, before)));
}

void StartupTimeline::mark(const std::string& phase) {
  const Clock::time_point now = Clock::now();
  phases_.emplace_back(phase, std::chrono::duration<double>(now - last_).count());
  last_ = now;
}

double StartupTimeline::total_seconds() const {
  return std::chrono::duration<double>(Clock::now() - process_start_).count();
}

std::string StartupTimeline::json() const {
  nlohmann::ordered_json j;
  j["before_main_s"] = rounded(std::chrono::duration<double>(main_start_ - process_start_).count());
  for (const auto& [phase, seconds] : phases_) j[phase + "_s"] = rounded(seconds);
  j["total_s"] = rounded(total_seconds());
  return j.dump();
}

}  // namespace motionstyle::server
