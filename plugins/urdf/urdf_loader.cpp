// Reads a URDF into a TreeSpec: TinyXML first for positioned errors, then urdfdom.
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "mesh_loader.h"
#include "srdf_reader.h"
#include "urdf_model.h"
#include "urdf_numbers.h"
#include "varplan/kit/loading/mesh_uri.h"
#include "varplan/kit/spatial/bounding_box.h"
#include "varplan/plugin/errors.h"
#include "xml_document.h"

namespace varplan::urdf {
namespace {

namespace fs = std::filesystem;

bool isMovable(int type) {
  return type == ::urdf::Joint::REVOLUTE || type == ::urdf::Joint::CONTINUOUS ||
         type == ::urdf::Joint::PRISMATIC;
}

const char* requiredAttribute(const xml::XmlDocument& doc, const TiXmlElement* element, const char* name) {
  const char* value = element->Attribute(name);
  if (value == nullptr || *value == '\0') {
    throw InputError(doc.where(element),
                     std::string("<") + element->Value() + "> has no '" + name + "' attribute");
  }
  return value;
}

/** Checks what urdfdom would reject without saying where: names, joint types, links, limits. */
void validateXml(const xml::XmlDocument& doc, std::map<std::string, const TiXmlElement*>& links,
                 std::map<std::string, const TiXmlElement*>& joints) {
  const TiXmlElement* robot = doc.root();
  if (std::string(robot->Value()) != "robot") {
    throw InputError(doc.where(robot),
                     std::string("the root element is <") + robot->Value() + ">, not <robot>");
  }
  for (const TiXmlElement* link = robot->FirstChildElement("link"); link;
       link = link->NextSiblingElement("link")) {
    const std::string name = requiredAttribute(doc, link, "name");
    if (!links.emplace(name, link).second) throw InputError(doc.where(link), "duplicate link '" + name + "'");
  }
  if (links.size() > std::size_t(kMaxRobotLinks)) {
    throw InputError(doc.where(robot), "the robot has " + std::to_string(links.size()) + " links; at most " +
                                           std::to_string(kMaxRobotLinks) + " are supported");
  }
  static const std::set<std::string> types{"revolute", "continuous", "prismatic",
                                           "fixed",    "floating",   "planar"};
  for (const TiXmlElement* joint = robot->FirstChildElement("joint"); joint;
       joint = joint->NextSiblingElement("joint")) {
    const std::string name = requiredAttribute(doc, joint, "name");
    if (!joints.emplace(name, joint).second)
      throw InputError(doc.where(joint), "duplicate joint '" + name + "'");
    const std::string type = requiredAttribute(doc, joint, "type");
    if (!types.count(type))
      throw InputError(doc.where(joint), "joint '" + name + "' has unknown type '" + type + "'");
    for (const char* end : {"parent", "child"}) {
      const TiXmlElement* element = joint->FirstChildElement(end);
      if (element == nullptr) throw InputError(doc.where(joint), "joint '" + name + "' has no <" + end + ">");
      const std::string link = requiredAttribute(doc, element, "link");
      if (!links.count(link)) {
        throw InputError(doc.where(element),
                         "joint '" + name + "' names unknown " + end + " link '" + link + "'");
      }
    }
    if (type == "revolute" || type == "prismatic") {
      const TiXmlElement* limit = joint->FirstChildElement("limit");
      if (limit == nullptr)
        throw InputError(doc.where(joint), "joint '" + name + "' (" + type + ") has no <limit>");
      double lower = 0.0, upper = 0.0;
      if (limit->QueryDoubleAttribute("lower", &lower) == TIXML_WRONG_TYPE ||
          limit->QueryDoubleAttribute("upper", &upper) == TIXML_WRONG_TYPE || !std::isfinite(lower) ||
          !std::isfinite(upper)) {
        throw InputError(doc.where(limit), "joint '" + name + "': lower and upper must be finite numbers");
      }
      if (lower > upper) throw InputError(doc.where(limit), "joint '" + name + "': lower limit above upper");
    }
    const TiXmlElement* axis = joint->FirstChildElement("axis");
    if (axis != nullptr && (type == "revolute" || type == "continuous" || type == "prismatic")) {
      const char* xyz = axis->Attribute("xyz");
      double x = 0, y = 0, z = 0;
      if (xyz == nullptr || std::sscanf(xyz, "%lf %lf %lf", &x, &y, &z) != 3 ||
          !(x * x + y * y + z * z > 0.0)) {
        throw InputError(doc.where(axis), "joint '" + name + "': axis must be three numbers, not all zero");
      }
    }
  }
}

Eigen::Isometry3d toIsometry(const ::urdf::Pose& pose) {
  double x, y, z, w;
  pose.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  result.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  result.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return result;
}

bool positiveFinite(double x) {
  return x > 0.0 && std::isfinite(x);
}

Body toBody(const xml::XmlDocument& doc, const TiXmlElement* link_element, const std::string& link,
            const ::urdf::Collision& collision, int index, double& radius) {
  Body body;
  body.name = link + "/" + (collision.name.empty() ? "collision" + std::to_string(index) : collision.name);
  body.pose = toIsometry(collision.origin);
  const std::string where = doc.where(link_element);
  if (!body.pose.matrix().allFinite())
    throw InputError(where, "link '" + link + "': the <collision> origin must be finite numbers");
  if (!collision.geometry) throw InputError(where, "link '" + link + "': <collision> without geometry");
  switch (collision.geometry->type) {
    case ::urdf::Geometry::BOX: {
      const auto& box = static_cast<const ::urdf::Box&>(*collision.geometry);
      if (!(positiveFinite(box.dim.x) && positiveFinite(box.dim.y) && positiveFinite(box.dim.z)))
        throw InputError(where, "link '" + link + "': box sizes must be positive finite numbers");
      body.shape = Box{{box.dim.x, box.dim.y, box.dim.z}};
      break;
    }
    case ::urdf::Geometry::SPHERE: {
      const auto& sphere = static_cast<const ::urdf::Sphere&>(*collision.geometry);
      if (!positiveFinite(sphere.radius))
        throw InputError(where, "link '" + link + "': sphere radius must be a positive finite number");
      body.shape = Sphere{sphere.radius};
      break;
    }
    case ::urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const ::urdf::Cylinder&>(*collision.geometry);
      if (!(positiveFinite(cylinder.radius) && positiveFinite(cylinder.length)))
        throw InputError(where,
                         "link '" + link + "': cylinder radius and length must be positive finite numbers");
      body.shape = Cylinder{cylinder.radius, cylinder.length};
      break;
    }
    case ::urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const ::urdf::Mesh&>(*collision.geometry);
      Mesh shape;
      shape.file = detail::resolveMeshUri(mesh.filename, doc.file().parent_path()).lexically_normal();
      shape.scale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      std::shared_ptr<const mesh::TriangleMesh> triangles;
      try {
        triangles = mesh::loadMesh(shape.file, shape.scale);
      } catch (const std::runtime_error& error) {
        throw InputError(where, "link '" + link + "': " + error.what() + " (from '" + mesh.filename + "')");
      }
      for (const Eigen::Vector3d& v : triangles->vertices) radius = std::max(radius, (body.pose * v).norm());
      body.shape = shape;
      return body;
    }
  }
  radius = std::max(radius, primitiveBounds(body.shape)->transformed(body.pose).maxNorm());
  return body;
}

