// The contract: every route of openapi.yaml is served, and every example in proto/examples
// (named ENDPOINT.STATUS.WHAT.json; "@path" strings stand for that file's text) validates
// against its schema and gets the documented status, with a body of the documented shape.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "json_schema.h"
#include "server_process.h"

namespace motionstyle::testing {
namespace {

using nlohmann::json;

ServerProcess& server() {
  static ServerProcess s({"--workers", "2"});
  return s;
}

// "@relative/path" strings become the text of that file in the source tree.
json expand(json value) {
  if (value.is_string() && value.get<std::string>().rfind("@", 0) == 0) {
    return read_text(source_path(value.get<std::string>().substr(1)));
  }
  if (value.is_object() || value.is_array()) {
    for (auto& v : value) v = expand(v);
  }
  return value;
}

TEST(Contract, EveryRouteOfTheOpenApiFileIsServed) {
  std::ifstream in(source_path("openapi.yaml"));
  const std::regex path_line("^  (/[a-z.-]+):\\s*$"), method_line("^    (get|post):\\s*$");
  std::string line, path;
  int routes = 0;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_match(line, m, path_line)) path = m[1];
    if (!std::regex_match(line, m, method_line) || path.empty()) continue;
    auto client = server().client();
    auto response = m[1] == "get" ? client->Get(path.c_str()) : client->Post(path.c_str(), "{}", "application/json");
    ASSERT_TRUE(response) << path;
    EXPECT_NE(response->status, 404) << m[1] << " " << path;
    EXPECT_NE(response->status, 405) << m[1] << " " << path;
    EXPECT_LT(response->status, 500) << m[1] << " " << path;
    ++routes;
  }
  EXPECT_EQ(routes, 12);  // 4 POST-only, POST and GET /metrics, 6 GET-only.
}

TEST(Contract, TheServerServesItsContractAndVersion) {
  auto client = server().client();
  auto contract = client->Get("/openapi.yaml");
  ASSERT_TRUE(contract);
  EXPECT_EQ(contract->status, 200);
  EXPECT_EQ(contract->body, read_text(source_path("openapi.yaml")));
  auto version = client->Get("/version");
  ASSERT_TRUE(version);
  const json v = json::parse(version->body);
  EXPECT_FALSE(v["version"].get<std::string>().empty());
  EXPECT_FALSE(v["git_revision"].get<std::string>().empty());
  ASSERT_EQ(v["models"].size(), 4u);
  for (const json& m : v["models"]) {
    EXPECT_TRUE(m.contains("tag") && m.contains("steps") && m.contains("data_hash")) << m.dump();
  }
}

TEST(Contract, WithoutTheBuiltPageTheRootSaysSoAndTheApiServes) {
  ServerProcess bare({"--workers", "1", "--web-dir", scratch_dir() + "/no-page-here"});
  auto root = bare.client()->Get("/");
  ASSERT_TRUE(root);
  EXPECT_EQ(root->status, 404);
  EXPECT_NE(json::parse(root->body)["error"]["message"].get<std::string>().find("not built"), std::string::npos);
  EXPECT_EQ(bare.client()->Get("/healthz")->status, 200);
}

TEST(Contract, EveryExampleValidatesAndGetsItsDocumentedStatus) {
  const std::string proto = source_path("proto");
  const std::map<std::string, std::string> schema_of = {
      {"transfer", "transfer.request.schema.json"}, {"interpolate", "interpolate.request.schema.json"},
      {"edit-contacts", "edit_contacts.request.schema.json"}, {"project", "project.request.schema.json"},
      {"metrics", "metrics.request.schema.json"}};
  const json error_schema = json::parse(read_text(proto + "/error.response.schema.json"));
  const json stylized_schema = json::parse(read_text(proto + "/stylized.response.schema.json"));
  int examples = 0;
  for (const auto& entry : std::filesystem::directory_iterator(proto + "/examples")) {
    const std::string name = entry.path().filename().string();
    const std::string endpoint = name.substr(0, name.find('.'));
    const int status = std::stoi(name.substr(endpoint.size() + 1, 3));
    ASSERT_TRUE(schema_of.count(endpoint)) << name;
    const json body = expand(json::parse(read_text(entry.path().string())));
    if (status != 400) {  // 400 examples show what the schema (and the server) refuse.
      const json schema = json::parse(read_text(proto + "/" + schema_of.at(endpoint)));
      EXPECT_EQ(schema_problem(body, schema, proto), "") << name;
    }
    auto response = server().client()->Post(("/" + endpoint).c_str(), body.dump(), "application/json");
    ASSERT_TRUE(response) << name;
    EXPECT_EQ(response->status, status) << name << ": " << response->body.substr(0, 300);
    const json answer = json::parse(response->body, nullptr, false);
    if (status >= 400) {
      EXPECT_EQ(schema_problem(answer, error_schema, proto), "") << name;
    } else if (endpoint == "transfer" || endpoint == "project" || endpoint == "edit-contacts") {
      EXPECT_EQ(schema_problem(answer, stylized_schema, proto), "") << name;
    } else if (endpoint == "interpolate") {
      for (const json& r : answer["results"]) EXPECT_EQ(schema_problem(r, stylized_schema, proto), "") << name;
    }
    ++examples;
  }
  EXPECT_GE(examples, 10);
}

}  // namespace
}  // namespace motionstyle::testing
