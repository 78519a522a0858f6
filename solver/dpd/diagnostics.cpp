#include "dpd/diagnostics.hpp"

#include <cmath>
#include <numeric>
#include <stdexcept>

#include "dpd/walls.hpp"

namespace biofsi::dpd {

Vec3 total_momentum(const Particles& p, double mass) {
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.frozen[i]) sum += p.velocity(i);
  return mass * sum;
}

double kinetic_temperature(const Particles& p, double mass) {
  const std::size_t n = p.mobile_count();
  if (n < 2) throw std::invalid_argument("dpd: temperature needs at least 2 mobile particles");
  const Vec3 mean = total_momentum(p, 1.0) / static_cast<double>(n);
  double sum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.frozen[i]) sum += (p.velocity(i) - mean).squaredNorm();
  return mass * sum / (3.0 * static_cast<double>(n - 1));
}

ProfileSampler::ProfileSampler(std::function<double(const Vec3&)> coordinate, double lower, double upper,
                               std::vector<double> bin_volumes)
    : coordinate_(std::move(coordinate)), lower_(lower), volume_(std::move(bin_volumes)) {
  if (volume_.empty() || !(upper > lower))
    throw std::invalid_argument("dpd: a profile needs >= 1 bin and upper > lower");
  width_ = (upper - lower) / bins();
  clear();
}

ProfileSampler ProfileSampler::along_axis(const Box& box, int axis, int bins) {
  if (axis < 0 || axis > 2 || bins < 1)
    throw std::invalid_argument("dpd: profile axis must be in [0, 2] and bins >= 1");
  const double volume = box.volume() / bins;
  return ProfileSampler([axis](const Vec3& r) { return r[axis]; }, 0.0, box.length[axis],
                        std::vector<double>(bins, volume));
}

ProfileSampler ProfileSampler::radial(const StraightTube& tube, double length, int bins) {
  if (bins < 1) throw std::invalid_argument("dpd: profile bins must be >= 1");
  std::vector<double> volume(bins);
  const double w = tube.radius() / bins;
  for (int k = 0; k < bins; ++k) volume[k] = M_PI * w * w * (2 * k + 1) * length;
  return ProfileSampler([tube](const Vec3& r) { return tube.radial_distance(r); }, 0.0, tube.radius(),
                        std::move(volume));
}

void ProfileSampler::clear() {
  count_.assign(bins(), 0.0);
  sum_v_.assign(bins(), Vec3::Zero());
  sum_v2_.assign(bins(), Vec3::Zero());
  samples_ = 0;
}

void ProfileSampler::sample(const Particles& p) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.frozen[i]) continue;
    const int k = static_cast<int>(std::floor((coordinate_(p.position(i)) - lower_) / width_));
    if (k < 0 || k >= bins()) continue;
    const Vec3 v = p.velocity(i);
    count_[k] += 1.0;
    sum_v_[k] += v;
    sum_v2_[k] += v.cwiseProduct(v);
  }
  ++samples_;
}

std::vector<double> ProfileSampler::density() const {
  std::vector<double> n(bins());
  for (int k = 0; k < bins(); ++k) n[k] = count_[k] / (volume_[k] * std::max<long>(samples_, 1));
  return n;
}

std::vector<double> ProfileSampler::velocity(int component) const {
  std::vector<double> u(bins());
  for (int k = 0; k < bins(); ++k) u[k] = count_[k] > 0 ? sum_v_[k][component] / count_[k] : NAN;
  return u;
}

double ProfileSampler::temperature(double mass) const {
  double fluctuation = 0.0, dof = 0.0;
  for (int k = 0; k < bins(); ++k) {
    if (count_[k] < 2) continue;
    fluctuation += (sum_v2_[k] - sum_v_[k].cwiseProduct(sum_v_[k]) / count_[k]).sum();
    dof += 3.0 * (count_[k] - 1.0);
  }
  return dof > 0 ? mass * fluctuation / dof : NAN;
}

double ProfileSampler::near_wall_density_deviation(double wall_coordinate, double depth, double bulk_density) const {
  const std::vector<double> n = density();
  double worst = 0.0;
  for (int k = 0; k < bins(); ++k)
    if (std::abs(centre(k) - wall_coordinate) <= depth) worst = std::max(worst, std::abs(n[k] / bulk_density - 1.0));
  return worst;
}

MeanError block_average(const std::vector<double>& blocks) {
  const double n = static_cast<double>(blocks.size());
  if (blocks.size() < 2) throw std::invalid_argument("dpd: block_average needs >= 2 blocks");
  const double mean = std::accumulate(blocks.begin(), blocks.end(), 0.0) / n;
  double var = 0.0;
  for (double b : blocks) var += (b - mean) * (b - mean);
  return {mean, std::sqrt(var / (n - 1.0) / n)};
}

}  // namespace biofsi::dpd
