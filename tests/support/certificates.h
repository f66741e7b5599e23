// Certificates in tests: every certificate a test makes is checked by the
// library's checker and written to the build tree (INTERLOCK_CERTIFICATE_DIR),
// where the last test runs the independent Python checker on all of them
// (one Python process: starting one costs more than checking most files).
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "interlock/blocking/certificate.h"
#include "interlock/check/certificate_check.h"
#include "interlock/pipeline/certificate_json.h"

namespace interlock::testing {

// Exit status and output of the Python checker (INTERLOCK_PYTHON_CHECKER,
// run with INTERLOCK_PYTHON) on `paths`.
inline std::pair<int, std::string> run_python_checker(const std::vector<std::string>& paths) {
  std::string command = std::string(INTERLOCK_PYTHON) + " " + INTERLOCK_PYTHON_CHECKER;
  for (const std::string& path : paths) command += " '" + path + "'";
  command += " 2>&1";
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return {-1, "cannot run " + command};
  std::array<char, 4096> buffer{};
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) out.append(buffer.data(), n);
  const int raw = pclose(pipe);
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, out};
}

// Mutated certificates go to the subfolder "mutated", the others are all
// expected valid.
inline std::string write_certificate_file(const std::string& name, const std::string& text, bool mutated = false) {
  const std::string path = std::string(INTERLOCK_CERTIFICATE_DIR) + (mutated ? "/mutated/" : "/") + name + ".json";
  std::ofstream(path) << text;
  return path;
}

// Expects the checker to accept the document and writes it as `name`, for
// the Python checker's test.
inline void expect_valid_certificate(const std::string& name, const std::string& text) {
  const std::string path = write_certificate_file(name, text);
  const CertificateVerdict verdict = check_certificate(text, path);
  EXPECT_TRUE(verdict.valid) << path << ": at " << verdict.path << ": " << verdict.reason;
}

// The certificate document of the engine's answer.
inline std::string certificate_text(const ContactSet& assembly, const PartitionOptions& options = {}) {
  return certificate_json(make_certificate(assembly, options, partition(assembly, options)), assembly);
}

// The certificate of the engine's answer, checked; returns it.
inline Certificate certify(const std::string& name, const ContactSet& assembly, const PartitionOptions& options) {
  const PartitionResult result = partition(assembly, options);
  Certificate certificate = make_certificate(assembly, options, result);
  expect_valid_certificate(name, certificate_json(certificate, assembly));
  return certificate;
}

}  // namespace interlock::testing
