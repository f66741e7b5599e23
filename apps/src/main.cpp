// interlock: exact infinitesimal partitioning of assemblies.
// Exit codes: 0 any answer, 2 usage or input error, 1 internal failure (and
// for `check` an invalid certificate, for `verify --claims` a claim not valid).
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
#include "interlock/apps/chart_svg.h"
#include "interlock/apps/dot_output.h"
#include "interlock/apps/note_text.h"
#include "interlock/apps/report.h"
#include "interlock/apps/solve_report.h"
#include "interlock/blocking/partition_internal.h"
#include "interlock/contact/tolerance.h"
#include "interlock/io/assembly_input.h"
#include "interlock/io/input_files.h"
#include "interlock/kernel/parse_number.h"
#include "interlock/pipeline/contacts.h"
#include "interlock/pipeline/solve.h"
#include "verify_commands.h"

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
  throw InputError(option, "", "unknown part \"" + token + "\"");
}

std::vector<std::size_t> resolve_parts(const ContactSet& assembly, const std::string& list, const std::string& option) {
  std::vector<std::size_t> parts;
  if (list.empty()) return parts;
  for (const std::string& token : split_commas(list)) parts.push_back(resolve_part(assembly, token, option));
  std::sort(parts.begin(), parts.end());
  parts.erase(std::unique(parts.begin(), parts.end()), parts.end());
  return parts;
}

// A message on one line: control characters (a file name may hold a
// newline) escaped; the readers escape what they quote already.
std::string one_line(const std::string& message) {
  std::string out;
  for (const char c : message) {
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      char code[8];
      std::snprintf(code, sizeof code, "\\x%02x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += code;
    } else {
      out += c;
    }
  }
  return out;
}

// The test suite's way to show that a failed certificate is exit status 1.
bool corrupt_answers_for_testing() { return std::getenv("INTERLOCK_TEST_CORRUPT_LP_ANSWERS") != nullptr; }

PartitionTuning tuning() {
  PartitionTuning out;
  out.corrupt_answers_for_testing = corrupt_answers_for_testing();
  return out;
}

MotionKind parse_motion(const std::string& text) {
  return text == "rigid" ? MotionKind::rigid : MotionKind::translation;
}

// Progress on stderr: on a terminal one line rewritten in place (at most
// five updates a second), unless --quiet; with --progress also when stderr
// is not a terminal, then one line per update (at most one a second).
class Progress {
 public:
  Progress(bool quiet, bool forced)
      : terminal_(isatty(STDERR_FILENO) != 0), enabled_(!quiet && (forced || terminal_)) {}
  ~Progress() { clear(); }
  void clear() {
    if (shown_ && terminal_) std::fputs("\r\033[K", stderr);
    shown_ = false;
  }
  // The search the updates come from: its method's name, and for mcc the
  // number of charts (the dimension of the twists; 0: not known yet).
  void searching(const std::string& method, std::size_t charts) {
    method_ = method;
    charts_ = charts;
  }
  void contacts(std::size_t done, std::size_t total) {
    show("contacts: " + std::to_string(done) + " of " + std::to_string(total) +
         " pairs of parts with overlapping boxes analysed");
  }
  // One line saying what is being done, shown at once (a long read or set-up).
  void note(const std::string& text) {
    if (!enabled_) return;
    std::fprintf(stderr, terminal_ ? "\r\033[K%s" : "%s\n", text.c_str());
    shown_ = true;
    last_ = {};  // the next update is due at once
  }
  void update(const PartitionStats& s) {
    // auto's rounds grow the work budget; a run of mcc or sides has one round.
    if (s.budget > budget_) {
      ++rounds_;
      budget_ = s.budget;
    }
    std::string line = method_;
    if (method_ == "auto")
      line += " round " + std::to_string(rounds_) + " (" + to_string(s.running) + ", work " + std::to_string(work(s)) +
              " of " + std::to_string(s.budget) + ")";
    line += ": ";
    if (s.running == PartitionMethod::mcc)
      line += "chart " + std::to_string(s.charts) + (charts_ ? " of " + std::to_string(charts_) : "") + ", ";
    line += counted(s.candidates, "candidate") + ", " + counted(s.lps, "LP") + ", " +
            counted(s.covering_sets, "covering set");
    show(line);
  }
  void cells(std::size_t covering_sets) { show("cells: " + counted(covering_sets, "covering set") + " found"); }

