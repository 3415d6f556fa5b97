#include "tire/tir_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "tests/tire/files.hpp"

namespace hardpoint::tire {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(TirFile, ReadsTheShippedFileIgnoringComments) {
  const TirFile f = TirFile::read(test::shipped("mf_185_80R14.tir"));
  EXPECT_EQ(f.number("VERTICAL", "FNOMIN"), 3800);
  EXPECT_EQ(f.number("MODEL", "USE_MODE"), 4);  // "= 4   $Tyre use switch (IUSED)"
  EXPECT_EQ(f.number("LATERAL_COEFFICIENTS", "PKY1"), -12.536);
  EXPECT_EQ(f.number("VERTICAL", "VERTICAL_STIFFNESS"), 1.75e5);  // written 1.75e+005
  EXPECT_EQ(f.text("MODEL", "PROPERTY_FILE_FORMAT"), "PAC2002");
  EXPECT_EQ(f.text("MODEL", "tyreside"), "LEFT");  // names are case-insensitive
  EXPECT_FALSE(f.has("MODEL", "CONTACT_MODEL"));   // commented out with '!'
}

TEST(TirFile, SkipsTableRowsAndKeepsUnknownKeys) {
  const TirFile f = TirFile::read(test::fixture("symmetric_pac2002.tir"));
  EXPECT_EQ(f.text("MODEL", "SOMETHING_NEW"), "ignored");
  EXPECT_EQ(f.text("UNITS", "FORCE"), "newton");  // tab-separated
  EXPECT_EQ(f.number("LATERAL_COEFFICIENTS", "PCY1"), 1.4);
}

TEST(TirFile, QuotedTextKeepsCommentCharactersAndCrLfIsAccepted) {
  const TirFile f = TirFile::parse("[MODEL]\r\nNAME = 'a $ b ! c'  $ comment\r\nX = +2.5\r\n", "t.tir");
  EXPECT_EQ(f.text("MODEL", "NAME"), "a $ b ! c");
  EXPECT_EQ(f.number("MODEL", "X"), 2.5);
}

TEST(TirFile, ValueErrorsNameFileLineSectionAndKey) {
  const TirFile f =
      TirFile::parse("[UNITS]\nFORCE = 'newton'\n[LATERAL_COEFFICIENTS]\nPCY1 = abc\nPDY1 = 1.5x\n", "t.tir");
  EXPECT_THAT(
      [&] { f.number("LATERAL_COEFFICIENTS", "PCY1"); },
      ThrowsMessage<TireFileError>("t.tir:4: [LATERAL_COEFFICIENTS] PCY1: expected a number, got 'abc'"));
  EXPECT_THAT(
      [&] { f.number("LATERAL_COEFFICIENTS", "PDY1"); },
      ThrowsMessage<TireFileError>(HasSubstr("t.tir:5: [LATERAL_COEFFICIENTS] PDY1: expected a number")));
  EXPECT_THAT([&] { f.number("UNITS", "FORCE"); },
              ThrowsMessage<TireFileError>("t.tir:2: [UNITS] FORCE: expected a number, got 'newton'"));
  // A missing key points at its section's header; a missing section says so.
  EXPECT_THAT([&] { f.number("LATERAL_COEFFICIENTS", "PEY1"); },
              ThrowsMessage<TireFileError>("t.tir:3: [LATERAL_COEFFICIENTS] PEY1 missing"));
  EXPECT_THAT([&] { f.number("VERTICAL", "FNOMIN"); },
              ThrowsMessage<TireFileError>("t.tir: [VERTICAL] FNOMIN missing (no such section)"));
  EXPECT_EQ(f.number_or("VERTICAL", "FNOMIN", 7), 7);
}

// Syntax problems do not stop the reading; each is kept with its line, in line order.
std::vector<std::string> problems_of(const char* text) {
  const TirFile file = TirFile::parse(text, "t.tir");
  std::vector<std::string> out;
  for (const TireFileError& e : file.problems()) out.push_back(e.what());
  return out;
}

TEST(TirFile, SyntaxErrorsNameTheLine) {
  using ::testing::ElementsAre;
  EXPECT_THAT(problems_of("[A]\nKEY 3\n"), ElementsAre("t.tir:2: expected KEY = value, got 'KEY 3'"));
  EXPECT_THAT(problems_of("KEY = 3\n"), ElementsAre("t.tir:1: KEY is outside any [SECTION]"));
  EXPECT_THAT(problems_of("[A]\nK = 1\n\nK = 2\n"), ElementsAre("t.tir:4: [A] K repeated (first at line 2)"));
  EXPECT_THAT(problems_of("[A\n"), ElementsAre(HasSubstr("t.tir:1: expected a section header")));
  EXPECT_THAT(problems_of("[A]\nK = 'abc\n"), ElementsAre("t.tir:2: [A] K: unterminated string"));
  // Every problem of the file, not only the first.
  EXPECT_THAT(problems_of("[A]\nK 1\n[B\nL = 'x\n[C]\nM = 1\nM = 2\n"),
              ElementsAre(HasSubstr("t.tir:2:"), HasSubstr("t.tir:3:"), HasSubstr("t.tir:4:"), HasSubstr("t.tir:7:")));
  EXPECT_THAT(problems_of("[A]\nK = 1\n"), ElementsAre());
}

TEST(TirFile, OnlySectionsWithoutKeysMayRepeat) {
  using ::testing::ElementsAre;
  // Real files repeat table-only sections such as [DEFLECTION_LOAD_CURVE].
  EXPECT_THAT(problems_of("[CURVE]\n{a b}\n1 2\n[CURVE]\n{a b}\n3 4\n"), ElementsAre());
  EXPECT_THAT(problems_of("[A]\nK = 1\n[A]\n"),
              ElementsAre("t.tir:3: [A] repeated (first at line 1); only a section without keys may repeat"));
  EXPECT_THAT(problems_of("[A]\n[A]\nK = 1\n"),
              ElementsAre("t.tir:3: [A] K: the section is repeated (first at line 1); only a section without keys "
                          "may repeat"));
}

TEST(TirFile, AnEmptyValueCountsAsAbsentExceptWhereTheValueIsNeeded) {
  const TirFile f = TirFile::parse("[MODEL]\nUSE_MODE =\nROAD_INCREMENT =  $ nothing\n", "t.tir");
  EXPECT_TRUE(f.problems().empty());
  EXPECT_FALSE(f.has("MODEL", "USE_MODE"));
  EXPECT_TRUE(f.is_empty("MODEL", "USE_MODE"));
  EXPECT_FALSE(f.is_empty("MODEL", "FITTYP"));
  EXPECT_EQ(f.number_or("MODEL", "USE_MODE", 7), 7);
  EXPECT_EQ(f.text("MODEL", "ROAD_INCREMENT"), std::nullopt);
  EXPECT_THAT([&] { f.number("MODEL", "USE_MODE"); }, ThrowsMessage<TireFileError>("t.tir:2: [MODEL] USE_MODE has no value"));
}

TEST(TirFile, RefusesNumbersThatAreNotFinite) {
  const TirFile f = TirFile::parse("[A]\nN = nan\nI = -inf\nH = 1e308\nB = 1e999\n", "t.tir");
  EXPECT_THAT([&] { f.number("A", "N"); }, ThrowsMessage<TireFileError>(HasSubstr("t.tir:2: [A] N: expected a number, got 'nan': not a number (NaN)")));
  EXPECT_THAT([&] { f.number("A", "I"); }, ThrowsMessage<TireFileError>(HasSubstr("t.tir:3: [A] I: expected a number, got '-inf': infinite")));
  EXPECT_THAT([&] { f.number("A", "H"); }, ThrowsMessage<TireFileError>(HasSubstr("t.tir:4: [A] H: expected a number, got '1e308': 1e+308 is too large")));
  EXPECT_THAT([&] { f.number_or("A", "B", 0); }, ThrowsMessage<TireFileError>(HasSubstr("t.tir:5: [A] B: expected a number")));
}

TEST(TirFile, MissingFileOrDirectoryIsAnError) {
  EXPECT_THAT([] { TirFile::read("/nonexistent/x.tir"); },
              ThrowsMessage<IoError>("/nonexistent/x.tir: no such file"));
  EXPECT_THAT([] { TirFile::read(HARDPOINT_SOURCE_DIR); },
              ThrowsMessage<IoError>(HasSubstr("is a directory, expected a tire property file")));
  const auto big = std::filesystem::temp_directory_path() / "hp_tir_big.tir";
  std::ofstream(big) << std::string(5 << 20, '$');  // 5 MiB of comment
  EXPECT_THAT([&] { TirFile::read(big); }, ThrowsMessage<InputError>(HasSubstr("larger than 4 MiB")));
  std::filesystem::remove(big);
}

}  // namespace
}  // namespace hardpoint::tire
