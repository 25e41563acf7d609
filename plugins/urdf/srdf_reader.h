#pragma once
/** \file
 * \brief The part of an SRDF that varplan uses: its disabled collision pairs.
 */
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace varplan::urdf {

/** \brief link1/link2 of every <disable_collisions>; InputError with file and line. */
std::vector<std::pair<std::string, std::string>> readDisabledCollisions(const std::filesystem::path& srdf);

}  // namespace varplan::urdf