 private:
  void show(const std::string& line) {
    if (!due()) return;
    if (terminal_) {
      std::fprintf(stderr, "\r\033[K%s", line.c_str());
    } else {
      std::fprintf(stderr, "%s\n", line.c_str());
    }
    shown_ = true;
  }

  bool due() {
    if (!enabled_) return false;
    const auto now = std::chrono::steady_clock::now();
    if (shown_ && now - last_ < std::chrono::milliseconds(terminal_ ? 200 : 1000)) return false;
    last_ = now;
    return true;
  }

  bool terminal_;
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point last_{};
  std::string method_ = "search";
  std::size_t charts_ = 0;
  std::size_t rounds_ = 0;
  std::size_t budget_ = 0;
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
  bool progress = false;
  bool check = false;
  bool summary = false;
  std::string bound = "outer";
  std::string fixed;
  std::string tolerance;
  double angle = 0.01;
  std::string dot;
  std::string dot_twist;
  std::string svg;
  int svg_chart = -1;       // -1: the chart of the separating twist, else 0
  std::size_t threads = 0;  // 0: as the machine allows
  std::string certificate;
  std::string hands = "two";
  std::string claims;
};

Vector parse_twist(const std::string& text, const std::string& option, const MotionSpace& space) {
  Vector twist;
  const std::vector<std::string> tokens = split_commas(text);
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    try {
      twist.push_back(parse_number(tokens[i]));
    } catch (const NumberSyntaxError& e) {
      throw InputError(option, "component " + std::to_string(i), e.what());
    }
  }
  if (twist.size() != static_cast<std::size_t>(space.dimension()))
    throw InputError(option, "",
                     std::to_string(twist.size()) + " components given, " + std::to_string(space.dimension()) +
                         " expected for " + to_string(space.kind) + " motion in " + std::to_string(space.ambient) +
                         "-D");
  return twist;
}

// One part has nothing to separate from: said before any work.
void require_two_parts(const std::string& file, const std::vector<std::string>& parts) {
  if (parts.size() >= 2) return;
  throw InputError(file, "",
                   (parts.empty() ? std::string("no parts") : "only one part (\"" + parts.front() + "\")") +
                       "; there is nothing to separate (an assembly needs at least two parts)");
}

// --dot-twist needs --dot, and a twist that moves (checked before any work).
void check_dot_options(const Arguments& args) {
  if (args.dot_twist.empty()) return;
  if (args.dot.empty()) throw InputError("--dot-twist", "", "needs --dot FILE, the file to draw the blocking graph in");
  bool zero = true;
  for (const std::string& token : split_commas(args.dot_twist)) {
    try {
      zero = zero && parse_number(token).is_zero();
    } catch (const NumberSyntaxError&) {
      return;  // parse_twist names the component
    }
  }
  if (zero) throw InputError("--dot-twist", "", "the zero twist moves nothing; give a nonzero twist");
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
    throw InputError("--dot", "",
                     "no proper subset moves, so there is no separating twist; choose one with --dot-twist");
  }
  std::ofstream file(args.dot);
  file << blocking_graph_dot(assembly, space, options.groups, twist, moving);
  if (!file) throw InputError("--dot", "", "cannot write " + args.dot);
}

// --svg draws a 2-D chart: only motion spaces of dimension 3 have them.
void require_svg_motion_space(const Arguments& args, const MotionSpace& space) {
  if (args.svg.empty()) return;
  if (space.dimension() != 3)
    throw InputError("--svg", "",
                     "charts can be drawn only when twists have 3 components (spatial translation, planar "
                     "rigid); " +
                         std::string(to_string(space.kind)) + " motion in " + std::to_string(space.ambient) +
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
    throw InputError(args.file, "", e.what());
  }
  std::ofstream file(args.svg);
  file << chart_svg(view, assembly.parts, title);
  if (!file) throw InputError("--svg", "", "cannot write " + args.svg);
}

