#ifndef VLPG_SERVER_CLI_VERSION_H_
#define VLPG_SERVER_CLI_VERSION_H_

namespace vlpg::server {

// The service's version string, "major.minor.patch".
const char* version();

}  // namespace vlpg::server

#endif  // VLPG_SERVER_CLI_VERSION_H_
