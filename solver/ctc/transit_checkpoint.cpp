#include "ctc/transit_checkpoint.hpp"

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "ctc/transit_state.hpp"
#include "io/atomic_file.hpp"

namespace biofsi::ctc {
namespace {

constexpr std::uint64_t magic = 0x31'4B'43'43'54'43'46'42ULL;  // "BFCTCCK1"
constexpr std::uint32_t format_version = 1;

template <class T>
void append(std::string& out, const T& value) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

// The caller has checked that `in` holds sizeof(T) bytes.
template <class T>
T take(std::string_view& in) {
  T value;
  std::memcpy(&value, in.data(), sizeof value);
  in.remove_prefix(sizeof value);
  return value;
}

// The header's fields in their order in the file; the checksum follows them.
std::string header_bytes(const CheckpointHeader& h, std::uint64_t payload_bytes) {
  std::string out;
  append(out, magic), append(out, format_version), append(out, h.fingerprint);
  append(out, static_cast<std::int64_t>(h.step)), append(out, static_cast<std::uint8_t>(h.ended));
  for (const std::uint64_t b : h.written.table_bytes) append(out, b);
  append(out, h.written.snapshots), append(out, payload_bytes);
  return out;
}

constexpr std::size_t header_size = 8 + 4 + 8 + 8 + 1 + 8 * WrittenSoFar::tables.size() + 8 + 8;
constexpr std::size_t checksum_size = 8;

[[noreturn]] void refuse(const std::filesystem::path& file, const std::string& what) {
  throw std::runtime_error("checkpoint " + file.string() + " " + what);
}

// The header checked and decoded; `payload_bytes` is the rest of the file.
CheckpointHeader decode(const std::filesystem::path& file, std::string_view bytes, std::uint64_t& payload_bytes) {
  if (bytes.size() < header_size + checksum_size) refuse(file, "ends within its header");
  std::string_view in = bytes;
  if (take<std::uint64_t>(in) != magic) refuse(file, "is not a ctc checkpoint (its magic number differs)");
  const auto version = take<std::uint32_t>(in);
  if (version != format_version)
    refuse(file,
           "has format version " + std::to_string(version) + ", this program reads " + std::to_string(format_version));
  std::string_view checksum = bytes.substr(header_size);
  if (checkpoint_fingerprint(bytes.substr(0, header_size)) != take<std::uint64_t>(checksum))
    refuse(file, "is damaged (its header checksum differs)");
  CheckpointHeader h;
  h.fingerprint = take<std::uint64_t>(in);
  h.step = take<std::int64_t>(in);
  h.ended = take<std::uint8_t>(in) != 0;
  for (std::uint64_t& b : h.written.table_bytes) b = take<std::uint64_t>(in);
  h.written.snapshots = take<std::uint64_t>(in);
  payload_bytes = take<std::uint64_t>(in);
  return h;
}

}  // namespace

std::filesystem::path checkpoint_file(const std::filesystem::path& run_folder) {
  return run_folder / "checkpoint" / "ctc_state.bin";
}

std::uint64_t checkpoint_fingerprint(std::string_view text) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;  // FNV-1a 64 offset basis and prime
  for (const unsigned char c : text) hash = (hash ^ c) * 0x100000001b3ULL;
  return hash;
}

void write_checkpoint(const std::filesystem::path& file, const CheckpointHeader& header, const CtcSystem& system,
                      const TransitSampler& sampler) {
  std::ostringstream payload;  // first, so that the header can count it
  if (!header.ended) save_state(payload, system), save_state(payload, sampler);
  const std::string state = std::move(payload).str();
  const std::string head = header_bytes(header, state.size());
  const std::uint64_t checksum = checkpoint_fingerprint(head);
  std::filesystem::create_directories(file.parent_path());
  io::write_file_atomically(file, [&](std::ostream& out) {
    out << head;
    out.write(reinterpret_cast<const char*>(&checksum), sizeof checksum);
    out << state;
  });
}

CheckpointHeader read_checkpoint_header(const std::filesystem::path& file) {
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(file, error);
  if (error) refuse(file, "cannot be read (" + error.message() + ")");
  std::ifstream in(file, std::ios::binary);
  std::string bytes(header_size + checksum_size, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  std::uint64_t payload_bytes = 0;
  const CheckpointHeader h = decode(file, bytes, payload_bytes);
  if (size != header_size + checksum_size + payload_bytes)
    refuse(file, "holds " + std::to_string(size) + " bytes, its header counts " +
                     std::to_string(header_size + checksum_size + payload_bytes) + " (truncated?)");
  return h;
}

TransitStart resume_start(const CtcParameters& parameters, const std::filesystem::path& run_folder,
                          std::uint64_t fingerprint) {
  const std::filesystem::path file = checkpoint_file(run_folder);
  const CheckpointHeader h = read_checkpoint_header(file);
  if (h.ended) refuse(file, "is of a run that ended: nothing left to run");
  if (h.fingerprint != fingerprint)
    refuse(file, "was written by another scene than " + run_folder.string() + "/scene.ini");
  check_cut_back(run_folder, h.written);
  TransitStart start = TransitStart::fresh(parameters);
  std::ifstream in(file, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(header_size + checksum_size));
  try {
    load_state(in, *start.system);
    load_state(in, *start.sampler);
  } catch (const std::runtime_error& e) {
    refuse(file, std::string("is not this scene's state: ") + e.what());
  }
  if (in.peek() != std::char_traits<char>::eof()) refuse(file, "has bytes after its state");
  if (start.system->step_count() != h.step)
    refuse(file, "is damaged: its header says step " + std::to_string(h.step) + ", its state step " +
                     std::to_string(start.system->step_count()));
  start.resumed = h.written;
  return start;
}

}  // namespace biofsi::ctc
