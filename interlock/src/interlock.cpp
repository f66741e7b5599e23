#include "interlock/interlock.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "interlock/io/assembly_input.h"
#include "interlock/io/input_files.h"
#include "interlock/io/writers.h"
#include "interlock/pipeline/contacts.h"

namespace interlock {
namespace {

std::vector<std::string> names_of(const ContactSet& contacts, const std::vector<std::size_t>& parts) {
  std::vector<std::string> out;
  for (std::size_t p : parts) out.push_back(contacts.parts[p]);
  return out;
}

// The engine's answer; the first separation gives subset and twist.
Partition from_engine(const ContactSet& contacts, const PartitionOptions& options, PartitionResult&& engine) {
  Partition out;
  if (options.certificate) out.certificate = make_certificate(contacts, options, engine);
  out.result = engine.separable ? Result::separable : Result::interlocked;
  out.method = engine.method;
  out.stats = engine.stats;
  if (engine.separable) {
    out.subset = names_of(contacts, engine.separations.front().subset);
    out.twist = engine.separations.front().twist;
  }
  out.separations = std::move(engine.separations);
  return out;
}

Partition from_solve(const PartitionOptions& options, SolveResult&& solved) {
  PartitionOptions certifying = options;
  certifying.certificate = options.certificate && solved.result != Result::undecided;
  Partition out = from_engine(solved.contacts.assembly, certifying, std::move(solved.partition));
  out.result = solved.result;
  out.bound = solved.bound;
  out.contact_seconds = solved.contact_seconds;
  out.partition_seconds = solved.partition_seconds;
  if (solved.result == Result::undecided) {
    // The outer bound's separation is not an answer, only what was tried.
    out.tried_subset = std::move(out.subset);
    out.tried_twist = std::move(out.twist);
    out.subset.clear();
    out.twist.clear();
    out.inner = explained(std::move(solved.inner));
    out.violated_contacts = std::move(solved.violated_contacts);
    out.violated_unions = std::move(solved.violated_unions);
    out.segment_contacts = std::move(solved.segment_contacts);
  }
  out.contacts = explained(std::move(solved.contacts));
  return out;
}

// solve's engine options: the motion, and the assembly's groups and ground.
PartitionOptions solve_settings(const Assembly& assembly, Motion motion, const SolveOptions& options) {
  PartitionOptions settings = options.partition;
  settings.motion = motion;
  add_assembly_bodies(assembly, part_names(assembly), settings);
  return settings;
}

std::function<ContactAnalysis(ContactBound)> analysis_of(const Assembly& assembly, const SolveOptions& options) {
  return [&](ContactBound bound) { return analyse_contacts(assembly, bound, options.contact_progress); };
}

}  // namespace

ContactSet read_contacts(const std::filesystem::path& path) { return read_contacts_file(path.string()); }

Assembly read_assembly(const std::filesystem::path& path, const ReadOptions& options) {
  Assembly out = read_assembly_file(path.string());
  if (options.tolerance) apply_tolerance(out, *options.tolerance);
  return out;
}

ContactSet find_contacts(const Assembly& assembly, const ContactOptions& options) {
  return explained(analyse_contacts(assembly, options.bound, options.progress));
}

Partition partition(const ContactSet& contacts, Motion motion, const PartitionOptions& options) {
  PartitionOptions settings = options;
  settings.motion = motion;
  return from_engine(contacts, settings, partition(contacts, settings));
}

Partition solve(const Assembly& assembly, Motion motion, const SolveOptions& options) {
  const PartitionOptions settings = solve_settings(assembly, motion, options);
  return from_solve(settings, solve(analysis_of(assembly, options), settings));
}

MultiHandSolve partition_any_hands(const ContactSet& contacts, Motion motion, const PartitionOptions& options) {
  PartitionOptions settings = options;
  settings.motion = motion;
  return solve_multi_hand(contacts, settings);
}

MultiHandSolve solve_any_hands(const Assembly& assembly, Motion motion, const SolveOptions& options) {
  return solve_multi_hand(analysis_of(assembly, options), solve_settings(assembly, motion, options));
}

Verification verify(const ContactSet& contacts, Motion motion, const std::vector<std::string>& subset,
                    const std::vector<Rational>& twist) {
  const MotionSpace space{contacts.ambient, motion};
  if (twist.size() != static_cast<std::size_t>(space.dimension()))
    throw std::invalid_argument("verify: " + std::to_string(twist.size()) + " twist components given, " +
                                std::to_string(space.dimension()) + " expected");
  std::vector<std::size_t> parts;
  for (const std::string& name : subset) {
    const auto it = std::find(contacts.parts.begin(), contacts.parts.end(), name);
    if (it == contacts.parts.end()) throw std::invalid_argument("verify: unknown part \"" + name + "\"");
    parts.push_back(static_cast<std::size_t>(it - contacts.parts.begin()));
  }
  std::sort(parts.begin(), parts.end());
  parts.erase(std::unique(parts.begin(), parts.end()), parts.end());
  return verify_separation(contacts, space, parts, twist);
}

void write_contacts(const ContactSet& contacts, const std::filesystem::path& path) {
  write_contacts_file(contacts, path.string());
}

}  // namespace interlock
