#include "core/nn/threads.h"

#include <dlfcn.h>
#include <torch/torch.h>

namespace motionstyle::nn {

void configure_threads(int intra_op_threads) {
  torch::set_num_threads(intra_op_threads);
  // Looked up at run time: the system BLAS may be OpenBLAS or the reference one.
  using SetThreads = void (*)(int);
  if (auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) {
    set(intra_op_threads);
  }
}

}  // namespace motionstyle::nn
