#pragma once
/// \file version.h
/// \brief The version episervo reports: `episervo --version`, and the marker of
/// every output folder.

namespace episervo {
namespace app {

/// `0.1.0 (git ff4e55c)`: the project's version (CMakeLists.txt) and the git
/// commit of the source tree at build time, `-dirty` when tracked files had
/// uncommitted changes; the version alone when the sources were not a git
/// checkout.
const char* versionText();

}  // namespace app
}  // namespace episervo
