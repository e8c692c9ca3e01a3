/// \file atomic_output_dir.cpp
/// \brief The output folders' markers, the rule of what episervo may write,
/// atomic and in-place folders.
#include "episervo/app/atomic_output_dir.h"

#include <pwd.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <random>
#include <set>
#include <stdexcept>
#include <system_error>

#include <nlohmann/json.hpp>

#include "episervo/app/version.h"
#include "episervo/io/files.h"
#include "episervo/io/yaml_strict.h"

namespace fs = std::filesystem;

namespace episervo {
namespace app {

namespace {
using Json = nlohmann::ordered_json;
using io::InputError;

constexpr int kMarkerFormat = 1;
constexpr std::size_t kForeignListed = 4;  ///< foreign entries named in the message

std::mutex g_command_mutex;
std::vector<std::string> g_command;

std::vector<std::string> commandLine() {
  std::lock_guard<std::mutex> lock(g_command_mutex);
  return g_command;
}
std::string randomSuffix() {
  std::random_device rd;
  static const char* digits = "abcdefghijklmnopqrstuvwxyz0123456789";
  std::string s;
  for (int i = 0; i < 8; ++i) s += digits[rd() % 36];
  return s;
}
/// What a marker says.
struct FolderMarker {
  std::string kind;
  bool complete = false;          ///< false: a folder being written; it owns everything it holds
  std::set<std::string> files;    ///< relative paths, '/'-separated; `name/`: a folder
  std::set<std::string> folders;  ///< every folder the files imply (`a/b/f` gives `a/`, `a/b/`)

  void add(const std::string& entry) {
    files.insert(entry);
    for (auto slash = entry.find('/'); slash != std::string::npos; slash = entry.find('/', slash + 1))
      folders.insert(entry.substr(0, slash + 1));
  }
  bool ownsFile(const std::string& name) const {
    if (files.count(name)) return true;
    const std::string tmp = ".tmp";  // io::writeTextFileAtomically()'s temporary of a listed file
    return name.size() > tmp.size() && name.compare(name.size() - tmp.size(), tmp.size(), tmp) == 0 &&
           files.count(name.substr(0, name.size() - tmp.size()));
  }
  bool ownsFolder(const std::string& name) const { return folders.count(name + "/") > 0; }
};

/// The marker of \p dir; false when there is none, or it is not an episervo
/// marker.
bool readMarker(const fs::path& dir, FolderMarker& marker) {
  std::ifstream in(dir / kFolderMarker);
  if (!in) return false;
  try {
    const Json j = Json::parse(in);
    if (!j.is_object() || j.value("written_by", "") != "episervo") return false;
    marker.kind = j.at("kind").get<std::string>();
    marker.complete = j.at("complete").get<bool>();
    for (const auto& f : j.at("files")) marker.add(f.get<std::string>());
  } catch (const std::exception&) {
    return false;
  }
  return true;
}

void writeMarker(const fs::path& dir, const std::string& kind, bool complete, const std::vector<std::string>& files) {
  Json j;
  j["written_by"] = "episervo";
  j["format"] = kMarkerFormat;
  j["kind"] = kind;
  j["version"] = versionText();
  j["command"] = commandLine();
  std::error_code ec;
  j["working_directory"] = fs::current_path(ec).string();
  j["complete"] = complete;
  j["files"] = files;
  io::writeTextFileAtomically((dir / kFolderMarker).string(), j.dump(2) + "\n");
}

/// Every file below \p dir (relative, '/'-separated, sorted), the marker itself
/// excluded.
std::vector<std::string> listFiles(const fs::path& dir) {
  std::vector<std::string> files;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
    if (it->is_directory() && !it->is_symlink()) continue;
    const std::string rel = it->path().lexically_relative(dir).generic_string();
    if (rel != kFolderMarker) files.push_back(rel);
  }
  std::sort(files.begin(), files.end());
  return files;
}

bool isEmptyFolder(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir, ec) && !fs::is_symlink(dir, ec) && fs::is_empty(dir, ec) && !ec;
}

/// Appends to \p foreign the entries of \p root / \p rel that \p marker does
/// not own.
void findForeign(const fs::path& root, const std::string& rel, const FolderMarker& marker,
                 std::vector<std::string>& foreign) {
  if (!marker.complete) return;  // a folder being written: all of it is episervo's
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(root / rel, ec)) {
    if (foreign.size() > kForeignListed) return;
    const std::string leaf = entry.path().filename().string();
    const std::string name = rel.empty() ? leaf : rel + "/" + leaf;
    if (rel.empty() && (leaf == kFolderMarker || leaf == std::string(kFolderMarker) + ".tmp")) continue;
    const bool folder = entry.is_directory(ec) && !entry.is_symlink(ec);
    if (folder) {
      FolderMarker inner;
      if (readMarker(entry.path(), inner)) {
        findForeign(entry.path(), "", inner,
                    foreign);  // a folder of its own (a trial's run, plots/)
      } else if (marker.ownsFolder(name)) {
        findForeign(root, name, marker, foreign);
      } else if (!isEmptyFolder(entry.path())) {
        foreign.push_back(name + "/");
      }
    } else if (!marker.ownsFile(name)) {
      foreign.push_back(name);
    }
  }
}

