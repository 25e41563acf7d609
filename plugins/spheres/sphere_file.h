#pragma once
/** \file
 * \brief Sphere sets given in a file: a URDF whose links' collision geometry is spheres (as
 *  VAMP's and cuRobo's spherized robots), read with line numbers.
 */
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace varplan::spheres {

/** \brief One link's spheres (centre x, y, z in the link frame, radius) and where the link
 *  was written ("file:line"), for errors found later. */
struct FileSpheres {
  std::vector<Eigen::Vector4d> spheres;
  std::string where;
};

/** \brief Every link of a URDF that has <collision> elements: their spheres. InputError
 *  naming file and line for malformed XML, a collision geometry that is not a sphere, a
 *  radius or origin that is not finite and positive, or a link named twice. */
std::map<std::string, FileSpheres> readSphereFile(const std::filesystem::path& file);

}  // namespace varplan::spheres
