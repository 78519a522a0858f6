#include "cilium/study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "analysis/wall_shear.hpp"
#include "cilium/channel.hpp"
#include "cilium/field_snapshots.hpp"
#include "cilium/measures.hpp"
#include "cilium/warm_start.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "io/progress.hpp"

namespace biofsi::cilium {

namespace {

using boundary::Face;

struct Cycle {  // the samples of one period
  std::vector<CiliumSample> samples;
  std::vector<double> t, drive, wss, wss_ref;  // per sample, beside the cilium's measures
  analysis::OsiAccumulator osi;
  std::vector<double> profile_times;           // t of the snapshots
  std::vector<Eigen::Matrix3Xd> profiles;
  // One measure of every sample, e.g. column(&CiliumSample::height).
  std::vector<double> column(double CiliumSample::*measure) const {
    std::vector<double> v;
    v.reserve(samples.size());
    for (const auto& s : samples) v.push_back(s.*measure);
    return v;
  }
};

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}
double mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); }

// max |a - b| / max |b| of two cycles' tip trajectories.
double cycle_change(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::abs(a[k] - b[k]));
  const double amp = max_abs(b);
  return amp > 0 ? d / amp : 0;
}

// The study's own part of a checkpoint: cycles done, samples taken, and the
// last cycle's tip trajectory (for the next periodicity test), in full precision.
struct StudyCheckpoint {
  int periods = 0;
  long sample = 0;
  std::vector<double> deflection;
};

void save_study(const std::filesystem::path& dir, const StudyCheckpoint& c) {
  io::write_file_atomically(dir / "study.txt", [&](std::ostream& out) {
    out.precision(17);
    out << c.periods << ' ' << c.sample << ' ' << c.deflection.size() << '\n';
    for (double d : c.deflection) out << d << '\n';
  });
}

StudyCheckpoint load_study(const std::filesystem::path& dir) {
  std::ifstream in(dir / "study.txt");
  StudyCheckpoint c;
  std::size_t n = 0;
  if (!(in >> c.periods >> c.sample >> n))
    throw std::runtime_error("resume: no readable checkpoint " + (dir / "study.txt").string());
  c.deflection.resize(n);
  for (double& d : c.deflection)
    if (!(in >> d)) throw std::runtime_error("resume: truncated " + (dir / "study.txt").string());
  return c;
}

// Keeps the header and the rows of the cycles before `cycles` (column 0 = cycle).
void truncate_series(const std::filesystem::path& file, int cycles) {
  std::ifstream in(file);
  std::string line, kept;
  std::getline(in, line);
  kept = line + '\n';
  while (std::getline(in, line))
    if (std::stod(line.substr(0, line.find(','))) < cycles) kept += line + '\n';
  in.close();
  std::ofstream(file, std::ios::trunc) << kept;
}

void check_stable(const flow::Fluid& fluid, long step, const char* which) {
  const auto inst = fluid.find_instability(0.3);
  if (inst.found) throw std::runtime_error(std::string(which) + ": " + inst.describe(step));
}

// The warm start of both channels from `from` (StudyControl::warm_start). A source run
// made before the reference became a column holds a full-box reference: either is read.
void start_warm(const PhysicalParameters& physical, const StudyControl::WarmStart& from, CiliumChannel& channel,
                CiliumChannel* reference) {
  {
    CiliumChannel source(physical, from.resolution);
    source.load(from.checkpoint / "cilium");
    warm_start(source, channel);
  }
  if (!reference || !std::filesystem::exists(from.checkpoint / "reference.fluid")) return;
  PhysicalParameters without = physical;
  without.with_cilium = false;
  for (const Footprint footprint : {Footprint::column, Footprint::full_box}) {
    CiliumChannel source(without, from.resolution, footprint);
    try {
      source.load(from.checkpoint / "reference");
    } catch (const std::runtime_error&) {
      continue;  // the other footprint
    }
    warm_start(source, *reference);
    return;
  }
  throw std::runtime_error("warm start: " + (from.checkpoint / "reference.fluid").string() +
                           " is neither a reference column nor a full box of that run");
}

