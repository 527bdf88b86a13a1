#include "server/service/install_paths.h"

#include <system_error>

namespace vlpg::server {
namespace {

constexpr char kWorldInstalled[] = "worlds/two_bedroom_house";
constexpr char kWorldInSource[] = "server/worlds/two_bedroom_house";
constexpr char kWebInstalled[] = "web";
constexpr char kWebInSource[] = "web";

bool present(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::exists(p, ec);
}

std::filesystem::path own_executable() {
  std::error_code ec;
  std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe;
}

}  // namespace

std::filesystem::path InstallPaths::resolve(const std::filesystem::path& installed,
                                            const std::filesystem::path& in_source) const {
  const std::filesystem::path exe = executable.empty() ? own_executable() : executable;
  if (!exe.empty()) {
    const std::filesystem::path dir = std::filesystem::absolute(exe).parent_path();
    const std::filesystem::path prefix = dir.parent_path() / "share" / "vlpg-nav" / installed;
    if (present(prefix)) return prefix.lexically_normal();
    std::filesystem::path up = dir;
    for (int level = 0; level < source_tree_levels && !up.empty(); ++level) {
      up = up.parent_path();
      // A source tree is recognised by its CMakeLists.txt beside the wanted path.
      if (present(up / in_source) && present(up / "CMakeLists.txt")) return up / in_source;
    }
  }
  if (!system_share.empty() && present(system_share / installed)) return system_share / installed;
  return in_source;
}

std::filesystem::path default_world_dir() {
  return InstallPaths{}.resolve(kWorldInstalled, kWorldInSource);
}

std::filesystem::path default_web_root() {
  return InstallPaths{}.resolve(kWebInstalled, kWebInSource);
}

}  // namespace vlpg::server
