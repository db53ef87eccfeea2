#include "fragdem/io/vtk_writer.hpp"

#include <cstdint>
#include <string_view>

#include "fragdem/io/atomic_file.hpp"
#include "fragdem/io/number_format.hpp"

namespace fragdem::io {

namespace {

// One <DataArray> of `count` tuples of `components` values; `value(k)` gives value k of the
// flattened array.  Integers pass through append_number exactly (all are below 2^53).
template <class ValueAt>
void append_array(std::string& out, std::string_view type, std::string_view name, int components,
                  std::size_t count, ValueAt value) {
  out += "        <DataArray type=\"";
  out += type;
  out += "\" Name=\"";
  out += name;
  out += "\" NumberOfComponents=\"" + std::to_string(components) + "\" format=\"ascii\">\n";
  const std::size_t n = count * static_cast<std::size_t>(components);
  for (std::size_t k = 0; k < n; ++k) {
    // A line per tuple keeps the file readable; no indentation, which would add a third to
    // the size of scalar arrays.
    if (k) out += (k % components == 0) ? '\n' : ' ';
    append_number(out, static_cast<double>(value(k)));
  }
  out += "\n        </DataArray>\n";
}

template <class T>
void append_scalars(std::string& out, std::string_view type, std::string_view name,
                    const std::vector<T>& a) {
  append_array(out, type, name, 1, a.size(), [&](std::size_t k) { return a[k]; });
}

void append_vectors(std::string& out, std::string_view name, const std::vector<Vec3>& a) {
  append_array(out, "Float64", name, 3, a.size(), [&](std::size_t k) { return a[k / 3][k % 3]; });
}

// XML comments may not contain "--"; names are user text.
std::string comment_safe(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '-' && !out.empty() && out.back() == '-') out += ' ';
    out += c;
  }
  if (!out.empty() && out.back() == '-') out += ' ';
  return out;
}

constexpr std::string_view kHeader = "<?xml version=\"1.0\"?>\n";

}  // namespace

void write_particles_vtu(const std::string& path, const world::ParticleStore& p,
                         const std::vector<std::string>& material_names,
                         const std::vector<std::int32_t>& fragment) {
  const std::size_t n = p.size();
  std::string out(kHeader);
  for (std::size_t m = 0; m < material_names.size(); ++m) {
    out += "<!-- material " + std::to_string(m) + ": " + comment_safe(material_names[m]) + " -->\n";
  }
  out += "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  out += "  <UnstructuredGrid>\n";
  out += "    <Piece NumberOfPoints=\"" + std::to_string(n) + "\" NumberOfCells=\"" +
         std::to_string(n) + "\">\n";
  out += "      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  append_scalars(out, "UInt32", "id", p.id);
  append_scalars(out, "Float64", "radius", p.radius);
  append_vectors(out, "velocity", p.v);
  append_vectors(out, "angular_velocity", p.w);
  append_vectors(out, "force", p.f_contact);
  append_scalars(out, "Int32", "material", p.material);
  append_scalars(out, "Int32", "cluster", p.cluster);
  append_scalars(out, "Int32", "generation", p.generation);
  append_scalars(out, "UInt8", "fixed", p.fixed);
  if (fragment.size() == n) append_scalars(out, "Int32", "fragment", fragment);
  out += "      </PointData>\n      <Points>\n";
  append_vectors(out, "position", p.x);
  // One vertex cell per sphere: filters that work on cells (threshold, extract) then work on
  // particles too, and the "Point Gaussian" representation can draw spheres of `radius`.
  out += "      </Points>\n      <Cells>\n";
  append_array(out, "Int64", "connectivity", 1, n, [](std::size_t k) { return k; });
  append_array(out, "Int64", "offsets", 1, n, [](std::size_t k) { return k + 1; });
  append_array(out, "UInt8", "types", 1, n, [](std::size_t) { return 1; });  // VTK_VERTEX
  out += "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  write_file_atomic(path, out);
}

void write_walls_vtp(const std::string& path, const std::vector<world::Wall>& walls,
                     double plane_half_size) {
  const WallMesh mesh = build_wall_mesh(walls, plane_half_size);
  const std::size_t cells = mesh.offsets.size();
  std::string out(kHeader);
  for (std::size_t k = 0; k < walls.size(); ++k) {
    out += "<!-- wall " + std::to_string(k) + ": " + comment_safe(walls[k].name) + " -->\n";
  }
  out += "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  out += "  <PolyData>\n";
  out += "    <Piece NumberOfPoints=\"" + std::to_string(mesh.points.size()) +
         "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" +
         std::to_string(cells) + "\">\n";
  out += "      <CellData Scalars=\"wall\" Vectors=\"force\">\n";
  append_scalars(out, "Int32", "wall", mesh.wall_of_cell);
  const auto& w = mesh.wall_of_cell;
  append_array(out, "Float64", "force", 3, cells,
               [&](std::size_t k) { return walls[w[k / 3]].force[k % 3]; });
  append_array(out, "Float64", "velocity", 3, cells,
               [&](std::size_t k) { return walls[w[k / 3]].velocity[k % 3]; });
  out += "      </CellData>\n      <Points>\n";
  append_vectors(out, "position", mesh.points);
  out += "      </Points>\n      <Polys>\n";
  append_scalars(out, "Int64", "connectivity", mesh.connectivity);
  append_scalars(out, "Int64", "offsets", mesh.offsets);
  out += "      </Polys>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  write_file_atomic(path, out);
}

}  // namespace fragdem::io
