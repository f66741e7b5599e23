#include "certificate_commands.h"

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "interlock/apps/certificate_json.h"
#include "interlock/apps/input_error.h"
#include "interlock/blocking/certificate.h"
#include "interlock/check/certificate_check.h"

namespace interlock {

void add_certificate_option(CLI::App* command, std::string& path) {
  command->add_option("--certificate", path,
                      "Write an interlock-certificate/1 proof of the answer, checkable by `interlock check`");
}

void write_certificate(const std::string& path, const Assembly& assembly, const PartitionOptions& options,
                       const PartitionResult& result) {
  if (path.empty()) return;
  const std::string text = certificate_json(make_certificate(assembly, options, result), assembly);
  std::ofstream file(path);
  file << text;
  if (!file) throw InputError("--certificate: cannot write " + path);
}

CLI::App* add_check_command(CLI::App& app, CheckArguments& args) {
  CLI::App* command = app.add_subcommand("check", "Check an interlock-certificate/1 file (exit 0 valid, 1 invalid)");
  command->add_option("FILE", args.file, "interlock-certificate/1 JSON file")->required();
  command->add_flag("--json", args.json, "JSON output");
  return command;
}

int run_check(const CheckArguments& args) {
  const CertificateVerdict verdict = check_certificate_file(args.file);
  if (args.json) {
    nlohmann::json out = {{"verdict", verdict.valid ? "valid" : "invalid"}, {"claim", verdict.claim},
                          {"nodes", verdict.nodes}};
    if (!verdict.valid) out["path"] = verdict.path, out["reason"] = verdict.reason;
    std::cout << out.dump() << "\n";
  } else if (verdict.valid) {
    std::cout << args.file << ": valid certificate: " << verdict.claim << " (" << verdict.nodes << " tree nodes)\n";
  } else {
    std::cout << args.file << ": INVALID certificate (" << verdict.claim << "): at " << verdict.path << ": "
              << verdict.reason << "\n";
  }
  return verdict.valid ? 0 : 1;
}

}  // namespace interlock
