#pragma once
/** \file
 * \brief A concave mesh as the hulls of slabs cut across its longest side.
 */
#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "mesh_loader.h"

namespace varplan::mesh {

/** \brief Points whose hulls, one per slab, contain the mesh's solid: the mesh's box cut into
 *  `slabs` equal slabs across `axis`, each slab's points its mesh vertices and the corners of
 *  its triangles clipped to the slab.
 *
 *  Why the hulls contain the solid: a point of the solid in a slab lies on a line within the
 *  slab's plane through it, which leaves the (bounded) solid through its surface on both
 *  sides, at points of triangles clipped to that slab; the point is between them. A slab the
 *  mesh leaves empty has no points. */
std::vector<std::vector<Eigen::Vector3d>> slabPoints(const TriangleMesh& mesh, int axis, int slabs);

/** \brief The volume the mesh's triangles enclose (divergence theorem), or 0 for a mesh that
 *  encloses none or whose triangles are not consistently oriented (it comes out negative). */
double enclosedVolume(const TriangleMesh& mesh);

/** \brief The volume and surface area of a convex hull. */
struct HullMeasure {
  double volume = 0.0;
  double area = 0.0;
};
/** \brief The hull of some points measured by a backend's own hull algorithm. */
using HullMeasurer = std::function<HullMeasure(const std::vector<Eigen::Vector3d>&)>;

/** \brief How many slabs (1, 2, 4 or 8) the mesh's hull model takes, given its whole hull:
 *  the slabs doubled while a doubling takes from the hulls at least the volume of a layer
 *  kSlabDepth deep over the whole hull's surface (the UR5's forearm and upper arm lose
 *  centimetres, its gripper's fingers and the Panda's links less than a millimetre on
 *  average). `axis` is the mesh box's longest side. The choice trades tightness for pieces
 *  only: every cut's hulls contain the solid. */
struct SlabPlan {
  int axis = 0;
  int slabs = 1;
};
SlabPlan planSlabs(const TriangleMesh& mesh, const HullMeasure& whole, const HullMeasurer& measure);

/** \brief FNV-1a of the triangles' indices, for cache keys: a slab cut depends on them, not
 *  only on the vertices a derivation's key hashes. */
std::uint64_t trianglesHash(const TriangleMesh& mesh);

inline constexpr double kSlabDepth = 0.002;  ///< metres, as URDF meshes are: a tenth of the default clearance
inline constexpr int kMostSlabs = 8;

}  // namespace varplan::mesh
