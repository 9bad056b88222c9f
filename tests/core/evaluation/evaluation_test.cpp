#include "core/evaluation/evaluation.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "core/stylize/stylizer_test_support.h"

namespace motionstyle {
namespace {

const EvaluationRow* find_row(const EvaluationReport& report, const std::string& experiment, const std::string& method) {
  for (const EvaluationRow& r : report.rows) {
    if (r.experiment == experiment && r.method == method) return &r;
  }
  return nullptr;
}

// A few validation pairs through the whole table on the bundled model: the contact experiment's
// row without the pairs whose path has no room for the timing's steps counts every output of
// the contact row but those, and its figures are of the same outputs.
TEST(Evaluation, TheContactRowWithoutImpossiblePairsCountsEveryOtherPair) {
  const char* dir = std::getenv("MOTIONSTYLE_DATA_DIR");
  if (!dir) GTEST_SKIP() << "MOTIONSTYLE_DATA_DIR is not set";
  auto index = index_dataset(dir);
  ASSERT_TRUE(index.ok()) << index.message();
  EvaluationOptions options;
  options.limit = 12;
  options.contact_editing = false;
  auto report = evaluate(testing::bundled_stylizer(), index.value(), options);
  ASSERT_TRUE(report.ok()) << report.message();

  const EvaluationRow* all = find_row(report.value(), "Contact 1.0", "Ours");
  const EvaluationRow* feasible =
      find_row(report.value(), "Contact 1.0", "Ours, but locomotion timed by a clip that stands");
  const EvaluationRow* impossible = find_row(report.value(), "Contact 1.0, locomotion from in place", "Ours");
  ASSERT_TRUE(all && feasible && impossible);
  EXPECT_EQ(all->samples, 12);
  EXPECT_EQ(feasible->samples + impossible->samples, all->samples);
  // Both parts non-empty, or a row that counted every pair (or none) would pass the sum.
  ASSERT_GT(feasible->samples, 0);
  ASSERT_GT(impossible->samples, 0);
  // XZ is a mean over outputs: the contact row's is its two parts' weighted mean (the impossible
  // pairs' row restyles the same requests a second time, in other batches).
  const double weighted_xz = (feasible->xz_cm * feasible->samples + impossible->xz_cm * impossible->samples) / all->samples;
  EXPECT_NEAR(all->xz_cm, weighted_xz, 0.01 * all->xz_cm + 0.01);
  for (const EvaluationRow* r : {all, feasible}) {
    EXPECT_GE(r->contact_precision, 0.0);
    EXPECT_LE(r->contact_precision, 1.0);
  }
}

}  // namespace
}  // namespace motionstyle
