#include "urdf_numbers.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "varplan/plugin/errors.h"

namespace varplan::urdf {
namespace {

enum class Sign { Any, Positive, NonZero };

/** The attribute as `count` numbers; absent attributes pass (urdfdom's defaults apply). */
void requireNumbers(const XmlDocument& doc, const TiXmlElement* element, const char* attribute, int count,
                    Sign sign) {
  const char* text = element->Attribute(attribute);
  if (text == nullptr) return;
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
}

void requireOrigin(const XmlDocument& doc, const TiXmlElement* parent) {
  if (const TiXmlElement* origin = parent->FirstChildElement("origin")) {
    requireNumbers(doc, origin, "xyz", 3, Sign::Any);
    requireNumbers(doc, origin, "rpy", 3, Sign::Any);
  }
}

void requireGeometry(const XmlDocument& doc, const TiXmlElement* geometry) {
  for (const TiXmlElement* shape = geometry->FirstChildElement(); shape;
       shape = shape->NextSiblingElement()) {
    const std::string kind = shape->Value();
    if (kind == "box") requireNumbers(doc, shape, "size", 3, Sign::Positive);
    if (kind == "sphere" || kind == "cylinder") requireNumbers(doc, shape, "radius", 1, Sign::Positive);
    if (kind == "cylinder") requireNumbers(doc, shape, "length", 1, Sign::Positive);
    if (kind == "mesh") requireNumbers(doc, shape, "scale", 3, Sign::NonZero);
  }
}

}  // namespace

void validateNumbers(const XmlDocument& doc) {
  const TiXmlElement* robot = doc.root();
  for (const TiXmlElement* link = robot->FirstChildElement("link"); link;
       link = link->NextSiblingElement("link")) {
    for (const TiXmlElement* collision = link->FirstChildElement("collision"); collision;
         collision = collision->NextSiblingElement("collision")) {
      requireOrigin(doc, collision);
      if (const TiXmlElement* geometry = collision->FirstChildElement("geometry"))
        requireGeometry(doc, geometry);
    }
  }
  for (const TiXmlElement* joint = robot->FirstChildElement("joint"); joint;
       joint = joint->NextSiblingElement("joint")) {
    requireOrigin(doc, joint);
    if (const TiXmlElement* axis = joint->FirstChildElement("axis"))
      requireNumbers(doc, axis, "xyz", 3, Sign::Any);
  }
}

}  // namespace varplan::urdf
