#include "core/io/csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/util/error.h"
#include "tests/support/expect_error.h"
#include "tests/support/temp_dir.h"

namespace triact {
namespace {

using test::TempDir;
using test::errorOf;
using test::writeText;

std::vector<std::vector<std::string>> readAll(const std::string& path, const std::vector<std::string>& header,
                                              bool comments = false) {
  std::vector<std::vector<std::string>> rows;
  CsvReadOptions o;
  o.allow_comments = comments;
  readCsv(path, header, [&](int, const std::vector<std::string>& f) { rows.push_back(f); }, o);
  return rows;
}

TEST(Csv, ReadsRowsAfterTheHeader) {
  TempDir dir;
  writeText(dir.file("a.csv"), "a,b\r\n1, 2\n\n3,4\n");
  const auto rows = readAll(dir.file("a.csv"), {"a", "b"});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"1", "2"}));
  EXPECT_EQ(rows[1], (std::vector<std::string>{"3", "4"}));
}

TEST(Csv, WrongHeaderNamesFileLineAndExpectation) {
  TempDir dir;
  writeText(dir.file("a.csv"), "a,c\n1,2\n");
  const std::string msg = errorOf([&] { readAll(dir.file("a.csv"), {"a", "b"}); });
  EXPECT_NE(msg.find("a.csv:1:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected the header 'a,b'"), std::string::npos) << msg;
}

TEST(Csv, WrongFieldCountNamesTheLine) {
  TempDir dir;
  writeText(dir.file("a.csv"), "a,b\n1,2\n3\n");
  const std::string msg = errorOf([&] { readAll(dir.file("a.csv"), {"a", "b"}); });
  EXPECT_NE(msg.find("a.csv:3: expected 2 fields"), std::string::npos) << msg;
}

TEST(Csv, CommentsOnlyWhereAllowed) {
  TempDir dir;
  writeText(dir.file("a.csv"), "# made by hand\na,b\n# note\n1,2\n");
  EXPECT_EQ(readAll(dir.file("a.csv"), {"a", "b"}, true).size(), 1u);
  EXPECT_FALSE(errorOf([&] { readAll(dir.file("a.csv"), {"a", "b"}, false); }).empty());
}

TEST(Csv, EmptyAndMissingFiles) {
  TempDir dir;
  writeText(dir.file("e.csv"), "");
  EXPECT_NE(errorOf([&] { readAll(dir.file("e.csv"), {"a"}); }).find("is empty"), std::string::npos);
  EXPECT_NE(errorOf([&] { readAll(dir.file("none.csv"), {"a"}); }).find("cannot be opened"), std::string::npos);
}

TEST(Csv, AtomicWriteKeepsBackupAndLeavesNoTemporary) {
  TempDir dir;
  writeFileAtomic(dir.file("l.csv"), "one\n");
  writeFileAtomic(dir.file("l.csv"), "two\n", true);
  EXPECT_EQ(test::readText(dir.file("l.csv")), "two\n");
  EXPECT_EQ(test::readText(dir.file("l.csv.bak")), "one\n");
  EXPECT_FALSE(std::filesystem::exists(dir.file("l.csv.tmp")));
}

TEST(Csv, FormatNumberRoundTrips) {
  for (double v : {0.0, 1.0, -210.0, 2650.125, 0.1, 1.0 / 3.0, 1e-9}) EXPECT_EQ(std::stod(formatNumber(v)), v);
  EXPECT_EQ(formatNumber(-210.0), "-210");
  EXPECT_EQ(formatNumber(NAN), "");
}

}  // namespace
}  // namespace triact
