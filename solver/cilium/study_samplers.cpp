#include "cilium/study_samplers.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace biofsi::cilium {

std::vector<double> Cycle::column(double CiliumSample::*measure) const {
  std::vector<double> v;
  v.reserve(samples.size());
  for (const auto& s : samples) v.push_back(s.*measure);
  return v;
}

CycleSampler::CycleSampler(const StudyChannels& channels, int samples_per_period, int profiles_per_period)
    : channels_(channels), steps_per_period_(channels.channel.setup().period),
      stress_scale_(channels.channel.setup().units.scale(units::dim::pressure)),
      drive_amplitude_(channels.channel.setup().drive_amplitude), samples_per_period_(samples_per_period),
      profile_stride_(std::max(1, samples_per_period / profiles_per_period)) {}

StudySample CycleSampler::sample(int k) {
  const CiliumChannel& channel = channels_.channel;
  const double T = steps_per_period_;
  StudySample s;
  s.t = double(channel.step_count()) / T;
  s.cilium = sample_cilium(channel.filament(), T);
  const auto wss_field = analysis::wall_shear(channel.fluid(), boundary::Face::zmin);
  s.wss = wss_field.mean_magnitude() * stress_scale_;
  s.wss_reference =
      channels_.reference
          ? analysis::wall_shear(channels_.reference->fluid(), boundary::Face::zmin).mean_magnitude() * stress_scale_
          : NAN;
  s.drive = channel.drive(channel.step_count()) / drive_amplitude_;
  cycle_.samples.push_back(s.cilium);
  cycle_.t.push_back(s.t);
  cycle_.drive.push_back(s.drive);
  cycle_.wss.push_back(s.wss);
  cycle_.wss_ref.push_back(s.wss_reference);
  cycle_.osi.add(wss_field, T / samples_per_period_);
  if (k % profile_stride_ == 0) {
    cycle_.profile_times.push_back(s.t);
    cycle_.profiles.push_back(channel.filament().positions());
  }
  return s;
}

Cycle CycleSampler::take() { return std::exchange(cycle_, Cycle{}); }

}  // namespace biofsi::cilium
