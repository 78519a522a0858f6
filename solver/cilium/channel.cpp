#include "cilium/channel.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "flow/checkpoint.hpp"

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

void write_matrix(std::ostream& out, const Eigen::Matrix3Xd& m) {
  out.write(reinterpret_cast<const char*>(m.data()), std::streamsize(sizeof(double) * m.size()));
}
void read_matrix(std::istream& in, Eigen::Matrix3Xd& m) {
  in.read(reinterpret_cast<char*>(m.data()), std::streamsize(sizeof(double) * m.size()));
}
}  // namespace

CiliumChannel::CiliumChannel(const PhysicalParameters& physical, const Resolution& resolution, Footprint without_cilium)
    : physical_(physical), setup_(lattice_setup(physical, resolution)) {
  if (!physical.with_cilium && without_cilium == Footprint::column) setup_.extent.nx = setup_.extent.ny = 1;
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

void CiliumChannel::place_cilium(const Eigen::Matrix3Xd& positions) {
  body_.value().place(positions, coupling_->body(0));
}

void CiliumChannel::step_held() {
  coupling_->set_background_force({drive(step_), 0, 0});
  coupling_->step();  // no structure update: the points keep their place and zero velocity
  ++step_;
}

Eigen::Matrix3Xd CiliumChannel::cilium_load() const { return body_.value().load(coupling_->body(0)); }

void CiliumChannel::steps(long n) {
  for (long k = 0; k < n; ++k) step();
}

void CiliumChannel::save(std::vector<io::CheckpointSection>& sections, const std::string& prefix) const {
  sections.push_back({prefix + ".fluid", [this](std::ostream& out) { flow::save_checkpoint(*fluid_, out); }});
  sections.push_back({prefix + ".cilium", [this](std::ostream& out) {
                        const long points = body_ ? long(body_->filament().points()) : 0;
                        out.write(reinterpret_cast<const char*>(&step_), sizeof step_);
                        out.write(reinterpret_cast<const char*>(&points), sizeof points);
                        if (!body_) return;
                        const auto& f = body_->filament();
                        write_matrix(out, f.positions());
                        write_matrix(out, f.velocities());
                        write_matrix(out, f.reference_positions());
                        const double t = f.time();
                        out.write(reinterpret_cast<const char*>(&t), sizeof t);
                      }});
}

void CiliumChannel::load(const io::CheckpointReader& reader, const std::string& prefix) {
  const std::string where = reader.file().string() + " (" + prefix + ")";
  reader.read(prefix + ".fluid", [&](std::istream& in) { flow::load_checkpoint(*fluid_, in, where); });
  reader.read(prefix + ".cilium", [&](std::istream& in) { load_cilium(in, where); });
}

void CiliumChannel::load_cilium(std::istream& in, const std::string& where) {
  long points = 0;
  in.read(reinterpret_cast<char*>(&step_), sizeof step_);
  in.read(reinterpret_cast<char*>(&points), sizeof points);
  const long expected = body_ ? long(body_->filament().points()) : 0;
  if (!in || points != expected)
    throw io::CheckpointError("checkpoint " + where + ": holds " + std::to_string(points) +
                              " cilium points, this channel has " + std::to_string(expected));
  if (!body_) return;
  auto& f = body_->filament();
  Eigen::Matrix3Xd x(3, points), u(3, points), ref(3, points);
  read_matrix(in, x);
  read_matrix(in, u);
  read_matrix(in, ref);
  double t = 0;
  in.read(reinterpret_cast<char*>(&t), sizeof t);
  if (!in) throw io::CheckpointError("checkpoint " + where + ": truncated cilium state");
  set_cilium(x, u);
  f.set_reference_positions(ref);
  f.set_time(t);
}

void CiliumChannel::set_cilium(const Eigen::Matrix3Xd& positions, const Eigen::Matrix3Xd& velocities) {
  body_.value().filament().set_state(positions, velocities);
  auto& pts = coupling_->body(0);
  pts.position = positions;
  pts.velocity = velocities;
}

}  // namespace biofsi::cilium
