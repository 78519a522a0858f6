#pragma once
// The chapter-4 channel with (or without) its cilium, in lattice units: the
// fluid (periodic x/y, bounce-back bottom, symmetry top), the oscillating or
// steady drive as the coupling's background force, and the immersed filament
// coupled in the order of thesis Fig. 2.7. Without the cilium the same
// channel runs the uniform-force kernel (no IB work at all): the reference
// for the WSS and OSI comparisons. That flow is homogeneous in x and y
// (periodic sides, uniform drive, uniform start), so by default it is one
// 1 x 1 x nz column, which carries it whole at 1/(nx ny) of the box's cost
// (tests/cilium/test_channel.cpp: the column equals the full box to round-off).
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cilium/parameters.hpp"
#include "flow/fluid.hpp"
#include "ibm/coupling.hpp"
#include "ibm/immersed_filament.hpp"
#include "io/checkpoint_file.hpp"

namespace biofsi::cilium {

// The footprint of a channel without the cilium: the 1 x 1 x nz column, or
// the cilium's whole box. A channel with the cilium always has the whole box.
enum class Footprint { column, full_box };

class CiliumChannel {
public:
  CiliumChannel(const PhysicalParameters& physical, const Resolution& resolution,
                Footprint without_cilium = Footprint::column);

  const LatticeSetup& setup() const { return setup_; }
  const PhysicalParameters& physical() const { return physical_; }
  bool has_cilium() const { return body_.has_value(); }
  long step_count() const { return step_; }
  // Time in drive periods (steady drive: in viscous times H^2/nu).
  double phase_time() const;
  // Drive force density at the start of step `n`: A sin(2 pi n / T), or A.
  double drive(long n) const;

  void step();
  void steps(long n);

  // The cilium held still (the steady solve of cilium/equilibrium.hpp). Requires
  // has_cilium(). place_cilium: puts it at `positions` at rest (the tip-deflection
  // reference unchanged); step_held: one step with it held where it is (eq. 66 with
  // U = 0, its state unchanged); cilium_load: the hydrodynamic force per unit length on
  // it in the last step (lattice units).
  void place_cilium(const Eigen::Matrix3Xd& positions);
  // Sets the cilium's positions and velocities (a checkpoint, a warm start); the
  // tip-deflection reference and the filament's clock are left as they are.
  void set_cilium(const Eigen::Matrix3Xd& positions, const Eigen::Matrix3Xd& velocities);
  void step_held();
  Eigen::Matrix3Xd cilium_load() const;

  // Checkpoints: the sections `prefix`.fluid (flow/checkpoint.hpp) and `prefix`.cilium (the
  // filament's positions, velocities, reference and time, and the step count) of a
  // checkpoint file (io/checkpoint_file.hpp), so a loaded channel continues bit for bit.
  // save() adds the sections (they write when the file is written, from this channel as it
  // is then). load() needs a channel built from the same parameters; it throws
  // io::CheckpointError naming the file otherwise.
  void save(std::vector<io::CheckpointSection>& sections, const std::string& prefix) const;
  void load(const io::CheckpointReader& reader, const std::string& prefix);

  flow::Fluid& fluid() { return *fluid_; }
  const flow::Fluid& fluid() const { return *fluid_; }
  // Requires has_cilium().
  const structure::Filament& filament() const { return body_->filament(); }
  const ibm::Coupling& coupling() const { return *coupling_; }
  std::int64_t last_substeps() const { return body_ ? body_->last_substeps() : 0; }

private:
  void load_cilium(std::istream& in, const std::string& where);

  PhysicalParameters physical_;
  LatticeSetup setup_;
  std::unique_ptr<flow::Fluid> fluid_;
  std::unique_ptr<ibm::Coupling> coupling_;
  std::optional<ibm::ImmersedFilament> body_;
  long step_ = 0;
};

}  // namespace biofsi::cilium
