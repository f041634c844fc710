// Writing result files without leaving half of one behind: shared by the
// OpenCV edge (host/cli) and the board tool (host/board).
#pragma once

#include <stdexcept>
#include <string>

namespace elas {

// Errors about a file: the message names the file and the reason.
class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes the bytes to a temporary name beside `path`, then renames it: a
// failed write leaves nothing under `path`. FileError naming it otherwise.
void write_file_atomic(const std::string& path, const std::string& bytes);
// Text files, the same way.
inline void write_text(const std::string& path, const std::string& text) { write_file_atomic(path, text); }
// Creates the directory (and parents); throws FileError naming it.
void make_dirs(const std::string& dir);

}  // namespace elas
