// The worked example of docs/library.md (run from this directory).
#include <interlock/interlock.h>

#include <filesystem>
#include <iostream>

int main() {
  namespace il = interlock;
  try {
    // 1. A contacts file (interlock-contacts/1, docs/formats.md).
    const il::ContactSet square = il::read_contacts("data/square_in_frame_2d.json");

    // 2. Both motions. The square cannot slide out of its frame...
    const il::Partition slide = il::partition(square, il::Motion::translation);
    std::cout << "translation: " << il::to_string(slide.result) << "\n";  // interlocked

    // ... but it can turn: the frame's parts B1 and B2 move with the exact
    // twist (1, -1, -1), (vx, vy, w) in the plane: a clockwise rotation
    // about (-1, -1) relative to the square A (the square turns the other way).
    const il::Partition turn = il::partition(square, il::Motion::rigid);
    std::cout << "rigid: " << il::to_string(turn.result) << ", moving:";
    for (const std::string& part : turn.subset) std::cout << ' ' << part;
    std::cout << ", twist:";
    for (const il::Rational& x : turn.twist) std::cout << ' ' << il::to_string(x);
    std::cout << "\n";
    const std::vector<il::Rational> expected = {il::parse_rational("1"), il::parse_rational("-1"),
                                                il::parse_rational("-1")};
    if (turn.twist != expected) return 1;  // exact comparison: no tolerance involved

    // 3. Claims from another solver, checked exactly.
    const il::Verification good = il::verify(square, il::Motion::rigid, turn.subset, turn.twist);
    const il::Verification bad = il::verify(square, il::Motion::rigid, {"A"}, {il::Rational(1), 0, 0});
    std::cout << "claimed turn valid: " << good.valid << ", claimed slide valid: " << bad.valid << " ("
              << bad.violated.size() << " contacts violated, e.g. contact " << bad.violated.front() << ")\n";

    // 4. From meshes: read, find the contacts, decide (solve does both, and
    //    under rigid motion uses both bounds of segment contacts).
    const il::Assembly stack = il::read_assembly("data/stack");
    const il::Partition lift = il::solve(stack, il::Motion::translation);
    std::cout << "stack: " << il::to_string(lift.result) << ", " << lift.subset.front() << " moves ("
              << il::to_string(lift.bound) << " contacts, " << lift.stats.lps << " LPs)\n";

    // 5. The contacts themselves, with what the analysis found, and written
    //    as a file that read_contacts (and `interlock partition`) reads back.
    const il::ContactSet contacts = il::find_contacts(stack);
    std::cout << contacts.contacts.size() << " point contacts between " << contacts.explanation->pairs.size()
              << " pairs\n";
    il::write_contacts(contacts, std::filesystem::temp_directory_path() / "stack_contacts.json");
  } catch (const il::InputError& e) {
    // A file that cannot be read: which file, where in it, what is wrong.
    std::cerr << e.file() << " | " << e.place() << " | " << e.problem() << "\n";
    return 2;
  }
  return 0;
}
