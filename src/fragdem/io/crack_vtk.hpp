// Broken bonds as a VTK point set (legacy ASCII PolyData, one vertex per break), for crack maps
// in ParaView: point data mode (1 tensile, 0 shear), type (the [[bond_type]] index), time [s]
// and step of the break.  Written atomically.
#pragma once
#include <string>
#include <vector>

#include "fragdem/world/bond_store.hpp"

namespace fragdem::io {

void write_crack_points_vtk(const std::string& path, const std::vector<world::BondBreak>& breaks);

}  // namespace fragdem::io
