// SPDX-License-Identifier: Apache-2.0
// SystemC elaborates one design per process: a test that starts a simulation runs it in a forked
// child, which sends back what it has to say as text.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <exception>
#include <map>
#include <sstream>
#include <string>

namespace emo::test {

// Runs `body` in a child process and returns what it printed to its pipe.
template <class Body>
inline std::string in_child(Body body) {
  int fds[2];
  if (pipe(fds) != 0) return "pipe failed";
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    std::string out;
    try {
      out = body();
    } catch (const std::exception& e) {
      out = std::string("exception=") + e.what() + "\n";
    }
    std::size_t done = 0;
    while (done < out.size()) {
      const ssize_t n = write(fds[1], out.data() + done, out.size() - done);
      if (n <= 0) break;
      done += static_cast<std::size_t>(n);
    }
    close(fds[1]);
    _exit(0);
  }
  close(fds[1]);
  std::string out;
  char buf[4096];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;)
    out.append(buf, static_cast<std::size_t>(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    out += "child_status=" + std::to_string(status) + "\n";
  return out;
}

// What a child sends back: one `key=value` a line, the value to the line's end.
using Summary = std::map<std::string, std::string>;

inline Summary parse_summary(const std::string& text) {
  Summary s;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto eq = line.find('=');
    if (eq != std::string::npos) s[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return s;
}

}  // namespace emo::test
