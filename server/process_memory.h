// Where the server's memory is, for GET /metrics: the resident size and what glibc's malloc
// holds (live allocations, and freed memory its arenas keep rather than return to the kernel).
#pragma once

namespace motionstyle::server {

struct ProcessMemory {
  double resident_bytes = 0;     // RSS (/proc/self/statm).
  double heap_in_use_bytes = 0;  // Live malloc allocations, the large separately mapped ones included.
  double heap_mapped_bytes = 0;  // Of those, the large blocks malloc maps on their own (tensors, bodies).
  double heap_free_bytes = 0;    // Freed but kept in malloc's arenas: reused, not returned.
};

ProcessMemory read_process_memory();

}  // namespace motionstyle::server
