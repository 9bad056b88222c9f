#include "core/nn/precision.h"

#include <ATen/autocast_mode.h>
#include <gtest/gtest.h>
#include <torch/torch.h>

namespace motionstyle::nn {
namespace {

TEST(Precision, ParsesTheThreeChoicesAndNamesThemOnError) {
  EXPECT_EQ(parse_precision("auto").value(), Precision::kAuto);
  EXPECT_EQ(parse_precision("fp32").value(), Precision::kFp32);
  EXPECT_EQ(parse_precision("bf16").value(), Precision::kBf16);
  auto bad = parse_precision("fp16");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("auto, fp32 or bf16"), std::string::npos) << bad.message();
  EXPECT_STREQ(precision_name(Precision::kBf16), "bf16");
}

TEST(Precision, AutoFollowsTheCpuAndExplicitChoicesStay) {
  EXPECT_EQ(resolve_precision(Precision::kAuto), cpu_has_native_bf16() ? Precision::kBf16 : Precision::kFp32);
  EXPECT_EQ(resolve_precision(Precision::kFp32), Precision::kFp32);
  EXPECT_EQ(resolve_precision(Precision::kBf16), Precision::kBf16);
}

TEST(Precision, AutocastHoldsForTheScopeOnly) {
  torch::NoGradGuard no_grad;
  const torch::Tensor a = torch::randn({8, 16}), b = torch::randn({16, 4});
  EXPECT_FALSE(at::autocast::is_cpu_enabled());
  {
    const ScopedBf16Autocast scope(true);
    EXPECT_TRUE(at::autocast::is_cpu_enabled());
    EXPECT_EQ(torch::mm(a, b).scalar_type(), torch::kBFloat16);
    {
      const ScopedBf16Autocast off(false);  // Disabled: changes nothing.
      EXPECT_TRUE(at::autocast::is_cpu_enabled());
    }
  }
  EXPECT_FALSE(at::autocast::is_cpu_enabled());
  EXPECT_EQ(torch::mm(a, b).scalar_type(), torch::kFloat32);
}

}  // namespace
}  // namespace motionstyle::nn
