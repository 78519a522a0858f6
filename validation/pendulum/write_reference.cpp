// Writes reference-data/pendulum_tip_series.csv: the analytic tip series (eq. 96 with its time
// factor restored, INTERPRETATIONS.md: Pendulum: eq. 96 time factor) at the sample times of
// validate_pendulum.
//   pendulum_write_reference [PATH]   (default: <source>/reference-data/pendulum_tip_series.csv)
#include <cstdio>
#include <string>

#include "pendulum_case.hpp"
#include "structure/hanging_chain.hpp"

int main(int argc, char** argv) {
  namespace pc = biofsi::validation::pendulum;
  const std::string path =
      argc > 1 ? argv[1] : std::string(BIOFSI_SOURCE_DIR) + "/reference-data/pendulum_tip_series.csv";
  const biofsi::structure::HangingChainSeries series(pc::length, pc::gravity, pc::small_angle);
  std::FILE* out = std::fopen(path.c_str(), "w");
  if (!out) {
    std::fprintf(stderr, "pendulum_write_reference: cannot write %s\n", path.c_str());
    return 1;
  }
  std::fprintf(out,
               "# source: thesis eq. 96 (small-angle swing of a hanging flexible rope, hinged top, "
               "free tip) with the time factor cos((z_i/2) sqrt(|g|/L) t) restored "
               "(reproductions/INTERPRETATIONS.md: Pendulum: eq. 96 time factor), computed with GSL "
               "(gsl_sf_bessel_zero_J0, J1, Jn) by "
               "validation/pendulum/write_reference.cpp; L = %g, |g| = %g, theta = %g, tip s = L, "
               "%zu terms (coefficients down to 1e-12 theta L)\n",
               pc::length, pc::gravity, pc::small_angle, series.terms());
  std::fprintf(out, "t,x_tip\n");
  for (double t : pc::sample_times(series.first_period()))
    std::fprintf(out, "%.4f,%.12e\n", t, series.tip_displacement(t));
  std::fclose(out);
  std::printf("wrote %s\n", path.c_str());
  return 0;
}
