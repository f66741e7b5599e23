// interlock: exact infinitesimal partitioning of assemblies.
// Exit codes: 0 any answer, 2 usage or input error, 1 internal failure.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <optional>

#include "certificate_commands.h"
#include "interlock/apps/assembly_input.h"
#include "interlock/apps/chart_svg.h"
#include "interlock/apps/dot_output.h"
#include "interlock/apps/input_files.h"
#include "interlock/apps/report.h"
#include "interlock/contact/tolerance.h"
#include "interlock/apps/solve.h"
#include "interlock/kernel/parse_number.h"

namespace interlock {
namespace {

constexpr int kExitAnswer = 0;
constexpr int kExitInternal = 1;
constexpr int kExitInput = 2;

constexpr const char* kAssemblyHelp =
    "voxel puzzle (.puz), mesh file or directory (OFF, OBJ, STL, PLY), interlock-assembly/1 manifest, "
    "COMPAS assembly JSON, or interlock-polygons/1";

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    out.push_back(text.substr(start, comma - start));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

// A part named on the command line, by name or by index.
std::size_t resolve_part(const ContactSet& assembly, const std::string& token, const std::string& option) {
  for (std::size_t p = 0; p < assembly.parts.size(); ++p)
    if (assembly.parts[p] == token) return p;
  if (!token.empty() && token.find_first_not_of("0123456789") == std::string::npos && token.size() < 10) {
    const std::size_t index = std::stoul(token);
    if (index < assembly.parts.size()) return index;
  }
  throw InputError(option + ": unknown part \"" + token + "\"");
}

std::vector<std::size_t> resolve_parts(const ContactSet& assembly, const std::string& list, const std::string& option) {
  std::vector<std::size_t> parts;
  if (list.empty()) return parts;
  for (const std::string& token : split_commas(list)) parts.push_back(resolve_part(assembly, token, option));
  std::sort(parts.begin(), parts.end());
  parts.erase(std::unique(parts.begin(), parts.end()), parts.end());
  return parts;
}

// The test suite's way to show that a failed certificate is exit status 1.
bool corrupt_answers_for_testing() { return std::getenv("INTERLOCK_TEST_CORRUPT_LP_ANSWERS") != nullptr; }

MotionKind parse_motion(const std::string& text) {
  return text == "rigid" ? MotionKind::rigid : MotionKind::translation;
}

// Progress on a terminal only: stderr must be a tty and --quiet not given.
class Progress {
 public:
  explicit Progress(bool quiet) : enabled_(!quiet && isatty(STDERR_FILENO)) {}
  ~Progress() { clear(); }
  void clear() {
    if (shown_) std::fputs("\r\033[K", stderr);
    shown_ = false;
  }
  void contacts(std::size_t done, std::size_t total) {
    if (!due()) return;
    std::fprintf(stderr, "\r\033[Kcontacts: %zu of %zu pairs of parts with overlapping boxes", done, total);
  }
  void update(const PartitionStats& s) {
    if (!due()) return;
    std::fprintf(stderr, "\r\033[Kchart %zu, %zu candidates, %zu LPs, %zu covering sets", s.charts, s.candidates,
                 s.lps, s.covering_sets);
  }

 private:
  // At most five updates a second.
  bool due() {
    if (!enabled_) return false;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(200)) return false;
    last_ = now;
    shown_ = true;
    return true;
  }

  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point last_{};
};

struct Arguments {
  std::string file;
  std::string motion = "translation";
  std::string method = "auto";
  std::vector<std::string> groups;
  std::string subset;
  std::string twist;
  bool json = false;
  bool all = false;
  bool quiet = false;
  bool check = false;
  bool summary = false;
  std::string bound = "outer";
  std::string fixed;
  std::string tolerance;
  double angle = 0.01;
  std::string dot;
  std::string dot_twist;
  std::string svg;
  int svg_chart = -1;  // -1: the chart of the separating twist, else 0
  std::size_t threads = 0;  // 0: as the machine allows
  std::string certificate;
  std::string hands = "two";
};

Vector parse_twist(const std::string& text, const std::string& option, const MotionSpace& space) {
  Vector twist;
  const std::vector<std::string> tokens = split_commas(text);
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    try {
      twist.push_back(parse_number(tokens[i]));
    } catch (const NumberSyntaxError& e) {
      throw InputError(option + ": component " + std::to_string(i) + ": " + e.what());
    }
  }
  if (twist.size() != static_cast<std::size_t>(space.dimension()))
    throw InputError(option + ": " + std::to_string(twist.size()) + " components given, " +
                     std::to_string(space.dimension()) + " expected for " + to_string(space.kind) + " motion in " +
                     std::to_string(space.ambient) + "-D");
  return twist;
}

