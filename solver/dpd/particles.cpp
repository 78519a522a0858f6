#include "dpd/particles.hpp"

#include <algorithm>
#include <stdexcept>

#include "dpd/permutation.hpp"

namespace biofsi::dpd {

std::size_t Particles::mobile_count() const {
  return size() - static_cast<std::size_t>(std::count(frozen.begin(), frozen.end(), 1));
}

std::size_t Particles::add(const Vec3& r, const Vec3& v, int type_, bool frozen_) {
  if (size() >= UINT32_MAX) throw std::length_error("dpd: more than 2^32-1 particles");
  if (type_ < 0) throw std::invalid_argument("dpd: particle type must be >= 0");
  x.push_back(r.x()), y.push_back(r.y()), z.push_back(r.z());
  vx.push_back(v.x()), vy.push_back(v.y()), vz.push_back(v.z());
  fx.push_back(0.0), fy.push_back(0.0), fz.push_back(0.0);
  type.push_back(type_);
  frozen.push_back(frozen_ ? 1 : 0);
  id.push_back(static_cast<std::uint32_t>(id.size()));
  return size() - 1;
}

void Particles::reserve(std::size_t n) {
  for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &fx, &fy, &fz}) v->reserve(n);
  type.reserve(n), frozen.reserve(n), id.reserve(n);
}

void Particles::set_position(std::size_t i, const Vec3& r) { x[i] = r.x(), y[i] = r.y(), z[i] = r.z(); }
void Particles::set_velocity(std::size_t i, const Vec3& v) { vx[i] = v.x(), vy[i] = v.y(), vz[i] = v.z(); }

void Particles::permute(const std::vector<std::uint32_t>& order) {
  for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &fx, &fy, &fz}) apply_permutation(*v, order);
  apply_permutation(type, order);
  apply_permutation(frozen, order);
  apply_permutation(id, order);
}

std::vector<std::uint32_t> Particles::index_by_id() const {
  std::vector<std::uint32_t> index(size());
  for (std::size_t i = 0; i < size(); ++i) index.at(id[i]) = static_cast<std::uint32_t>(i);
  return index;
}

}  // namespace biofsi::dpd
