// Replays the committed corpora of the server's fuzz targets (fuzz/corpus/*), so that what
// the fuzzers found stays fixed. The targets trap on a broken invariant.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "fuzz/server_fuzz_targets.h"
#include "test_support.h"

namespace motionstyle::testing {
namespace {

int replay(const std::string& corpus, void (*target)(const uint8_t*, size_t)) {
  int inputs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(source_path("fuzz/corpus/" + corpus))) {
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    target(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
    ++inputs;
  }
  return inputs;
}

TEST(FuzzCorpus, HttpRequestParser) { EXPECT_GT(replay("http_request", fuzz::fuzz_http_request), 0); }
TEST(FuzzCorpus, RequestBodies) { EXPECT_GT(replay("request_body", fuzz::fuzz_request_body), 0); }
TEST(FuzzCorpus, QueryStringsAndHeaders) { EXPECT_GT(replay("query_and_headers", fuzz::fuzz_query_and_headers), 0); }
TEST(FuzzCorpus, GltfReader) { EXPECT_GT(replay("gltf_reader", fuzz::fuzz_gltf), 0); }

}  // namespace
}  // namespace motionstyle::testing
