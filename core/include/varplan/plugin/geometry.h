#pragma once
/** \file
 * \brief Backend-neutral descriptions of collision geometry.
 *
 * Robot models and worlds describe their bodies with these types, and every
 * collision backend consumes them, so that any backend can run any robot in
 * any world. Planar shapes (Rectangle, Polygon) lie in the local xy-plane of
 * their pose; 3D backends extrude them along local z.
 */
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "varplan/plugin/types.h"

namespace varplan {

/** \brief Planar rectangle centred on its pose, sides size.x() by size.y(). */
struct Rectangle {
  Eigen::Vector2d size;
};

/** \brief Simple planar polygon (convex or not), vertices in order. */
struct Polygon {
  std::vector<Eigen::Vector2d> vertices;
};

/** \brief Box centred on its pose. */
struct Box {
  Eigen::Vector3d size;
};

struct Sphere {
  double radius;
};

/** \brief Cylinder along local z, centred on its pose. */
struct Cylinder {
  double radius;
  double length;
};

/** \brief Capsule along local z; length is that of the cylindrical part (FCL's convention). */
struct Capsule {
  double radius;
  double length;
};

/** \brief Triangle mesh stored in a file, scaled per axis. */
struct Mesh {
  std::filesystem::path file;
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
};

using Shape = std::variant<Rectangle, Polygon, Box, Sphere, Cylinder, Capsule, Mesh>;

/** \brief True for the planar shapes (Rectangle, Polygon). */
bool isPlanar(const Shape& shape);

/** \brief Human-readable name of the shape's kind ("rectangle", "box", ...). */
std::string shapeKindName(const Shape& shape);

/** \brief One rigid collision body: a shape and its pose in the owner's frame. */
struct Body {
  std::string name;
  Shape shape;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

/** \brief Axis-aligned planar workspace rectangle; everything outside it is obstacle. */
struct PlanarBounds {
  Eigen::Vector2d min;
  Eigen::Vector2d max;
};

/** \brief The static obstacles, with poses in the world (robot root) frame. */
struct World {
  std::vector<Body> obstacles;
  std::optional<PlanarBounds> bounds;
};

}  // namespace varplan
