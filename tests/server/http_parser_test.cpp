#include "server/http_parser.h"

#include <gtest/gtest.h>

namespace motionstyle::server {
namespace {

HttpLimits small_limits() {
  HttpLimits limits;
  limits.max_header_bytes = 1024;
  limits.max_body_bytes = 100;
  return limits;
}

TEST(HttpRequestParser, ReadsARequestFedOneByteAtATime) {
  const std::string wire = "POST /transfer?style=elderly&x=a%20b+c HTTP/1.1\r\nHost: h\r\nContent-Length: 5\r\n\r\nhello";
  HttpRequestParser parser(small_limits());
  for (char c : wire) {
    ASSERT_FALSE(parser.done());
    EXPECT_EQ(parser.feed(std::string_view(&c, 1)), 1u);
  }
  ASSERT_TRUE(parser.done());
  const HttpRequest r = parser.take();
  EXPECT_EQ(r.method, "POST");
  EXPECT_EQ(r.path, "/transfer");
  EXPECT_EQ(r.get_header_value("host"), "h");
  EXPECT_EQ(r.body, "hello");
  EXPECT_EQ(r.params.find("style")->second, "elderly");
  EXPECT_EQ(r.params.find("x")->second, "a b c");
}

TEST(HttpRequestParser, StopsAtTheEndOfEachPipelinedRequest) {
  const std::string wire = "GET /healthz HTTP/1.1\r\n\r\nPOST /a HTTP/1.1\r\nContent-Length: 2\r\n\r\nokGET /readyz HTTP/1.1\r\n\r\n";
  HttpRequestParser parser(small_limits());
  std::string_view rest(wire);
  std::vector<std::string> paths;
  while (!rest.empty()) {
    rest.remove_prefix(parser.feed(rest));
    ASSERT_TRUE(parser.done());
    paths.push_back(parser.take().path);
  }
  EXPECT_EQ(paths, (std::vector<std::string>{"/healthz", "/a", "/readyz"}));
}

TEST(HttpRequestParser, DecodesChunkedBodies) {
  HttpRequestParser parser(small_limits());
  const std::string wire = "POST /p HTTP/1.1\r\nTransfer-Encoding: chunked\r\n\r\n5;ext=1\r\nhello\r\n6\r\n world\r\n0\r\nTrailer: x\r\n\r\n";
  EXPECT_EQ(parser.feed(wire), wire.size());
  ASSERT_TRUE(parser.done());
  EXPECT_EQ(parser.take().body, "hello world");
}

TEST(HttpRequestParser, RefusesAChunkedBodyAsSoonAsItPassesTheLimit) {
  HttpRequestParser parser(small_limits());
  parser.feed("POST /p HTTP/1.1\r\nTransfer-Encoding: chunked\r\n\r\n");
  parser.feed("40\r\n" + std::string(64, 'a') + "\r\n");
  EXPECT_FALSE(parser.failed());
  // The next chunk's size alone says the body would pass 100 bytes: refused before its data.
  parser.feed("40\r\n");
  ASSERT_TRUE(parser.failed());
  EXPECT_EQ(parser.error().kind, ErrorKind::kTooLarge);
}

TEST(HttpRequestParser, RefusesALargeContentLengthBeforeTheBody) {
  HttpRequestParser parser(small_limits());
  parser.feed("POST /p HTTP/1.1\r\nContent-Length: 101\r\n\r\n");
  ASSERT_TRUE(parser.failed());
  EXPECT_EQ(parser.error().kind, ErrorKind::kTooLarge);
}

TEST(HttpRequestParser, RefusesHeadersBeyondTheLimit) {
  HttpRequestParser parser(small_limits());
  parser.feed("GET / HTTP/1.1\r\nX: " + std::string(2000, 'a'));
  ASSERT_TRUE(parser.failed());
  EXPECT_EQ(parser.error().kind, ErrorKind::kHeadersTooLarge);
}

TEST(HttpRequestParser, RefusesAmbiguousFraming) {
  for (const std::string& wire : {
           std::string("POST / HTTP/1.1\r\nContent-Length: 3\r\nTransfer-Encoding: chunked\r\n\r\n"),
           std::string("POST / HTTP/1.1\r\nContent-Length: 3\r\nContent-Length: 4\r\n\r\n"),
           std::string("POST / HTTP/1.1\r\nContent-Length: -3\r\n\r\n"),
           std::string("POST / HTTP/1.1\r\nTransfer-Encoding: gzip\r\n\r\n"),
           std::string("GET / HTTP/1.1\r\n folded: x\r\n\r\n"),
           std::string("GET nopath HTTP/1.1\r\n\r\n"),
           std::string("GET /?a=%F HTTP/1.1\r\n\r\n"),
       }) {
    HttpRequestParser parser(small_limits());
    parser.feed(wire);
    EXPECT_TRUE(parser.failed()) << wire;
  }
}

TEST(HttpRequestParser, KnowsWhenTheClientWantsToCloseOrContinue) {
  HttpRequestParser old_http(small_limits());
  old_http.feed("GET / HTTP/1.0\r\n\r\n");
  EXPECT_TRUE(old_http.wants_close());
  HttpRequestParser closing(small_limits());
  closing.feed("GET / HTTP/1.1\r\nConnection: close\r\n\r\n");
  EXPECT_TRUE(closing.wants_close());
  HttpRequestParser expecting(small_limits());
  expecting.feed("POST / HTTP/1.1\r\nContent-Length: 4\r\nExpect: 100-continue\r\n\r\n");
  EXPECT_TRUE(expecting.headers_complete());
  EXPECT_TRUE(expecting.expects_continue());
  EXPECT_FALSE(expecting.done());
}

TEST(QueryString, KeepsInvalidUtf8BytesForTheReaderToRefuse) {
  std::multimap<std::string, std::string> params;
  ASSERT_TRUE(parse_query("style=%FF&%FF=1", params));
  EXPECT_EQ(params.find("style")->second, "\xFF");
  EXPECT_EQ(params.count("\xFF"), 1u);
}

}  // namespace
}  // namespace motionstyle::server
