#include "adhesion/model.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "adhesion/random.hpp"
#include "adhesion/rates.hpp"

namespace biofsi::adhesion {

namespace {

const AdhesionParameters& validated(const AdhesionParameters& p) {
  p.validate();
  return p;
}

void require_index(int i, int count, const char* what) {
  if (i < 0 || i >= count) {
    std::ostringstream s;
    s << "adhesion: " << what << " index = " << i << " is outside the allowed range [0, " << count - 1 << "]";
    throw std::invalid_argument(s.str());
  }
}

}  // namespace

AdhesionModel::AdhesionModel(const AdhesionParameters& parameters, int receptor_count, const Eigen::Matrix3Xd& ligands,
                             const Vec3& periods)
    : parameters_(validated(parameters)), grid_(ligands, parameters.d_on, periods),
      ligand_of_(std::max(receptor_count, 0), -1), receptor_of_(ligands.cols(), -1) {
  if (receptor_count < 0)
    throw std::invalid_argument("adhesion: receptor_count = " + std::to_string(receptor_count) +
                                " is outside the allowed range [0, inf)");
}

void AdhesionModel::require_receptors(const Eigen::Matrix3Xd& receptors) const {
  if (receptors.cols() != receptor_count())
    throw std::invalid_argument("adhesion: receptor positions have " + std::to_string(receptors.cols()) +
                                " columns, expected " + std::to_string(receptor_count()));
}

Vec3 AdhesionModel::bond_vector(const Bond& b, const Eigen::Matrix3Xd& receptors) const {
  return grid_.separation(receptors.col(b.receptor), ligands().col(b.ligand));
}

void AdhesionModel::form_bond(int receptor, int ligand, long step) {
  require_index(receptor, receptor_count(), "receptor");
  require_index(ligand, ligand_count(), "ligand");
  if (ligand_of_[receptor] >= 0 || receptor_of_[ligand] >= 0)
    throw std::invalid_argument("adhesion: receptor " + std::to_string(receptor) + " or ligand " +
                                std::to_string(ligand) + " is already bound");
  const Bond b{receptor, ligand, step};
  bonds_.insert(std::upper_bound(bonds_.begin(), bonds_.end(), b,
                                 [](const Bond& x, const Bond& y) { return x.receptor < y.receptor; }),
                b);
  ligand_of_[receptor] = ligand;
  receptor_of_[ligand] = receptor;
}

std::vector<Rupture> AdhesionModel::decide_ruptures(const Eigen::Matrix3Xd& receptors, long step) const {
  std::vector<Rupture> out;
  for (const Bond& b : bonds_) {
    const double length = bond_vector(b, receptors).norm();
    // eq. 90: certain beyond d_off, else with probability 1 - exp(-k_off dt).
    const double xi = uniform01(parameters_.seed, step, b.receptor, b.ligand, Event::rupture);
    if (length >= parameters_.d_off || xi < off_probability(parameters_, length)) out.push_back({b, step, length});
  }
  return out;
}

void AdhesionModel::candidates_of(int receptor, const Vec3& x, long step, std::vector<Candidate>& out) const {
  grid_.for_each_within(x, [&](int ligand, const Vec3&, double length) {
    if (receptor_of_[ligand] >= 0) return;                    // only free ligands (section 2.8)
    const double p_on = on_probability(parameters_, length);  // eq. 89
    if (p_on <= 0.0) return;
    const double xi = uniform01(parameters_.seed, step, receptor, ligand, Event::formation);
    if (xi < p_on) out.push_back({xi / p_on, receptor, ligand});
  });
}

std::vector<AdhesionModel::Candidate> AdhesionModel::formation_candidates(const Eigen::Matrix3Xd& receptors,
                                                                          long step) const {
  std::vector<int> free;
  for (int r = 0; r < receptor_count(); ++r)
    if (ligand_of_[r] < 0) free.push_back(r);
  std::vector<Candidate> all;
  const int n = static_cast<int>(free.size());
#pragma omp parallel if (n >= parallel_threshold_)
  {
    std::vector<Candidate> mine;
#pragma omp for schedule(static) nowait
    for (int k = 0; k < n; ++k) candidates_of(free[k], receptors.col(free[k]), step, mine);
#pragma omp critical(adhesion_candidates)
    all.insert(all.end(), mine.begin(), mine.end());
  }
  // The merge order depends on the threads; sorting by (priority, ids) removes that.
  std::sort(all.begin(), all.end(), [](const Candidate& a, const Candidate& b) {
    return std::tie(a.priority, a.receptor, a.ligand) < std::tie(b.priority, b.receptor, b.ligand);
  });
  return all;
}

StepEvents AdhesionModel::step(const Eigen::Matrix3Xd& receptors, long step) {
  require_receptors(receptors);
  StepEvents events;
  events.ruptured = decide_ruptures(receptors, step);
  const std::vector<Candidate> candidates = formation_candidates(receptors, step);
  // Apply: ruptured bonds go; their ends stay unavailable for formation in this step
  // because candidates were only taken among the ends free at the start of the step.
  for (const Rupture& r : events.ruptured) {
    ligand_of_[r.bond.receptor] = -1;
    receptor_of_[r.bond.ligand] = -1;
  }
  if (!events.ruptured.empty())
    std::erase_if(bonds_, [&](const Bond& b) { return ligand_of_[b.receptor] != b.ligand; });
  for (const Candidate& c : candidates) {
    if (ligand_of_[c.receptor] >= 0 || receptor_of_[c.ligand] >= 0) continue;
    ligand_of_[c.receptor] = c.ligand;
    receptor_of_[c.ligand] = c.receptor;
    events.formed.push_back({c.receptor, c.ligand, step});
  }
  if (!events.formed.empty()) {
    bonds_.insert(bonds_.end(), events.formed.begin(), events.formed.end());
    std::sort(bonds_.begin(), bonds_.end(), [](const Bond& a, const Bond& b) { return a.receptor < b.receptor; });
  }
  return events;
}

void AdhesionModel::add_forces(const Eigen::Matrix3Xd& receptors, Eigen::Matrix3Xd& receptor_forces,
                               Eigen::Matrix3Xd* ligand_forces) const {
  require_receptors(receptors);
  if (receptor_forces.cols() != receptor_count())
    throw std::invalid_argument("adhesion: receptor_forces must have receptor_count columns");
  if (ligand_forces && ligand_forces->cols() != ligand_count())
    throw std::invalid_argument("adhesion: ligand_forces must have ligand_count columns");
  for (const Bond& b : bonds_) {
    const Vec3 f = bond_force_on_receptor(parameters_, bond_vector(b, receptors));  // eq. 93
    receptor_forces.col(b.receptor) += f;
    if (ligand_forces) ligand_forces->col(b.ligand) -= f;
  }
}

double AdhesionModel::energy(const Eigen::Matrix3Xd& receptors) const {
  require_receptors(receptors);
  double e = 0.0;
  for (const Bond& b : bonds_) e += bond_energy(parameters_, bond_vector(b, receptors).norm());
  return e;
}

}  // namespace biofsi::adhesion
