#include "cilium/study_summary.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace biofsi::cilium {

namespace {

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}
double mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); }
double largest(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }
double smallest(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

// The shape of the cilium: tip, height, basal angle, the curvature sites, the point of
// most stretch (Fig. 4.4-4.6) and their lags behind the drive.
void add_shape_values(std::map<std::string, double>& v, const Cycle& c) {
  const auto deflection = c.column(&CiliumSample::tip_deflection), tas = c.column(&CiliumSample::tip_angular_speed);
  const auto height = c.column(&CiliumSample::height), basal = c.column(&CiliumSample::basal_angle_deg);
  const auto curv_a = c.column(&CiliumSample::curvature_a), curv_b = c.column(&CiliumSample::curvature_b),
             curv_c = c.column(&CiliumSample::curvature_c);
  v["max_tip_deflection_over_L"] = largest(deflection);
  v["min_tip_deflection_over_L"] = smallest(deflection);
  v["max_height_over_L"] = largest(height);
  v["min_height_over_L"] = smallest(height);
  v["mean_height_over_L"] = mean(height);
  v["max_basal_angle_deg"] = largest(basal);
  v["min_basal_angle_deg"] = smallest(basal);
  v["max_tip_angular_speed_rad_per_T"] = max_abs(tas);
  v["phase_lag_tip_deflection_deg"] = phase_lag_deg(c.t, deflection);
  v["phase_lag_tip_angular_speed_deg"] = phase_lag_deg(c.t, tas);
  v["phase_lag_curvature_A_deg"] = phase_lag_deg(c.t, curv_a);
  v["phase_lag_curvature_B_deg"] = phase_lag_deg(c.t, curv_b);
  v["phase_lag_curvature_C_deg"] = phase_lag_deg(c.t, curv_c);
  v["max_curvature_A_L"] = max_abs(curv_a);
  v["max_curvature_B_L"] = max_abs(curv_b);
  v["max_curvature_C_L"] = max_abs(curv_c);
  v["mean_curvature_A_L"] = mean(curv_a);
  double mts_min = 1, mts_max = 0, states = 0;
  for (const auto& s : c.samples) {
    mts_min = std::min(mts_min, s.mts_location);
    mts_max = std::max(mts_max, s.mts_location);
    states = std::max(states, double(s.stretch_state));
  }
  v["mts_location_min_over_L"] = mts_min;
  v["mts_location_max_over_L"] = mts_max;
  v["max_stretch_state"] = states;
  v["stroke_asymmetry_tip_deflection"] = stroke_asymmetry(deflection);
}

// The bottom wall: mean WSS, its decrease from the reference's, OSI (eq. 105, Fig. 4.12).
void add_wall_values(std::map<std::string, double>& v, const Cycle& c, bool with_reference) {
  v["mean_wss_Pa"] = mean(c.wss);
  if (with_reference) {
    v["mean_wss_reference_Pa"] = mean(c.wss_ref);
    v["wss_decrease_percent"] = 100 * (1 - mean(c.wss) / mean(c.wss_ref));
  }
  v["osi_area_fraction_below_0.5"] = c.osi.area_fraction_below(0.5 - 1e-3);
  v["osi_min"] = smallest(c.osi.osi());
}

}  // namespace

double cycle_change(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::abs(a[k] - b[k]));
  const double amp = max_abs(b);
  return amp > 0 ? d / amp : 0;
}

std::map<std::string, double> cycle_values(const Cycle& c, bool with_reference) {
  std::map<std::string, double> v;
  add_shape_values(v, c);
  add_wall_values(v, c, with_reference);
  return v;
}

void add_run_values(std::map<std::string, double>& v, const StudyChannels& channels, const Resolution& resolution,
                    const StudyControl& control) {
  const auto& setup = channels.channel.setup();
  v["steps_per_period"] = setup.period;
  v["cells"] = double(setup.extent.cells());
  if (channels.reference) v["reference_cells"] = double(channels.reference->setup().extent.cells());
  v["tau"] = resolution.tau;
  v["cells_per_length"] = resolution.cells_per_length;
  v["warm_start_from_cells_per_length"] = control.warm_start ? control.warm_start->resolution.cells_per_length : 0;
  v["filament_substeps_last"] = double(channels.channel.last_substeps());
  const auto& timing = channels.channel.coupling().timing();
  v["ib_over_fluid_time"] = timing.ib_seconds / timing.fluid_seconds;
}

}  // namespace biofsi::cilium
