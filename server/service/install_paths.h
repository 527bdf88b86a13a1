#ifndef VLPG_SERVER_SERVICE_INSTALL_PATHS_H_
#define VLPG_SERVER_SERVICE_INSTALL_PATHS_H_

#include <filesystem>
#include <string>
#include <vector>

namespace vlpg::server {

// Where the files that ship with vlpg-nav (the default world, the dashboard) are found, so that
// the binary works from any folder, not only from the repository root.
struct InstallPaths {
  // The running executable; empty: the process's own (/proc/self/exe).
  std::filesystem::path executable;
  // The image's data folder (docker/Dockerfile copies worlds/ and web/ there).
  std::filesystem::path system_share = "/usr/share/vlpg-nav";
  // How many folders above the executable's a source tree is looked for (build/server/vlpg-nav
  // sits two below the repository root).
  int source_tree_levels = 3;

  // The first existing one of: <exe dir>/../share/vlpg-nav/<installed> (an install prefix), the
  // <in_source> of a source tree up to source_tree_levels above the executable, <system_share>/
  // <installed>; else 'in_source' as given (relative to the working folder, as before).
  std::filesystem::path resolve(const std::filesystem::path& installed,
                                const std::filesystem::path& in_source) const;
};

// The default world folder (two_bedroom_house) and dashboard folder of this executable.
std::filesystem::path default_world_dir();
std::filesystem::path default_web_root();

}  // namespace vlpg::server

#endif  // VLPG_SERVER_SERVICE_INSTALL_PATHS_H_
