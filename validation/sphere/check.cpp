// Validation: an oscillating sphere in a quiescent fluid (thesis 3.3, Fig. 3.3b).
//
// Set-up (sphere_case.hpp). A rigid sphere of radius R, Saff-Kuijlaars points at the
// thesis density (4000 at R = 20: 1.26 dx^2 per point), dV = dA dx, moves as
// U = U_m cos(wt) x through fluid at rest, coupled by direct forcing with Tao's lambda
// (eq. 64-67) and the 4-point delta with h = dx (eq. 74-75) in the order of Fig. 2.7.
// Re = 2 U_m R / nu = 40 (diameter), eps = sqrt(w R^2 / 2 nu) = 4 (INTERPRETATIONS.md: IB:
// oscillating sphere numbers).
// Drag: Suzuki & Inamuro's eq. 97 with the internal-mass term (4 eps^2/9 = 7.1 in C_D units;
// INTERPRETATIONS.md: IB: Suzuki-Inamuro drag keeps the internal mass),
//   C_D = [ sum_n F_n dV_n - d/dt sum_{|x - X_c| <= R} rho u ] / (6 pi rho nu U_m R):
// the force the sphere exerts on the fluid (= minus the hydrodynamic force on the
// sphere), the sign of reference-data/sphere_unsteady_stokes_cd.csv. The internal term
// is taken from the fluid itself (nodes within R, half-force velocity, central
// difference in time), as eq. 97 is written; the rigid-motion form rho V_s dU/dt is
// reported beside it.
// Reference: unsteady Stokes, C_D = (1+eps) cos wt - (eps + 2 eps^2/9) sin wt (amplitude
// 9.060, leading the velocity by 56.5 deg), compared over the last of 4 periods (3 in
// --quick) by a Fourier fit at w. The run starts at wt = -pi/2 where U = 0, from rest:
// no impulsive start, so no acoustic pulse rings in the closed box.
//
// Lattice. MRT with the magic Lambda = 3/16 (tau = 3 nu + 1/2; the thesis' other rates).
// Acoustic scaling: U_m = 0.05 (Mach 0.087) at every R, T = 2 pi Re R/(4 eps^2 U_m)
// = 78.5 R steps rounded up to a multiple of 4 (U_m follows); tau = 0.530, 0.545,
// 0.560, 0.575 at R = 4, 6, 8, 10.
// Boundaries. Half-way bounce-back walls on all faces, +-bR from the centre in y, z
// and bR plus the stroke U_m/w = 0.625 R in x, b = 4: a closed box. A periodic box
// would add image spheres and, since the sphere puts a net force into the fluid, an
// oscillating mean flow; walls give the confined added mass, O((R/bR)^3). The full run
// measures the box effect at the finest R with b = 6. The thesis box (40R x 36R x 36R at
// R = 20: 4e8 cells) does not fit here (INTERPRETATIONS.md: IB: sphere domain size).
//
// Two series over R. (1) The thesis method: the points on the nominal radius R. The 4-point
// delta with h = dx makes that sphere act larger than R: the steady-array calibration below
// measures R_h - R = 0.69, 0.61, 0.56, 0.54 cells at R = 4, 6, 8, 10 (the Stokes layer is
// only R/eps = 1-2.5 cells thick here), and C_D at eps = 4 is dominated by the R^3
// acceleration terms (added and internal mass), so a 5 % larger radius is a ~30 % larger
// amplitude at R = 10. (2) The calibrated sphere: the points retracted to R - (R_h - R), with
// R_h measured at the same R and tau on steady Stokes flow through a cubic array of spheres
// against Hasimoto's drag (hydrodynamic_radius.hpp), a problem this test does not otherwise
// use: the hydrodynamic-radius calibration of Ladd (1994) for bounce-back particles, or
// Breugem's (2012) inward retraction of IB points, with the distance measured, not tuned
// on the oscillating curve.
// What is checked (pass/fail): the reference file against the formula; the no-slip residual
// at the points (< 1 % of U_m); amplitude and phase errors falling with R (observed order
// >= 0.8: the diffuse interface is first order; for the calibrated sphere over R <= 6, since
// beyond that its error is the box and finite-Re part); the steady-array runs converged (the
// drag's geometric tail < 1e-5) and, in the full run, the retracted points' own R_h - R
// below a tenth of the excess they correct; in the full run, the first-order (p = 1)
// Richardson extrapolation of the thesis method's two finest resolutions, and the calibrated
// sphere at the finest R in a wider box (walls at 6R), within the targets of this case, 5 % in
// amplitude and 5 deg in phase. The amplitude and phase at each R are measurements (no
// tolerance). Full run only: the box effect (6R against 4R) and the finite-Re effect (Re = 4
// against 40, same nu and w, the part Mei's 1994 drag would explain) on the calibrated sphere.
// Measured (full run, `make validate`): thesis method +108/+60/+41/+32 % amplitude, +13.4/+8.5/
// +5.5/+3.6 deg at R = 4/6/8/10; calibrated +14.6/+9.0/+6.7/+6.4 %, +5.2/+2.2/+0.5/-0.5 deg;
// calibrated R = 10 with walls at 6R +4.7 %, -0.35 deg (box effect -1.6 %; finite Re at
// R = 8: +1.2 %, -2.3 deg).
// BIOFSI_SPHERE_RADII="4,6,8,10,12" replaces the full run's series.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <omp.h>

