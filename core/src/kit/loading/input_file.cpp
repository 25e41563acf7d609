#include "varplan/kit/loading/input_file.h"

#include <fstream>

#include "varplan/plugin/errors.h"

namespace varplan::detail {
namespace fs = std::filesystem;
namespace {

/** Length of the UTF-8 sequence starting at text[i], or 0 if it is not a valid one
 *  (overlong forms, surrogates and code points above U+10FFFF are invalid). */
std::size_t utf8Length(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  unsigned low = 0x80, high = 0xBF;  // the allowed range of the second byte
  if (lead >= 0xC2 && lead <= 0xDF)
    length = 2;
  else if (lead >= 0xE0 && lead <= 0xEF)
    length = 3, low = lead == 0xE0 ? 0xA0 : 0x80, high = lead == 0xED ? 0x9F : 0xBF;
  else if (lead >= 0xF0 && lead <= 0xF4)
    length = 4, low = lead == 0xF0 ? 0x90 : 0x80, high = lead == 0xF4 ? 0x8F : 0xBF;
  else
    return 0;
  if (i + length > text.size()) return 0;
  if (byte(i + 1) < low || byte(i + 1) > high) return 0;
  for (std::size_t k = 2; k < length; ++k) {
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  }
  return length;
}

std::string lineOf(const std::string& text, std::size_t offset) {
  std::size_t line = 1;
  for (std::size_t k = 0; k < offset; ++k) line += text[k] == '\n';
  return std::to_string(line);
}

}  // namespace

void requireRegularFile(const fs::path& file, std::uintmax_t max_bytes, const std::string& what) {
  std::error_code error;
  const fs::file_status status = fs::status(file, error);
  if (status.type() == fs::file_type::not_found) throw InputError(file.string(), what + " not found");
  if (error) throw InputError(file.string(), "cannot read the " + what + ": " + error.message());
  if (status.type() == fs::file_type::directory)
    throw InputError(file.string(), "is a directory; a " + what + " was expected");
  if (status.type() != fs::file_type::regular)
    throw InputError(file.string(),
                     "is not a regular file (a FIFO, device or socket); a " + what + " was expected");
  const std::uintmax_t size = fs::file_size(file, error);
  if (error) throw InputError(file.string(), "cannot read the " + what + ": " + error.message());
  if (size > max_bytes) {
    throw InputError(file.string(), "is " + std::to_string(size) + " bytes; the largest " + what +
                                        " varplan reads is " + std::to_string(max_bytes) + " bytes");
  }
}

std::string checkedText(std::string text, const std::string& where) {
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // a byte-order mark
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    if (text[i] == '\0') throw InputError(where + ":" + lineOf(text, i), "holds a NUL byte: not a text file");
    const std::size_t length = utf8Length(text, i);
    if (length == 0)
      throw InputError(where + ":" + lineOf(text, i), "is not UTF-8 text (invalid byte sequence)");
    if (!(text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n')) out.append(text, i, length);
    i += length;
  }
  return out;
}

std::string readInputText(const fs::path& file, std::uintmax_t max_bytes) {
  requireRegularFile(file, max_bytes);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "cannot open the file (permissions?)");
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {  // bounded even if the file grows
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes)
      throw InputError(file.string(), "grew beyond " + std::to_string(max_bytes) + " bytes while read");
  }
  if (in.bad()) throw InputError(file.string(), "cannot read the file");
  return checkedText(std::move(text), file.string());
}

}  // namespace varplan::detail
