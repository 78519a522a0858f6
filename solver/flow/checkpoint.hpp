#pragma once
// Checkpoints of a Fluid: the whole population storage (ghost layer included), the time
// step, the force field and the convective-outflow history, raw binary behind a header that
// names the layout. A run resumed from a checkpoint continues bit for bit as if never
// interrupted. The payload goes into a section of a checkpoint file (io/checkpoint_file.hpp,
// which adds the checksum and the version); a file of its own holds one section "fluid".
#include <filesystem>
#include <istream>
#include <ostream>

#include "flow/fluid.hpp"

namespace biofsi::flow {

void save_checkpoint(const Fluid& fluid, std::ostream& out);
// The fluid must have been built from the same setup (extent, variant); throws
// io::CheckpointError naming `where` and the mismatch otherwise.
void load_checkpoint(Fluid& fluid, std::istream& in, const std::string& where);

// A checkpoint file of kind "fluid" (written atomically; read verified, io::CheckpointError).
void save_checkpoint(const Fluid& fluid, const std::filesystem::path& file);
void load_checkpoint(Fluid& fluid, const std::filesystem::path& file);

}  // namespace biofsi::flow
