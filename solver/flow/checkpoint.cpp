#include "flow/checkpoint.hpp"

#include <cstdint>
#include <cstring>
#include <string>

#include "io/checkpoint_file.hpp"

namespace biofsi::flow {

namespace {

constexpr char magic[8] = {'B', 'I', 'O', 'F', 'S', 'I', 'C', '1'};
constexpr const char* file_kind = "fluid";

struct Header {
  char magic[8];
  std::int64_t nx, ny, nz, time, padded_cells, collision, forcing, viscosity, sites;
};

Header header_of(const Fluid& f) {
  Header h{};
  std::memcpy(h.magic, magic, sizeof magic);
  const auto& e = f.extent();
  h.nx = e.nx, h.ny = e.ny, h.nz = e.nz, h.time = f.time();
  h.padded_cells = f.storage().padded_cells();
  h.collision = int(f.setup().collision), h.forcing = int(f.setup().forcing);
  h.viscosity = int(f.setup().viscosity);
  h.sites = std::int64_t(f.on_node_sites().size());
  return h;
}

template <class T>
void write(std::ostream& out, const T* data, std::size_t n) {
  out.write(reinterpret_cast<const char*>(data), std::streamsize(n * sizeof(T)));
}
template <class T>
void read(std::istream& in, T* data, std::size_t n) {
  in.read(reinterpret_cast<char*>(data), std::streamsize(n * sizeof(T)));
}

}  // namespace

void save_checkpoint(const Fluid& fluid, std::ostream& out) {
  const Header h = header_of(fluid);
  write(out, &h, 1);
  write(out, fluid.storage().data(), std::size_t(lbm::Q * h.padded_cells));
  if (fluid.setup().forcing == lbm::Forcing::field)
    for (int a = 0; a < 3; ++a) write(out, fluid.force_field(a).data(), fluid.force_field(a).size());
  for (const auto& s : fluid.on_node_sites()) {
    write(out, s.previous.data(), s.previous.size());
    const char has = s.has_previous;
    write(out, &has, 1);
  }
}

void load_checkpoint(Fluid& fluid, std::istream& in, const std::string& where) {
  Header h{};
  read(in, &h, 1);
  const Header expected = header_of(fluid);
  if (!in || std::memcmp(h.magic, magic, sizeof magic) != 0)
    throw io::CheckpointError("checkpoint " + where + ": not a biofsi fluid state");
  if (h.nx != expected.nx || h.ny != expected.ny || h.nz != expected.nz || h.collision != expected.collision ||
      h.forcing != expected.forcing || h.viscosity != expected.viscosity || h.sites != expected.sites)
    throw io::CheckpointError("checkpoint " + where + ": written for a " + std::to_string(h.nx) + "x" +
                              std::to_string(h.ny) + "x" + std::to_string(h.nz) +
                              " fluid of another setup than this one");
  read(in, fluid.storage().data(), std::size_t(lbm::Q * h.padded_cells));
  if (fluid.setup().forcing == lbm::Forcing::field)
    for (int a = 0; a < 3; ++a) read(in, fluid.force_field(a).data(), fluid.force_field(a).size());
  for (auto& s : fluid.on_node_sites_for_restart()) {
    read(in, s.previous.data(), s.previous.size());
    char has = 0;
    read(in, &has, 1);
    s.has_previous = has != 0;
  }
  if (!in) throw io::CheckpointError("checkpoint " + where + ": truncated fluid state");
  fluid.restore_time(h.time);
}

void save_checkpoint(const Fluid& fluid, const std::filesystem::path& file) {
  io::write_checkpoint(file, file_kind, {{"fluid", [&](std::ostream& out) { save_checkpoint(fluid, out); }}});
}

void load_checkpoint(Fluid& fluid, const std::filesystem::path& file) {
  const io::CheckpointReader reader(file);
  reader.require_kind(file_kind);
  reader.read("fluid", [&](std::istream& in) { load_checkpoint(fluid, in, file.string()); });
}

}  // namespace biofsi::flow
