#include "interlock/io/input_error.h"

#include <gtest/gtest.h>

#include "interlock/io/input_files.h"
#include "interlock/io/mesh_readers.h"
#include "interlock/io/puz_reader.h"

namespace interlock {
namespace {

template <typename Read>
InputError error_of(Read&& read) {
  try {
    read();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", "", "");
}

TEST(InputError, WhatJoinsFilePlaceAndProblem) {
  const InputError e("a.json", "/parts/1", "expected a string");
  EXPECT_EQ(std::string(e.what()), "a.json: /parts/1: expected a string");
  EXPECT_EQ(std::string(InputError("dir", "", "no mesh files").what()), "dir: no mesh files");
  const InputError line = InputError::at_line("a.off", 6, "vertex index 3 out of range");
  EXPECT_EQ(std::string(line.what()), "a.off:6: vertex index 3 out of range");
  EXPECT_EQ(line.place(), "line 6");
}

TEST(InputError, ReadersFillTheParts) {
  const InputError json =
      error_of([] { parse_contacts(R"({"format": "interlock-contacts/1", "parts": "A", "contacts": []})", "c.json"); });
  EXPECT_EQ(json.file(), "c.json");
  EXPECT_EQ(json.place(), "/parts");
  EXPECT_EQ(std::string(json.what()), json.file() + ": " + json.place() + ": " + json.problem());

  const InputError off =
      error_of([] { parse_mesh("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", MeshFormat::off, "t.off", "t"); });
  EXPECT_EQ(off.file(), "t.off");
  EXPECT_EQ(off.place(), "line 6");
  EXPECT_NE(off.problem().find("out of range"), std::string::npos) << off.what();

  const InputError puz = error_of([] { parse_puz("2 1 1\n1 x\n", "p.puz"); });
  EXPECT_EQ(puz.file(), "p.puz");
  EXPECT_EQ(puz.place(), "line 2");
  EXPECT_FALSE(puz.problem().empty());
}

}  // namespace
}  // namespace interlock
