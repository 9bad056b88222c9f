// A real motionstyle-server on an ephemeral loopback port, started for a test and stopped
// (SIGTERM) after it, with an HTTP client to talk to it.
#pragma once

#include <httplib.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "test_support.h"

namespace motionstyle::testing {

class ServerProcess {
 public:
  explicit ServerProcess(std::vector<std::string> args = {}) {
    int out[2];
    if (pipe(out) != 0) throw std::runtime_error("pipe failed");
    pid_ = fork();
    if (pid_ == 0) {
      dup2(out[1], STDOUT_FILENO);
      close(out[0]);
      close(out[1]);
      std::vector<std::string> all = {MOTIONSTYLE_SERVER_BINARY, "--port", "0", "--models", source_path("models/default")};
      all.insert(all.end(), args.begin(), args.end());
      std::vector<char*> argv;
      for (std::string& a : all) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
    close(out[1]);
    // Log lines (JSON) may come first; "listening on http://127.0.0.1:PORT ..." once it is ready.
    FILE* stream = fdopen(out[0], "r");
    stdout_ = stream;
    char line[4096] = {0};
    while (fgets(line, sizeof line, stream)) {
      const std::string text = line;
      const size_t colon = text.find("listening on http://127.0.0.1:");
      if (colon == std::string::npos) continue;
      port_ = std::stoi(text.substr(colon + 30));
      // The server logs a line per request to stdout: keep reading it, so that a full pipe
      // never blocks the server.
      drain_ = std::thread([stream] {
        char rest[4096];
        while (fgets(rest, sizeof rest, stream)) {
        }
      });
      return;
    }
    // Do not leave a server behind (it would hold the test's output open).
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
    throw std::runtime_error("the server exited before listening");
  }

  ~ServerProcess() {
    if (pid_ > 0) stop();
    if (drain_.joinable()) drain_.join();
    if (stdout_) fclose(stdout_);
  }

  // SIGTERM, then the exit status (0 when it drained cleanly).
  int stop() {
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  int port() const { return port_; }
  pid_t pid() const { return pid_; }
  std::unique_ptr<httplib::Client> client() const {
    auto c = std::make_unique<httplib::Client>("127.0.0.1", port_);
    c->set_read_timeout(120, 0);
    return c;
  }

 private:
  pid_t pid_ = -1;
  int port_ = 0;
  FILE* stdout_ = nullptr;
  std::thread drain_;
};

// The resident memory of process `pid`, in kB (-1 if it cannot be read).
inline long resident_kb(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

inline std::string read_text(const std::string& path) {
  FILE* f = fopen(path.c_str(), "rb");
  if (!f) throw std::runtime_error("cannot read " + path);
  std::string text;
  char buffer[65536];
  size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, f)) > 0) text.append(buffer, n);
  fclose(f);
  return text;
}

}  // namespace motionstyle::testing
