// Thread counts for libtorch and the BLAS beneath it, set once at start-up.
#pragma once

namespace motionstyle::nn {

// Sets libtorch's intra-op threads and, when the BLAS is OpenBLAS, its own pool to the same
// count: otherwise OpenBLAS keeps one busy thread per core beside libtorch's and two processes
// (or workers) oversubscribe the cores. Measured: one manifold training step at one thread ran
// 1.5 steps/s beside a second training process with OpenBLAS at its default, 2.2 with this.
// Call before the first tensor operation; not thread-safe.
void configure_threads(int intra_op_threads);

}  // namespace motionstyle::nn
