#include "ctc/transit_state.hpp"

#include <cstdint>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "core/binary_stream.hpp"

namespace biofsi::ctc {
namespace {

constexpr std::uint64_t system_magic = 0x32'53'54'41'54'53'43'54ULL;   // "TCSTATS2"
constexpr std::uint64_t sampler_magic = 0x31'4D'41'53'43'54'43'54ULL;  // "TCTCSAM1"

[[noreturn]] void corrupt(const std::string& what) { throw std::runtime_error("ctc state: " + what); }

using core::get_binary;
using core::put_binary;

template <class T>
void put_vector(std::ostream& out, const std::vector<T>& v) {
  put_binary<std::uint64_t>(out, v.size());
  out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
}

template <class T>
std::vector<T> get_vector(std::istream& in) {
  const auto n = get_binary<std::uint64_t>(in);
  if (n > (std::uint64_t(1) << 36)) corrupt("a length of " + std::to_string(n) + " is not plausible");
  std::vector<T> v(n);
  if (!in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T))))
    corrupt("the stream ends early");
  return v;
}

void put_matrix(std::ostream& out, const Eigen::Matrix3Xd& m) {
  put_vector(out, std::vector<double>(m.data(), m.data() + m.size()));
}

Eigen::Matrix3Xd get_matrix(std::istream& in) {
  const std::vector<double> v = get_vector<double>(in);
  if (v.size() % 3) corrupt("a 3 x n matrix of " + std::to_string(v.size()) + " numbers");
  return Eigen::Map<const Eigen::Matrix3Xd>(v.data(), 3, static_cast<Eigen::Index>(v.size() / 3));
}

void put_particles(std::ostream& out, const dpd::Particles& p) {
  for (const auto* v : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.fx, &p.fy, &p.fz}) put_vector(out, *v);
  put_vector(out, p.type);
  put_vector(out, p.frozen);
  put_vector(out, p.id);
}

dpd::Particles get_particles(std::istream& in) {
  dpd::Particles p;
  for (auto* v : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.fx, &p.fy, &p.fz}) *v = get_vector<double>(in);
  p.type = get_vector<int>(in);
  p.frozen = get_vector<std::uint8_t>(in);
  p.id = get_vector<std::uint32_t>(in);
  for (const auto* v : {&p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.fx, &p.fy, &p.fz})
    if (v->size() != p.x.size()) corrupt("particle arrays of different lengths");
  if (p.type.size() != p.x.size() || p.frozen.size() != p.x.size() || p.id.size() != p.x.size())
    corrupt("particle arrays of different lengths");
  return p;
}

void expect(std::istream& in, std::uint64_t value, const char* what) {
  const auto found = get_binary<std::uint64_t>(in);
  if (found != value) corrupt(std::string(what) + " " + std::to_string(found) + ", expected " + std::to_string(value));
}

// Eigen vectors are not trivially copyable: their three doubles one by one.
void put_vec3(std::ostream& out, const Vec3& v) {
  put_binary(out, v.x()), put_binary(out, v.y()), put_binary(out, v.z());
}

Vec3 get_vec3(std::istream& in) {
  const double x = get_binary<double>(in), y = get_binary<double>(in);
  return {x, y, get_binary<double>(in)};
}

void put_cell(std::ostream& out, const CellState& c) {
  put_vec3(out, c.centre), put_vec3(out, c.velocity), put_binary(out, c.area), put_binary(out, c.volume),
      put_binary(out, c.travelled);
}

CellState get_cell(std::istream& in) {
  CellState c;
  c.centre = get_vec3(in), c.velocity = get_vec3(in);
  c.area = get_binary<double>(in), c.volume = get_binary<double>(in), c.travelled = get_binary<double>(in);
  return c;
}

}  // namespace