// --tolerance EPS (exact, positive) and --angle, or nothing.
std::optional<ToleranceOptions> tolerance_options(const Arguments& args) {
  if (args.tolerance.empty()) return std::nullopt;
  ToleranceOptions options;
  try {
    options.distance = parse_number(args.tolerance);
  } catch (const NumberSyntaxError& e) {
    throw InputError("--tolerance", "", e.what());
  }
  if (options.distance.sign() <= 0) throw InputError("--tolerance", "", "must be positive");
  if (!(args.angle > 0 && args.angle < 0.5)) throw InputError("--angle", "", "must be in (0, 0.5) radians");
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
  options.certificate = !args.certificate.empty();
  for (const std::string& group : args.groups) options.groups.push_back(resolve_parts(assembly, group, "--group"));
  if (!args.fixed.empty()) {
    options.stationary = resolve_parts(assembly, args.fixed, "--fixed");
    options.groups.push_back(options.stationary);
  }
  return options;
}

// The same for a contacts file, whose groups and ground the command line adds to.
PartitionOptions partition_options(const Arguments& args, const ContactSet& assembly,
                                   const ContactsFileSettings& file) {
  PartitionOptions options = partition_options(args, assembly);
  options.groups.insert(options.groups.end(), file.groups.begin(), file.groups.end());
  if (!file.fixed.empty()) {
    options.stationary.insert(options.stationary.end(), file.fixed.begin(), file.fixed.end());
    std::sort(options.stationary.begin(), options.stationary.end());
    options.stationary.erase(std::unique(options.stationary.begin(), options.stationary.end()),
                             options.stationary.end());
    options.groups.push_back(options.stationary);
  }
  return options;
}

// The same for an assembly file, whose own groups and ground come first
// (--fixed replaces the file's ground).
PartitionOptions partition_options(const Arguments& args, const Assembly& assembly) {
  ContactSet names;
  names.parts = part_names(assembly);
  PartitionOptions options = partition_options(args, names);
  add_assembly_bodies(assembly, names.parts, options);
  return options;
}

int run_partition(const Arguments& args) {
  check_dot_options(args);
  Progress progress(args.quiet, args.progress);
  progress.note("reading the contacts file");
  ContactsFileSettings settings;
  const ContactSet assembly = read_contacts_file(args.file, &settings);
  require_two_parts(args.file, assembly.parts);
  PartitionOptions options = partition_options(args, assembly, settings);
  const MotionSpace space{assembly.ambient, options.motion};
  require_svg_motion_space(args, space);
  if (args.hands == "any") return run_hands_any(args.file, assembly, options, args.json, args.certificate);
  progress.note("preparing the pair cones of " + std::to_string(assembly.parts.size()) + " parts");
  progress.searching(args.method, static_cast<std::size_t>(space.dimension()));
  options.progress = [&progress](const PartitionStats& s) { progress.update(s); };
  PartitionResult result;
  try {
    result = partition(assembly, PartitionSettings{options, tuning()});
  } catch (const std::invalid_argument& e) {
    throw InputError(args.file, "", e.what());
  }
  progress.clear();
  if (answer_undecided(settings.bound, space, result)) {
    note_no_certificate(args.certificate);
  } else {
    write_certificate(args.certificate, assembly, options, result);
  }
  write_dot(args, assembly, options, result);
  write_svg(args, assembly, options, result, args.file + ", " + to_string(options.motion));
  std::cout << (args.json ? partition_json(assembly, space, result, settings.bound)
                          : partition_text(assembly, space, result, settings.bound));
  return kExitAnswer;
}

