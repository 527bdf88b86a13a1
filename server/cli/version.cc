#include "server/cli/version.h"

namespace vlpg::server {

const char* version() { return "0.1.0"; }

}  // namespace vlpg::server
