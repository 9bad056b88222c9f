// The C allocator's settings for a process that runs the networks, set once at start-up.
#pragma once

namespace motionstyle::nn {

// Keeps freed memory in the heap for the next forward pass instead of handing it back to the
// kernel. glibc's defaults map every block over 128 KiB afresh (mmap) and trim the heap's top
// once 128 KiB are free, so a pass whose activations are a few MB faults and zeroes new pages
// on every call. With blocks up to 32 MiB taken from the heap and up to 64 MiB of free space
// kept, nn_bench at batch 16 (one thread, idle machine) ran 13-23% faster (bench/RESULTS.md).
// Memory stays bounded by the largest pass plus that 64 MiB per arena. glibc only; call before
// the first tensor operation.
void configure_allocator();

}  // namespace motionstyle::nn