/// \p inner is \p outer or lies inside it (both absolute and normal).
bool within(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
    if (o->empty()) continue;  // a trailing separator
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

fs::path canonicalOrSame(const fs::path& p) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(p, ec);
  return ec ? p.lexically_normal() : c;
}

fs::path homeFolder() {
  if (const char* home = std::getenv("HOME"); home && *home) return canonicalOrSame(home);
  if (const passwd* pw = ::getpwuid(::getuid()); pw && pw->pw_dir) return canonicalOrSame(pw->pw_dir);
  return {};
}

[[noreturn]] void refuse(const std::string& option, const fs::path& dir, const std::string& why) {
  throw InputError(option, 0, "", "'" + dir.string() + "' " + why);
}

/// `/`, the home folder, the working folder and its ancestors: refused whatever
/// they hold.
void refuseSpecialFolders(const fs::path& dir, const std::string& option) {
  const fs::path real = canonicalOrSame(dir);
  std::error_code ec;
  const fs::path cwd = canonicalOrSame(fs::current_path(ec));
  const std::string own = ": episervo writes its output into a folder of its own; give " + option + " a new folder";
  if (real == real.root_path()) refuse(option, dir, "is the root folder" + own);
  const fs::path home = homeFolder();
  if (!home.empty() && real == home) refuse(option, dir, "is the home folder" + own);
  if (real == cwd) refuse(option, dir, "is the working folder" + own);
  if (within(cwd, real)) refuse(option, dir, "holds the working folder" + own);
}

/// "`episervo run`" for "run".
std::string commandOf(const std::string& kind) {
  return kind == "plots" ? "`episervo plot` (or `--plots`)" : "`episervo " + kind + "`";
}

/// The rule, for an absolute normal \p dir.
void checkFolder(const fs::path& dir, const std::string& kind, const std::string& option) {
  refuseSpecialFolders(dir, option);
  std::error_code ec;
  const auto status = fs::symlink_status(dir, ec);
  if (!fs::exists(status)) return;
  if (!fs::is_directory(status)) refuse(option, dir, "exists and is not a folder; give " + option + " another path");
  if (fs::is_empty(dir, ec)) return;
  FolderMarker marker;
  if (!readMarker(dir, marker)) {
    refuse(option, dir,
           "is not empty and was not written by episervo (it has no " + std::string(kFolderMarker) +
               "): episervo writes only into a new, empty or episervo-written "
               "folder; give " +
               option + " another folder");
  }
  if (marker.kind != kind) {
    refuse(option, dir,
           "holds the output of " + commandOf(marker.kind) + ", not of " + commandOf(kind) + "; give " + option +
               " another folder");
  }
  std::vector<std::string> foreign;
  findForeign(dir, "", marker, foreign);
  if (!foreign.empty()) {
    std::string names;
    for (std::size_t i = 0; i < foreign.size() && i < kForeignListed; ++i) names += (i ? ", " : "") + foreign[i];
    if (foreign.size() > kForeignListed) names += ", ...";
    refuse(option, dir,
           "holds files episervo did not write (" + names + "); move them out of it, or give " + option +
               " another folder");
  }
}

fs::path absoluteNormal(const std::string& dir) {
  std::error_code ec;
  fs::path p = fs::absolute(fs::path(dir), ec).lexically_normal();
  if (p.filename().empty() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  return p;
}

}  // namespace

