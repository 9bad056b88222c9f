#include "core/nn/allocator.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace motionstyle::nn {

void configure_allocator() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
#endif
}

}  // namespace motionstyle::nn
