// VTK XML snapshots for ParaView: particles as an UnstructuredGrid (.vtu) of vertex cells,
// walls as PolyData (.vtp).  The encoding is ASCII with every number in its shortest exact
// form: slower and larger than binary, but readable by every VTK/ParaView version, easy to
// check by eye and to parse back in tests.  Each file is written atomically (temp + rename),
// so ParaView never opens a half-written snapshot.  snapshots.pvd is kept by PvdSeries.
//
// Particle point data: id (stable id), radius [m], velocity [m/s], angular_velocity
// [rad/s], force (contact force, N), material (index; names listed in a comment and in
// run.json), cluster (-1 = none), generation, fixed (0/1), and for bonded runs fragment (the
// label of the particle's bonded fragment, 0 = the largest).
// Wall cell data: wall (index in the scenario's wall list), force (exerted by the particles
// on the wall, N), velocity [m/s].
#pragma once
#include <string>
#include <vector>

#include "fragdem/io/pvd_series.hpp"
#include "fragdem/io/wall_mesh.hpp"
#include "fragdem/world/particle_store.hpp"
#include "fragdem/world/wall.hpp"

namespace fragdem::io {

// Throws std::runtime_error when the file cannot be written.
void write_particles_vtu(const std::string& path, const world::ParticleStore& particles,
                         const std::vector<std::string>& material_names,
                         const std::vector<std::int32_t>& fragment = {});

// `plane_half_size` [m]: half the side of the square drawn for each plane wall; see
// plane_patch_half_size() for one that covers the particles.
void write_walls_vtp(const std::string& path, const std::vector<world::Wall>& walls,
                     double plane_half_size);

}  // namespace fragdem::io
