#include "io/csv_writer.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "core/format.hpp"
#include "io/write_error.hpp"

namespace biofsi::io {
namespace {

std::string header_line(const std::vector<std::string>& numeric, const std::vector<std::string>& text, CsvOrder order) {
  std::set<std::string> seen;
  std::string line;
  const bool texts_first = order == CsvOrder::texts_first;
  for (const auto* names : {texts_first ? &text : &numeric, texts_first ? &numeric : &text})
    for (const auto& name : *names) {
      if (name.empty() || name.find_first_of(",\"\r\n") != std::string::npos)
        throw std::invalid_argument("csv column name '" + name + "' is empty or holds ',', '\"' or a line break");
      if (!seen.insert(name).second) throw std::invalid_argument("csv column name '" + name + "' appears twice");
      if (!line.empty()) line += ',';
      line += name;
    }
  if (line.empty()) throw std::invalid_argument("csv writer needs at least one column");
  return line;
}

std::string quoted(const std::string& text) {
  if (text.find_first_of("\r\n") != std::string::npos)
    throw std::invalid_argument("csv text value holds a line break: '" + text + "'");
  if (text.find_first_of(",\"") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// The first line of an existing, non-empty file; "" if there is none.
std::string existing_header(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  if (in) std::getline(in, line);
  return line;
}

}  // namespace

CsvWriter::CsvWriter(const std::filesystem::path& file, std::vector<std::string> numeric_columns,
                     std::vector<std::string> text_columns, CsvMode mode, CsvOrder order)
    : file_(file), numeric_count_(numeric_columns.size()), text_count_(text_columns.size()), order_(order) {
  const std::string header = header_line(numeric_columns, text_columns, order);
  const std::string old = mode == CsvMode::append ? existing_header(file) : "";
  if (!old.empty() && old != header)
    throw std::runtime_error("cannot append to " + file.string() + ": its header '" + old + "' differs from '" +
                             header + "'");
  out_.open(file, old.empty() ? std::ios::trunc : std::ios::app);
  if (!out_) throw std::runtime_error("cannot open " + file.string() + " for writing");
  if (old.empty()) out_ << header << '\n' << std::flush;
  if (!out_) throw_write_error(file);
  whole_rows_bytes_ = std::filesystem::file_size(file);  // the header, or the rows kept on an append
}

void CsvWriter::row(std::span<const double> values, std::span<const std::string> texts) {
  if (values.size() != numeric_count_ || texts.size() != text_count_)
    throw std::invalid_argument("csv row for " + file_.string() + " has " + std::to_string(values.size()) +
                                " numbers and " + std::to_string(texts.size()) + " texts, expected " +
                                std::to_string(numeric_count_) + " and " + std::to_string(text_count_));
  std::vector<std::string> fields;
  for (const double x : values) fields.push_back(core::csv_number(x));
  for (const auto& t : texts) fields.push_back(quoted(t));
  if (order_ == CsvOrder::texts_first)
    std::rotate(fields.begin(), fields.begin() + std::ptrdiff_t(values.size()), fields.end());
  std::string line;
  for (std::size_t k = 0; k < fields.size(); ++k) {
    if (k > 0) line.append(1, ',');  // by position: an empty text is still a field
    line.append(fields[k]);
  }
  out_ << line << '\n' << std::flush;
  if (!out_) drop_partial_row();
  whole_rows_bytes_ += line.size() + 1;
  ++rows_;
}

// A row the disk took only in part (full, or past the size limit) is cut off again, so the
// file ends at its last whole row, and the failure is reported naming the file.
void CsvWriter::drop_partial_row() {
  const int error = errno;
  out_.close();
  std::error_code ignored;
  std::filesystem::resize_file(file_, whole_rows_bytes_, ignored);
  throw_write_error(file_, error);
}

}  // namespace biofsi::io
