#pragma once
/** \file
 * \brief Per-thread working memory of collision queries, beside the immutable backends.
 */
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "varplan/plugin/robot_model.h"

namespace varplan {

/** \brief What one thread's collision queries compute and keep between calls, as Pinocchio's
 *  Data beside its Model: the link poses of the configuration posed last, so that a distance,
 *  its gradient and a collision check at one configuration run the forward kinematics once,
 *  and the backends' scratch buffers, so that a query neither allocates nor keeps hidden
 *  thread_local state. A context is never shared between threads: each loop of queries holds
 *  its own (the CollisionBackend calls without one use one per thread). */
class QueryContext {
 public:
  QueryContext() = default;
  QueryContext(const QueryContext&) = delete;
  QueryContext& operator=(const QueryContext&) = delete;

  /** \brief robot.linkPoses(q), computed only when the robot or q differ from the last call.
   *  The reference stays valid until the next call. */
  const std::vector<Eigen::Isometry3d>& linkPoses(const RobotModel& robot, const Configuration& q);

  /** \brief The scratch of type T that `owner` (a backend) keeps here, made on first use and
   *  kept across queries; a backend clears what it reuses. At most kSlots owners keep scratch
   *  in one context (the least recently used gives way). */
  template <class T>
  T& scratch(const void* owner) {
    return *static_cast<T*>(
        slot(owner, &kTag<T>, [] { return std::shared_ptr<void>(std::make_shared<T>()); }));
  }

  static constexpr std::size_t kSlots = 8;

 private:
  template <class T>
  static constexpr char kTag = 0;  ///< its address names T (within one library)
  struct Slot {
    const void* owner;
    const void* type;
    std::shared_ptr<void> data;
  };
  void* slot(const void* owner, const void* type, std::shared_ptr<void> (*make)());

  std::uint64_t robot_ = 0;  ///< RobotModel::instanceId() of the poses, 0 for none
  Configuration q_;
  std::vector<Eigen::Isometry3d> poses_;
  std::vector<Slot> slots_;  ///< the most recently used first
};

}  // namespace varplan
