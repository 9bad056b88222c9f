// The container and Kubernetes files say things the server must honour: the environment the
// Deployment sets configures it, and the probes and the HEALTHCHECK ask routes it serves.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "server_process.h"

namespace motionstyle::testing {
namespace {

std::vector<std::pair<std::string, std::string>> deployment_environment(const std::string& yaml) {
  std::vector<std::pair<std::string, std::string>> env;
  const std::regex entry(R"re(\{name: (MOTIONSTYLE_[A-Z_]+), value: "([^"]*)"\})re");
  for (auto it = std::sregex_iterator(yaml.begin(), yaml.end(), entry); it != std::sregex_iterator(); ++it) {
    env.emplace_back((*it)[1], (*it)[2]);
  }
  return env;
}

TEST(Deployment, TheKubernetesEnvironmentConfiguresTheServerAndItsProbesAreServed) {
  const std::string yaml = read_text(source_path("docker/k8s/deployment.yaml"));
  const auto env = deployment_environment(yaml);
  ASSERT_GE(env.size(), 4u);
  std::map<std::string, std::string> values(env.begin(), env.end());
  for (const auto& [name, value] : env) setenv(name.c_str(), value.c_str(), 1);
  ServerProcess server;
  for (const auto& [name, value] : env) unsetenv(name.c_str());

  auto client = server.client();
  auto models = client->Get("/models");
  ASSERT_TRUE(models);
  const nlohmann::json m = nlohmann::json::parse(models->body);
  EXPECT_EQ(std::to_string(m["workers"].get<int>()), values["MOTIONSTYLE_WORKERS"]);
  EXPECT_EQ(std::to_string(m["max_batch"].get<int>()), values["MOTIONSTYLE_MAX_BATCH"]);

  const std::string dockerfile = read_text(source_path("docker/Dockerfile"));
  EXPECT_NE(dockerfile.find("CMD [\"motionstyle-healthcheck\"]"), std::string::npos);
  EXPECT_NE(dockerfile.find("MOTIONSTYLE_PORT=8080"), std::string::npos);
  EXPECT_NE(dockerfile.find("USER motionstyle"), std::string::npos);
  const std::regex probe(R"(path: (/[a-z]+))");
  int probes = 0;
  for (auto it = std::sregex_iterator(yaml.begin(), yaml.end(), probe); it != std::sregex_iterator(); ++it, ++probes) {
    auto answer = client->Get((*it)[1].str().c_str());
    ASSERT_TRUE(answer) << (*it)[1];
    EXPECT_EQ(answer->status, 200) << (*it)[1];
  }
  EXPECT_EQ(probes, 3);  // Startup, liveness, readiness.
  EXPECT_NE(yaml.find("path: /readyz"), std::string::npos);
}

// The image's HEALTHCHECK asks the port the server was told, not 8080.
TEST(Deployment, TheHealthCheckAsksThePortTheServerListensOn) {
  ServerProcess server;
  const std::string script = "bash " + source_path("docker/healthcheck.sh");
  const auto run_with_port = [&](int port) {
    return std::system(("MOTIONSTYLE_PORT=" + std::to_string(port) + " " + script + " 2>/dev/null").c_str());
  };
  EXPECT_EQ(run_with_port(server.port()), 0);
  server.stop();
  EXPECT_NE(run_with_port(server.port()), 0);  // Nothing listens there now.
}

// The image's PID 1 hands a stop sent while the libraries and models load to the server once it
// can take it: the server exits 0 instead of being killed.
TEST(Deployment, TheEntrypointHandsAnEarlyStopToTheServer) {
  const std::string server_dir = std::string(MOTIONSTYLE_SERVER_BINARY).substr(0, std::string(MOTIONSTYLE_SERVER_BINARY).rfind('/'));
  const std::string command = "PATH=" + server_dir + ":$PATH bash " + source_path("docker/entrypoint.sh") +
                              " --port 0 --models " + source_path("models/default") +
                              " >/dev/null 2>&1 & pid=$!; sleep 0.2; kill -TERM $pid; wait $pid";
  const int status = std::system(("bash -c '" + command + "'").c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

}  // namespace
}  // namespace motionstyle::testing
