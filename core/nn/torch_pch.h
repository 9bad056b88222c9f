// Precompiled header for the translation units that use libtorch: parsing torch/torch.h costs
// ~10 s per file on this machine, so it is parsed once per target.
#pragma once

#include <torch/torch.h>
