#include "certificate_commands.h"

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include <chrono>
#include "interlock/io/certificate_json.h"

#include "interlock/apps/report.h"
#include "interlock/blocking/certificate.h"
#include "interlock/blocking/multi_hand.h"
#include "interlock/blocking/pair_cones.h"
#include "interlock/check/certificate_check.h"
#include "interlock/io/input_error.h"

namespace interlock {

void add_certificate_option(CLI::App* command, std::string& path) {
  command->add_option("--certificate", path,
                      "Write an interlock-certificate/1 proof of the answer, checkable by `interlock check`");
}

void write_certificate(const std::string& path, const ContactSet& assembly, const PartitionOptions& options,
                       const PartitionResult& result) {
  if (path.empty()) return;
  const std::string text = certificate_json(make_certificate(assembly, options, result), assembly);
  std::ofstream file(path);
  file << text;
  if (!file) throw InputError("--certificate", "", "cannot write " + path);
}

void add_hands_option(CLI::App* command, std::string& hands) {
  command
      ->add_option("--hands", hands,
                   "two (default: a subset moves, the rest stays) or any (each part its own twist, the fixed parts "
                   "staying: LOCKED or MOBILE)")
      ->check(CLI::IsMember({"two", "any"}));
}

namespace {

enum class MultiHandAnswer { locked, mobile, undecided };

const char* to_string(MultiHandAnswer answer) {
  return answer == MultiHandAnswer::locked ? "locked" : answer == MultiHandAnswer::mobile ? "mobile" : "undecided";
}

struct MultiHandRun {
  MultiHandAnswer answer = MultiHandAnswer::locked;
  MultiHandResult result;  // of the deciding contacts
  ContactSet assembly;     // those contacts
  std::string bound = "exact";
  double seconds = 0;
};

std::string print_multi_hand(const MultiHandRun& run, bool json) {
  const Certificate& c = run.result.certificate;
  const MotionSpace space{run.assembly.ambient, c.motion};
  std::vector<std::string> moving;
  for (std::size_t p = 0; p < c.motion_field.size(); ++p)
    if (!is_zero(c.motion_field[p])) moving.push_back(run.assembly.parts[p]);
  if (json) {
    nlohmann::json out = {{"result", to_string(run.answer)},
                          {"motion", to_string(c.motion)},
                          {"hands", "any"},
                          {"bound", run.bound},
                          {"twist_components", space.component_names()}};
    if (run.answer == MultiHandAnswer::mobile) {
      out["moving"] = moving;
      out["motion_field"] = nlohmann::json::parse(motion_field_json(c.motion_field, run.assembly));
    }
    out["stats"] = {{"bodies", c.bodies.size()}, {"lps", run.result.lps}, {"seconds", run.seconds}};
    return out.dump() + "\n";
  }
  std::string out;
  const std::string motion = to_string(c.motion);
  if (run.answer == MultiHandAnswer::locked) {
    out = "LOCKED under infinitesimal " + motion +
          ", multi-handed: no part can move, each with its own twist, without all moving together\n";
  } else if (run.answer == MultiHandAnswer::undecided) {
    out = "UNDECIDED under infinitesimal " + motion +
          ", multi-handed: mobile with the outer bound of the segment contacts, locked with the inner bound\n";
  } else {
    out = "MOBILE under infinitesimal " + motion + ", multi-handed: " + std::to_string(moving.size()) +
          " parts move (twists relative to the ground):\n";
    for (std::size_t p = 0; p < c.motion_field.size(); ++p)
      if (!is_zero(c.motion_field[p]))
        out += "  " + run.assembly.parts[p] + ": " + join_exact(c.motion_field[p]) + "\n";
  }
  return out + "stats: bodies " + std::to_string(c.bodies.size()) + ", LPs " + std::to_string(run.result.lps) +
         ", contacts " + run.bound + "\n";
}

MultiHandRun decide_multi_hand(const ContactSet& assembly, const PartitionOptions& options, const std::string& file) {
  MultiHandRun run;
  const auto start = std::chrono::steady_clock::now();
  try {
    run.result = multi_hand(assembly, options);
  } catch (const std::invalid_argument& e) {
    throw InputError(file, "", e.what());
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.answer =
      run.result.certificate.claim == CertificateClaim::locked ? MultiHandAnswer::locked : MultiHandAnswer::mobile;
  run.assembly = assembly;
  return run;
}

int finish(const MultiHandRun& run, bool json, const std::string& certificate_path) {
  if (!certificate_path.empty() && run.answer != MultiHandAnswer::undecided) {
    std::ofstream file(certificate_path);
    file << certificate_json(run.result.certificate, run.assembly);
    if (!file) throw InputError("--certificate", "", "cannot write " + certificate_path);
  }
  std::cout << print_multi_hand(run, json);
  return 0;
}

bool has_segment_contacts_between_bodies(const ContactAnalysis& contacts, const PartitionOptions& options) {
  std::vector<std::vector<std::size_t>> groups = options.groups;
  groups.push_back(options.stationary);
  const Bodies bodies = glue(contacts.assembly.parts.size(), groups);
  for (std::size_t u = 0; u < contacts.union_notes.size(); ++u) {
    const UnionContact& c = contacts.assembly.union_contacts[u];
    if (contacts.union_notes[u].from_segment && bodies.body_of_part[c.moving] != bodies.body_of_part[c.fixed])
      return true;
  }
  return false;
}

}  // namespace

int run_hands_any(const std::string& file, const ContactSet& assembly, const PartitionOptions& options, bool json,
                  const std::string& certificate_path) {
  return finish(decide_multi_hand(assembly, options, file), json, certificate_path);
}

int run_hands_any(const std::string& file, const std::function<ContactAnalysis(ContactBound)>& analyse,
                  const PartitionOptions& options, bool json, const std::string& certificate_path) {
  const ContactAnalysis outer = analyse(ContactBound::outer);
  MultiHandRun run = decide_multi_hand(outer.assembly, options, file);
  if (options.motion == MotionKind::translation || !has_segment_contacts_between_bodies(outer, options))
    return finish(run, json, certificate_path);
  run.bound = "outer";
  if (run.answer == MultiHandAnswer::locked) return finish(run, json, certificate_path);
  MultiHandRun inner = decide_multi_hand(analyse(ContactBound::inner).assembly, options, file);
  inner.bound = "inner";
  inner.seconds += run.seconds;
  if (inner.answer == MultiHandAnswer::locked) inner.answer = MultiHandAnswer::undecided;
  return finish(inner, json, certificate_path);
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
    nlohmann::json out = {
        {"verdict", verdict.valid ? "valid" : "invalid"}, {"claim", verdict.claim}, {"nodes", verdict.nodes}};
    if (!verdict.valid) out["path"] = verdict.path, out["reason"] = verdict.reason;
    std::cout << out.dump() << "\n";
  } else if (verdict.valid) {
    std::cout << args.file << ": valid certificate: " << verdict.claim << " (" << counted(verdict.nodes, "tree node")
              << ")\n";
  } else {
    std::cout << args.file << ": INVALID certificate (" << verdict.claim << "): at " << verdict.path << ": "
              << verdict.reason << "\n";
  }
  return verdict.valid ? 0 : 1;
}

}  // namespace interlock
