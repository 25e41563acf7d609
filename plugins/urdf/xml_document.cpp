#include "xml_document.h"

#include <fstream>
#include <sstream>

#include "varplan/kit/loading/input_file.h"
#include "varplan/plugin/errors.h"

namespace varplan::urdf {

XmlDocument::XmlDocument(const std::filesystem::path& file, const std::string& text) : file_(file) {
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

}  // namespace varplan::urdf
