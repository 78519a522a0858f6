#pragma once
// The chapter-6 system: the DPD fluid in the vessel (frozen wall layer + bounce-back, body
// force f/n per particle along the centreline), the CTC membrane on its own DPD particles
// with plasma and cytoplasm kept apart (MembraneSweep: continuous collision), and the receptor-ligand
// bonds (adhesion::AdhesionModel), advanced together: one DPD step (membrane and bond
// forces through the force hook) then one Monte Carlo step of the bonds.
//
// Coordinates: the DPD box is [0, L) with the vessel shifted into it; every reported position
// is in the thesis's frame, with O (the lower wall at the start of the inlet) at the origin.
#include <iosfwd>
#include <memory>
#include <vector>

#include "adhesion/model.hpp"
#include "ctc/membrane_surface.hpp"
#include "ctc/membrane_sweep.hpp"
#include "ctc/parameters.hpp"
#include "ctc/vessel_wall.hpp"
#include "dpd/simulation.hpp"
#include "membrane/membrane.hpp"

namespace biofsi::ctc {

enum ParticleType : int { plasma = 0, wall = 1, cytoplasm = 2, vertex = 3, type_count = 4 };

struct CellState {
  Vec3 centre;           // centroid of the membrane vertices, thesis frame, unwrapped along y
  Vec3 velocity;         // mean vertex velocity
  double area = 0;       // membrane area
  double volume = 0;     // enclosed volume
  double travelled = 0;  // centre displacement along y since the release
};

class CtcSystem {
public:
  explicit CtcSystem(const CtcParameters& parameters);

  void step();
  long step_count() const { return sim_->step_count(); }
  double time() const { return sim_->time(); }

  CellState cell_state() const;
  // Adds v to the velocity of the cell: its vertices and its cytoplasm (an impact set up
  // at a given speed, as the stress tests do).
  void launch_cell(const Vec3& v);
  // Membrane contacts of fluid particles so far (each a bounce-back), those of them that hit
  // max_contacts in one step and rode with the membrane instead (should be 0), and the
  // steps in which a particle squeezed between the membrane and the wall rode with the
  // membrane (see bounce_off_membrane).
  long membrane_contacts() const { return contacts_; }
  long pinned_particles() const { return pinned_; }
  long squeezed_particles() const { return squeezed_; }
  // Plasma particles inside the membrane plus cytoplasm particles outside it, by the exact
  // ray parity of MembraneSurface::inside (0 by construction of MembraneSweep).
  int leaks() const { return static_cast<int>(leaked_particles().size()); }
  struct Leak {
    Vec3 position;             // thesis frame, the image nearest the cell
    int type;                  // plasma or cytoplasm
    double membrane_distance;  // signed distance from the membrane (NaN: none within reach)
    double wall_distance;      // signed distance from the vessel wall (phi)
  };
  std::vector<Leak> leaked_particles() const;
  // The cell-wall contact (thesis Fig. 6.2 highlights it): how much of the membrane lies
  // within `reach` of the wall, and how many receptors could bind (within d_on, unbonded).
  struct WallContact {
    double area = 0;          // vertex areas (barycentric) of the vertices within reach
    int free_receptors = 0;   // unbonded receptors within d_on of the wall
    double min_distance = 0;  // smallest vertex distance from the wall
  };
  WallContact wall_contact(double reach) const;
  // Each vertex's distance from the wall (-phi: positive in the fluid).
  Eigen::VectorXd vertex_wall_distances() const;
  // Membrane vertices in the thesis frame (unwrapped) and their velocities.
  Eigen::Matrix3Xd vertex_positions() const;
  Eigen::Matrix3Xd vertex_velocities() const;
  const membrane::Membrane& membrane() const { return *membrane_; }
  const std::vector<int>& receptor_vertices() const { return receptors_; }

  bool adhesion() const { return bonds_ != nullptr; }
  const adhesion::AdhesionModel& bonds() const { return *bonds_; }  // requires adhesion()
  const adhesion::StepEvents& last_events() const { return events_; }
  // A ligand's position in the thesis frame and the centreline arclength nearest to it.
  Vec3 ligand_position(int ligand) const;
  double ligand_arclength(int ligand) const;
  // A box position (as the particles hold it) in the thesis frame.
  Vec3 to_thesis(const Vec3& box_position) const { return box_position - origin_; }
  // Distance of a point (thesis frame) from the vessel's centreline.
  double axis_offset(const Vec3& point) const;

  const geometry::Vessel& vessel() const { return wall_->vessel(); }
  const CtcParameters& parameters() const { return p_; }
  const dpd::Simulation& fluid() const { return *sim_; }
  std::size_t particle_count() const { return sim_->particles().size(); }
  double period() const { return vessel().period_length(); }
  // One period as the transit length (times run.transit_fraction).
  double transit_length() const { return p_.run.transit_fraction * period(); }

private:
  friend void save_state(std::ostream& out, const CtcSystem& system);  // transit_state.hpp
  friend void load_state(std::istream& in, CtcSystem& system);
  // Column k: the position or velocity (field) of vertex k's particle; index from index_by_id.
  Eigen::Matrix3Xd vertex_columns(const dpd::Particles& p, const std::vector<std::uint32_t>& index,
                                  Vec3 (dpd::Particles::*field)(std::size_t) const) const;
  Eigen::Matrix3Xd unwrapped_vertices(const dpd::Particles& p, const std::vector<std::uint32_t>& index) const;
  // The membrane's and the bonds' forces on the vertices (sub-cycled: dpd::Simulation::set_fast_forces).
  void cell_forces(const Eigen::Matrix3Xd& wrapped, Eigen::Matrix3Xd& f);
  // An upper bound of the highest frequency of those forces (springs and bonds) at wrapped.
  double cell_force_frequency(const Eigen::Matrix3Xd& wrapped) const;
  Eigen::Matrix3Xd unwrapped(const Eigen::Matrix3Xd& wrapped) const;
  void bounce_off_membrane(const dpd::Particles& p, std::vector<dpd::Simulation::Bounce>& out);
  // A particle whose bounce off the membrane leaves it closer to the vessel wall than it
  // then moves in one step (gap < |v'| dt) is squeezed in a membrane-wall gap that the step
  // does not resolve. Bounced back by both surfaces at every step, it would gain twice
  // their relative velocity per step (the membrane sliding along the no-slip wall): found
  // as the speed watchdog's stop at the f = 45 transit's first wall impact, at dt and dt/4
  // alike. It rides with the membrane instead (MembraneSweep::Path::ride): the no-slip
  // condition of the membrane, without the pumping.
  bool squeezed_against_wall(const MembraneSweep::Path& path, const Vec3& velocity) const;

  CtcParameters p_;
  Vec3 origin_;  // O in box coordinates
  std::shared_ptr<const VesselWall> wall_;
  std::unique_ptr<dpd::Simulation> sim_;
  std::unique_ptr<membrane::Membrane> membrane_;
  std::vector<std::uint32_t> vertex_ids_;
  std::vector<int> receptors_;
  MembraneSurface surface_;
  MembraneSweep sweep_;
  long contacts_ = 0, pinned_ = 0, squeezed_ = 0;
  std::unique_ptr<adhesion::AdhesionModel> bonds_;
  adhesion::StepEvents events_;
  Vec3 release_centre_;  // thesis frame
  // Vertex 0 followed continuously (box coordinates, not wrapped): every vertex is unwrapped
  // as its minimum image from it, so the cell never splits across the periodic seam.
  Vec3 anchor_;
};

}  // namespace biofsi::ctc