#include "csv_reader.hpp"

#include "hydrodynamic_radius.hpp"
#include "sphere_case.hpp"
#include "summary.hpp"

namespace {

using namespace biofsi::validation::sphere;
using biofsi::validation::Summary;

// reference-data/sphere_unsteady_stokes_cd.csv: C_D at t/T in [0, 1], linearly
// interpolated (its 1/400 spacing costs < 3e-4 of the amplitude).
struct Reference {
  std::vector<double> t, cd;
  double at(double frac) const {
    const auto k = std::size_t(std::min(double(t.size() - 2), std::floor(frac * double(t.size() - 1))));
    const double w = (frac - t[k]) / (t[k + 1] - t[k]);
    return (1 - w) * cd[k] + w * cd[k + 1];
  }
  double deviation_from_formula() const {
    double d = 0;
    for (std::size_t k = 0; k < t.size(); ++k) d = std::max(d, std::abs(cd[k] - stokes_cd(2 * pi * t[k])));
    return d;
  }
};

Reference read_reference() {
  const std::string path = std::string(BIOFSI_SOURCE_DIR) + "/reference-data/sphere_unsteady_stokes_cd.csv";
  io::CSVReader<2, io::trim_chars<' '>, io::no_quote_escape<','>, io::throw_on_overflow,
                io::single_line_comment<'#'>>
      in(path);  // the '# source: ...' line is a comment
  in.read_header(io::ignore_extra_column, "t_over_T", "cd");
  Reference r;
  double t = 0, cd = 0;
  while (in.read_row(t, cd)) {
    r.t.push_back(t);
    r.cd.push_back(cd);
  }
  return r;
}

std::vector<int> parse_radii(const std::string& text) {
  std::vector<int> radii;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t comma = std::min(text.find(',', pos), text.size());
    const std::string item = text.substr(pos, comma - pos);
    const int R = std::atoi(item.c_str());
    if (R < 3 || R > 40)
      throw std::invalid_argument("BIOFSI_SPHERE_RADII: radius '" + item + "' must be an integer in [3, 40] cells");
    radii.push_back(R);
    pos = comma + 1;
  }
  if (radii.size() < 2) throw std::invalid_argument("BIOFSI_SPHERE_RADII needs at least two radii");
  std::sort(radii.begin(), radii.end());
  return radii;
}

double amplitude_error(const Result& r) { return std::abs(r.fit.amplitude - stokes_amplitude) / stokes_amplitude; }
double phase_error(const Result& r) { return std::abs(r.fit.lead_deg - stokes_lead_deg); }

// Diagnostic of the diffuse interface: the radius R_e = x R of the sphere whose
// unsteady-Stokes drag, with the internal term still taken over V_s (radius R),
// has the measured acceleration (sin) component:
//   x (eps x + 2 eps^2 x^2 / 9) + (4 eps^2 / 9)(x^3 - 1) = A sin(lead).
// Returned as R_e - R in cells; a constant across R says "a sphere larger by a
// fixed fraction of a cell", the first-order error of the method.
double effective_radius_excess(const Result& r) {
  const double target = r.fit.amplitude * std::sin(r.fit.lead_deg * pi / 180);
  const auto s = [](double x) {
    return x * (eps * x + 2 * eps * eps * x * x / 9) + 4 * eps * eps / 9 * (x * x * x - 1);
  };
  return (solve_increasing(s, target, 0.5, 2.0) - 1) * r.c.radius;  // s is increasing in x
}

