// The sentences of the library's notes (apps/note_text.h): the same lines
// the CLI printed when the library composed them.
#include "interlock/apps/note_text.h"

#include <gtest/gtest.h>

namespace interlock {
namespace {

Vec3 v3(long x, long y, long z) { return {Rational(x), Rational(y), Rational(z)}; }

TEST(NoteText, EveryKindAsBefore) {
  using K = Note::Kind;
  Note reflection = Note::on_part(K::reflecting_transform, "box");
  reflection.value = Rational(-1);
  const std::vector<std::pair<Note, std::string>> cases = {
      {Note::on_file(K::directory_manifest, "d/assembly.json"), "read the directory's manifest d/assembly.json"},
      {Note::on_names(K::stl_solids, {"a", "b"}, "x/pair.stl"),
       "x/pair.stl: 2 solids, read as one part each: \"a\", \"b\""},
      {Note::on_names(K::ignored_files, {"c.mtl", "readme.txt"}),
       "ignored 2 files without a mesh extension: c.mtl, readme.txt"},
      {Note::on_names(K::ignored_files, {"notes.txt"}), "ignored 1 file without a mesh extension: notes.txt"},
      {Note::on_part(K::disconnected_shells, "twins", 2),
       "part \"twins\" has 2 disconnected shells (separate bodies, or walls of cavities); they move as one part"},
      {reflection,
       "part \"box\": the transform reflects (det R = -1); the vertex order of its faces was reversed to keep them "
       "outward"},
      {Note::on_names(K::compas_supports, {"10"}), "fixed: supports 10 (COMPAS is_support)"},
      {Note::on_names(K::compas_skipped_nodes, {"7"}), "skipped 1 node without a block: 7"},
      {Note::on_names(K::compas_skipped_nodes, {"7", "8"}), "skipped 2 nodes without a block: 7, 8"},
      {Note::on_part(K::repeated_points, "square", 1),
       "part \"square\": dropped 1 repeated consecutive points (zero-length edges)"},
      {Note::on_part(K::clockwise_polygon, "square"),
       "part \"square\": clockwise polygon reversed to counter-clockwise"},
      {Note::on_part(K::flipped_faces, "a"), "part \"a\": faces were oriented inward; flipped all of them"},
      {Note::on_part(K::merged_vertices, "top", 4), "part \"top\": merged 4 duplicated vertex(es) (equal coordinates)"},
      {Note::on_part(K::zero_area_faces, "top", 2), "part \"top\": ignored 2 face(s) of zero area"},
  };
  for (const auto& [note, text] : cases) EXPECT_EQ(note_text(note), text) << to_string(note.kind);
}

TEST(NoteText, NamesFromFilesAreShownPrintableAndListsCapped) {
  std::vector<std::string> nodes;
  for (int i = 0; i < 12; ++i) nodes.push_back("n" + std::to_string(i));
  EXPECT_EQ(note_text(Note::on_names(Note::Kind::compas_skipped_nodes, nodes)),
            "skipped 12 nodes without a block: n0, n1, n2, n3, n4, n5, n6, n7, n8, n9 and 2 more");
  EXPECT_EQ(note_text(Note::on_part(Note::Kind::clockwise_polygon, "a\nb")),
            "part \"a\\nb\": clockwise polygon reversed to counter-clockwise");
}

TEST(NoteText, UnionContactsOfMeshes) {
  const std::vector<std::string> parts = {"block", "cap"};
  const UnionContactNote point{UnionContactNote::Source::meshes,       0, 1, false, 3,
                               {UnionContactPlace::point(v3(1, 0, 2))}};
  EXPECT_EQ(union_note_text(point, parts), "\"block\" / \"cap\": point (1, 0, 2), 3 separating planes");
  UnionContactNote segment{UnionContactNote::Source::meshes,
                           0,
                           1,
                           true,
                           2,
                           {UnionContactPlace::segment(v3(0, 0, 1), v3(1, 0, 1), ContactBound::outer, v3(1, 0, 1))}};
  EXPECT_EQ(union_note_text(segment, parts),
            "\"block\" / \"cap\": segment (0, 0, 1)-(1, 0, 1), 2 separating planes, outer bound at (1, 0, 1)");
  segment.places[0].bound = ContactBound::inner;
  EXPECT_EQ(union_note_text(segment, parts),
            "\"block\" / \"cap\": segment (0, 0, 1)-(1, 0, 1), 2 separating planes, inner bound (one plane for the "
            "whole segment)");
  EXPECT_THROW(union_note_text(point, {"block"}), std::out_of_range);  // a part the names do not have
}

TEST(NoteText, UnionContactsOfVoxels) {
  const std::vector<std::string> parts = {"P1", "P2"};
  UnionContactPlace edge = UnionContactPlace::segment(v3(1, 1, 0), v3(1, 1, 1), ContactBound::outer, v3(1, 1, 0));
  edge.moving_cell = v3(0, 0, 0);
  edge.fixed_cell = v3(1, 1, 0);
  UnionContactNote note{UnionContactNote::Source::voxels, 0, 1, true, 0, {edge}};
  EXPECT_EQ(union_note_text(note, parts),
            "P1 / P2: edge (1,1,0)-(1,1,1), outer bound at (1,1,0) [cells (0,0,0) of P1, (1,1,0) of P2]");
  note.places[0].bound = ContactBound::inner;
  EXPECT_EQ(
      union_note_text(note, parts),
      "P1 / P2: edge (1,1,0)-(1,1,1), inner bound (one plane along the edge) [cells (0,0,0) of P1, (1,1,0) of P2]");
  UnionContactPlace vertex = UnionContactPlace::point(v3(1, 1, 1));
  vertex.moving_cell = v3(1, 1, 1);
  note.places = {vertex, vertex};
  EXPECT_EQ(union_note_text(note, parts),
            "P1 / P2: vertex (1,1,1) [cells (1,1,1) of P1, (0,0,0) of P2]; vertex (1,1,1) [cells (1,1,1) of P1, "
            "(0,0,0) of P2]");
}

TEST(NoteText, Shortcuts) {
  EXPECT_EQ(shortcut_text(Shortcut::none), "");
  EXPECT_EQ(shortcut_text(Shortcut::disconnected), "disconnected contact graph");
  EXPECT_EQ(shortcut_text(Shortcut::every_body_locked),
            "every body is locked to its neighbours: no relative motion at all");
  EXPECT_EQ(shortcut_text(Shortcut::translation_separates), "a translation separates");
}

}  // namespace
}  // namespace interlock
