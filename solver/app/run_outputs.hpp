#pragma once
// What a run writes into its run directory (the time loop says when):
//   probes.csv      step, then rho ux uy uz of every probe (output.probes)
//   wall_shear.csv  step, mean wall shear of zmin and zmax (output.wall_shear)
//   fields/fluid_<step>.vti + fluid.pvd   rho, velocity (and tau if power-law)
//   profile.csv     z, ux, uy, uz, rho, tau of one column at the end (output.profile)
// CSV rows are flushed as they are written; every VTK file and the .pvd are
// written atomically, so a run that stops keeps a readable series.
#include <memory>
#include <optional>

#include "app/fluid_case.hpp"
#include "flow/fluid.hpp"
#include "io/csv_writer.hpp"
#include "io/run_directory.hpp"
#include "io/vtk.hpp"

namespace biofsi::app {

class RunOutputs {
public:
  // Opens the CSV files (headers only) in `run`.
  RunOutputs(const io::RunDirectory& run, const FluidCase& c);

  void sample(const flow::Fluid& fluid);       // one CSV row each (probes, wall shear)
  void write_field(const flow::Fluid& fluid);  // one .vti and its .pvd entry
  void write_profile(const flow::Fluid& fluid) const;

  std::optional<long> last_field_step() const { return last_field_step_; }
  std::filesystem::path last_field_file() const { return last_field_file_; }

private:
  std::filesystem::path root_;
  const FluidCase& case_;
  std::unique_ptr<io::CsvWriter> probes_, wall_shear_;
  io::PvdCollection pvd_;
  std::optional<long> last_field_step_;
  std::filesystem::path last_field_file_;
};

}  // namespace biofsi::app