std::string label(const Result& r) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "R=%d b=%gR Re=%g", r.c.radius, r.c.half_width, r.c.reynolds);
  std::string l = buf;
  if (r.c.retraction != 0) {
    std::snprintf(buf, sizeof buf, " retracted %.3f", r.c.retraction);
    l += buf;
  }
  return l;
}

void report(Summary& s, const Result& r) {
  const std::string l = label(r);
  // Each R's amplitude and phase are measurements, not checks: the thesis method's error is
  // first order in 1/R (+108 % amplitude at R = 4, measured), so no single-R tolerance would be
  // anything but a number picked to pass. The order rows over R and, in the full run, the
  // extrapolated and wide-box rows against the 5 % / 5 deg targets are what passes or fails.
  s.info_error_row("amplitude " + l, r.fit.amplitude, stokes_amplitude, amplitude_error(r), r.seconds);
  s.info_error_row("phase lead deg " + l, r.fit.lead_deg, stokes_lead_deg, phase_error(r));
  s.error_row("no-slip residual/U_m " + l, r.max_slip, 0, r.max_slip, 0.01);
  s.info_row("effective radius excess cells " + l, effective_radius_excess(r));
  s.info_row("amplitude rigid internal term " + l, r.fit_rigid.amplitude);
  s.info_row("phase rigid internal term deg " + l, r.fit_rigid.lead_deg);
  s.info_row("internal momentum / rigid " + l, r.internal_ratio);
  s.info_row("periodicity dA/A " + l, std::abs(r.fit.amplitude - r.fit_previous.amplitude) / r.fit.amplitude);
  s.info_row("periodicity dphase deg " + l, r.fit.lead_deg - r.fit_previous.lead_deg);
  s.info_row("tau " + l, r.tau);
  s.info_row("U_m " + l, r.velocity);
  s.info_row("steps per period " + l, double(r.period));
  s.info_row("cells " + l, double(r.cells));
  s.info_row("points " + l, r.points);
  std::printf("%s: A = %.4f (%+.2f%%), lead = %.2f deg (%+.2f); rigid-term A = %.4f lead = %.2f; "
              "R_e - R = %.2f cells; internal/rigid %.3f; slip %.1e; periodicity dA/A %.1e; tau %.4f U_m %.4f T %ld; "
              "%ld cells; %.1f s (IB %.2e s/step, fluid %.2e s/step)\n",
              l.c_str(), r.fit.amplitude, 100 * (r.fit.amplitude / stokes_amplitude - 1), r.fit.lead_deg,
              r.fit.lead_deg - stokes_lead_deg, r.fit_rigid.amplitude, r.fit_rigid.lead_deg, effective_radius_excess(r),
              r.internal_ratio, r.max_slip, std::abs(r.fit.amplitude - r.fit_previous.amplitude) / r.fit.amplitude,
              r.tau, r.velocity, r.period, r.cells, r.seconds, r.ib_per_step, r.fluid_per_step);
  std::fflush(stdout);
}

void write_curves(const std::string& dir, const std::vector<Result>& runs, const Reference& ref) {
  std::filesystem::create_directories(dir);
  std::ofstream csv(std::filesystem::path(dir) / "sphere_cd.csv");
  csv << "radius,half_width,reynolds,retraction,t_over_T,cd,cd_rigid_internal_term,reference\n";
  char buf[160];
  for (const auto& r : runs)
    for (std::size_t k = 0; k < r.cd.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%d,%g,%g,%.4f,%.6f,%.6f,%.6f,%.6f\n", r.c.radius, r.c.half_width, r.c.reynolds,
                    r.c.retraction, r.phase[k], r.cd[k], r.cd_rigid[k], ref.at(r.phase[k]));
      csv << buf;
    }
}

// RMS of C_D - reference over the last period, over the reference amplitude.
double curve_deviation(const Result& r, const Reference& ref) {
  double sq = 0;
  for (std::size_t k = 0; k < r.cd.size(); ++k) sq += std::pow(r.cd[k] - ref.at(r.phase[k]), 2);
  return std::sqrt(sq / double(r.cd.size())) / stokes_amplitude;
}