int run_verify(const Arguments& args) {
  if (args.claims.empty() && (args.subset.empty() || args.twist.empty()))
    throw InputError(args.subset.empty() ? "--subset" : "--twist", "", "required (or --claims FILE)");
  const ClaimsInput input = verify_input(args.file, tolerance_options(args));
  if (!args.claims.empty()) return run_claims(input, args.claims, args.json);
  const ContactSet& assembly = input.contacts.assembly;
  const MotionSpace space{assembly.ambient, parse_motion(args.motion)};
  const std::vector<std::size_t> subset = resolve_parts(assembly, args.subset, "--subset");
  if (subset.empty()) throw InputError("--subset", "", "the subset is empty");
  if (subset.size() == assembly.parts.size()) throw InputError("--subset", "", "the subset contains every part");
  const Vector twist = parse_twist(args.twist, "--twist", space);
  const VerifyResult result = verify_claimed_separation(input, space.kind, subset, twist);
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
  Progress progress(args.quiet, args.progress);
  std::vector<CoveringSet> found;
  try {
    result.stats = stream_covering_sets(
        input.problem,
        [&](const CoveringSet& set) {
          found.push_back(set);
          progress.cells(found.size());
          return Visit::proceed;
        },
        options);
  } catch (const std::invalid_argument& e) {
    throw InputError(args.file, "", e.what());
  }
  progress.clear();
  result.maximal = keep_maximal(std::move(found));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << (args.json ? cells_json(input.names, result, seconds) : cells_text(input.names, result));
  return kExitAnswer;
}

// The command line's assembly, with --tolerance.
Assembly open_assembly(const Arguments& args) {
  Assembly assembly = read_assembly_file(args.file);
  if (const std::optional<ToleranceOptions> tolerance = tolerance_options(args)) apply_tolerance(assembly, *tolerance);
  return assembly;
}

// The contact analysis reporting its progress.
std::function<ContactAnalysis(ContactBound)> analysis_of(const Assembly& assembly, Progress& progress) {
  return [&assembly, &progress](ContactBound bound) {
    return analyse_contacts(assembly, bound,
                            [&progress](std::size_t done, std::size_t total) { progress.contacts(done, total); });
  };
}

// What the contacts file keeps of the assembly besides the contacts: its
// groups and ground, and the bound when segment contacts depend on it.
ContactsFileSettings contacts_settings(const Arguments& args, const Assembly& input, const ContactAnalysis& contacts,
                                       ContactBound bound) {
  ContactsFileSettings settings;
  const auto indices = [&](const std::vector<std::string>& names, const std::string& where) {
    std::string list;
    for (const std::string& name : names) list += (list.empty() ? "" : ",") + name;
    return resolve_parts(contacts.assembly, list, args.file + ": " + where);
  };
  for (const std::vector<std::string>& group : input.groups) settings.groups.push_back(indices(group, "groups"));
  settings.fixed = indices(input.fixed, "fixed");
  if (std::any_of(contacts.union_notes.begin(), contacts.union_notes.end(),
                  [](const UnionContactNote& note) { return note.from_segment; }))
    settings.bound = bound;
  return settings;
}

int run_contacts(const Arguments& args) {
  Progress progress(args.quiet, args.progress);
  const Assembly assembly = open_assembly(args);
  const ContactBound bound = args.bound == "inner" ? ContactBound::inner : ContactBound::outer;
  const ContactAnalysis contacts = analysis_of(assembly, progress)(bound);
  progress.clear();
  if (args.summary) {
    std::cout << args.file << ": " << analysis_text(contacts);
    for (const UnionContactNote& note : contacts.union_notes)
      std::cout << "  union: " << union_note_text(note, contacts.assembly.parts) << "\n";
    return kExitAnswer;
  }
  std::cout << analysis_json(contacts, "contacts of " + args.file + " (" + args.bound + " bound)",
                             contacts_settings(args, assembly, contacts, bound));
  return kExitAnswer;
}

int run_solve(const Arguments& args) {
  check_dot_options(args);
  Progress progress(args.quiet, args.progress);
  const Assembly assembly = open_assembly(args);
  require_two_parts(args.file, part_names(assembly));
  PartitionOptions options = partition_options(args, assembly);
  progress.searching(args.method, 0);  // 2-D or 3-D: known after the analysis
  if (args.hands == "any")
    return run_hands_any(args.file, analysis_of(assembly, progress), options, args.json, args.certificate);
  options.progress = [&progress](const PartitionStats& s) { progress.update(s); };
  SolveResult result;
  try {
    result = solve(analysis_of(assembly, progress), options, tuning());
  } catch (const std::invalid_argument& e) {
    throw InputError(args.file, "", e.what());
  }
  progress.clear();
  if (result.result != Result::undecided) {
    write_certificate(args.certificate, result.contacts.assembly, options, result.partition);
    write_dot(args, result.contacts.assembly, options, result.partition);
  } else {
    note_no_certificate(args.certificate);
  }
  write_svg(args, result.contacts.assembly, options, result.partition,
            args.file + ", " + to_string(options.motion) + ", " + to_string(result.bound) + " contacts");
  std::cout << (args.json ? solve_json(result, options.motion) : solve_text(result, options.motion));
  return kExitAnswer;
}