// --dot FILE: the blocking graph at --dot-twist, or at the separating twist.
void write_dot(const Arguments& args, const ContactSet& assembly, const PartitionOptions& options,
               const PartitionResult& result) {
  if (args.dot.empty()) return;
  const MotionSpace space{assembly.ambient, options.motion};
  Vector twist;
  std::vector<std::size_t> moving;
  if (!args.dot_twist.empty()) {
    twist = parse_twist(args.dot_twist, "--dot-twist", space);
  } else if (result.separable) {
    twist = result.separations.front().twist;
    moving = result.separations.front().subset;
  } else {
    throw InputError("--dot: no proper subset moves, so there is no separating twist; choose one with --dot-twist");
  }
  std::ofstream file(args.dot);
  file << blocking_graph_dot(assembly, space, options.groups, twist, moving);
  if (!file) throw InputError("--dot: cannot write " + args.dot);
}

// --svg draws a 2-D chart: only motion spaces of dimension 3 have them.
void require_svg_motion_space(const Arguments& args, const MotionSpace& space) {
  if (args.svg.empty()) return;
  if (space.dimension() != 3)
    throw InputError("--svg: charts can be drawn only when twists have 3 components (spatial translation, planar "
                     "rigid); " + std::string(to_string(space.kind)) + " motion in " + std::to_string(space.ambient) +
                     "-D has " + std::to_string(space.dimension()));
}

// --svg FILE: chart --svg-chart, or the first chart holding the separating
// twist, or chart 0.
void write_svg(const Arguments& args, const ContactSet& assembly, const PartitionOptions& options,
               const PartitionResult& result, const std::string& title) {
  if (args.svg.empty()) return;
  const MotionSpace space{assembly.ambient, options.motion};
  require_svg_motion_space(args, space);
  std::size_t chart = 0;
  if (args.svg_chart >= 0) {
    chart = static_cast<std::size_t>(args.svg_chart);
  } else if (result.separable) {
    chart = chart_of_twist(result.separations.front().twist);
  }
  ChartView view;
  try {
    view = chart_view(assembly, options, chart);
  } catch (const std::invalid_argument& e) {
    throw InputError(args.file + ": " + e.what());
  }
  std::ofstream file(args.svg);
  file << chart_svg(view, assembly.parts, title);
  if (!file) throw InputError("--svg: cannot write " + args.svg);
}

// --tolerance EPS (exact, positive) and --angle, or nothing.
std::optional<ToleranceOptions> tolerance_options(const Arguments& args) {
  if (args.tolerance.empty()) return std::nullopt;
  ToleranceOptions options;
  try {
    options.distance = parse_number(args.tolerance);
  } catch (const NumberSyntaxError& e) {
    throw InputError(std::string("--tolerance: ") + e.what());
  }
  if (options.distance.sign() <= 0) throw InputError("--tolerance: must be positive");
  if (!(args.angle > 0 && args.angle < 0.5)) throw InputError("--angle: must be in (0, 0.5) radians");
  options.max_angle = args.angle;
  return options;
}

// The engine's options from the command line; `assembly` names the parts.
PartitionOptions partition_options(const Arguments& args, const ContactSet& assembly) {
  PartitionOptions options;
  options.motion = parse_motion(args.motion);
  options.method = *parse_partition_method(args.method);  // CLI11 checked the name
  options.all = args.all;
  options.threads = args.threads;
  options.check_certificates = args.check;
  options.corrupt_answers_for_testing = corrupt_answers_for_testing();
  options.record_sides_tree = !args.certificate.empty();
  for (const std::string& group : args.groups) options.groups.push_back(resolve_parts(assembly, group, "--group"));
  if (!args.fixed.empty()) {
    options.stationary = resolve_parts(assembly, args.fixed, "--fixed");
    options.groups.push_back(options.stationary);
  }
  return options;
}

