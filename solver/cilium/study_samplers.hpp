#pragma once
// What a study measures (cilium/study.hpp): at each of the samples_per_period samples of a
// cycle the cilium (cilium/measures.hpp), the drive and the bottom-wall shear of both
// channels; over the cycle the OSI (eq. 105) and the cilium's shape at profiles_per_period
// phases. The cycle's record is what the summary and profiles.csv / osi.csv are made of.
#include <vector>

#include <Eigen/Core>

#include "analysis/wall_shear.hpp"
#include "cilium/measures.hpp"
#include "cilium/study_channels.hpp"

namespace biofsi::cilium {

// One sample: t in periods, the drive over its amplitude, the cilium, the mean wall shear
// stress magnitude on the bottom wall in Pa (the reference's is NAN without one).
struct StudySample {
  double t = 0, drive = 0;
  CiliumSample cilium;
  double wss = 0, wss_reference = 0;
};

struct Cycle {  // the samples of one period
  std::vector<CiliumSample> samples;
  std::vector<double> t, drive, wss, wss_ref;  // per sample, beside the cilium's measures
  analysis::OsiAccumulator osi;
  std::vector<double> profile_times;  // t of the snapshots
  std::vector<Eigen::Matrix3Xd> profiles;
  // One measure of every sample, e.g. column(&CiliumSample::height).
  std::vector<double> column(double CiliumSample::*measure) const;
};

class CycleSampler {
public:
  CycleSampler(const StudyChannels& channels, int samples_per_period, int profiles_per_period);

  // Measures sample k (0-based within its cycle) of the present state and adds it to the cycle.
  StudySample sample(int k);
  // The cycle sampled since the last take(); the next one starts empty.
  Cycle take();
  int samples_per_period() const { return samples_per_period_; }

private:
  const StudyChannels& channels_;
  double steps_per_period_, stress_scale_, drive_amplitude_;
  int samples_per_period_, profile_stride_;
  Cycle cycle_;
};

}  // namespace biofsi::cilium
