#include "xml_document.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "varplan/kit/loading/input_file.h"
#include "varplan/plugin/errors.h"

namespace varplan::xml {
namespace {

constexpr int kMaxXmlNesting = 256;  // a URDF nests about 5 deep

/** Refuses elements nested deeper than kMaxXmlNesting before TinyXML (and urdfdom's copy of it),
 *  which recurse on them, can run out of stack. Tags inside comments count too: a scan that
 *  tried to skip them could be fooled into missing real ones. */
void checkXmlNesting(const std::string& text, const std::filesystem::path& file) {
  int depth = 0, line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') ++line;
    if (text[i] != '<' || i + 1 >= text.size()) continue;
    const char next = text[i + 1];
    if (next == '/') {
      depth = std::max(0, depth - 1);
    } else if (next != '?' && next != '!') {
      const std::size_t end = text.find('>', i);
      if (end == std::string::npos || text[end - 1] != '/') ++depth;  // <x .../> closes itself
    }
    if (depth > kMaxXmlNesting) {
      throw InputError(file.string() + ":" + std::to_string(line),
                       "XML nested more than " + std::to_string(kMaxXmlNesting) + " elements deep");
    }
  }
}

}  // namespace

XmlDocument::XmlDocument(const std::filesystem::path& file, const std::string& text) : file_(file) {
  checkXmlNesting(text, file);
  document_.Parse(text.c_str());
  if (document_.Error()) {
    throw InputError(file.string() + ":" + std::to_string(document_.ErrorRow()) + ":" +
                         std::to_string(document_.ErrorCol()),
                     std::string("not well-formed XML: ") + document_.ErrorDesc());
  }
  if (document_.RootElement() == nullptr) throw InputError(file.string(), "no XML root element");
}

std::string XmlDocument::where(const TiXmlNode* node) const {
  return node == nullptr ? file_.string() : file_.string() + ":" + std::to_string(node->Row());
}

std::string readTextFile(const std::filesystem::path& file) {
  return detail::readInputText(file);
}

std::optional<std::vector<double>> numbersAttribute(const XmlDocument& doc, const TiXmlElement* element,
                                                    const char* attribute, int count, Sign sign) {
  const char* text = element->Attribute(attribute);
  if (text == nullptr) return std::nullopt;
  std::istringstream words(text);
  std::vector<double> values;
  bool ok = true;
  for (std::string word; ok && words >> word;) {
    char* end = nullptr;
    const double value = std::strtod(word.c_str(), &end);
    ok = end != word.c_str() && *end == '\0' && std::isfinite(value) &&
         (sign != Sign::Positive || value > 0.0) && (sign != Sign::NonZero || value != 0.0);
    values.push_back(value);
  }
  if (!ok || values.size() != std::size_t(count)) {
    const char* what = sign == Sign::Positive ? " positive" : sign == Sign::NonZero ? " non-zero" : "";
    throw InputError(doc.where(element), std::string("<") + element->Value() + " " + attribute +
                                             "> must be " + std::to_string(count) + what + " finite number" +
                                             (count > 1 ? "s" : "") + ", got '" + text + "'");
  }
  return values;
}

}  // namespace varplan::xml
