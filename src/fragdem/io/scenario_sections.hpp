// Internal to the scenario reader: one function per top-level section, all reporting into the
// same IssueCollector so that every problem of a file is listed at once.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "fragdem/io/scenario.hpp"
#include "fragdem/io/table_reader.hpp"

namespace fragdem::io {

// Names defined by one kind of entry (materials, walls, stages), for duplicate detection and
// for checking references to them.
class NameIndex {
 public:
  explicit NameIndex(std::string what) : what_(std::move(what)) {}
  // Records the name at r[key]; reports an empty or duplicate name.
  void add(const TableReader& r, std::string_view key, const std::string& name);
  [[nodiscard]] bool contains(const std::string& name) const;
  // Reports at r[key] when `name` is not defined; `note` is appended (e.g. a default's origin).
  bool check(const TableReader& r, std::string_view key, const std::string& name,
             const std::string& note = "") const;
  [[nodiscard]] std::string unknown_message(const std::string& name) const;
  [[nodiscard]] const std::vector<std::string>& names() const { return names_; }

 private:
  std::string what_;
  std::vector<std::string> names_;
  std::vector<SourcePosition> where_;
};

struct ReadContext {
  IssueCollector& issues;
  Scenario& scenario;
  std::filesystem::path base_dir;  // the scenario file's folder: relative paths start there
  NameIndex materials{"material"};
  NameIndex walls{"wall"};
  NameIndex stages{"stage"};
  NameIndex bond_types{"bond type"};
};

// The [[key]] entries of the document; reports a plain table or non-table elements.
std::vector<TableReader> entries(const TableReader& root, std::string_view key);

void read_run(const TableReader& root, ReadContext& c);
void read_materials(const TableReader& root, ReadContext& c);
void read_interactions(const TableReader& root, ReadContext& c);
void read_particles(const TableReader& root, ReadContext& c);
void read_generators(const TableReader& root, ReadContext& c);
// One [[generate]] kind = "random_fill" entry (read_random_fill.cpp).
void read_random_fill(const TableReader& r, ReadContext& c, const std::string& material);
// One [[generate]] kind = "bonded_specimen" entry (read_bonded_specimen.cpp).
void read_bonded_specimen(const TableReader& r, ReadContext& c, const std::string& material);
void read_walls(const TableReader& root, ReadContext& c);
void read_stages(const TableReader& root, ReadContext& c);
void read_output(const TableReader& root, ReadContext& c);
void read_bond_types(const TableReader& root, ReadContext& c);
void read_explicit_bonds(const TableReader& root, ReadContext& c);
void read_lab(const TableReader& root, ReadContext& c);
void read_breakage(const TableReader& root, ReadContext& c);

// Explicit particles overlapping each other or crossing a cylinder wall.
void check_particle_geometry(ReadContext& c);

}  // namespace fragdem::io
