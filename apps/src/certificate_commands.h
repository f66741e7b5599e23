// The CLI's certificate options and the `check` command (internal to the
// interlock executable).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "interlock/blocking/partition.h"

namespace interlock {

void add_certificate_option(CLI::App* command, std::string& path);

// --certificate FILE: the certificate of `result` (about `assembly`'s
// contacts); nothing when `path` is empty.
void write_certificate(const std::string& path, const Assembly& assembly, const PartitionOptions& options,
                       const PartitionResult& result);

struct CheckArguments {
  std::string file;
  bool json = false;
};

CLI::App* add_check_command(CLI::App& app, CheckArguments& args);

// Exit status 0 valid, 1 invalid (the reason on stdout); InputError if the
// file is unreadable or malformed.
int run_check(const CheckArguments& args);

}  // namespace interlock
