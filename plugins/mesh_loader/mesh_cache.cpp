#include "mesh_cache.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <system_error>

#include "cache_file.h"

namespace varplan::mesh::detail {
namespace {

/** Bumped whenever the file layout or what a mesh holds changes. */
constexpr char kMagic[16] = "varplan-mesh-1\n";

struct Fnv1a {
  std::uint64_t state;
  void addBytes(const char* data, std::size_t size) {
    for (std::size_t i = 0; i < size; ++i)
      state = (state ^ static_cast<unsigned char>(data[i])) * 1099511628211ULL;
  }
  template <typename T>
  void add(const T& value) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    addBytes(bytes, sizeof(T));
  }
};

constexpr std::uint64_t kNameBasis = 1469598103934665603ULL, kCheckBasis = 0x9e3779b97f4a7c15ULL;

std::uint64_t hashOf(const std::string& bytes, const Eigen::Vector3d& scale, std::uint64_t reader_version,
                     std::uint64_t basis) {
  Fnv1a hash{basis};
  hash.addBytes(kMagic, sizeof kMagic);
  hash.add(reader_version);
  for (int i = 0; i < 3; ++i) hash.add(scale[i]);
  hash.add(bytes.size());
  hash.addBytes(bytes.data(), bytes.size());
  return hash.state;
}

struct Header {
  char magic[16];
  std::uint64_t check, vertices, triangles;
};

}  // namespace

MeshKey meshKey(const std::string& bytes, const Eigen::Vector3d& scale, std::uint64_t reader_version) {
  char name[17];
  std::snprintf(name, sizeof name, "%016llx",
                static_cast<unsigned long long>(hashOf(bytes, scale, reader_version, kNameBasis)));
  return {name, hashOf(bytes, scale, reader_version, kCheckBasis)};
}

std::shared_ptr<TriangleMesh> readCachedMesh(const std::filesystem::path& file, std::uint64_t check,
                                             std::size_t max_vertices, std::size_t max_triangles,
                                             bool points) {
  std::ifstream in(file, std::ios::binary);
  Header header{};
  if (!in.read(reinterpret_cast<char*>(&header), sizeof header)) return nullptr;
  if (std::memcmp(header.magic, kMagic, sizeof kMagic) != 0 || header.check != check ||
      header.vertices > max_vertices || header.triangles > max_triangles ||
      (points ? header.vertices == 0 || header.triangles != 0 : header.triangles == 0))
    return nullptr;
  std::error_code error;
  const auto size = std::filesystem::file_size(file, error);
  if (error || size != sizeof header + header.vertices * sizeof(Eigen::Vector3d) +
                           header.triangles * sizeof(std::array<int, 3>))
    return nullptr;
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->vertices.resize(header.vertices);
  mesh->triangles.resize(header.triangles);
  if (!in.read(reinterpret_cast<char*>(mesh->vertices.data()),
               std::streamsize(header.vertices * sizeof(Eigen::Vector3d))) ||
      !in.read(reinterpret_cast<char*>(mesh->triangles.data()),
               std::streamsize(header.triangles * sizeof(std::array<int, 3>))))
    return nullptr;
  for (const Eigen::Vector3d& v : mesh->vertices) {
    if (!v.allFinite()) return nullptr;
  }
  const auto count = static_cast<int>(header.vertices);
  for (const auto& t : mesh->triangles) {
    for (int i : t) {
      if (i < 0 || i >= count) return nullptr;
    }
  }
  return mesh;
}

void writeCachedMesh(const std::filesystem::path& file, std::uint64_t check, const TriangleMesh& mesh) {
  writeFileAtomically(file, [&](std::ostream& out) {
    Header header{};
    std::memcpy(header.magic, kMagic, sizeof kMagic);
    header.check = check;
    header.vertices = mesh.vertices.size();
    header.triangles = mesh.triangles.size();
    out.write(reinterpret_cast<const char*>(&header), sizeof header);
    out.write(reinterpret_cast<const char*>(mesh.vertices.data()),
              std::streamsize(mesh.vertices.size() * sizeof(Eigen::Vector3d)));
    out.write(reinterpret_cast<const char*>(mesh.triangles.data()),
              std::streamsize(mesh.triangles.size() * sizeof(std::array<int, 3>)));
  });
}

}  // namespace varplan::mesh::detail
