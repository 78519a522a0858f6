#include "ctc/transit_samplers.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace biofsi::ctc {

namespace {

constexpr double site_gap = 9.0;  // formations further apart along the centreline (one d_c) are separate sites

// Clusters of formation arclengths (sorted, periodic over the centreline length L).
void formation_sites(std::vector<double> s, double L, TransitSummary& out) {
  if (s.empty()) return;
  std::sort(s.begin(), s.end());
  std::vector<std::vector<double>> sites{{s[0]}};
  for (std::size_t k = 1; k < s.size(); ++k) {
    if (s[k] - s[k - 1] > site_gap) sites.emplace_back();
    sites.back().push_back(s[k]);
  }
  if (sites.size() > 1 && s.front() + L - s.back() <= site_gap) {  // the seam joins the first and last
    for (double v : sites.front()) sites.back().push_back(v + L);
    sites.erase(sites.begin());
  }
  out.formation_sites = static_cast<int>(sites.size());
  const auto& hot =
      *std::max_element(sites.begin(), sites.end(), [](const auto& a, const auto& b) { return a.size() < b.size(); });
  double mean = 0;
  for (double v : hot) mean += v;
  mean /= static_cast<double>(hot.size());
  out.hotspot_arclength = mean - L * std::floor(mean / L);
}

}  // namespace

CellState cell_state_now(const CtcSystem& system) {
  alignas(16) const CellState c = system.cell_state();
  CellState copy;
  copy = c;
  return copy;
}

TransitSampler::TransitSampler(const CtcSystem& system) : system_(system), initial_(cell_state_now(system)) {}

void TransitSampler::count_step() {
  const int substeps = system_.fluid().last_fast_substeps();
  interval_substeps_ = std::max(interval_substeps_, substeps);
  substep_sum_ += substeps;
  if (!system_.adhesion()) {
    ++steps_with_[0];
    return;
  }
  const int b = system_.bonds().bond_count();
  ++steps_with_[b];
  bond_steps_ += b;
  max_bonds_ = std::max(max_bonds_, b);
  for (const auto& bond : system_.last_events().formed)
    formation_arclengths_.push_back(system_.ligand_arclength(bond.ligand));
}

CellSample TransitSampler::sample(const CellState& c) {
  CellSample s;
  s.cell = c;
  s.axis_offset = system_.axis_offset(c.centre);
  s.bonds = system_.adhesion() ? system_.bonds().bond_count() : 0;
  s.leaked = system_.leaked_particles();
  s.contact = system_.wall_contact(system_.parameters().bonds.d_on);
  s.interval_substeps = std::exchange(interval_substeps_, 0);
  s.area_ratio = c.area / initial_.area;
  s.volume_ratio = c.volume / initial_.volume;
  max_area_expansion_ = std::max(max_area_expansion_, s.area_ratio - 1.0);
  min_volume_ratio_ = std::min(min_volume_ratio_, s.volume_ratio);
  max_leaks_ = std::max(max_leaks_, static_cast<int>(s.leaked.size()));
  max_height_ = std::max(max_height_, c.centre.z());
  max_axis_offset_ = std::max(max_axis_offset_, s.axis_offset);
  max_contact_area_ = std::max(max_contact_area_, s.contact.area);
  return s;
}

void TransitSampler::summarise(TransitSummary& out) const {
  out.mean_bonds = bond_steps_ / double(out.steps);
  out.max_bonds = max_bonds_;
  out.mean_substeps = substep_sum_ / double(out.steps);
  out.max_substeps = system_.fluid().most_fast_substeps();
  out.bonds_formed = static_cast<long>(formation_arclengths_.size());
  formation_sites(formation_arclengths_, system_.vessel().centreline_length(), out);
  out.max_area_expansion = max_area_expansion_;
  out.min_volume_ratio = min_volume_ratio_;
  out.max_leaks = max_leaks_;
  out.max_height = max_height_;
  out.max_axis_offset = max_axis_offset_;
  out.max_contact_area = max_contact_area_;
  out.membrane_contacts = system_.membrane_contacts();
  out.pinned = system_.pinned_particles();
  out.squeezed = system_.squeezed_particles();
}

}  // namespace biofsi::ctc
