#pragma once
// Writing a whole file so that a reader (or a crash) never sees half of it: the data goes to
// path + ".tmp", is fsync'ed, renamed over path (rename(2) is atomic within a file system), and
// the folder is fsync'ed so the rename itself survives a power cut. Internal to the library.
#include <string>

namespace walkmate::core {

/// Replaces path's content with data. Throws InputError (file = the path that failed: the
/// temporary file or the target, reason = what failed and strerror) and leaves path untouched
/// (no temporary file behind) when anything fails.
void write_file_atomically(const std::string& path, const std::string& data);

}  // namespace walkmate::core
