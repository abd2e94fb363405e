// SPDX-License-Identifier: Apache-2.0
// Runs a command line through the shell, as the tests that drive the tools do: its exit status and
// what it wrote to the pipe (its stdout; redirect in the command line for its stderr).
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace emo::test {

struct ShellResult {
  int status;          // the exit status; -1 when the command did not exit
  std::string output;  // what it wrote to stdout
};

inline ShellResult run_shell(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  char buf[512];
  while (pipe && fgets(buf, sizeof buf, pipe)) output += buf;
  const int status = pipe ? pclose(pipe) : -1;
  return {status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

}  // namespace emo::test
