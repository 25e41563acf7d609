#include "varplan/kit/loading/mesh_uri.h"

namespace varplan::detail {
namespace fs = std::filesystem;

fs::path resolveMeshUri(const std::string& uri, const fs::path& folder) {
  const std::string package = "package://", file = "file://";
  if (uri.rfind(file, 0) == 0) return uri.substr(file.size());
  if (uri.rfind(package, 0) == 0) {
    // package://name/rest: the folder `name` found above the URDF, else rest beside it.
    const std::string rest = uri.substr(package.size());
    const auto slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    for (fs::path dir = fs::absolute(folder); !dir.empty(); dir = dir.parent_path()) {
      std::error_code error;  // the overloads that cannot throw
      if (dir.filename() == name && fs::exists(dir / inside, error)) return dir / inside;
      if (fs::exists(dir / name / inside, error)) return dir / name / inside;
      if (dir == dir.parent_path()) break;
    }
    return folder / inside;
  }
  return folder / uri;
}

}  // namespace varplan::detail
