#include "sphere_cache.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "cache_file.h"

namespace varplan::spheres {
namespace {

/** Bumped whenever coverSurface() would answer differently for the same input. */
constexpr int kCoverVersion = 1;
constexpr std::size_t kMaxCachedSpheres = 1 << 20;

struct Fnv1a {
  std::uint64_t state;
  template <typename T>
  void add(const T& value) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    for (unsigned char byte : bytes) state = (state ^ byte) * 1099511628211ULL;
  }
};

/** The hash of the geometry and parameters, as 16 hex digits; `basis` picks one of two
 *  independent hashes (the file name and a check inside the file). */
std::string keyOf(const std::vector<Eigen::Vector3d>& vertices,
                  const std::vector<std::array<int, 3>>& triangles, double max_overestimate,
                  std::size_t max_voxels, const std::vector<Eigen::Vector4d>& given, std::uint64_t basis) {
  Fnv1a hash{basis};
  hash.add(kCoverVersion);
  hash.add(max_overestimate);
  hash.add(max_voxels);
  hash.add(vertices.size());
  for (const Eigen::Vector3d& v : vertices) {
    for (int i = 0; i < 3; ++i) hash.add(v[i]);
  }
  hash.add(triangles.size());
  for (const auto& t : triangles) hash.add(t);
  if (!given.empty()) {  // (no term without them: the keys of generated covers stay as they were)
    hash.add(given.size());
    for (const Eigen::Vector4d& s : given) {
      for (int i = 0; i < 4; ++i) hash.add(s[i]);
    }
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash.state));
  return text;
}

constexpr std::uint64_t kNameBasis = 1469598103934665603ULL, kCheckBasis = 0x9e3779b97f4a7c15ULL;

bool readCover(const std::filesystem::path& file, const std::string& check, SphereCover& cover) {
  std::ifstream in(file);
  std::string magic, check_text, count_text, bound_text;
  if (!(in >> magic >> check_text >> count_text >> bound_text) ||
      magic != "varplan-spheres-" + std::to_string(kCoverVersion) || check_text != check)
    return false;
  const unsigned long long count = std::strtoull(count_text.c_str(), nullptr, 10);
  cover.overestimate = std::strtod(bound_text.c_str(), nullptr);
  if (count == 0 || count > kMaxCachedSpheres || !std::isfinite(cover.overestimate)) return false;
  cover.spheres.resize(count);
  for (Eigen::Vector4d& s : cover.spheres) {
    for (int i = 0; i < 4; ++i) {
      std::string word;
      if (!(in >> word)) return false;
      s[i] = std::strtod(word.c_str(), nullptr);
      if (!std::isfinite(s[i])) return false;
    }
    if (!(s[3] > 0.0)) return false;
  }
  return true;
}

void writeCover(const std::filesystem::path& file, const std::string& check, const SphereCover& cover) {
  mesh::writeFileAtomically(file, [&](std::ostream& out) {
    char number[64];
    auto hex = [&number](double x) {
      std::snprintf(number, sizeof number, "%a", x);
      return std::string(number);
    };
    out << "varplan-spheres-" << kCoverVersion << ' ' << check << ' ' << cover.spheres.size() << ' '
        << hex(cover.overestimate) << '\n';
    for (const Eigen::Vector4d& s : cover.spheres)
      out << hex(s[0]) << ' ' << hex(s[1]) << ' ' << hex(s[2]) << ' ' << hex(s[3]) << '\n';
  });
}

}  // namespace

std::filesystem::path cacheDirectory() {
  const std::filesystem::path root = mesh::varplanCacheRoot();
  return root.empty() ? root : root / "spheres";
}

SphereCover cachedSurfaceCover(const std::vector<Eigen::Vector3d>& vertices,
                               const std::vector<std::array<int, 3>>& triangles, double max_overestimate,
                               std::size_t max_voxels, const std::filesystem::path& directory,
                               const std::vector<Eigen::Vector4d>& given) {
  if (directory.empty()) return coverSurface(vertices, triangles, max_overestimate, max_voxels, given);
  const std::filesystem::path file =
      directory / (keyOf(vertices, triangles, max_overestimate, max_voxels, given, kNameBasis) + ".txt");
  const std::string check = keyOf(vertices, triangles, max_overestimate, max_voxels, given, kCheckBasis);
  SphereCover cover;
  if (readCover(file, check, cover)) return cover;
  cover = coverSurface(vertices, triangles, max_overestimate, max_voxels, given);
  if (!cover.spheres.empty()) writeCover(file, check, cover);
  return cover;
}

}  // namespace varplan::spheres
