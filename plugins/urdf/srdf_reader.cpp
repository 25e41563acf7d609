#include "srdf_reader.h"

#include "varplan/plugin/errors.h"
#include "xml_document.h"

namespace varplan::urdf {

std::vector<std::pair<std::string, std::string>> readDisabledCollisions(const std::filesystem::path& srdf) {
  const xml::XmlDocument doc(srdf, xml::readTextFile(srdf));
  if (std::string(doc.root()->Value()) != "robot") {
    throw InputError(doc.where(doc.root()), "an SRDF's root element is <robot>");
  }
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const TiXmlElement* e = doc.root()->FirstChildElement("disable_collisions"); e;
       e = e->NextSiblingElement("disable_collisions")) {
    const char* a = e->Attribute("link1");
    const char* b = e->Attribute("link2");
    if (a == nullptr || b == nullptr)
      throw InputError(doc.where(e), "<disable_collisions> needs link1 and link2");
    pairs.emplace_back(a, b);
  }
  return pairs;
}

}  // namespace varplan::urdf