void write_profiles(const std::filesystem::path& file, const Cycle& c, double L) {
  io::CsvWriter w(file, {"t_over_T", "s_over_L", "x_over_L", "y_over_L", "z_over_L"});
  for (std::size_t k = 0; k < c.profiles.size(); ++k) {
    const auto& x = c.profiles[k];
    for (Eigen::Index i = 0; i < x.cols(); ++i)
      w.row({c.profile_times[k], double(i) / double(x.cols() - 1), (x(0, i) - x(0, 0)) / L,
             (x(1, i) - x(1, 0)) / L, (x(2, i) - x(2, 0)) / L});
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

}  // namespace

void StudyControl::validate() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument("study control: " + what); };
  if (min_periods < 1 || max_periods < min_periods)
    fail("need 1 <= min_periods <= max_periods (got " + std::to_string(min_periods) + ", " + std::to_string(max_periods) + ")");
  if (!(periodic_tolerance > 0)) fail("periodic_tolerance must be > 0");
  if (samples_per_period < 8 || samples_per_period % 2 != 0)
    fail("samples_per_period = " + std::to_string(samples_per_period) + " must be even and >= 8");
  if (profiles_per_period < 1 || profiles_per_period > samples_per_period)
    fail("profiles_per_period must be in [1, samples_per_period]");
  if (fields_per_period < 0 || (fields_per_period > 0 && samples_per_period % fields_per_period != 0))
    fail("fields_per_period = " + std::to_string(fields_per_period) + " must be 0 or divide samples_per_period = " +
         std::to_string(samples_per_period));
}

