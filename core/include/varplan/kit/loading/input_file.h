#pragma once
/** \file
 * \brief Reading an input file strictly: a regular file of bounded size holding UTF-8 text.
 *
 * Every text file varplan reads (problem, world, robot, URDF, SRDF, MoveIt scene and
 * request, result JSON) comes through readInputText, so a directory, a FIFO, a device, an
 * endless or a binary file is refused with a message naming it, never read, blocked on or
 * allowed to exhaust memory.
 */
#include <cstdint>
#include <filesystem>
#include <string>

namespace varplan::detail {

/** \brief The largest text input file read: 64 MiB (a MoveIt scene with inline meshes is a few). */
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{64} << 20;

/** \brief Throws InputError(file, why) unless `file` names an existing regular file (after
 *  symbolic links) of at most max_bytes; `what` says what the file is for ("mesh file"). */
void requireRegularFile(const std::filesystem::path& file, std::uintmax_t max_bytes = kMaxInputFileBytes,
                        const std::string& what = "file");

/** \brief The file's text: a leading UTF-8 byte-order mark removed, CRLF line endings made LF.
 *  Throws InputError naming the file (and the line) when it is not a regular file, is too
 *  large, holds a NUL byte or is not valid UTF-8. */
std::string readInputText(const std::filesystem::path& file, std::uintmax_t max_bytes = kMaxInputFileBytes);

/** \brief The same checks on text already in memory (a document given as a string); `where`
 *  names it in errors. */
std::string checkedText(std::string text, const std::string& where);

}  // namespace varplan::detail