void save_state(std::ostream& out, const CtcSystem& s) {
  put_binary(out, system_magic);
  put_binary<std::uint64_t>(out, s.particle_count());
  put_binary<std::uint64_t>(out, s.vertex_ids_.size());
  const dpd::Simulation::Resumable d = s.sim_->resumable();
  put_particles(out, d.particles);
  for (const auto* v : {&d.list_x, &d.list_y, &d.list_z}) put_vector(out, *v);
  put_matrix(out, d.fast_x), put_matrix(out, d.fast_f);
  put_binary(out, d.largest_move2), put_binary(out, d.step), put_binary(out, d.builds);
  put_binary(out, d.last_substeps), put_binary(out, d.most_substeps), put_binary(out, d.fast_forces_current);
  put_vec3(out, s.anchor_), put_binary(out, s.contacts_), put_binary(out, s.pinned_);
  put_binary(out, s.squeezed_);
  std::vector<adhesion::Bond> bonds;
  if (s.bonds_) bonds = s.bonds_->bonds();
  put_vector(out, bonds);
  if (!out) throw std::runtime_error("ctc state: the stream could not be written");
}

void load_state(std::istream& in, CtcSystem& s) {
  expect(in, system_magic, "a system state of format");
  expect(in, s.particle_count(), "a system of particles");
  expect(in, s.vertex_ids_.size(), "a membrane of vertices");
  if (s.step_count() != 0 || (s.bonds_ && s.bonds_->bond_count() != 0))
    throw std::logic_error("ctc state: load_state needs a freshly built system");
  dpd::Simulation::Resumable d;
  d.particles = get_particles(in);
  for (auto* v : {&d.list_x, &d.list_y, &d.list_z}) *v = get_vector<double>(in);
  d.fast_x = get_matrix(in), d.fast_f = get_matrix(in);
  d.largest_move2 = get_binary<double>(in), d.step = get_binary<long>(in), d.builds = get_binary<long>(in);
  d.last_substeps = get_binary<int>(in), d.most_substeps = get_binary<int>(in),
  d.fast_forces_current = get_binary<bool>(in);
  s.anchor_ = get_vec3(in), s.contacts_ = get_binary<long>(in), s.pinned_ = get_binary<long>(in);
  s.squeezed_ = get_binary<long>(in);
  const std::vector<adhesion::Bond> bonds = get_vector<adhesion::Bond>(in);
  if (!bonds.empty() && !s.bonds_) corrupt("bonds saved from a run with adhesion");
  for (const adhesion::Bond& b : bonds) s.bonds_->form_bond(b.receptor, b.ligand, b.formed_step);
  s.sim_->resume(std::move(d));
  s.events_ = {};
}

void save_state(std::ostream& out, const TransitSampler& s) {
  put_binary(out, sampler_magic);
  put_cell(out, s.initial_);
  put_binary<std::uint64_t>(out, s.steps_with_.size());
  for (const auto& [bonds, steps] : s.steps_with_) put_binary(out, bonds), put_binary(out, steps);
  put_vector(out, s.formation_arclengths_);
  put_binary(out, s.bond_steps_), put_binary(out, s.substep_sum_), put_binary(out, s.interval_substeps_),
      put_binary(out, s.max_bonds_);
  put_binary(out, s.max_area_expansion_), put_binary(out, s.min_volume_ratio_), put_binary(out, s.max_height_);
  put_binary(out, s.max_axis_offset_), put_binary(out, s.max_contact_area_), put_binary(out, s.max_leaks_);
  if (!out) throw std::runtime_error("ctc state: the stream could not be written");
}

void load_state(std::istream& in, TransitSampler& s) {
  expect(in, sampler_magic, "a sampler state of format");
  s.initial_ = get_cell(in);
  s.steps_with_.clear();
  for (auto n = get_binary<std::uint64_t>(in); n > 0; --n) {
    const int bonds = get_binary<int>(in);
    s.steps_with_[bonds] = get_binary<long>(in);
  }
  s.formation_arclengths_ = get_vector<double>(in);
  s.bond_steps_ = get_binary<double>(in), s.substep_sum_ = get_binary<double>(in);
  s.interval_substeps_ = get_binary<int>(in), s.max_bonds_ = get_binary<int>(in);
  s.max_area_expansion_ = get_binary<double>(in), s.min_volume_ratio_ = get_binary<double>(in),
  s.max_height_ = get_binary<double>(in);
  s.max_axis_offset_ = get_binary<double>(in), s.max_contact_area_ = get_binary<double>(in),
  s.max_leaks_ = get_binary<int>(in);
}

}  // namespace biofsi::ctc