Case case_of(int radius, double half_width, double reynolds, bool quick, double retraction = 0) {
  Case c;
  c.radius = radius;
  c.half_width = half_width;
  c.reynolds = reynolds;
  c.settle_periods = quick ? 2 : 3;
  c.retraction = retraction;
  return c;
}
Result run_case(int radius, double half_width, double reynolds, bool quick, double retraction = 0) {
  return run(case_of(radius, half_width, reynolds, quick, retraction));
}

// The steady-array hydrodynamic radius at the oscillating case's tau and point count.
HydrodynamicRadius calibrate(Summary& s, int R, double retraction) {
  const Case c = case_of(R, 4, 40, false, retraction);
  const HydrodynamicRadius h = measure_hydrodynamic_radius(R, retraction, points_of(c), lattice_of(c).tau);
  char buf[64];
  std::snprintf(buf, sizeof buf, "R=%d retracted %.3f", R, retraction);
  const std::string l = buf;
  s.info_row("steady array R_h - R cells " + l, h.excess, h.seconds);
  s.info_row("steady array drag / 6 pi rho nu U R " + l, h.drag_ratio);
  s.info_row("steady array Re " + l, h.reynolds);
  s.error_row("steady array drag not converged " + l, h.converged, 0, h.converged, 1e-5);
  std::printf("steady array %s: R_h - R = %.4f cells, F/(6 pi nu U R) = %.4f, Re %.3f, tail %.1e, %ld steps, %.1f s\n",
              l.c_str(), h.excess, h.drag_ratio, h.reynolds, h.converged, h.steps, h.seconds);
  std::fflush(stdout);
  return h;
}

// Observed orders of the amplitude and phase errors over a series of R (threshold 0.8: the
// diffuse interface is first order). Computed over R <= 6 for the retracted series: beyond,
// its error is the box and finite-Re part, which does not fall with R.
void report_orders(Summary& s, const std::vector<Result>& runs, const std::string& which,
                   int max_radius = std::numeric_limits<int>::max()) {
  std::vector<double> h, amp, phase;
  for (const Result& r : runs)
    if (r.c.radius <= max_radius) {
      h.push_back(1.0 / r.c.radius);
      amp.push_back(amplitude_error(r));
      phase.push_back(phase_error(r));
    }
  if (h.size() < 2) return;
  s.order_row("amplitude error order (R series" + which + ")", biofsi::validation::observed_order(h, amp), 0.8);
  s.order_row("phase error order (R series" + which + ")", biofsi::validation::observed_order(h, phase), 0.8);
}

// Error series e(R) = C / R extrapolated from the two finest resolutions (p = 1).
double first_order_limit(double R1, double v1, double R2, double v2) { return (R2 * v2 - R1 * v1) / (R2 - R1); }

}  // namespace