/** Moving joints in chain order: those on the paths from the root to the tips, or, with
 *  no tip named, every moving joint: the tips are then the child links of the moving
 *  joints with no moving joint below them, in the order of their joints' names (one tip
 *  for a chain; a two-armed robot's two wrists). */
std::vector<::urdf::JointConstSharedPtr> chooseJoints(const ::urdf::ModelInterface& model,
                                                      const RobotSource& source) {
  auto path_to = [&](const std::string& tip) {
    std::vector<::urdf::JointConstSharedPtr> path;
    for (auto link = model.getLink(tip); link && link->parent_joint;
         link = model.getLink(link->parent_joint->parent_link_name)) {
      path.push_back(link->parent_joint);
    }
    std::reverse(path.begin(), path.end());
    return path;
  };
  std::vector<std::string> tips = source.tip_links;
  if (tips.empty()) {
    std::vector<::urdf::JointConstSharedPtr> moving;
    for (const auto& [name, joint] : model.joints_) {
      if (isMovable(joint->type) && !joint->mimic) moving.push_back(joint);
    }
    for (const auto& joint : moving) {
      const bool terminal = std::none_of(moving.begin(), moving.end(), [&](const auto& other) {
        if (other == joint) return false;
        const auto above = path_to(other->child_link_name);
        return std::find(above.begin(), above.end(), joint) != above.end();
      });
      if (terminal) tips.push_back(joint->child_link_name);
    }
  }
  std::vector<::urdf::JointConstSharedPtr> chosen;
  for (const std::string& tip : tips) {
    if (!model.getLink(tip)) {
      std::string names;
      for (const auto& [name, link] : model.links_) names += (names.empty() ? "" : ", ") + name;
      throw InputError(source.file.string(),
                       "tip link '" + tip + "' is not a link of the robot (links: " + names + ")");
    }
    for (const auto& joint : path_to(tip)) {
      if (joint->type == ::urdf::Joint::FLOATING || joint->type == ::urdf::Joint::PLANAR) {
        throw InputError(source.file.string(),
                         "joint '" + joint->name + "' is floating or planar: not supported");
      }
      if (isMovable(joint->type) && !joint->mimic &&
          std::find(chosen.begin(), chosen.end(), joint) == chosen.end()) {
        chosen.push_back(joint);
      }
    }
  }
  return chosen;
}

