#pragma once
/** \file
 * \brief An XML file read with TinyXML for what urdfdom does not give: line numbers.
 */
#include <tinyxml.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace varplan::xml {

/** \brief A parsed XML file; InputError "file:line:column" on a syntax error. */
class XmlDocument {
 public:
  XmlDocument(const std::filesystem::path& file, const std::string& text);
  const TiXmlElement* root() const { return document_.RootElement(); }
  /** \brief "file:line" of an element. */
  std::string where(const TiXmlNode* node) const;
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  TiXmlDocument document_;
};

/** \brief The text of a file; InputError naming it when it cannot be read. */
std::string readTextFile(const std::filesystem::path& file);

/** \brief What numbersAttribute() demands of each number besides being finite. */
enum class Sign { Any, Positive, NonZero };

/** \brief An attribute as exactly `count` finite numbers (separated by spaces), or nullopt
 *  when the element has no such attribute; InputError at the element's line otherwise. */
std::optional<std::vector<double>> numbersAttribute(const XmlDocument& doc, const TiXmlElement* element,
                                                    const char* attribute, int count, Sign sign = Sign::Any);

}  // namespace varplan::xml