int main(int argc, char** argv) {
  Summary summary("sphere", biofsi::validation::parse_options(argc, argv));
  const bool quick = summary.quick();
  const Reference reference = read_reference();
  summary.error_row("reference file vs formula (max |dC_D|)", reference.deviation_from_formula(), 0,
                    reference.deviation_from_formula(), 1e-8);

  // The calibration's drag law against Zick & Homsy's (1982, J. Fluid Mech. 115, 13, Table 2)
  // simple cubic array: K = 2.008 at c = 0.027, 2.810 at c = 0.064 (the box L = 4R).
  for (const auto& [c, k] : {std::pair{0.027, 2.008}, std::pair{0.064, 2.810}})
    summary.error_row("cubic array drag factor K(c=" + std::to_string(c).substr(0, 5) + ") vs Zick-Homsy",
                      cubic_array_drag_factor(c), k, std::abs(cubic_array_drag_factor(c) - k) / k, 1e-3);

  std::vector<int> radii = quick ? std::vector<int>{4, 6} : std::vector<int>{4, 6, 8, 10};
  if (const char* env = std::getenv("BIOFSI_SPHERE_RADII"); env && !quick) radii = parse_radii(env);

  // The thesis method: the points on the nominal radius R.
  std::vector<Result> series;
  for (int R : radii) {
    series.push_back(run_case(R, 4, 40, quick));
    report(summary, series.back());
    summary.info_row("curve rms deviation/amplitude " + label(series.back()),
                     curve_deviation(series.back(), reference));
  }
  report_orders(summary, series, "");

  // The calibrated sphere: the points retracted by the excess of the steady-array hydrodynamic
  // radius at each R (hydrodynamic_radius.hpp), so that the sphere acts as one of radius R.
  std::vector<Result> calibrated;
  for (int R : radii) {
    const double excess = calibrate(summary, R, 0).excess;
    if (!quick) {
      // The retracted points' own hydrodynamic radius: one calibration step must remove at
      // least 90 % of the excess (moving the points changes their spacing, so the residual is
      // not exactly 0; measured 7 % of it at R = 4, 1 % at R = 10).
      const HydrodynamicRadius again = calibrate(summary, R, excess);
      summary.error_row("steady array |R_h - R| after / before retraction R=" + std::to_string(R), again.excess, 0,
                        std::abs(again.excess) / excess, 0.1);
    }
    calibrated.push_back(run_case(R, 4, 40, quick, excess));
    report(summary, calibrated.back());
  }
  report_orders(summary, calibrated, " retracted", 6);

  const Result& finest = series.back();
  summary.info_row("IB seconds per step (finest)", finest.ib_per_step);
  summary.info_row("fluid seconds per step (finest)", finest.fluid_per_step);
  summary.info_row("IB microseconds per point per step (finest)", 1e6 * finest.ib_per_step / finest.points);
  summary.info_row("fluid MLUPS (finest)", double(finest.cells) / finest.fluid_per_step * 1e-6);
  summary.info_row("OpenMP threads", omp_get_max_threads());

  std::vector<Result> extra;
  if (!quick) {
    const Result& coarse = series[series.size() - 2];
    const double R1 = coarse.c.radius, R2 = finest.c.radius;
    const double A = first_order_limit(R1, coarse.fit.amplitude, R2, finest.fit.amplitude);
    const double phi = first_order_limit(R1, coarse.fit.lead_deg, R2, finest.fit.lead_deg);
    summary.error_row("amplitude R->inf (first-order extrapolation)", A, stokes_amplitude,
                      std::abs(A - stokes_amplitude) / stokes_amplitude, 0.05);
    summary.error_row("phase lead deg R->inf (first-order extrapolation)", phi, stokes_lead_deg,
                      std::abs(phi - stokes_lead_deg), 5.0);
    // The calibrated sphere at the finest R in a wider box (walls at 6R instead of 4R; 1.9e6
    // cells at R = 10): the 5 % / 5 deg target, and the box part of what remains.
    const Result& cal = calibrated.back();
    extra.push_back(run_case(cal.c.radius, 6, 40, quick, cal.c.retraction));
    const Result& wide = extra.back();
    report(summary, wide);
    summary.error_row("amplitude retracted, finest R, b=6R (target)", wide.fit.amplitude, stokes_amplitude,
                      amplitude_error(wide), 0.05, wide.seconds);
    summary.error_row("phase lead deg retracted, finest R, b=6R (target)", wide.fit.lead_deg, stokes_lead_deg,
                      phase_error(wide), 5.0);
    summary.info_row("box effect dA/A retracted (b=6R vs 4R, finest R)",
                     (wide.fit.amplitude - cal.fit.amplitude) / wide.fit.amplitude);
    summary.info_row("box effect dphase deg retracted (b=6R vs 4R, finest R)", wide.fit.lead_deg - cal.fit.lead_deg);
    // Finite Re on the calibrated sphere at the second finest R: Re = 4 (same nu and w, U_m ten
    // times smaller), the part of the difference that Mei's (1994) finite-Re drag explains.
    const Result& at40 = calibrated[calibrated.size() - 2];
    extra.push_back(run_case(at40.c.radius, 4, 4, quick, at40.c.retraction));
    const Result& slow = extra.back();
    report(summary, slow);
    summary.info_row("finite-Re effect dA/A retracted (Re=40 vs 4, second finest R)",
                     (at40.fit.amplitude - slow.fit.amplitude) / slow.fit.amplitude);
    summary.info_row("finite-Re effect dphase deg retracted (Re=40 vs 4, second finest R)",
                     at40.fit.lead_deg - slow.fit.lead_deg);
  }
  series.insert(series.end(), calibrated.begin(), calibrated.end());
  series.insert(series.end(), extra.begin(), extra.end());
  write_curves(summary.options().out_dir, series, reference);
  return summary.finish();
}