/** A joint off the chosen chain is held at zero, or at the limit nearest it: folded into the origin. */
void holdJoint(const ::urdf::Joint& joint, LinkNode& node) {
  double held = 0.0;
  if (joint.limits && joint.type != ::urdf::Joint::CONTINUOUS) {
    held = std::clamp(0.0, joint.limits->lower, joint.limits->upper);
  }
  if (node.kind == JointKind::Revolute) {
    node.origin.rotate(Eigen::AngleAxisd(held, node.axis));
  } else {
    node.origin.translate(held * node.axis);
  }
}

/** The links parent first (breadth first from the root), each with its joint and bodies. */
std::map<std::string, int> addLinks(const xml::XmlDocument& doc, const ::urdf::ModelInterface& model,
                                    const std::map<std::string, const TiXmlElement*>& link_elements,
                                    const std::vector<::urdf::JointConstSharedPtr>& chosen, TreeSpec& spec) {
  std::map<std::string, int> index;
  std::vector<::urdf::LinkConstSharedPtr> order{model.getRoot()};
  for (std::size_t i = 0; i < order.size(); ++i) {
    for (const auto& child : order[i]->child_links) order.push_back(child);
  }
  int groups = 0;
  for (const auto& link : order) {
    LinkNode node;
    node.name = link->name;
    if (const auto& joint = link->parent_joint) {
      node.parent = index.at(joint->parent_link_name);
      node.origin = toIsometry(joint->parent_to_joint_origin_transform);
      if (isMovable(joint->type))
        node.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z).normalized();

      node.kind = joint->type == ::urdf::Joint::PRISMATIC ? JointKind::Prismatic : JointKind::Revolute;
      const auto found = std::find(chosen.begin(), chosen.end(), joint);
      if (found != chosen.end()) {
        node.joint = static_cast<int>(found - chosen.begin());
      } else if (isMovable(joint->type)) {
        holdJoint(*joint, node);
      }
      node.rigid_group = node.joint >= 0 ? ++groups : spec.links[std::size_t(node.parent)].rigid_group;
    }
    double radius = 0.0;
    int c = 0;
    for (const auto& collision : link->collision_array) {
      node.bodies.push_back(toBody(doc, link_elements.at(link->name), link->name, *collision, c++, radius));
    }
    index[link->name] = static_cast<int>(spec.links.size());
    spec.links.push_back(std::move(node));
    spec.body_radius.push_back(radius);
  }
  return index;
}

void addJoints(const std::vector<::urdf::JointConstSharedPtr>& chosen,
               const std::map<std::string, int>& index, TreeSpec& spec) {
  for (const auto& joint : chosen) {
    JointSpec j;
    j.name = joint->name;
    j.kind = joint->type == ::urdf::Joint::PRISMATIC ? JointKind::Prismatic : JointKind::Revolute;
    const double inf = std::numeric_limits<double>::infinity();
    j.limit = {-inf, inf};
    if (joint->type != ::urdf::Joint::CONTINUOUS && joint->limits)
      j.limit = {joint->limits->lower, joint->limits->upper};
    if (joint->limits && joint->limits->velocity > 0.0 && std::isfinite(joint->limits->velocity))
      j.limit.velocity = joint->limits->velocity;
    j.child_link = index.at(joint->child_link_name);
    spec.joints.push_back(j);
  }
}