void setCommandLine(int argc, const char* const* argv) {
  std::lock_guard<std::mutex> lock(g_command_mutex);
  g_command.assign(argv, argv + argc);
}

std::string folderNameFrom(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                      c == '_' || c == '.' || c == '+' || c >= 0x80;
    const char put = keep ? ch : '_';
    if (put == '_' && !out.empty() && out.back() == '_') continue;
    out += put;
  }
  const auto first = out.find_first_not_of("._-");
  if (first == std::string::npos) return "";
  out = out.substr(first);
  out.erase(out.find_last_not_of("._") + 1);
  if (out.size() > 100) {
    std::size_t cut = 100;
    while (cut > 0 && (static_cast<unsigned char>(out[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 character
    out.erase(cut);
  }
  return out;
}

void requireWritableFolder(const std::string& dir, const std::string& kind, const std::string& option) {
  checkFolder(absoluteNormal(dir), kind, option);
}

AtomicOutputDir::AtomicOutputDir(std::string final_dir, std::string kind, std::string option)
    : kind_(std::move(kind)), option_(std::move(option)) {
  const fs::path final_path = absoluteNormal(final_dir);
  final_ = final_path.string();
  checkFolder(final_path, kind_, option_);
  std::error_code ec;
  fs::create_directories(final_path.parent_path(), ec);
  if (ec)
    throw InputError(option_, 0, "", "cannot create '" + final_path.parent_path().string() + "': " + ec.message());
  for (int attempt = 0; attempt < 16; ++attempt) {
    const fs::path candidate = final_ + ".tmp-" + randomSuffix();
    if (fs::create_directory(candidate, ec)) {
      temp_ = candidate.string();
      try {
        writeMarker(candidate, kind_, false, {});
      } catch (const std::exception&) {
        fs::remove_all(candidate, ec);
        temp_.clear();
        throw InputError(option_, 0, "", "cannot write in '" + final_path.parent_path().string() + "'");
      }
      return;
    }
    if (ec)
      throw InputError(option_, 0, "", "cannot write in '" + final_path.parent_path().string() + "': " + ec.message());
  }
  throw InputError(option_, 0, "", "cannot create a temporary folder beside '" + final_ + "'");
}

AtomicOutputDir::~AtomicOutputDir() {
  if (!committed_ && !keep_ && !temp_.empty()) {
    std::error_code ec;
    fs::remove_all(temp_, ec);
  }
}

std::string AtomicOutputDir::file(const std::string& name) const { return (fs::path(temp_) / name).string(); }

void AtomicOutputDir::commit() {
  writeMarker(temp_, kind_, true, listFiles(temp_));
  try {
    checkFolder(final_, kind_,
                option_);  // again: a file may have been put into DIR meanwhile
  } catch (const InputError& e) {
    keep_ = true;
    throw InputError(e.file(), e.line(), e.key(), e.message() + " (the new output is kept in '" + temp_ + "')");
  }
  std::error_code ec;
  fs::path old;
  if (fs::exists(final_, ec)) {
    old = final_ + ".old-" + randomSuffix();
    fs::rename(final_, old, ec);
    if (ec) throw std::runtime_error("cannot replace '" + final_ + "': " + ec.message());
  }
  fs::rename(temp_, final_, ec);
  if (ec) throw std::runtime_error("cannot move '" + temp_ + "' to '" + final_ + "': " + ec.message());
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

void prepareFolderInPlace(const std::string& dir, const std::string& kind, const std::vector<std::string>& entries,
                          const std::string& option) {
  const fs::path path = absoluteNormal(dir);
  checkFolder(path, kind, option);
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec) throw InputError(option, 0, "", "cannot create '" + path.string() + "': " + ec.message());
  FolderMarker before;
  std::vector<std::string> files = entries;
  if (readMarker(path, before)) {  // an earlier version's entries stay owned
    for (const auto& f : before.files)
      if (std::find(files.begin(), files.end(), f) == files.end()) files.push_back(f);
  }
  try {
    writeMarker(path, kind, true, files);
  } catch (const std::exception&) {
    throw InputError(option, 0, "", "cannot write in '" + path.string() + "'");
  }
}
}  // namespace app
}  // namespace episervo
