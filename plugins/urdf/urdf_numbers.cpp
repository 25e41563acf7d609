#include "urdf_numbers.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "varplan/plugin/errors.h"

namespace varplan::urdf {
namespace {

using xml::Sign;

void requireOrigin(const xml::XmlDocument& doc, const TiXmlElement* parent) {
  if (const TiXmlElement* origin = parent->FirstChildElement("origin")) {
    xml::numbersAttribute(doc, origin, "xyz", 3, Sign::Any);
    xml::numbersAttribute(doc, origin, "rpy", 3, Sign::Any);
  }
}

void requireGeometry(const xml::XmlDocument& doc, const TiXmlElement* geometry) {
  for (const TiXmlElement* shape = geometry->FirstChildElement(); shape;
       shape = shape->NextSiblingElement()) {
    const std::string kind = shape->Value();
    if (kind == "box") xml::numbersAttribute(doc, shape, "size", 3, Sign::Positive);
    if (kind == "sphere" || kind == "cylinder")
      xml::numbersAttribute(doc, shape, "radius", 1, Sign::Positive);
    if (kind == "cylinder") xml::numbersAttribute(doc, shape, "length", 1, Sign::Positive);
    if (kind == "mesh") xml::numbersAttribute(doc, shape, "scale", 3, Sign::NonZero);
  }
}

}  // namespace

void validateNumbers(const xml::XmlDocument& doc) {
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
      xml::numbersAttribute(doc, axis, "xyz", 3, Sign::Any);
  }
}

}  // namespace varplan::urdf
