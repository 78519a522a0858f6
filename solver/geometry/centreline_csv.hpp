#pragma once
// The centreline of a vessel as a CSV table, for paper-figures/vessel_centreline.py.
#include <string>

#include "geometry/vessel.hpp"

namespace biofsi::geometry {

// Writes one period of the centreline sampled every `spacing` (and at its end) to `path`:
// a '# source:' comment line, then the columns
//   s,x,y,z,tx,ty,tz,nx,ny,nz,curvature,radius
// (t the unit tangent, n the in-plane normal plane_normal x t, radius the tube radius D/2),
// so that the walls in the centreline plane are the curves p +- radius n.
// Throws std::invalid_argument for spacing <= 0 and std::runtime_error if the file cannot
// be written.
void write_centreline_csv(const Vessel& vessel, const std::string& path, double spacing = 0.25);

}  // namespace biofsi::geometry
