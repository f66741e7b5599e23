// The CLI's certificate options and the `check` command (internal to the
// interlock executable).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include <functional>

#include "interlock/blocking/partition.h"
#include "interlock/model/contact_analysis.h"

namespace interlock {

void add_certificate_option(CLI::App* command, std::string& path);

// --certificate FILE: the certificate of `result` (about `assembly`'s
// contacts); nothing when `path` is empty.
void write_certificate(const std::string& path, const ContactSet& assembly, const PartitionOptions& options,
                       const PartitionResult& result);

// An undecided answer has no certificate (none can prove it): with
// --certificate PATH, a note on stderr that nothing was written.
void note_no_certificate(const std::string& path);

// --hands two (the default: a subset moves, the rest stays) or any.
void add_hands_option(CLI::App* command, std::string& hands);

// The multi-handed test (multi_hand.h) on `assembly` (read from `file`):
// LOCKED or MOBILE, text or --json, and the certificate when
// `certificate_path` is not empty.
int run_hands_any(const std::string& file, const ContactSet& assembly, const PartitionOptions& options, bool json,
                  const std::string& certificate_path);

// The same for an assembly's contacts: under rigid motion with segment
// contacts between bodies, the outer bound first (LOCKED is exact), then the
// inner bound (MOBILE is exact); UNDECIDED if neither.
int run_hands_any(const std::string& file, const std::function<ContactAnalysis(ContactBound)>& analyse,
                  const PartitionOptions& options, bool json, const std::string& certificate_path);

struct CheckArguments {
  std::string file;
  bool json = false;
};

CLI::App* add_check_command(CLI::App& app, CheckArguments& args);

// Exit status 0 valid, 1 invalid (the reason on stdout); InputError if the
// file is unreadable or malformed.
int run_check(const CheckArguments& args);

}  // namespace interlock
