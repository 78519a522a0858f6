#pragma once
// A warm start: one channel's state carried onto another channel of the same case at
// another resolution and/or tau, so that a fine run starts from a coarse run's periodic
// cycle instead of from rest (the approach to the periodic state costs most of a run's
// periods: 7-8 from rest, reproductions/chapter4/resolution/REPORT.md).
//   fluid     per target cell, the source's density, velocity and deviatoric stress
//             interpolated trilinearly at the same physical place (measured from the
//             cilium's base: both boxes are centred on it; periodic in x and y; in z the
//             velocity goes to 0 at the half-way wall, the stress and density are held
//             constant below the first node and above the last, the symmetry plane),
//             carried in SI and rebuilt as f_i = f_i^eq(rho, u) + f_i^neq with
//             f_i^neq = w_i Q_i:Pi / (2 c_s^4), Pi = -sigma / (1 - 1/(2 tau)) (eq. 46
//             inverted, with the target's local tau from the source's local viscosity);
//   filament  the source's positions and velocities as cubic splines of the arclength
//             (GSL), sampled at the target's points and walked out from the base at the
//             target's segment length, so the resampled cilium is inextensible as well;
//   phase     the caller starts the target at step 0 from a source at a whole number of
//             periods: sin(2 pi n / T) is 0 at both (cilium/study_setup.cpp does this).
// The reference (no-cilium) column is carried the same way.
#include "cilium/channel.hpp"

namespace biofsi::cilium {

// Throws std::invalid_argument when the two channels are not the same case (another
// box in L, another drive, with/without the cilium).
void warm_start(const CiliumChannel& source, CiliumChannel& target);

}  // namespace biofsi::cilium
