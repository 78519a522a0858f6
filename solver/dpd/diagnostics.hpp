#pragma once
// Measurements on a DPD fluid: momentum, temperature, binned density and velocity profiles,
// near-wall density deviation, and the block average used for error bars.
#include <functional>
#include <vector>

#include "dpd/box.hpp"
#include "dpd/particles.hpp"

namespace biofsi::dpd {

class StraightTube;

// Sum of m v over the mobile particles.
Vec3 total_momentum(const Particles& p, double mass);

// m sum |v - V|^2 / (3 (N - 1)) over the N mobile particles, V their mean velocity: the
// temperature of a fluid at rest (3 degrees of freedom go to the centre of mass).
double kinetic_temperature(const Particles& p, double mass);

// Accumulates, per bin of a scalar coordinate of the position (an axis, or the distance from
// a tube axis), the particle count and the sums of v and v^2 of mobile particles.
class ProfileSampler {
public:
  ProfileSampler(std::function<double(const Vec3&)> coordinate, double lower, double upper,
                 std::vector<double> bin_volumes);
  // Bins of equal width along `axis` over the whole box.
  static ProfileSampler along_axis(const Box& box, int axis, int bins);
  // Bins of equal width in the distance from the tube axis, 0..radius, for a tube segment
  // of the given length.
  static ProfileSampler radial(const StraightTube& tube, double length, int bins);

  void sample(const Particles& p);
  void clear();

  int bins() const { return static_cast<int>(volume_.size()); }
  double centre(int k) const { return lower_ + (k + 0.5) * width_; }
  double width() const { return width_; }
  long samples() const { return samples_; }
  std::vector<double> density() const;                // mean number density per bin
  std::vector<double> velocity(int component) const;  // mean velocity per bin (NaN if empty)
  // Temperature of the motion relative to the streaming profile: the streaming velocity of
  // a particle is the mean velocity of its bin over all samples, so
  //   kBT = m sum_bins sum_components [S2 - S1^2/n] / (3 sum_bins (n - 1)),
  // n the bin's count over all samples, S1, S2 the sums of v and v^2. The profile's variation
  // inside one bin adds (du/dz width)^2 / 12 per particle: keep bins thin where shear is high.
  double temperature(double mass) const;
  // max |n_k / bulk_density - 1| over the bins whose centre lies within `depth` of
  // wall_coordinate (e.g. the tube radius, or a planar wall's position).
  double near_wall_density_deviation(double wall_coordinate, double depth, double bulk_density) const;

private:
  std::function<double(const Vec3&)> coordinate_;
  double lower_, width_;
  std::vector<double> volume_;
  std::vector<double> count_;
  std::vector<Vec3> sum_v_, sum_v2_;
  long samples_ = 0;
};

struct MeanError {
  double mean;
  double error;  // standard error of the mean
};
// Mean and standard error of block values (each block long compared with the correlation
// time, so the blocks are independent).
MeanError block_average(const std::vector<double>& blocks);

}  // namespace biofsi::dpd