/** The SRDF's disabled pairs and the problem's allowed_collisions. */
void addAllowedPairs(const RobotSource& source, const std::map<std::string, int>& index, TreeSpec& spec) {
  if (!source.srdf.empty()) {
    for (const auto& [a, b] : readDisabledCollisions(source.srdf)) {
      if (index.count(a) && index.count(b)) spec.allowed_pairs.emplace_back(index.at(a), index.at(b));
    }
  }
  for (const auto& [a, b] : source.allowed_collisions) {
    for (const std::string& name : {a, b}) {
      if (!index.count(name)) {
        throw InputError(source.file.string(),
                         "allowed_collisions names '" + name + "', not a link of the robot");
      }
    }
    spec.allowed_pairs.emplace_back(index.at(a), index.at(b));
  }
}

}  // namespace

/** A URDF's joints must form a tree: no link the child of two joints, no loop. Checked here,
 *  before urdfdom, which builds such graphs out of shared pointers it then leaks (fuzz_urdf
 *  found it) and names neither the link nor the line. */
void requireKinematicTree(const xml::XmlDocument& doc,
                          const std::map<std::string, const TiXmlElement*>& joints) {
  std::map<std::string, const TiXmlElement*> parent_joint;  // child link -> its joint
  std::map<std::string, std::string> parent_of;
  for (const auto& [name, joint] : joints) {
    const std::string child = joint->FirstChildElement("child")->Attribute("link");
    const auto [first, inserted] = parent_joint.emplace(child, joint);
    if (!inserted) {
      throw InputError(doc.where(joint), "link '" + child + "' is the child of joint '" + name +
                                             "' and of the joint at " + doc.where(first->second) +
                                             ": a URDF's joints must form a tree");
    }
    parent_of[child] = joint->FirstChildElement("parent")->Attribute("link");
  }
  for (const auto& entry : parent_of) {
    const std::string& start = entry.first;
    std::string link = start;
    for (std::size_t steps = 0; parent_of.count(link); ++steps) {
      link = parent_of.at(link);
      if (steps > parent_of.size()) {
        throw InputError(doc.where(parent_joint.at(start)), "the joints form a loop through link '" + start +
                                                                "': a URDF's joints must form a tree");
      }
    }
  }
}

/** Joint origins and axes must be finite: urdfdom reads "nan" and "inf" as numbers. */
void requireFiniteJoints(const xml::XmlDocument& doc, const ::urdf::ModelInterface& model,
                         const std::map<std::string, const TiXmlElement*>& joints) {
  for (const auto& [name, joint] : model.joints_) {
    const ::urdf::Pose& o = joint->parent_to_joint_origin_transform;
    const Eigen::Matrix<double, 10, 1> values{o.position.x,  o.position.y, o.position.z, o.rotation.x,
                                              o.rotation.y,  o.rotation.z, o.rotation.w, joint->axis.x,
                                              joint->axis.y, joint->axis.z};
    if (!values.allFinite())
      throw InputError(doc.where(joints.at(name)),
                       "joint '" + name + "': origin and axis must be finite numbers");
  }
}

std::unique_ptr<RobotModel> loadUrdf(const RobotSource& source) {
  const std::string text = source.text.empty() ? xml::readTextFile(source.file) : source.text;
  const xml::XmlDocument doc(source.file, text);
  std::map<std::string, const TiXmlElement*> link_elements, joint_elements;
  validateXml(doc, link_elements, joint_elements);
  requireKinematicTree(doc, joint_elements);
  validateNumbers(doc);
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  const ::urdf::ModelInterfaceSharedPtr model = ::urdf::parseURDF(text);
  if (!model || !model->getRoot()) {
    throw InputError(source.file.string(),
                     "urdfdom rejected the URDF (a link with no parent other than the root, "
                     "a cycle, or a malformed element)");
  }
  requireFiniteJoints(doc, *model, joint_elements);
  const auto chosen = chooseJoints(*model, source);
  TreeSpec spec;
  const std::map<std::string, int> index = addLinks(doc, *model, link_elements, chosen, spec);
  addJoints(chosen, index, spec);
  if (spec.joints.empty())
    throw InputError(source.file.string(), "the robot has no moving joint to plan for");
  if (std::all_of(spec.links.begin(), spec.links.end(), [](const LinkNode& l) { return l.bodies.empty(); })) {
    throw InputError(source.file.string(), "no link has <collision> geometry: there is nothing to check");
  }
  addAllowedPairs(source, index, spec);
  return std::make_unique<UrdfModel>(std::move(spec));
}

}  // namespace varplan::urdf
