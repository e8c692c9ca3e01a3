#include "episervo/app/version.h"

#include "version_info.h"  // generated: src/scripts/version.cmake

namespace episervo {
namespace app {

const char* versionText() { return EPISERVO_VERSION_TEXT; }

}  // namespace app
}  // namespace episervo
