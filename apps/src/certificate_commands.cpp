#include "certificate_commands.h"

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "interlock/apps/report.h"
#include "interlock/blocking/certificate.h"
#include "interlock/check/certificate_check.h"
#include "interlock/io/input_error.h"
#include "interlock/pipeline/certificate_json.h"
#include "interlock/pipeline/solve.h"

namespace interlock {

void add_certificate_option(CLI::App* command, std::string& path) {
  command->add_option("--certificate", path,
                      "Write an interlock-certificate/1 proof of the answer, checkable by `interlock check`");
}

namespace {

void write_certificate_file(const std::string& path, const Certificate& certificate, const ContactSet& assembly) {
  std::ofstream file(path);
  file << certificate_json(certificate, assembly);
  if (!file) throw InputError("--certificate", "", "cannot write " + path);
}

}  // namespace

void write_certificate(const std::string& path, const ContactSet& assembly, const PartitionOptions& options,
                       const PartitionResult& result) {
  if (!path.empty()) write_certificate_file(path, make_certificate(assembly, options, result), assembly);
}

void note_no_certificate(const std::string& path) {
  if (path.empty()) return;
  std::cerr << "interlock: note: no certificate written to " << path
            << ": the answer is undecided, and no certificate can prove an undecided answer\n";
}

void add_hands_option(CLI::App* command, std::string& hands) {
  command
      ->add_option("--hands", hands,
                   "two (default: a subset moves, the rest stays) or any (each part its own twist, the fixed parts "
                   "staying: LOCKED or MOBILE)")
      ->check(CLI::IsMember({"two", "any"}));
}

namespace {

std::string print_multi_hand(const MultiHandSolve& run, bool json) {
  const Certificate& c = run.result.certificate;
  const MotionSpace space{run.contacts.ambient, c.motion};
  std::vector<std::string> moving;
  for (std::size_t p = 0; p < c.motion_field.size(); ++p)
    if (!is_zero(c.motion_field[p])) moving.push_back(run.contacts.parts[p]);
  if (json) {
    nlohmann::json out = {{"result", to_string(run.answer)},
                          {"motion", to_string(c.motion)},
                          {"hands", "any"},
                          {"bound", to_string(run.bound)},
                          {"twist_components", space.component_names()}};
    if (run.answer == MultiHandAnswer::mobile) {
      out["moving"] = moving;
      out["motion_field"] = nlohmann::json::parse(motion_field_json(c.motion_field, run.contacts));
    }
    out["stats"] = {{"bodies", c.bodies.size()}, {"lps", run.result.lps}, {"seconds", run.seconds}};
    return out.dump(2) + "\n";
  }
  std::string out;
  const std::string motion = motion_words(c.motion);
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
        out += "  " + run.contacts.parts[p] + ": " + join_exact(c.motion_field[p]) + "\n";
  }
  return out + "stats: bodies " + std::to_string(c.bodies.size()) + ", LPs " + std::to_string(run.result.lps) +
         ", contacts " + to_string(run.bound) + "\n";
}

template <class Decide>
MultiHandSolve decide_multi_hand(const Decide& decide, const std::string& file) {
  try {
    return decide();
  } catch (const std::invalid_argument& e) {
    throw InputError(file, "", e.what());
  }
}

int finish(const MultiHandSolve& run, bool json, const std::string& certificate_path) {
  if (run.answer == MultiHandAnswer::undecided)
    note_no_certificate(certificate_path);
  else if (!certificate_path.empty())
    write_certificate_file(certificate_path, run.result.certificate, run.contacts);
  std::cout << print_multi_hand(run, json);
  return 0;
}

}  // namespace

int run_hands_any(const std::string& file, const ContactSet& assembly, const PartitionOptions& options, bool json,
                  const std::string& certificate_path) {
  const MultiHandSolve run = decide_multi_hand([&] { return solve_multi_hand(assembly, options); }, file);
  return finish(run, json, certificate_path);
}

int run_hands_any(const std::string& file, const std::function<ContactAnalysis(ContactBound)>& analyse,
                  const PartitionOptions& options, bool json, const std::string& certificate_path) {
  const MultiHandSolve run = decide_multi_hand([&] { return solve_multi_hand(analyse, options); }, file);
  return finish(run, json, certificate_path);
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
    std::cout << out.dump(2) << "\n";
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