StudyResult run_study(const PhysicalParameters& physical, const Resolution& resolution,
                      const StudyControl& control, const std::filesystem::path& out) {
  control.validate();
  if (!physical.with_cilium) throw std::invalid_argument("run_study: the study needs the cilium (with_cilium)");
  if (physical.womersley <= 0) throw std::invalid_argument("run_study: needs an oscillating drive (womersley > 0)");
  const auto t0 = std::chrono::steady_clock::now();
  CiliumChannel channel(physical, resolution);
  std::unique_ptr<CiliumChannel> reference;
  if (control.reference) {
    PhysicalParameters without = physical;
    without.with_cilium = false;
    reference = std::make_unique<CiliumChannel>(without, resolution);
  }
  const auto& setup = channel.setup();
  const double T = setup.period, L = setup.filament.length;
  const double stress_scale = setup.units.scale(units::dim::pressure);
  const int S = control.samples_per_period;
  std::filesystem::create_directories(out / "checkpoint");
  StudyCheckpoint resumed;
  if (control.resume) {
    resumed = load_study(out / "checkpoint");
    channel.load(out / "checkpoint" / "cilium");
    if (reference) reference->load(out / "checkpoint" / "reference");
    truncate_series(out / "series.csv", resumed.periods);
  } else if (control.warm_start) {
    start_warm(physical, *control.warm_start, channel, reference.get());
  }
  io::CsvWriter series(out / "series.csv",
                       {"cycle", "t_over_T", "drive_over_A", "tip_deflection_over_L", "tip_angular_speed_rad_per_T",
                        "height_over_L", "basal_angle_deg", "max_curvature_L", "mts_location_over_L", "curvature_A_L",
                        "curvature_B_L", "curvature_C_L", "stretch_state", "wss_mean_Pa", "wss_mean_reference_Pa"},
                       {}, control.resume ? io::CsvMode::append : io::CsvMode::truncate);
  io::ProgressLine progress("cilium Re=" + std::to_string(physical.reynolds_peak) + " Wo=" + std::to_string(physical.womersley),
                            std::uint64_t(std::ceil(control.max_periods * T)), stderr,
                            control.progress ? std::nullopt : std::optional(io::ProgressStyle::off));
  StudyResult result;
  Cycle previous, current;
  long sample = resumed.sample;
  std::vector<double> previous_deflection = resumed.deflection;  // of the last whole cycle
  FieldSnapshots fields(out / "fields", control.fields_per_period, S);
  for (int cycle = resumed.periods; cycle < control.max_periods; ++cycle) {
    current = Cycle{};
    fields.start_cycle();
    for (int k = 0; k < S; ++k) {
      ++sample;
      const long target = std::lround(double(sample) * T / S);
      while (channel.step_count() < target) {
        channel.step();
        if (reference) reference->step();
        progress.update(std::uint64_t(channel.step_count()));
      }
      const double t = double(channel.step_count()) / T;
      const CiliumSample cs = sample_cilium(channel.filament(), T);
      const auto wss_field = analysis::wall_shear(channel.fluid(), Face::zmin);
      const double wss = wss_field.mean_magnitude() * stress_scale;
      const double wss_ref = reference ? analysis::wall_shear(reference->fluid(), Face::zmin).mean_magnitude() * stress_scale : NAN;
      const double drive = channel.drive(channel.step_count()) / setup.drive_amplitude;
      series.row({double(cycle), t, drive, cs.tip_deflection, cs.tip_angular_speed, cs.height, cs.basal_angle_deg,
                  cs.max_curvature, cs.mts_location, cs.curvature_a, cs.curvature_b, cs.curvature_c,
                  double(cs.stretch_state), wss, wss_ref});
      current.samples.push_back(cs);
      current.t.push_back(t);
      current.drive.push_back(drive);
      current.wss.push_back(wss);
      current.wss_ref.push_back(wss_ref);
      current.osi.add(wss_field, T / S);
      // t/T = k/S, up to the round-off of the step count (the drive's phase, not the sample's).
      fields.sample(k, double(k) / S, channel.fluid(), channel.filament().positions());
      if (k % std::max(1, S / control.profiles_per_period) == 0) {
        current.profile_times.push_back(t);
        current.profiles.push_back(channel.filament().positions());
      }
    }
    check_stable(channel.fluid(), channel.step_count(), "cilium channel");
    result.periods = cycle + 1;
    const auto deflection = current.column(&CiliumSample::tip_deflection);
    const double change = previous_deflection.empty() ? INFINITY : cycle_change(previous_deflection, deflection);
    result.values["cycle_to_cycle_change"] = change;
    previous = std::move(current);
    previous_deflection = deflection;
    // The state a resume continues from (also to extend a finished run).
    channel.save(out / "checkpoint" / "cilium");
    if (reference) reference->save(out / "checkpoint" / "reference");
    save_study(out / "checkpoint", {result.periods, sample, deflection});
    if (result.periods >= control.min_periods && change < control.periodic_tolerance) {
      result.periodic = true;
      break;
    }
  }
  if (previous.samples.empty())
    throw std::runtime_error("resume: the checkpoint is already at run.max_periods = " +
                             std::to_string(control.max_periods) + "; nothing left to run");
  progress.finish();
  const Cycle& c = previous;  // the recorded cycle
  write_profiles(out / "profiles.csv", c, L);
  write_osi(out / "osi.csv", c, setup.extent.nx, setup.extent.ny, stress_scale);
  const auto deflection = c.column(&CiliumSample::tip_deflection), tas = c.column(&CiliumSample::tip_angular_speed);
  const auto height = c.column(&CiliumSample::height), basal = c.column(&CiliumSample::basal_angle_deg);
  const auto curv_a = c.column(&CiliumSample::curvature_a), curv_b = c.column(&CiliumSample::curvature_b),
             curv_c = c.column(&CiliumSample::curvature_c);

  auto& v = result.values;
  v["periods"] = result.periods;
  v["periodic"] = result.periodic;
  v["max_tip_deflection_over_L"] = *std::max_element(deflection.begin(), deflection.end());
  v["min_tip_deflection_over_L"] = *std::min_element(deflection.begin(), deflection.end());
  v["max_height_over_L"] = *std::max_element(height.begin(), height.end());
  v["min_height_over_L"] = *std::min_element(height.begin(), height.end());
  v["mean_height_over_L"] = mean(height);
  v["max_basal_angle_deg"] = *std::max_element(basal.begin(), basal.end());
  v["min_basal_angle_deg"] = *std::min_element(basal.begin(), basal.end());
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
  v["mean_wss_Pa"] = mean(c.wss);
  if (reference) {
    v["mean_wss_reference_Pa"] = mean(c.wss_ref);
    v["wss_decrease_percent"] = 100 * (1 - mean(c.wss) / mean(c.wss_ref));
  }
  v["osi_area_fraction_below_0.5"] = c.osi.area_fraction_below(0.5 - 1e-3);
  const auto osi = c.osi.osi();
  v["osi_min"] = *std::min_element(osi.begin(), osi.end());
  v["steps_per_period"] = T;
  v["cells"] = double(setup.extent.cells());
  if (reference) v["reference_cells"] = double(reference->setup().extent.cells());
  v["tau"] = resolution.tau;
  v["cells_per_length"] = resolution.cells_per_length;
  v["warm_start_from_cells_per_length"] = control.warm_start ? control.warm_start->resolution.cells_per_length : 0;
  v["filament_substeps_last"] = double(channel.last_substeps());
  const auto& timing = channel.coupling().timing();
  v["ib_over_fluid_time"] = timing.ib_seconds / timing.fluid_seconds;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  v["wall_seconds"] = result.seconds;
  io::CsvWriter summary(out / "summary.csv", {"value"}, {"quantity"});
  for (const auto& [key, value] : v) {
    const std::string name[] = {key};
    const double val[] = {value};
    summary.row(val, name);
  }
  return result;
}

}  // namespace biofsi::cilium
