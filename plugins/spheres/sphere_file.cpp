#include "sphere_file.h"

#include "varplan/plugin/errors.h"
#include "xml_document.h"

namespace varplan::spheres {
namespace {

/** The sphere of one <collision>: its radius, and its centre from the <origin> (a sphere
 *  turns into itself, so rpy does not matter). */
Eigen::Vector4d collisionSphere(const xml::XmlDocument& doc, const TiXmlElement* collision) {
  const TiXmlElement* geometry = collision->FirstChildElement("geometry");
  const TiXmlElement* sphere = geometry ? geometry->FirstChildElement("sphere") : nullptr;
  if (sphere == nullptr) {
    throw InputError(doc.where(geometry ? geometry : collision),
                     "a sphere file's <collision> geometry must be a <sphere radius=...>");
  }
  const auto radius = xml::numbersAttribute(doc, sphere, "radius", 1, xml::Sign::Positive);
  if (!radius) throw InputError(doc.where(sphere), "<sphere> has no radius");
  Eigen::Vector4d out(0.0, 0.0, 0.0, radius->front());
  if (const TiXmlElement* origin = collision->FirstChildElement("origin")) {
    if (const auto xyz = xml::numbersAttribute(doc, origin, "xyz", 3))
      out.head<3>() << (*xyz)[0], (*xyz)[1], (*xyz)[2];
  }
  return out;
}

}  // namespace

std::map<std::string, FileSpheres> readSphereFile(const std::filesystem::path& file) {
  const xml::XmlDocument doc(file, xml::readTextFile(file));
  if (std::string(doc.root()->Value()) != "robot")
    throw InputError(doc.where(doc.root()), "a sphere file is a URDF: its root element must be <robot>");
  std::map<std::string, FileSpheres> links;
  for (const TiXmlElement* link = doc.root()->FirstChildElement("link"); link != nullptr;
       link = link->NextSiblingElement("link")) {
    const char* name = link->Attribute("name");
    if (name == nullptr) throw InputError(doc.where(link), "<link> has no name");
    FileSpheres spheres{{}, doc.where(link)};
    for (const TiXmlElement* collision = link->FirstChildElement("collision"); collision != nullptr;
         collision = collision->NextSiblingElement("collision")) {
      spheres.spheres.push_back(collisionSphere(doc, collision));
    }
    if (spheres.spheres.empty()) continue;
    const auto [where, added] = links.emplace(name, std::move(spheres));
    if (!added) {
      throw InputError(doc.where(link), "link '" + std::string(name) + "' is named twice (first at " +
                                            where->second.where + ")");
    }
  }
  return links;
}

}  // namespace varplan::spheres
