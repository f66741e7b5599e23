// Running the interlock binary from the tests (INTERLOCK_CLI is its path).
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace interlock::testing {

struct CliRun {
  int status = -1;
  std::string out;  // stdout and stderr together
};

inline CliRun run_cli(const std::string& arguments, bool corrupt_lp_answers = false) {
  const std::string command = std::string(corrupt_lp_answers ? "INTERLOCK_TEST_CORRUPT_LP_ANSWERS=1 " : "") +
                              INTERLOCK_CLI + " " + arguments + " 2>&1";
  CliRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buffer{};
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.out.append(buffer.data(), n);
  const int raw = pclose(pipe);
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return run;
}

}  // namespace interlock::testing
