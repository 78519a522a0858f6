#include "ctc/transit_checkpoint.hpp"

#include <stdexcept>
#include <string>

#include "core/binary_stream.hpp"
#include "ctc/transit_state.hpp"
#include "io/checkpoint_file.hpp"

namespace biofsi::ctc {
namespace {

constexpr const char* kind = "ctc transit";

using core::get_binary;
using core::put_binary;

void write_header(std::ostream& out, const CheckpointHeader& h) {
  put_binary(out, h.fingerprint), put_binary(out, static_cast<std::int64_t>(h.step)),
      put_binary(out, static_cast<std::uint8_t>(h.ended));
  for (const std::uint64_t b : h.written.table_bytes) put_binary(out, b);
  put_binary(out, h.written.snapshots);
}

CheckpointHeader read_header(std::istream& in) {
  CheckpointHeader h;
  h.fingerprint = get_binary<std::uint64_t>(in);
  h.step = static_cast<long>(get_binary<std::int64_t>(in));
  h.ended = get_binary<std::uint8_t>(in) != 0;
  for (std::uint64_t& b : h.written.table_bytes) b = get_binary<std::uint64_t>(in);
  h.written.snapshots = get_binary<std::uint64_t>(in);
  return h;
}

// The verified file of kind "ctc transit" (io::CheckpointError otherwise).
io::CheckpointReader open_checkpoint(const std::filesystem::path& file) {
  io::CheckpointReader reader(file);
  reader.require_kind(kind);
  return reader;
}

CheckpointHeader header_of(const io::CheckpointReader& reader) {
  CheckpointHeader h;
  reader.read("header", [&](std::istream& in) { h = read_header(in); });
  return h;
}

[[noreturn]] void refuse(const std::filesystem::path& file, const std::string& what) {
  throw std::runtime_error("checkpoint " + file.string() + " " + what);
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
  std::vector<io::CheckpointSection> sections{{"header", [&](std::ostream& out) { write_header(out, header); }}};
  if (!header.ended) {
    sections.push_back({"system", [&](std::ostream& out) { save_state(out, system); }});
    sections.push_back({"sampler", [&](std::ostream& out) { save_state(out, sampler); }});
  }
  std::filesystem::create_directories(file.parent_path());
  io::write_checkpoint(file, kind, sections);
}

CheckpointHeader read_checkpoint_header(const std::filesystem::path& file) { return header_of(open_checkpoint(file)); }

TransitStart resume_start(const CtcParameters& parameters, const std::filesystem::path& run_folder,
                          std::uint64_t fingerprint) {
  const std::filesystem::path file = checkpoint_file(run_folder);
  const io::CheckpointReader reader = open_checkpoint(file);
  const CheckpointHeader h = header_of(reader);
  if (h.ended) refuse(file, "is of a run that ended: nothing left to run");
  if (h.fingerprint != fingerprint)
    refuse(file, "was written by another scene than " + run_folder.string() + "/scene.ini");
  check_cut_back(run_folder, h.written);
  TransitStart start = TransitStart::fresh(parameters);
  try {
    reader.read("system", [&](std::istream& in) { load_state(in, *start.system); });
    reader.read("sampler", [&](std::istream& in) { load_state(in, *start.sampler); });
  } catch (const io::CheckpointError&) {
    throw;
  } catch (const std::runtime_error& e) {
    refuse(file, std::string("is not this scene's state: ") + e.what());
  }
  if (start.system->step_count() != h.step)
    refuse(file, "is damaged: its header says step " + std::to_string(h.step) + ", its state step " +
                     std::to_string(start.system->step_count()));
  start.resumed = h.written;
  return start;
}

}  // namespace biofsi::ctc
