// CSV time series: written with %.10g and read back with fast-cpp-csv-parser.
#include <gtest/gtest.h>
// csv.h trips GCC 12's -Wstringop-truncation inside its own error class.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wstringop-truncation"
#include <libfccp/csv.h>
#pragma GCC diagnostic pop

#include <sys/resource.h>

#include <cmath>
#include <csignal>
#include <string>

#include "io/csv_writer.hpp"
#include "io/write_error.hpp"
#include "test_support.hpp"

namespace biofsi::io {
namespace {

using testing::TempDir;
using Reader = ::io::CSVReader<3, ::io::trim_chars<' '>, ::io::double_quote_escape<',', '"'>>;

TEST(CsvWriter, RoundTripThroughFastCppCsvParser) {
  TempDir dir;
  const auto file = dir / "probes.csv";
  const std::vector<std::string> events = {"start", "a, b", "say \"hi\""};
  {
    CsvWriter csv(file, {"time", "ux"}, {"event"});
    for (int i = 0; i < 3; ++i) {
      const std::vector<double> row = {0.1 * i, std::exp(-i) / 3.0};
      csv.row(row, std::vector<std::string>{events[i]});
    }
    EXPECT_EQ(csv.rows_written(), 3u);
  }
  Reader in(file.string());
  in.read_header(::io::ignore_no_column, "time", "ux", "event");
  double t, u;
  std::string event;
  int i = 0;
  while (in.read_row(t, u, event)) {
    EXPECT_NEAR(t, 0.1 * i, 1e-10 * std::max(1.0, 0.1 * i));
    EXPECT_NEAR(u, std::exp(-i) / 3.0, 1e-9 * std::exp(-i) / 3.0);  // %.10g: 10 significant digits
    EXPECT_EQ(event, events[i]);
    ++i;
  }
  EXPECT_EQ(i, 3);
  EXPECT_EQ(testing::read_text(file).substr(0, 19), "time,ux,event\n0,0.3");
}

TEST(CsvWriter, EveryRowIsOnDiskBeforeTheWriterCloses) {
  TempDir dir;
  CsvWriter csv(dir / "series.csv", {"step", "energy"});
  csv.row({1, 0.5});
  csv.row({2, std::nan("")});  // an unstable run: the row is still written
  EXPECT_EQ(testing::read_text(dir / "series.csv"), "step,energy\n1,0.5\n2,nan\n");
}

TEST(CsvWriter, TextsFirstPutsTheLabelBeforeItsValue) {
  TempDir dir;
  const auto file = dir / "summary.csv";
  {
    CsvWriter csv(file, {"value"}, {"quantity"}, CsvMode::truncate, CsvOrder::texts_first);
    const double v[] = {0.25};
    const std::string q[] = {"tip, max"};
    csv.row(v, q);
  }
  EXPECT_EQ(testing::read_text(file), "quantity,value\n\"tip, max\",0.25\n");
}

TEST(CsvWriter, AppendKeepsOldRowsAndChecksTheHeader) {
  TempDir dir;
  const auto file = dir / "series.csv";
  { CsvWriter(file, {"step", "energy"}).row({1, 0.5}); }
  { CsvWriter(file, {"step", "energy"}, {}, CsvMode::append).row({2, 0.25}); }
  EXPECT_EQ(testing::read_text(file), "step,energy\n1,0.5\n2,0.25\n");
  EXPECT_THROW(CsvWriter(file, {"step", "power"}, {}, CsvMode::append), std::runtime_error);
  { CsvWriter(dir / "new.csv", {"a"}, {}, CsvMode::append).row({3}); }
  EXPECT_EQ(testing::read_text(dir / "new.csv"), "a\n3\n");
}

TEST(CsvWriter, RejectsBadColumnsAndRows) {
  TempDir dir;
  EXPECT_THROW(CsvWriter(dir / "x.csv", {"a,b"}), std::invalid_argument);
  EXPECT_THROW(CsvWriter(dir / "x.csv", {"a", "a"}), std::invalid_argument);
  EXPECT_THROW(CsvWriter(dir / "x.csv", {}), std::invalid_argument);
  CsvWriter csv(dir / "x.csv", {"a", "b"}, {"note"});
  EXPECT_THROW(csv.row({1.0}), std::invalid_argument);
  const std::vector<double> two = {1, 2};
  EXPECT_THROW(csv.row(two, std::vector<std::string>{"line\nbreak"}), std::invalid_argument);
}

TEST(CsvWriter, TenSignificantDigits) {
  TempDir dir;
  { CsvWriter(dir / "p.csv", {"x", "y"}).row({M_PI, -1.0 / 3e12}); }
  EXPECT_EQ(testing::read_text(dir / "p.csv"), "x,y\n3.141592654,-3.333333333e-13\n");
}

// A write the disk takes only in part (here: past a file-size limit of 1000 bytes) is a
// WriteError naming the file, and the file is cut back to its last whole row.
TEST(CsvWriter, AFailedWriteLeavesOnlyWholeRows) {
  TempDir dir;
  const auto file = dir / "full.csv";
  rlimit before{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &before), 0);
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);  // the write fails with EFBIG instead
  rlimit limit = before;
  limit.rlim_cur = 1000;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &limit), 0);
  std::string why;
  {
    CsvWriter w(file, {"a", "b", "c"});
    try {
      for (int k = 0; k < 1000; ++k) w.row({k * 1.0 / 3, -k / 7.0, 1e-300 * k});
    } catch (const WriteError& e) {
      why = e.what();
    }
  }
  setrlimit(RLIMIT_FSIZE, &before);
  std::signal(SIGXFSZ, previous);
  EXPECT_EQ(why, "file size limit exceeded writing " + file.string());
  const std::string text = testing::read_text(file);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  EXPECT_LE(text.size(), 1000u);
}

}  // namespace
}  // namespace biofsi::io
