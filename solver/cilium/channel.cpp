#include "cilium/channel.hpp"

#include <cmath>
#include <numbers>

namespace biofsi::cilium {

namespace {
flow::FluidSetup fluid_setup(const LatticeSetup& s, const Resolution& r, bool with_cilium) {
  flow::FluidSetup f;
  f.extent = s.extent;
  f.collision = r.collision;
  f.forcing = with_cilium ? lbm::Forcing::field : lbm::Forcing::uniform;
  f.params.tau = r.tau;
  f.params.mrt_magic = r.mrt_magic;
  f.viscosity = s.viscosity;
  f.params.power_law = s.power_law;
  f.faces[4].type = boundary::Type::bounce_back;  // the plate the cilium stands on
  f.faces[5].type = boundary::Type::symmetry;     // mid-plane between the plates
  return f;
}
}  // namespace

CiliumChannel::CiliumChannel(const PhysicalParameters& physical, const Resolution& resolution)
    : physical_(physical), setup_(lattice_setup(physical, resolution)) {
  fluid_ = std::make_unique<flow::Fluid>(fluid_setup(setup_, resolution, physical.with_cilium));
  fluid_->initialize_uniform(1.0, {0, 0, 0});
  if (!physical.with_cilium) return;
  coupling_ = std::make_unique<ibm::Coupling>(*fluid_);
  body_.emplace("cilium", structure::Filament(setup_.filament), setup_.h);
  coupling_->add_body(body_->points());
}

double CiliumChannel::drive(long n) const {
  if (setup_.period <= 0) return setup_.drive_amplitude;
  return setup_.drive_amplitude * std::sin(2 * std::numbers::pi * double(n) / setup_.period);
}

double CiliumChannel::phase_time() const {
  if (setup_.period > 0) return double(step_) / setup_.period;
  const double nu = setup_.units.lattice_viscosity(), H = setup_.extent.nz;
  return double(step_) * nu / (H * H);
}

void CiliumChannel::step() {
  // The force acts over step n -> n+1; sampled at its start (the drive is slow:
  // T ~ 1e4-1e6 steps).
  const flow::Vec3 g{drive(step_), 0, 0};
  if (!coupling_) {
    fluid_->set_uniform_force(g);
    fluid_->step();
  } else {
    coupling_->set_background_force({g[0], g[1], g[2]});
    coupling_->step([this](std::size_t, ibm::LagrangianPoints& p) { body_->update(p); });
  }
  ++step_;
}

void CiliumChannel::steps(long n) {
  for (long k = 0; k < n; ++k) step();
}

}  // namespace biofsi::cilium
