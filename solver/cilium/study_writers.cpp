#include "cilium/study_writers.hpp"

namespace biofsi::cilium {

SampleWriters::SampleWriters(const std::filesystem::path& out, const StudyChannels& channels, int samples_per_period,
                             int fields_per_period, bool resume)
    : channels_(channels), samples_per_period_(samples_per_period),
      series_(out / "series.csv",
              {"cycle", "t_over_T", "drive_over_A", "tip_deflection_over_L", "tip_angular_speed_rad_per_T",
               "height_over_L", "basal_angle_deg", "max_curvature_L", "mts_location_over_L", "curvature_A_L",
               "curvature_B_L", "curvature_C_L", "stretch_state", "wss_mean_Pa", "wss_mean_reference_Pa"},
              {}, resume ? io::CsvMode::append : io::CsvMode::truncate),
      fields_(out / "fields", fields_per_period, samples_per_period) {}

void SampleWriters::start_cycle() { fields_.start_cycle(); }

void SampleWriters::write(int cycle, int k, const StudySample& s) {
  const CiliumSample& cs = s.cilium;
  series_.row({double(cycle), s.t, s.drive, cs.tip_deflection, cs.tip_angular_speed, cs.height, cs.basal_angle_deg,
               cs.max_curvature, cs.mts_location, cs.curvature_a, cs.curvature_b, cs.curvature_c,
               double(cs.stretch_state), s.wss, s.wss_reference});
  // t/T = k/S, up to the round-off of the step count (the drive's phase, not the sample's).
  fields_.sample(k, double(k) / samples_per_period_, channels_.channel.fluid(),
                 channels_.channel.filament().positions());
}

void write_profiles(const std::filesystem::path& file, const Cycle& c, double L) {
  io::CsvWriter w(file, {"t_over_T", "s_over_L", "x_over_L", "y_over_L", "z_over_L"});
  for (std::size_t k = 0; k < c.profiles.size(); ++k) {
    const auto& x = c.profiles[k];
    for (Eigen::Index i = 0; i < x.cols(); ++i)
      w.row({c.profile_times[k], double(i) / double(x.cols() - 1), (x(0, i) - x(0, 0)) / L, (x(1, i) - x(1, 0)) / L,
             (x(2, i) - x(2, 0)) / L});
  }
}

void write_osi(const std::filesystem::path& file, const Cycle& c, int nx, int ny, double stress_scale) {
  io::CsvWriter w(file, {"x", "y", "osi", "mean_wss_x_Pa", "mean_wss_magnitude_Pa"});
  const auto osi = c.osi.osi();
  const auto tx = c.osi.mean_tx();
  const auto mag = c.osi.mean_magnitude();
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      const std::size_t i = std::size_t(x + nx * y);
      w.row({double(x), double(y), osi[i], tx[i] * stress_scale, mag[i] * stress_scale});
    }
}

void write_summary(const std::filesystem::path& file, const std::map<std::string, double>& values) {
  io::CsvWriter summary(file, {"value"}, {"quantity"}, io::CsvMode::truncate, io::CsvOrder::texts_first);
  for (const auto& [key, value] : values) {
    const std::string name[] = {key};
    const double val[] = {value};
    summary.row(val, name);
  }
}

}  // namespace biofsi::cilium