// Options shared by several commands.
void add_progress_options(CLI::App* command, Arguments& args) {
  CLI::Option* quiet = command->add_flag("--quiet", args.quiet, "No progress display");
  command
      ->add_flag("--progress", args.progress, "Progress on stderr also when it is not a terminal (one line per update)")
      ->excludes(quiet);
}

void add_dot_options(CLI::App* command, Arguments& args) {
  command->add_option("--dot", args.dot, "Write the blocking graph at the separating twist as Graphviz DOT");
  command->add_option("--dot-twist", args.dot_twist, "With --dot: draw it at this twist t1,...,tD instead");
}

void add_svg_options(CLI::App* command, Arguments& args) {
  command->add_option("--svg", args.svg,
                      "Write a chart of the direction sphere as SVG: pair polygons and the search's points (D = 3)");
  command
      ->add_option("--svg-chart", args.svg_chart,
                   "With --svg: the chart 0, 1 or 2 (default: the separating twist's, else 0)")
      ->check(CLI::Range(0, 2));
}

void add_method_option(CLI::App* command, Arguments& args) {
  command
      ->add_option("--method", args.method,
                   "auto (default: mcc and sides in turn with growing LP budgets), mcc (maximally covered cells), "
                   "sides (branch and bound over the side of each body) or subsets (baseline, <= 20 bodies)")
      ->check(CLI::IsMember({"auto", "mcc", "sides", "subsets"}));
  command
      ->add_option("--threads", args.threads,
                   "auto: 2 runs sides and mcc side by side, 1 in turn (default: 2 on a machine with two cores); "
                   "the answer is the same")
      ->check(CLI::Range(1, 2));
}

void add_tolerance_options(CLI::App* command, Arguments& args) {
  command->add_option("--tolerance", args.tolerance, "Snap faces of meshes within EPS to common planes (float meshes)");
  command->add_option("--angle", args.angle, "With --tolerance: largest angle between snapped faces, radians (0.01)");
}

// The subcommands, each with its options bound to `args`.
struct Commands {
  CLI::App* partition;
  CLI::App* verify;
  CLI::App* cells;
  CLI::App* contacts;
  CLI::App* solve;
  CLI::App* check;
};

const std::vector<std::string> kMotions = {"translation", "rigid"};

// What partition and solve share: the answer's form, its checks and pictures.
void add_decision_options(CLI::App* command, Arguments& args) {
  command->add_flag("--all", args.all, "Report every distinct movable subset found");
  command->add_flag("--json", args.json, "JSON output");
  add_progress_options(command, args);
  command->add_flag("--check", args.check, "Re-verify every LP certificate");
  add_certificate_option(command, args.certificate);
  add_hands_option(command, args.hands);
  add_dot_options(command, args);
  add_svg_options(command, args);
}

CLI::App* add_partition_command(CLI::App& app, Arguments& args) {
  CLI::App* command = app.add_subcommand("partition", "Find a subset that can move, or report INTERLOCKED");
  command->add_option("FILE", args.file, "interlock-contacts/1 JSON file")->required();
  command->add_option("--motion", args.motion, "translation (default) or rigid")->check(CLI::IsMember(kMotions));
  add_method_option(command, args);
  command->add_option("--group", args.groups,
                      "Glue parts A,B,... into one body (repeatable; adds to the file's groups)");
  command->add_option("--fixed", args.fixed, "Glue parts A,B,... into the ground (adds to the file's)");
  add_decision_options(command, args);
  return command;
}

