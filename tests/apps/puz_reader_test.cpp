// The .puz reader: layout, ids, one precise InputError per problem, mutation
// fuzzing, and the real data sets (DESIA, TopoLite) through the contact
// analysis.
#include "interlock/apps/puz_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "interlock/contact/voxel_contacts.h"

#ifndef INTERLOCK_TEST_DATA_DIR
#error "INTERLOCK_TEST_DATA_DIR must point at the tests' data folder"
#endif

namespace interlock {
namespace {

const std::string kSource = "in.puz";

std::string puz_error(const std::string& text) {
  try {
    parse_puz(text, kSource);
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
    return message;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return "";
}

TEST(PuzReader, LayoutIsXFastestThenRowsYThenLayersZ) {
  const VoxelGrid g = parse_puz("2 3 2\n1 2\n3 4\n5 6\n\n7 8\n9 10\n11 12\n", kSource);
  EXPECT_EQ(g.nx, 2u);
  EXPECT_EQ(g.ny, 3u);
  EXPECT_EQ(g.nz, 2u);
  ASSERT_EQ(g.cells.size(), 12u);
  EXPECT_EQ(g.ids, (std::vector<std::string>{"1", "2", "3", "4", "5", "6", "7", "8", "9", "10", "11", "12"}));
  EXPECT_EQ(g.ids[g.at(1, 0, 0) - 1], "2");
  EXPECT_EQ(g.ids[g.at(0, 1, 0) - 1], "3");
  EXPECT_EQ(g.ids[g.at(0, 2, 0) - 1], "5");
  EXPECT_EQ(g.ids[g.at(0, 0, 1) - 1], "7");
  EXPECT_EQ(g.ids[g.at(1, 2, 1) - 1], "12");
}

// Ids as numbers: leading zeros dropped ("0" for zero).
std::string number_of(const std::string& id) {
  const std::size_t first = id.find_first_not_of('0');
  return first == std::string::npos ? "0" : id.substr(first);
}

bool numerically_less(const std::string& a, const std::string& b) {
  const std::string x = number_of(a), y = number_of(b);
  return x.size() != y.size() ? x.size() < y.size() : x < y;
}

TEST(PuzReader, IdsAreNamesAsWrittenSortedNumerically) {
  // "010" is named "010" and comes after "9"; any spelling of zero is empty.
  const VoxelGrid g = parse_puz("6 1 1\n010 9 0 010 00 -0\n", kSource);
  EXPECT_EQ(g.ids, (std::vector<std::string>{"9", "010"}));
  EXPECT_EQ(g.cells, (std::vector<std::size_t>{2, 1, 0, 2, 0, 0}));
  const VoxelGrid big =
      parse_puz("3 1 1 \n 123456789012345678901234567890 2 123456789012345678901234567889\n", kSource);
  EXPECT_EQ(big.ids,
            (std::vector<std::string>{"2", "123456789012345678901234567889", "123456789012345678901234567890"}));
  EXPECT_EQ(big.cells, (std::vector<std::size_t>{3, 1, 2}));
}

TEST(PuzReader, OneNumberWrittenTwoWaysIsAnError) {
  // Names are ids as written, so "1" and "01" would be one part with two
  // names (or two parts with one number): rejected, naming both spellings.
  EXPECT_EQ(puz_error("3 1 1\n1 0 01\n"),
            "in.puz:2: part id \"01\" is the number of part \"1\" (line 2) written differently; parts are named by "
            "their ids as written, so write each id one way");
  EXPECT_EQ(puz_error("2 1 2\n007 0\n\n7 0\n"),
            "in.puz:4: part id \"7\" is the number of part \"007\" (line 2) written differently; parts are named by "
            "their ids as written, so write each id one way");
}

TEST(PuzReader, WhitespaceIsFlexible) {
  const VoxelGrid a = parse_puz("2 2 1\n1 0\n0 2\n", kSource);
  for (const std::string text : {"\n\n2 2 1\r\n1 0\r\n\r\n0 2\r\n", "2 2 1\n1 0 0 2", "2\t2  1\n\t1\n0\n0\n2\n\n\n",
                                 "\xEF\xBB\xBF"
                                 "2 2 1\n1 0 0 2\n"}) {
    const VoxelGrid b = parse_puz(text, kSource);
    EXPECT_EQ(b.nx, a.nx);
    EXPECT_EQ(b.cells, a.cells);
    EXPECT_EQ(b.ids, a.ids);
  }
}

TEST(PuzReader, ErrorsNameFileLineAndProblem) {
  EXPECT_EQ(puz_error(""), "in.puz:1: empty file; expected the header line \"X Y Z\"");
  EXPECT_EQ(puz_error("\n \n"), "in.puz:2: empty file; expected the header line \"X Y Z\"");
  EXPECT_EQ(puz_error("2 2\n1 1 1 1\n"),
            "in.puz:1: the header must be three positive integers \"X Y Z\" on one line, found 2 numbers");
  EXPECT_EQ(puz_error("2 2 1 1\n1 1 1 1\n"),
            "in.puz:1: the header must be exactly three positive integers \"X Y Z\" on one line (more found)");
  EXPECT_EQ(puz_error("2 x 1\n1 1\n"), "in.puz:1: the header must be three positive integers \"X Y Z\"; Y is \"x\"");
  EXPECT_EQ(puz_error("2 -1 1\n1 1\n"), "in.puz:1: the header must be three positive integers \"X Y Z\"; Y is \"-1\"");
  EXPECT_EQ(puz_error("2 1 0\n"), "in.puz:1: dimension Z must be positive, got 0");
  EXPECT_EQ(puz_error("2 1 1.0\n1 1\n"),
            "in.puz:1: the header must be three positive integers \"X Y Z\"; Z is \"1.0\"");
  EXPECT_EQ(puz_error("1000000000 1 1\n"), "in.puz:1: dimension X = 1000000000 too large (more than 100000000 cells)");
  EXPECT_EQ(puz_error("99999999999999999999999 1 1\n"),
            "in.puz:1: dimension X = 99999999999999999999999 too large (more than 100000000 cells)");
  EXPECT_EQ(puz_error("10000 10000 2\n"),
            "in.puz:1: dimensions 10000 x 10000 x 2 too large (more than 100000000 cells)");
  EXPECT_EQ(puz_error("2 2 1\n1 1\n1 x\n"),
            "in.puz:3: expected a part id (a nonnegative integer, 0 = empty), got \"x\"");
  EXPECT_EQ(puz_error("2 2 1\n1 1\n1 1.5\n"),
            "in.puz:3: expected a part id (a nonnegative integer, 0 = empty), got \"1.5\"");
  EXPECT_EQ(puz_error("2 2 1\n1 -3\n1 1\n"), "in.puz:2: negative part id -3 (ids are nonnegative integers, 0 = empty)");
  EXPECT_EQ(puz_error("2 2 1\n1 1\n1\n\n"),
            "in.puz:4: too few numbers: expected 4 (2 x 2 x 1) after the header, found 3");
  EXPECT_EQ(puz_error("2 2 1\n1 1\n1 1\n\n7\n"),
            "in.puz:5: too many numbers: expected 4 (2 x 2 x 1) after the header, found \"7\" after them");
  EXPECT_EQ(puz_error("2 2 1\n0 0\n0 00\n"), "in.puz:1: no part: every cell is 0");
  // A huge header with a short body fails cheaply.
  EXPECT_EQ(puz_error("10000 10000 1\n1 2 3\n"),
            "in.puz:2: too few numbers: expected 100000000 (10000 x 10000 x 1) after the header, found 3");
  // Control bytes are shown escaped, the message stays one line.
  const std::string message = puz_error(std::string("1 1 1\n\x01\x02", 8));
  EXPECT_EQ(message.rfind("in.puz:2: expected a part id", 0), 0u) << message;
}

TEST(PuzReader, UnreadableFile) {
  try {
    read_puz_file("/nonexistent/dir/x.puz");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/dir/x.puz: cannot read file:", 0), 0u) << e.what();
  }
}

// Deterministic mutation fuzzing: parse either succeeds with a consistent
// grid or throws InputError (one line, naming the source); never anything
// else.
TEST(PuzReader, FuzzedInputsSucceedOrThrowInputError) {
  const std::vector<std::string> seeds = {
      "4 4 4\n4 1 1 1 \n3 2 2 1 \n3 2 1 1 \n2 2 1 5 \n\n4 4 7 4 \n3 4 4 4 \n2 5 5 5 \n2 5 9 5 \n\n6 6 7 7 \n3 6 9 7 "
      "\n8 6 9 7 \n8 5 9 7 \n\n6 3 9 9 \n3 3 9 8 \n6 6 8 8 \n8 8 8 7 \n\n\n",
      "2 2 1\n1 0\n0 2\n",
      "3 1 2\n7 7 0\n\n0 012 3\n",
  };
  const std::vector<std::string> tokens = {
      " ",         "\n",     "0",  "1",           "9",   "-", "-1",           "x",
      "00",        "\r\n",   "\t", "99999999999", "1.5", "+", "\xEF\xBB\xBF", std::string(1, '\0'),
      "100000000", "4 4 4\n"};
  std::mt19937 rng(12345);
  std::size_t successes = 0, errors = 0;
  for (int iteration = 0; iteration < 4000; ++iteration) {
    std::string text = seeds[static_cast<std::size_t>(iteration) % seeds.size()];
    const int mutations = 1 + static_cast<int>(rng() % 4);
    for (int m = 0; m < mutations; ++m) {
      const std::size_t at = text.empty() ? 0 : rng() % (text.size() + 1);
      switch (rng() % 5) {
        case 0:  // flip a byte
          if (!text.empty()) text[std::min(at, text.size() - 1)] = static_cast<char>(rng() % 256);
          break;
        case 1:  // insert a token
          text.insert(at, tokens[rng() % tokens.size()]);
          break;
        case 2:  // delete a range
          text.erase(at, rng() % 6);
          break;
        case 3:  // duplicate a range
          text.insert(at, text.substr(at, rng() % 12));
          break;
        default:  // truncate
          text.resize(at);
          break;
      }
    }
    try {
      const VoxelGrid g = parse_puz(text, kSource);
      ++successes;
      ASSERT_EQ(g.cells.size(), g.nx * g.ny * g.nz);
      ASSERT_FALSE(g.ids.empty());
      std::set<std::size_t> used;
      for (const std::size_t c : g.cells) {
        ASSERT_LE(c, g.ids.size());
        if (c != 0) used.insert(c);
      }
      ASSERT_EQ(used.size(), g.ids.size());  // every id names some cell
      for (std::size_t i = 1; i < g.ids.size(); ++i) ASSERT_TRUE(numerically_less(g.ids[i - 1], g.ids[i]));
      if (g.cells.size() <= 1000) {
        for (const ContactBound bound : {ContactBound::outer, ContactBound::inner}) {
          const ContactSet a = voxel_assembly(g, bound);
          ASSERT_EQ(a.parts, g.ids);
        }
      }
    } catch (const InputError& e) {
      ++errors;
      const std::string message = e.what();
      ASSERT_EQ(message.rfind(kSource + ":", 0), 0u) << message;
      ASSERT_EQ(message.find('\n'), std::string::npos) << message;
    } catch (const std::exception& e) {
      FAIL() << "unexpected exception " << e.what() << " for input:\n" << text;
    }
  }
  EXPECT_GT(successes, 100u);
  EXPECT_GT(errors, 100u);
}

// ---- The real data sets ----

std::string shared_path(const std::string& relative) { return std::string(INTERLOCK_TEST_DATA_DIR) + "/" + relative; }

struct DataSet {
  const char* path;  // under datasets/
  std::size_t nx, ny, nz;
  std::size_t parts;
  std::size_t filled;
};

// Part counts and dimensions checked independently (distinct nonzero
// numbers and nonzero cells counted with a script on the raw files).
const std::vector<DataSet> kDataSets = {
    {"desia/Cube_4x4x4_K9.puz", 4, 4, 4, 9, 64},           {"desia/Cube_4x4x4_origin.puz", 4, 4, 4, 1, 64},
    {"desia/Cube_Hollow_4x4x4_K7", 4, 4, 4, 7, 56},        {"desia/cube_5x5x5_K16.puz", 5, 5, 5, 16, 125},
    {"desia/bunny_15x14x11_K80.puz", 15, 14, 11, 80, 966}, {"desia/cartoon_dog.puz", 19, 14, 7, 14, 581},
    {"topolite/Cube_4x4x4_K9.puz", 4, 4, 4, 9, 64},        {"topolite/bunny_15x14x11_K80.puz", 15, 14, 11, 80, 966},
};

TEST(PuzDataSets, EveryPuzFileIsListed) {
  // Every .puz file of the two folders (and DESIA's extensionless puzzle) is
  // in kDataSets, so none is skipped silently.
  std::set<std::string> listed;
  for (const DataSet& d : kDataSets) listed.insert(d.path);
  for (const char* folder : {"desia", "topolite"}) {
    const std::filesystem::path dir = shared_path(std::string("datasets/") + folder);
    ASSERT_TRUE(std::filesystem::exists(dir)) << dir;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
      if (entry.is_regular_file() && entry.path().extension() == ".puz") {
        EXPECT_TRUE(listed.count(std::string(folder) + "/" + entry.path().filename().string()))
            << entry.path() << " not in kDataSets";
      }
  }
}

TEST(PuzDataSets, ParseAndGiveAssemblies) {
  for (const DataSet& d : kDataSets) {
    const std::string path = shared_path(std::string("datasets/") + d.path);
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    SCOPED_TRACE(d.path);
    const VoxelGrid g = read_puz_file(path);
    EXPECT_EQ(g.nx, d.nx);
    EXPECT_EQ(g.ny, d.ny);
    EXPECT_EQ(g.nz, d.nz);
    EXPECT_EQ(g.ids.size(), d.parts);
    EXPECT_EQ(static_cast<std::size_t>(g.cells.size() - std::count(g.cells.begin(), g.cells.end(), 0)), d.filled);
    // DESIA numbers its parts 1..K.
    for (std::size_t k = 0; k < g.ids.size(); ++k) EXPECT_EQ(g.ids[k], std::to_string(k + 1));
    for (const ContactBound bound : {ContactBound::outer, ContactBound::inner}) {
      const VoxelContacts r = voxel_contacts(g, bound);
      EXPECT_EQ(r.assembly.parts, g.ids);
      EXPECT_EQ(r.union_info.size(), r.assembly.union_contacts.size());
      for (const Contact& c : r.assembly.contacts) EXPECT_LT(c.moving, c.fixed);
      if (d.parts > 1) {
        EXPECT_FALSE(r.assembly.contacts.empty());
      }
      std::set<std::pair<std::size_t, std::size_t>> pairs;
      for (const Contact& c : r.assembly.contacts) pairs.emplace(c.moving, c.fixed);
      std::cout << "  " << d.path << " [" << to_string(bound) << "]: " << g.ids.size() << " parts, " << pairs.size()
                << " pairs with face contact, " << r.assembly.contacts.size() << " contacts, "
                << r.assembly.union_contacts.size() << " union contacts (cube pairs: " << r.stats.face_pairs
                << " face, " << r.stats.edge_pairs << " edge, " << r.stats.vertex_pairs << " vertex; unions implied "
                << r.stats.implied_unions << ", merged " << r.stats.merged_unions << ", dominated "
                << r.stats.dominated_unions << ")\n";
    }
  }
}

TEST(PuzDataSets, CopiesInBothFoldersAgree) {
  for (const char* name : {"Cube_4x4x4_K9.puz", "bunny_15x14x11_K80.puz"}) {
    const std::string a = shared_path(std::string("datasets/desia/") + name);
    const std::string b = shared_path(std::string("datasets/topolite/") + name);
    ASSERT_TRUE(std::filesystem::exists(a) && std::filesystem::exists(b)) << a << " " << b;
    const VoxelGrid x = read_puz_file(a), y = read_puz_file(b);
    EXPECT_EQ(x.cells, y.cells);
    EXPECT_EQ(x.ids, y.ids);
  }
}

}  // namespace
}  // namespace interlock
