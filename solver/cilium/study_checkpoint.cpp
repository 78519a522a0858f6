#include "cilium/study_checkpoint.hpp"

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include <fmt/format.h>

#include "io/atomic_file.hpp"
#include "io/checkpoint_file.hpp"

#include "core/binary_stream.hpp"

namespace biofsi::cilium {
namespace {

using core::get_binary;
using core::put_binary;

void write_progress(std::ostream& out, const StudyProgress& now) {
  put_binary(out, now.periods);
  put_binary(out, now.sample);
  put_binary(out, now.change);
  put_binary(out, std::uint64_t(now.deflection.size()));
  out.write(reinterpret_cast<const char*>(now.deflection.data()),
            std::streamsize(sizeof(double) * now.deflection.size()));
}

StudyProgress read_progress(const io::CheckpointReader& reader) {
  StudyProgress p;
  reader.read("progress", [&](std::istream& in) {
    p.periods = get_binary<decltype(p.periods)>(in);
    p.sample = get_binary<decltype(p.sample)>(in);
    p.change = get_binary<decltype(p.change)>(in);
    const auto n = get_binary<std::uint64_t>(in);
    if (n > (1u << 24)) return;  // the reader reports the section as not fitting
    p.deflection.resize(n);
    in.read(reinterpret_cast<char*>(p.deflection.data()), std::streamsize(sizeof(double) * n));
  });
  return p;
}

// The first field of a CSV row as the cycle number; false for a row that is not one.
bool cycle_of(const std::string& row, double& cycle) {
  char* end = nullptr;
  cycle = std::strtod(row.c_str(), &end);
  return end != row.c_str() && *end == ',';
}

}  // namespace

std::filesystem::path checkpoint_file(const std::filesystem::path& dir) { return dir / "study.ckpt"; }

std::string checkpoint_kind(const LatticeSetup& setup, bool reference) {
  return fmt::format("cilium study {}x{}x{} cells{}", setup.extent.nx, setup.extent.ny, setup.extent.nz,
                     reference ? " with reference" : "");
}

void save_checkpoint(const std::filesystem::path& dir, const StudyChannels& channels, const StudyProgress& now) {
  std::vector<io::CheckpointSection> sections{{"progress", [&](std::ostream& out) { write_progress(out, now); }}};
  channels.channel.save(sections, "cilium");
  if (channels.reference) channels.reference->save(sections, "reference");
  std::filesystem::create_directories(dir);
  io::write_checkpoint(checkpoint_file(dir), checkpoint_kind(channels.channel.setup(), channels.reference != nullptr),
                       sections);
}

StudyProgress read_progress(const std::filesystem::path& dir, const std::string& kind) {
  const io::CheckpointReader reader(checkpoint_file(dir));
  reader.require_kind(kind);
  return read_progress(reader);
}

StudyProgress load_checkpoint(const std::filesystem::path& dir, StudyChannels& channels) {
  const io::CheckpointReader reader(checkpoint_file(dir));
  reader.require_kind(checkpoint_kind(channels.channel.setup(), channels.reference != nullptr));
  channels.channel.load(reader, "cilium");
  if (channels.reference) channels.reference->load(reader, "reference");
  return read_progress(reader);
}

void truncate_series(const std::filesystem::path& file, int cycles) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return;  // no row written yet
  const std::string text{std::istreambuf_iterator<char>(in), {}};
  in.close();
  std::size_t kept = text.find('\n');
  if (kept == std::string::npos) return;  // not even a whole header: the writer starts anew
  ++kept;
  for (std::size_t end; (end = text.find('\n', kept)) != std::string::npos; kept = end + 1) {
    double cycle = 0;
    if (!cycle_of(text.substr(kept, end - kept), cycle) || cycle >= cycles) break;
  }
  if (kept == text.size()) return;
  io::write_file_atomically(file, [&](std::ostream& out) { out.write(text.data(), std::streamsize(kept)); });
}

}  // namespace biofsi::cilium