// The same for an assembly file, whose own groups and ground come first
// (--fixed replaces the file's ground).
PartitionOptions partition_options(const Arguments& args, const AssemblyInput& input) {
  ContactSet names;
  names.parts = input.parts;
  PartitionOptions options = partition_options(args, names);
  for (const std::vector<std::string>& group : input.groups) {
    std::string list;
    for (const std::string& name : group) list += (list.empty() ? "" : ",") + name;
    options.groups.push_back(resolve_parts(names, list, args.file + ": groups"));
  }
  if (args.fixed.empty() && !input.fixed.empty()) {
    std::string list;
    for (const std::string& name : input.fixed) list += (list.empty() ? "" : ",") + name;
    options.stationary = resolve_parts(names, list, args.file + ": fixed");
    options.groups.push_back(options.stationary);
  }
  return options;
}

int run_partition(const Arguments& args) {
  const ContactSet assembly = read_contacts_file(args.file);
  PartitionOptions options = partition_options(args, assembly);
  const MotionSpace space{assembly.ambient, options.motion};
  require_svg_motion_space(args, space);
  if (args.hands == "any") return run_hands_any(args.file, assembly, options, args.json, args.certificate);
  Progress progress(args.quiet);
  options.progress = [&progress](const PartitionStats& s) { progress.update(s); };
  PartitionResult result;
  try {
    result = partition(assembly, options);
  } catch (const std::invalid_argument& e) {
    throw InputError(args.file + ": " + e.what());
  }
  write_certificate(args.certificate, assembly, options, result);
  write_dot(args, assembly, options, result);
  write_svg(args, assembly, options, result, args.file + ", " + to_string(options.motion));
  std::cout << (args.json ? partition_json(assembly, space, result) : partition_text(assembly, space, result));
  return kExitAnswer;
}

int run_verify(const Arguments& args) {
  const ContactSet assembly = read_contacts_file(args.file);
  const MotionSpace space{assembly.ambient, parse_motion(args.motion)};
  const std::vector<std::size_t> subset = resolve_parts(assembly, args.subset, "--subset");
  if (subset.empty()) throw InputError("--subset: the subset is empty");
  if (subset.size() == assembly.parts.size()) throw InputError("--subset: the subset contains every part");
  const Vector twist = parse_twist(args.twist, "--twist", space);
  const VerifyResult result = verify_separation(assembly, space, subset, twist);
  std::cout << (args.json ? verify_json(result) : verify_text(result));
  return kExitAnswer;
}

