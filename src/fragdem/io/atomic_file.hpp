// Whole-file writes that never leave a half-written file behind: the content goes to a
// temporary file beside the target, which is then renamed over it.  rename() within one
// directory is atomic on POSIX, so a reader (ParaView, a plotting script, `fragdem resume`)
// sees either the old file or the new one, even if the run is killed mid-write.
#pragma once
#include <string>
#include <string_view>

namespace fragdem::io {

// Writes `content` to `path` atomically; creates missing parent directories.
// Throws std::runtime_error when the file cannot be written.
void write_file_atomic(const std::string& path, std::string_view content);

}  // namespace fragdem::io
