#pragma once
// Time series as CSV: one header line of column names, then one line per row,
// numbers written with 10 significant digits (core::csv_number). Every row is flushed, so a run that becomes
// unstable or is killed keeps every row it wrote.
//
// Reading CSV elsewhere uses fast-cpp-csv-parser: #include <libfccp/csv.h>,
// ::io::CSVReader<N, ::io::trim_chars<' '>, ::io::double_quote_escape<',', '"'>>.
// (Write ::io:: with the leading colons: inside biofsi, io:: means biofsi::io.)
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

namespace biofsi::io {

enum class CsvMode {
  truncate,  // start a new file
  append,    // add rows to an existing file with the same header (resume); new file if none
};

// Where the text columns go: after the numbers (a time series with an event name), or first
// (a table of named values, `quantity,value`, read as a list of labels).
enum class CsvOrder { numbers_first, texts_first };

class CsvWriter {
public:
  // Columns: the numeric ones, then the text ones (e.g. an event name), or the reverse.
  // Names must be unique and free of ',', '"' and line breaks
  // (std::invalid_argument). Appending to a file whose header differs is a
  // std::runtime_error naming both headers.
  CsvWriter(const std::filesystem::path& file, std::vector<std::string> numeric_columns,
            std::vector<std::string> text_columns = {}, CsvMode mode = CsvMode::truncate,
            CsvOrder order = CsvOrder::numbers_first);

  // One row; the counts must match the columns (std::invalid_argument).
  // Non-finite numbers are written as nan / inf / -inf. Texts are quoted when
  // they hold ',' or '"'; a line break in a text is std::invalid_argument. A failed write
  // (a full disk) is an io::WriteError, and the file keeps only its whole rows.
  void row(std::span<const double> values, std::span<const std::string> texts = {});
  void row(std::initializer_list<double> values) { row(std::span<const double>(values.begin(), values.size())); }

  std::size_t rows_written() const { return rows_; }
  const std::filesystem::path& file() const { return file_; }

private:
  std::filesystem::path file_;
  std::size_t numeric_count_, text_count_;
  CsvOrder order_;
  std::ofstream out_;
  std::size_t rows_ = 0;
  std::uint64_t whole_rows_bytes_ = 0;  // the file's size at its last whole row
  [[noreturn]] void drop_partial_row();
};

}  // namespace biofsi::io
