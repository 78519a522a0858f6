#include "io/checkpoint_file.hpp"

#include <algorithm>
#include <array>
#include <fstream>

#include <boost/crc.hpp>

#include "io/atomic_file.hpp"

namespace biofsi::io {
namespace {

constexpr std::array<char, 8> magic = {'B', 'I', 'O', 'F', 'S', 'I', 'C', 'K'};
constexpr std::uint64_t max_name = 4096;  // kind and section names: longer is a garbled file

template <class T>
void put(std::ostream& out, T value) {
  out.write(reinterpret_cast<const char*>(&value), sizeof value);
}

void put_text(std::ostream& out, const std::string& s) {
  put(out, std::uint32_t(s.size()));
  out.write(s.data(), std::streamsize(s.size()));
}

// Passes everything on to `target` and keeps the CRC-32 and the byte count of it, so a
// section streams to the file without a copy in memory.
class CrcBuffer final : public std::streambuf {
public:
  explicit CrcBuffer(std::streambuf* target) : target_(target) {}
  std::uint32_t crc() const { return crc_.checksum(); }
  std::uint64_t count() const { return count_; }

protected:
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    const std::streamsize written = target_->sputn(s, n);
    crc_.process_bytes(s, std::size_t(written));
    count_ += std::uint64_t(written);
    return written;
  }
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    const char ch = traits_type::to_char_type(c);
    return xsputn(&ch, 1) == 1 ? c : traits_type::eof();
  }

private:
  std::streambuf* target_;
  boost::crc_32_type crc_;
  std::uint64_t count_ = 0;
};

void write_section(std::ostream& out, const CheckpointSection& section) {
  put_text(out, section.name);
  const auto size_at = out.tellp();
  put(out, std::uint64_t(0));  // the size, known once the payload is written
  CrcBuffer buffer(out.rdbuf());
  std::ostream payload(&buffer);
  section.write(payload);
  if (!payload) out.setstate(std::ios::badbit);
  const auto end = out.tellp();
  out.seekp(size_at);
  put(out, buffer.count());
  out.seekp(end);
  put(out, buffer.crc());
}

}  // namespace

void write_checkpoint(const std::filesystem::path& file, const std::string& kind,
                      const std::vector<CheckpointSection>& sections) {
  write_file_atomically(file, [&](std::ostream& out) {
    out.write(magic.data(), magic.size());
    put(out, checkpoint_format_version);
    put_text(out, kind);
    put(out, std::uint32_t(sections.size()));
    for (const auto& section : sections) write_section(out, section);
  });
}

void CheckpointReader::fail(const std::string& what) const {
  throw CheckpointError("checkpoint " + file_.string() + ": " + what);
}

namespace {

// Reads the header and sections of `in` with `fail` for what does not fit; `left` is what
// the file holds after the current position.
class Scanner {
public:
  Scanner(std::istream& in, std::uint64_t size, std::function<void(const std::string&)> fail)
      : in_(in), left_(size), fail_(std::move(fail)) {}
  template <class T>
  T get(const char* what) {
    T value{};
    take(sizeof value, what);
    in_.read(reinterpret_cast<char*>(&value), sizeof value);
    return value;
  }
  std::string text(const char* what) {
    const auto n = get<std::uint32_t>(what);
    if (n > max_name) fail_(std::string("garbled ") + what + " (" + std::to_string(n) + " bytes long)");
    take(n, what);
    std::string s(n, '\0');
    in_.read(s.data(), n);
    return s;
  }
  // Streams n payload bytes through a CRC-32.
  std::uint32_t crc_of(std::uint64_t n, const std::string& what) {
    take(n, what.c_str());
    boost::crc_32_type crc;
    std::array<char, 1 << 16> chunk;
    for (std::uint64_t done = 0; done < n;) {
      const auto part = std::min<std::uint64_t>(chunk.size(), n - done);
      in_.read(chunk.data(), std::streamsize(part));
      crc.process_bytes(chunk.data(), part);
      done += part;
    }
    return crc.checksum();
  }
  std::uint64_t left() const { return left_; }

private:
  void take(std::uint64_t n, const char* what) {
    if (n > left_)
      fail_(std::string("truncated (") + what + " needs " + std::to_string(n) + " bytes, " + std::to_string(left_) +
            " left)");
    left_ -= n;
  }
  std::istream& in_;
  std::uint64_t left_;
  std::function<void(const std::string&)> fail_;
};

}  // namespace

CheckpointReader::CheckpointReader(std::filesystem::path file) : file_(std::move(file)) {
  std::error_code error;
  const auto size = std::filesystem::file_size(file_, error);
  std::ifstream in(file_, std::ios::binary);
  if (error || !in) fail("cannot be read (no such file?)");
  Scanner scan(in, size, [this](const std::string& what) { fail(what); });
  std::array<char, 8> head{};
  for (char& c : head) c = scan.get<char>("the header");
  if (head != magic) fail("not a biofsi checkpoint");
  const auto version = scan.get<std::uint32_t>("the version");
  if (version != checkpoint_format_version)
    fail("format version " + std::to_string(version) + " not supported (this program reads version " +
         std::to_string(checkpoint_format_version) + ")");
  kind_ = scan.text("the kind");
  const auto count = scan.get<std::uint32_t>("the section count");
  for (std::uint32_t k = 0; k < count; ++k) {
    const std::string name = scan.text("a section name");
    const auto n = scan.get<std::uint64_t>("a section size");
    const auto offset = std::uint64_t(in.tellg());
    const std::uint32_t crc = scan.crc_of(n, "section '" + name + "'");
    if (scan.get<std::uint32_t>("a checksum") != crc) fail("bad checksum in section '" + name + "'");
    entries_.push_back({name, offset, n});
  }
  if (scan.left() != 0) fail(std::to_string(scan.left()) + " bytes after the last section");
}

void CheckpointReader::require_kind(const std::string& expected) const {
  if (kind_ != expected) fail("written by '" + kind_ + "', not by this run ('" + expected + "')");
}

bool CheckpointReader::has(const std::string& section) const {
  for (const auto& e : entries_)
    if (e.name == section) return true;
  return false;
}

void CheckpointReader::read(const std::string& section, const std::function<void(std::istream&)>& read) const {
  for (const auto& e : entries_) {
    if (e.name != section) continue;
    std::ifstream in(file_, std::ios::binary);
    in.seekg(std::streamoff(e.offset));
    try {
      read(in);
    } catch (const CheckpointError&) {
      throw;
    } catch (const std::runtime_error& e) {  // the reader's own refusal (a stream ending early, a bad length)
      fail("section '" + section + "': " + e.what());
    }
    if (!in || std::uint64_t(in.tellg()) != e.offset + e.size)
      fail("section '" + section + "' does not fit this run (its " + std::to_string(e.size) +
           " bytes are not what this run reads)");
    return;
  }
  fail("no section '" + section + "'");
}

}  // namespace biofsi::io
