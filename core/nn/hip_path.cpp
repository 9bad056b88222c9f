#include "core/nn/hip_path.h"

namespace motionstyle::nn {

torch::Tensor project_hip_path(const torch::Tensor& hip_cm) {
  const torch::Tensor yaw = hip_cm.select(2, 3).cumsum(1);
  const torch::Tensor vx = hip_cm.select(2, 0), vz = hip_cm.select(2, 2);
  // Local (x, z) rotated by the yaw about +y into the world, then summed.
  const torch::Tensor dx = vx * yaw.cos() + vz * yaw.sin();
  const torch::Tensor dz = -vx * yaw.sin() + vz * yaw.cos();
  return torch::stack({dx.cumsum(1), dz.cumsum(1)}, 2);
}

}  // namespace motionstyle::nn