int run_cells(const Arguments& args) {
  const PolytopesFile input = read_polytopes_file(args.file);
  const auto start = std::chrono::steady_clock::now();
  CoveredCellsOptions options;
  options.check_certificates = args.check;
  options.corrupt_answers_for_testing = corrupt_answers_for_testing();
  CoveredCellsResult result;
  try {
    result = maximal_covering_sets(input.problem, options);
  } catch (const std::invalid_argument& e) {
    throw InputError(args.file + ": " + e.what());
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << (args.json ? cells_json(input.names, result, seconds) : cells_text(input.names, result));
  return kExitAnswer;
}

// The command line's assembly, with --tolerance, reporting the contact
// analysis' progress.
AssemblyInput open_assembly(const Arguments& args, Progress& progress) {
  const std::optional<ToleranceOptions> tolerance = tolerance_options(args);
  return open_assembly(
      args.file, [&progress](std::size_t done, std::size_t total) { progress.contacts(done, total); },
      tolerance ? &*tolerance : nullptr);
}

int run_contacts(const Arguments& args) {
  Progress progress(args.quiet);
  const AssemblyInput input = open_assembly(args, progress);
  const ContactBound bound = args.bound == "inner" ? ContactBound::inner : ContactBound::outer;
  const ContactAnalysis contacts = input.analyse(bound);
  progress.clear();
  if (args.summary) {
    std::cout << args.file << ": " << analysis_text(contacts);
    for (const UnionContactNote& note : contacts.union_notes) std::cout << "  union: " << note.description << "\n";
    return kExitAnswer;
  }
  std::cout << analysis_json(contacts, "contacts of " + args.file + " (" + args.bound + " bound)");
  return kExitAnswer;
}

int run_solve(const Arguments& args) {
  Progress progress(args.quiet);
  const AssemblyInput input = open_assembly(args, progress);
  PartitionOptions options = partition_options(args, input);
  if (args.hands == "any") return run_hands_any(args.file, input.analyse, options, args.json, args.certificate);
  options.progress = [&progress](const PartitionStats& s) { progress.update(s); };
  SolveResult result;
  try {
    result = solve(input.analyse, options);
  } catch (const std::invalid_argument& e) {
    throw InputError(args.file + ": " + e.what());
  }
  progress.clear();
  if (result.answer != Answer::undecided) {
    write_certificate(args.certificate, result.contacts.assembly, options, result.partition);
    write_dot(args, result.contacts.assembly, options, result.partition);
  }
  write_svg(args, result.contacts.assembly, options, result.partition,
            args.file + ", " + to_string(options.motion) + ", " + result.bound + " contacts");
  std::cout << (args.json ? solve_json(result, options.motion) : solve_text(result, options.motion));
  return kExitAnswer;
}

// Options shared by several commands.
void add_dot_options(CLI::App* command, Arguments& args) {
  command->add_option("--dot", args.dot, "Write the blocking graph at the separating twist as Graphviz DOT");
  command->add_option("--dot-twist", args.dot_twist, "With --dot: draw it at this twist t1,...,tD instead");
}

void add_svg_options(CLI::App* command, Arguments& args) {
  command->add_option("--svg", args.svg,
                      "Write a chart of the direction sphere as SVG: pair polygons and the search's points (D = 3)");
  command->add_option("--svg-chart", args.svg_chart,
                      "With --svg: the chart 0, 1 or 2 (default: the separating twist's, else 0)")
      ->check(CLI::Range(0, 2));
}

void add_method_option(CLI::App* command, Arguments& args) {
  command
      ->add_option("--method", args.method,
                   "auto (default: mcc and sides in turn with growing LP budgets), mcc (maximally covered cells), "
                   "sides (branch and bound over the side of each body) or subsets (baseline, <= 20 bodies)")
      ->check(CLI::IsMember({"auto", "mcc", "sides", "subsets"}));
  command->add_option("--threads", args.threads,
                      "auto: 2 runs sides and mcc side by side, 1 in turn (default: 2 on a machine with two cores); "
                      "the answer is the same")
      ->check(CLI::Range(1, 2));
}

void add_tolerance_options(CLI::App* command, Arguments& args) {
  command->add_option("--tolerance", args.tolerance, "Snap faces of meshes within EPS to common planes (float meshes)");
  command->add_option("--angle", args.angle, "With --tolerance: largest angle between snapped faces, radians (0.01)");
}

int run(int argc, char** argv) {
  CLI::App app{"interlock: exact infinitesimal partitioning of assemblies (maximally covered cells)"};
  app.set_version_flag("--version", std::string("interlock ") + INTERLOCK_VERSION);
  app.require_subcommand(1);
  Arguments args;
  const std::vector<std::string> motions = {"translation", "rigid"};

  CLI::App* partition_cmd = app.add_subcommand("partition", "Find a subset that can move, or report INTERLOCKED");
  partition_cmd->add_option("FILE", args.file, "interlock-contacts/1 JSON file")->required();
  partition_cmd->add_option("--motion", args.motion, "translation (default) or rigid")
      ->check(CLI::IsMember(motions));
  add_method_option(partition_cmd, args);
  partition_cmd->add_option("--group", args.groups, "Glue parts A,B,... into one body (repeatable)");
  partition_cmd->add_flag("--all", args.all, "Report every distinct movable subset found");
  partition_cmd->add_flag("--json", args.json, "JSON output");
  partition_cmd->add_flag("--quiet", args.quiet, "No progress display");
  partition_cmd->add_flag("--check", args.check, "Re-verify every LP certificate");
  add_certificate_option(partition_cmd, args.certificate);
  add_hands_option(partition_cmd, args.hands);
  add_dot_options(partition_cmd, args);
  add_svg_options(partition_cmd, args);

  CLI::App* verify_cmd = app.add_subcommand("verify", "Check a claimed subset and twist exactly");
  verify_cmd->add_option("FILE", args.file, "interlock-contacts/1 JSON file")->required();
  verify_cmd->add_option("--motion", args.motion, "translation or rigid")->check(CLI::IsMember(motions))->required();
  verify_cmd->add_option("--subset", args.subset, "Parts that move, A,B,...")->required();
  verify_cmd->add_option("--twist", args.twist, "Twist components t1,...,tD (exact numbers)")->required();
  verify_cmd->add_flag("--json", args.json, "JSON output");

  CLI::App* cells_cmd = app.add_subcommand("cells", "Maximal covering sets of polytopes in a domain");
  cells_cmd->add_option("FILE", args.file, "interlock-polytopes/1 JSON file")->required();
  cells_cmd->add_flag("--json", args.json, "JSON output");
  cells_cmd->add_flag("--check", args.check, "Re-verify every LP certificate");

  CLI::App* contacts_cmd = app.add_subcommand("contacts", "Exact contacts of an assembly, as interlock-contacts/1");
  contacts_cmd->add_option("ASSEMBLY", args.file, kAssemblyHelp)->required();
  contacts_cmd->add_option("--bound", args.bound, "outer (default) or inner bound for edge contacts under rotation")
      ->check(CLI::IsMember({"outer", "inner"}));
  contacts_cmd->add_flag("--summary", args.summary, "Counts, per-pair summaries and the union contacts instead of the file");
  contacts_cmd->add_flag("--json", args.json, "The interlock-contacts/1 file (the default)");
  contacts_cmd->add_flag("--quiet", args.quiet, "No progress display");
  add_tolerance_options(contacts_cmd, args);

  CLI::App* solve_cmd = app.add_subcommand("solve", "Contacts and partition of an assembly in one go");
  solve_cmd->add_option("ASSEMBLY", args.file, kAssemblyHelp)->required();
  solve_cmd->add_option("--motion", args.motion, "translation (default) or rigid")->check(CLI::IsMember(motions));
  add_method_option(solve_cmd, args);
  solve_cmd->add_option("--group", args.groups, "Glue parts A,B,... into one body (repeatable)");
  solve_cmd->add_option("--fixed", args.fixed, "Glue parts A,B,... into the ground");
  solve_cmd->add_flag("--all", args.all, "Report every distinct movable subset found");
  solve_cmd->add_flag("--json", args.json, "JSON output");
  solve_cmd->add_flag("--quiet", args.quiet, "No progress display");
  solve_cmd->add_flag("--check", args.check, "Re-verify every LP certificate");
  add_certificate_option(solve_cmd, args.certificate);
  add_hands_option(solve_cmd, args.hands);
  add_dot_options(solve_cmd, args);
  add_svg_options(solve_cmd, args);
  add_tolerance_options(solve_cmd, args);

  CheckArguments check_args;
  CLI::App* check_cmd = add_check_command(app, check_args);

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitInput;
  }
  try {
    if (partition_cmd->parsed()) return run_partition(args);
    if (verify_cmd->parsed()) return run_verify(args);
    if (contacts_cmd->parsed()) return run_contacts(args);
    if (solve_cmd->parsed()) return run_solve(args);
    if (check_cmd->parsed()) return run_check(check_args);
    return run_cells(args);
  } catch (const InputError& e) {
    std::cerr << "interlock: error: " << e.what() << "\n";
    return kExitInput;
  } catch (const std::exception& e) {
    std::cerr << "interlock: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}

}  // namespace
}  // namespace interlock

int main(int argc, char** argv) { return interlock::run(argc, argv); }
