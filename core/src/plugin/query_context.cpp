#include "varplan/plugin/query_context.h"

#include <algorithm>

namespace varplan {

const std::vector<Eigen::Isometry3d>& QueryContext::linkPoses(const RobotModel& robot,
                                                              const Configuration& q) {
  const bool same = robot_ == robot.instanceId() && q_.size() == q.size() && q_ == q;
  if (!same) {
    robot_ = 0;  // until the poses are in: linkPoses may throw
    poses_ = robot.linkPoses(q);
    q_ = q;
    robot_ = robot.instanceId();
  }
  return poses_;
}

void* QueryContext::slot(const void* owner, const void* type, std::shared_ptr<void> (*make)()) {
  auto found = std::find_if(slots_.begin(), slots_.end(),
                            [&](const Slot& s) { return s.owner == owner && s.type == type; });
  if (found == slots_.end()) {
    if (slots_.size() >= kSlots) slots_.pop_back();
    slots_.insert(slots_.begin(), Slot{owner, type, make()});
  } else if (found != slots_.begin()) {
    std::rotate(slots_.begin(), found, found + 1);
  }
  return slots_.front().data.get();
}

}  // namespace varplan
