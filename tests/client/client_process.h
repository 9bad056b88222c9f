// Runs the `motionstyle` command as a child process, as a user or a farm would.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <vector>

namespace motionstyle::testing {

// Starts `motionstyle ARGS...` with stdout and stderr sent to files; returns its pid.
inline pid_t start_client(std::vector<std::string> args, const std::string& stdout_path, const std::string& stderr_path) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int out = open(stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open(stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(out, STDOUT_FILENO);
    dup2(err, STDERR_FILENO);
    args.insert(args.begin(), MOTIONSTYLE_CLIENT_BINARY);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

// The exit code, or -1 when it was killed.
inline int wait_client(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline int run_client(const std::vector<std::string>& args, const std::string& stdout_path, const std::string& stderr_path) {
  return wait_client(start_client(args, stdout_path, stderr_path));
}

}  // namespace motionstyle::testing
