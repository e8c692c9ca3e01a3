#pragma once
/// \file atomic_output_dir.h
/// \brief An output directory written atomically: every run folder, and the merge's output.

#include <string>

namespace episervo {
namespace app {

/// A directory written atomically: everything goes into a temporary sibling
/// (`DIR.tmp-XXXXXXXX`), and commit() renames it to DIR (replacing an older DIR).
/// If commit() is never called, the destructor removes the temporary directory,
/// so a failed run leaves nothing half-written in DIR.
class AtomicOutputDir {
public:
  /// Creates the temporary directory; throws io::InputError (key `--out`) if the
  /// parent of `final_dir` cannot be created or written.
  explicit AtomicOutputDir(std::string final_dir);
  ~AtomicOutputDir();
  AtomicOutputDir(const AtomicOutputDir&) = delete;
  AtomicOutputDir& operator=(const AtomicOutputDir&) = delete;

  /// Path of a file inside the temporary directory.
  std::string file(const std::string& name) const;
  const std::string& tempPath() const { return temp_; }
  const std::string& finalPath() const { return final_; }
  /// Moves the temporary directory into place.
  void commit();

private:
  std::string final_;
  std::string temp_;
  bool committed_ = false;
};

}  // namespace app
}  // namespace episervo
