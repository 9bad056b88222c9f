#include "server/process_memory.h"

#include <malloc.h>
#include <unistd.h>

#include <cstdio>

namespace motionstyle::server {

ProcessMemory read_process_memory() {
  ProcessMemory m;
  if (FILE* statm = std::fopen("/proc/self/statm", "r")) {
    long pages = 0, resident = 0;
    if (std::fscanf(statm, "%ld %ld", &pages, &resident) == 2) {
      m.resident_bytes = static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE));
    }
    std::fclose(statm);
  }
  // mallinfo2 walks every arena under its lock: cheap at the rate /metrics is scraped.
  const struct mallinfo2 info = mallinfo2();
  m.heap_mapped_bytes = static_cast<double>(info.hblkhd);
  m.heap_in_use_bytes = static_cast<double>(info.uordblks + info.hblkhd);
  m.heap_free_bytes = static_cast<double>(info.fordblks);
  return m;
}

}  // namespace motionstyle::server
