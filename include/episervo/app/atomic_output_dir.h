#pragma once
/// \file atomic_output_dir.h
/// \brief The folders episervo writes, and the one rule that keeps it from touching anything else.
///
/// Every folder episervo writes (a run, a sweep, `reproduce`, a merge, a run's `plots/`) holds a
/// marker, `.episervo.json` (kFolderMarker): the kind of folder, the command line that wrote it,
/// the working folder, the version, and the files it wrote. A command writes only into a folder
/// that is
///  - absent, or empty, or
///  - marked by an earlier command of the same kind, and holding nothing but what its marker
///    lists (and folders with markers of their own, and empty folders);
/// anything else is bad input: io::InputError at the option that named the folder (exit status 2,
/// one line naming the folder and what to do). A file episervo did not write (a user's notes in an
/// old run folder) therefore makes the command refuse, so it is never replaced. `/`, the home
/// folder, the working folder and its ancestors are refused whatever they hold.

#include <string>
#include <vector>

namespace episervo {
namespace app {

/// The marker's file name, in every folder episervo writes.
constexpr const char* kFolderMarker = ".episervo.json";

/// The command line of this process, recorded in the markers (main() sets it; empty otherwise).
void setCommandLine(int argc, const char* const* argv);

/// The folder name made from free text (a scenario's or a sweep's `name`, the default output
/// folder `out/<name>`): every character but letters, digits, `-`, `_`, `.`, `+` and non-ASCII
/// (UTF-8) bytes becomes `_` (path separators, spaces, quotes, control characters, ...), runs of `_`
/// are collapsed, leading `.`, `-`, `_` and trailing `.`, `_` are dropped, and the result is cut to
/// 100 bytes (on a UTF-8 character boundary). `fig2 (a)` gives `fig2_a`, `../x` gives `x`.
/// \returns "" when nothing is left (`..`, `/`, `---`): the caller refuses the name.
std::string folderNameFrom(const std::string& text);

/// Throws io::InputError (file \p option, e.g. `--out`) unless a command of kind \p kind (`run`,
/// `sweep`, `reproduce`, `merge`, `plots`) may write the folder \p dir by the rule above.
void requireWritableFolder(const std::string& dir, const std::string& kind, const std::string& option);

/// A folder written atomically: everything goes into a temporary sibling (`DIR.tmp-XXXXXXXX`,
/// marked at once as a folder being written), and commit() lists what it holds into its marker
/// and renames it to DIR, replacing an older DIR of the same kind. If commit() is never called
/// (an error, an interruption), the destructor removes the temporary folder: DIR is left as it was.
class AtomicOutputDir {
public:
  /// Checks the rule for \p final_dir (requireWritableFolder()), then creates the temporary
  /// folder. \throws io::InputError (file \p option) when DIR may not be written or its parent
  /// cannot be created or written.
  AtomicOutputDir(std::string final_dir, std::string kind, std::string option = "--out");
  ~AtomicOutputDir();
  AtomicOutputDir(const AtomicOutputDir&) = delete;
  AtomicOutputDir& operator=(const AtomicOutputDir&) = delete;

  /// Path of a file inside the temporary directory.
  std::string file(const std::string& name) const;
  const std::string& tempPath() const { return temp_; }
  const std::string& finalPath() const { return final_; }
  /// Writes the marker's list of files and moves the temporary folder into place. DIR is checked
  /// again first: if something not episervo's appeared in it meanwhile, nothing is replaced, the
  /// new output is kept in the temporary folder and io::InputError says where.
  void commit();

private:
  std::string final_, kind_, option_;
  std::string temp_;
  bool committed_ = false, keep_ = false;
};

/// A folder written in place (a sweep's, which resumes): checked by the rule, created, and marked
/// with \p entries, the relative names it may hold (`name/` for a folder whose entries are checked
/// in turn; every `FILE` also owns `FILE.tmp`, io::writeTextFileAtomically()'s temporary).
/// \throws io::InputError (file \p option) as AtomicOutputDir does.
void prepareFolderInPlace(const std::string& dir, const std::string& kind, const std::vector<std::string>& entries,
                          const std::string& option = "--out");

}  // namespace app
}  // namespace episervo
