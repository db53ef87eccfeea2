// snapshots.pvd: the ParaView collection that lists every snapshot with its time, so that
// ParaView opens the whole run as one animated source.  Particles are part 0 and walls
// part 1 of each time step (ParaView groups the parts of one time into a multiblock).
// The file is rewritten atomically after every snapshot, so an interrupted run still has a
// valid series of the snapshots it finished.
#pragma once
#include <string>
#include <vector>

namespace fragdem::io {

class PvdSeries {
 public:
  struct Entry {
    double time;       // [s]
    int part;          // 0 particles, 1 walls
    std::string file;  // relative to the directory of the .pvd file
  };

  // An empty series for `path`; nothing is written until add().
  explicit PvdSeries(std::string path);

  // Continues the series in `path` after a resume: reads the entries fragdem wrote there and
  // keeps those at times <= `keep_until_time`.  A missing file gives an empty series.
  static PvdSeries resume(std::string path, double keep_until_time);

  // Adds one snapshot and rewrites the file.  File paths are given as the .pvd path is (both
  // relative to the working directory, or both absolute) and stored relative to the .pvd's
  // directory; an empty `walls_file` adds the particles only.  Entries at or after `time`
  // are replaced, so a series restarted from an earlier time never lists a time twice.
  void add(double time, const std::string& particles_file, const std::string& walls_file = "");

  void write() const;
  [[nodiscard]] const std::vector<Entry>& entries() const { return entries_; }
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::vector<Entry> entries_;
};

}  // namespace fragdem::io
