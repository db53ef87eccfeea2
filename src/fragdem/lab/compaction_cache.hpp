// A file cache of compacted assemblies (lab/compacted_assembly.hpp): the compaction of a large
// specimen takes minutes and its result depends only on the CompactionSpec, so a sweep over
// bond properties (seed sec. 6.5: alpha, aggregate strength, three seeds) compacts each box
// once.  The file name carries a hash of every spec field that changes the result; the file
// repeats the full key, so a hash collision reads as a miss, never as a wrong assembly.
// Plain text, 17 significant digits: the cached assembly is bit-identical to a fresh one.
#pragma once
#include <optional>
#include <string>

#include "fragdem/lab/compacted_assembly.hpp"

namespace fragdem::lab {

// The key: every field of the spec that the result depends on, as text.
std::string compaction_key(const CompactionSpec& spec);

// The cached assembly for `spec` in `dir`, if present and complete.
std::optional<CompactedAssembly> load_compaction(const std::string& dir,
                                                 const CompactionSpec& spec);
// Stores it (atomically: a killed run leaves no partial file).
void store_compaction(const std::string& dir, const CompactionSpec& spec,
                      const CompactedAssembly& a);

// Held around the lookup, and on a miss the compaction and store, of one box: a second run of
// the same box (the two jobs of a sweep over bond properties start together on an empty cache)
// waits for the first one's result instead of compacting the box again, ~35 minutes at the
// seed's size.  An advisory flock(2) on DIR/compaction_<hash>.lock, which the kernel drops when
// its holder exits or is killed, so no stale lock survives a crash.  Runs of other boxes do not
// wait.  While waiting it polls the stop request (core/stop_request.hpp), so Ctrl-C still ends
// the run.
class CompactionLock {
 public:
  CompactionLock(const std::string& dir, const CompactionSpec& spec);
  ~CompactionLock();
  CompactionLock(const CompactionLock&) = delete;
  CompactionLock& operator=(const CompactionLock&) = delete;
  // Whether the lock was held by another run when this one asked for it.
  bool waited() const { return waited_; }

 private:
  int fd_ = -1;
  bool waited_ = false;
};

}  // namespace fragdem::lab