CLI::App* add_verify_command(CLI::App& app, Arguments& args) {
  CLI::App* command = app.add_subcommand("verify", "Check a claimed subset and twist, or a file of claims, exactly");
  command
      ->add_option("FILE", args.file, std::string("interlock-contacts/1 JSON file, or an assembly: ") + kAssemblyHelp)
      ->required();
  CLI::Option* claims = command->add_option(
      "--claims", args.claims, "interlock-claims/1 file: a verdict per claim (exit 0 all valid, 1 some not)");
  CLI::Option* motion =
      command->add_option("--motion", args.motion, "translation or rigid")->check(CLI::IsMember(kMotions));
  command->add_option("--subset", args.subset, "Parts that move, A,B,...")->excludes(claims)->needs(motion);
  command->add_option("--twist", args.twist, "Twist components t1,...,tD (exact numbers)")
      ->excludes(claims)
      ->needs(motion);
  motion->excludes(claims);
  command->add_flag("--json", args.json, "JSON output");
  add_tolerance_options(command, args);
  return command;
}

CLI::App* add_cells_command(CLI::App& app, Arguments& args) {
  CLI::App* command = app.add_subcommand("cells", "Maximal covering sets of polytopes in a domain");
  command->add_option("FILE", args.file, "interlock-polytopes/1 JSON file")->required();
  command->add_flag("--json", args.json, "JSON output");
  command->add_flag("--check", args.check, "Re-verify every LP certificate");
  add_progress_options(command, args);
  return command;
}

CLI::App* add_contacts_command(CLI::App& app, Arguments& args) {
  CLI::App* command = app.add_subcommand("contacts", "Exact contacts of an assembly, as interlock-contacts/1");
  command->add_option("ASSEMBLY", args.file, kAssemblyHelp)->required();
  command->add_option("--bound", args.bound, "outer (default) or inner bound for edge contacts under rotation")
      ->check(CLI::IsMember({"outer", "inner"}));
  command->add_flag("--summary", args.summary, "Counts, per-pair summaries and the union contacts instead of the file");
  command->add_flag("--json", args.json, "The interlock-contacts/1 file (the default)");
  add_progress_options(command, args);
  add_tolerance_options(command, args);
  return command;
}

CLI::App* add_solve_command(CLI::App& app, Arguments& args) {
  CLI::App* command = app.add_subcommand("solve", "Contacts and partition of an assembly in one go");
  command->add_option("ASSEMBLY", args.file, kAssemblyHelp)->required();
  command->add_option("--motion", args.motion, "translation (default) or rigid")->check(CLI::IsMember(kMotions));
  add_method_option(command, args);
  command->add_option("--group", args.groups, "Glue parts A,B,... into one body (repeatable)");
  command->add_option("--fixed", args.fixed, "Glue parts A,B,... into the ground");
  add_decision_options(command, args);
  add_tolerance_options(command, args);
  return command;
}

// The parsed subcommand, run; input errors are exit status 2, others 1.
int run_command(const Commands& commands, const Arguments& args, const CheckArguments& check_args) {
  try {
    if (commands.partition->parsed()) return run_partition(args);
    if (commands.verify->parsed()) return run_verify(args);
    if (commands.contacts->parsed()) return run_contacts(args);
    if (commands.solve->parsed()) return run_solve(args);
    if (commands.check->parsed()) return run_check(check_args);
    return run_cells(args);
  } catch (const InputError& e) {
    std::cerr << "interlock: error: " << one_line(e.what()) << "\n";
    if (args.json) std::cout << input_error_json(e);  // the same as data, with the exact point
    return kExitInput;
  } catch (const std::exception& e) {
    std::cerr << "interlock: internal error: " << one_line(e.what()) << "\n";
    return kExitInternal;
  }
}

int run(int argc, char** argv) {
  CLI::App app{"interlock: exact infinitesimal partitioning of assemblies (maximally covered cells)"};
  app.set_version_flag("--version", std::string("interlock ") + INTERLOCK_VERSION);
  app.require_subcommand(1);
  Arguments args;
  CheckArguments check_args;
  const Commands commands{add_partition_command(app, args), add_verify_command(app, args),
                          add_cells_command(app, args),     add_contacts_command(app, args),
                          add_solve_command(app, args),     add_check_command(app, check_args)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitInput;
  }
  return run_command(commands, args, check_args);
}

}  // namespace
}  // namespace interlock

int main(int argc, char** argv) { return interlock::run(argc, argv); }
