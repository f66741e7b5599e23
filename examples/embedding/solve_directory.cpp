// solve_directory ASSEMBLY...: the translation and rigid-motion answers for
// each assembly (a directory of mesh files, a manifest, ...), exactly.
#include <interlock/interlock.h>

#include <iostream>

namespace {

std::string joined(const std::vector<interlock::Rational>& twist) {
  std::string out;
  for (const interlock::Rational& x : twist) out += (out.empty() ? "" : ", ") + interlock::to_string(x);
  return "(" + out + ")";
}

void report(const std::string& path, const char* motion_name, const interlock::Partition& p) {
  std::cout << path << ", " << motion_name << ": ";
  if (p.result != interlock::Result::separable) {
    std::cout << (p.result == interlock::Result::interlocked ? "interlocked" : "undecided") << "\n";
    return;
  }
  std::cout << "separable:";
  for (const std::string& part : p.subset) std::cout << ' ' << part;
  std::cout << " moves with twist " << joined(p.twist) << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  try {
    for (int i = 1; i < argc; ++i) {
      const interlock::Assembly assembly = interlock::read_assembly(argv[i]);
      report(argv[i], "translation", interlock::solve(assembly, interlock::Motion::translation));
      report(argv[i], "rigid", interlock::solve(assembly, interlock::Motion::rigid));
    }
  } catch (const interlock::InputError& e) {
    std::cerr << "solve_directory: " << e.file() << ": " << (e.place().empty() ? "" : e.place() + ": ") << e.problem()
              << "\n";
    return 2;
  }
  return 0;
}
