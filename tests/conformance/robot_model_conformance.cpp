// Every robot-model plugin: names and limits that agree, point Jacobians against finite
// differences of its own kinematics, and sweep bounds that cover sampled motion.
#include <map>

#include "conformance/conformance.h"
#include "mesh_loader.h"
#include "support/finite_difference.h"
#include "varplan/kit/spatial/bounding_box.h"

namespace varplan::test {
namespace {

// One line per robot-model plugin: the robot files its suite loads.
const std::map<std::string, std::vector<std::string>> kSampleRobots{
    {"planar_chain", {"robots/planar/two_link.yaml", "robots/planar/six_link.yaml"}},
    {"urdf",
     {"robots/spatial/seven_dof_arm.urdf", "robots/spatial/snake_16.urdf", "robots/panda/panda.urdf"}},
};

class RobotModelConformance : public ::testing::TestWithParam<std::string> {
 protected:
  std::vector<std::unique_ptr<RobotModel>> robots() const {
    std::vector<std::unique_ptr<RobotModel>> out;
    const auto found = kSampleRobots.find(GetParam());
    if (found == kSampleRobots.end()) {
      ADD_FAILURE() << "robot-model plugin '" << GetParam() << "' has no sample robot in kSampleRobots";
      return out;
    }
    for (const std::string& file : found->second) {
      RobotSource source;
      source.file = sourceFile(file);
      out.push_back(installedPlugins().createRobotModel(GetParam(), source));
    }
    return out;
  }
};

TEST_P(RobotModelConformance, NamesLimitsAndPairsAgree) {
  for (const auto& robot : robots()) {
    ASSERT_GT(robot->dof(), 0);
    Configuration middle(robot->dof());
    for (int j = 0; j < robot->dof(); ++j) {
      const JointLimit limit = robot->jointLimit(j);
      EXPECT_LT(limit.lower, limit.upper) << robot->jointName(j);
      EXPECT_FALSE(robot->jointName(j).empty());
      middle[j] =
          std::isfinite(limit.lower) && std::isfinite(limit.upper) ? 0.5 * (limit.lower + limit.upper) : 0.0;
    }
    EXPECT_TRUE(robot->withinLimits(middle));
    for (int j = 0; j < robot->dof(); ++j) {
      if (!std::isfinite(robot->jointLimit(j).upper)) continue;
      Configuration outside = middle;
      outside[j] = robot->jointLimit(j).upper + 1e-3;
      EXPECT_FALSE(robot->withinLimits(outside)) << robot->jointName(j);
    }
    EXPECT_EQ(static_cast<int>(robot->linkPoses(middle).size()), robot->linkCount());
    for (const auto& [a, b] : robot->selfCollisionPairs()) {
      EXPECT_LT(a, b);
      EXPECT_LT(b, robot->linkCount());
    }
    EXPECT_EQ(robot->sweepBounds().size(), robot->dof());
  }
}

TEST_P(RobotModelConformance, PointJacobiansMatchFiniteDifferencesOfTheKinematics) {
  std::mt19937 rng(7);
  for (const auto& robot : robots()) {
    for (int sample = 0; sample < 5; ++sample) {
      const Configuration q = randomConfiguration(*robot, rng);
      const std::vector<Eigen::Isometry3d> poses = robot->linkPoses(q);
      for (int link = 0; link < robot->linkCount(); ++link) {
        const Eigen::Vector3d local(0.013, -0.021, 0.017);  // a point fixed to the link, off its axes
        const Eigen::Vector3d point = poses[std::size_t(link)] * local;
        auto position = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
          return robot->linkPoses(x)[std::size_t(link)] * local;
        };
        const Eigen::MatrixXd numeric = centralJacobian(position, q, 1e-6);
        const Eigen::Matrix3Xd analytic = robot->pointJacobian(q, link, point);
        EXPECT_LT((analytic - numeric).cwiseAbs().maxCoeff(), 1e-6 * (1.0 + numeric.cwiseAbs().maxCoeff()))
            << robot->linkName(link) << "\n"
            << analytic << "\nvs\n"
            << numeric;
      }
    }
  }
}

/** Points of a body in its link's frame: the corners of a primitive's box, a mesh's vertices. */
std::vector<Eigen::Vector3d> bodyPoints(const Body& body) {
  std::vector<Eigen::Vector3d> points{body.pose.translation()};
  if (const auto* mesh = std::get_if<Mesh>(&body.shape)) {
    for (const Eigen::Vector3d& v : mesh::loadMesh(mesh->file, mesh->scale)->vertices)
      points.push_back(body.pose * v);
  }
  const std::optional<Aabb> box = primitiveBounds(body.shape);
  if (!box) return points;
  for (int corner = 0; corner < 8; ++corner) {
    points.push_back(body.pose * Eigen::Vector3d(corner & 1 ? box->hi.x() : box->lo.x(),
                                                 corner & 2 ? box->hi.y() : box->lo.y(),
                                                 corner & 4 ? box->hi.z() : box->lo.z()));
  }
  return points;
}

TEST_P(RobotModelConformance, SweepBoundsCoverTheMotionOfBodyPoints) {
  std::mt19937 rng(11);
  for (const auto& robot : robots()) {
    const Eigen::VectorXd r = robot->sweepBounds();
    for (int sample = 0; sample < 20; ++sample) {
      const Configuration a = randomConfiguration(*robot, rng), b = randomConfiguration(*robot, rng);
      const std::vector<Eigen::Isometry3d> from = robot->linkPoses(a);
      for (double t = 0.1; t <= 1.0; t += 0.1) {
        const Configuration q = a + t * (b - a);
        const double bound = r.cwiseProduct((q - a).cwiseAbs()).sum();
        const std::vector<Eigen::Isometry3d> to = robot->linkPoses(q);
        for (int link = 0; link < robot->linkCount(); ++link) {
          for (const Body& body : robot->linkBodies(link)) {
            for (const Eigen::Vector3d& p : bodyPoints(body)) {
              const double moved = (to[std::size_t(link)] * p - from[std::size_t(link)] * p).norm();
              EXPECT_LE(moved, bound + 1e-9) << robot->linkName(link);
            }
          }
        }
      }
    }
  }
}

/** sweepBoundsAt(q) bounds every body point's speed at q (finite differences of its motion),
 *  is no more than sweepBounds(), and changes between two configurations by no more than the
 *  global sweep between them: what PathChecker's per-piece rates rest on. */
TEST_P(RobotModelConformance, SweepBoundsAtAConfigurationCoverItsMotionAndChangeNoFasterThanTheSweep) {
  std::mt19937 rng(13);
  for (const auto& robot : robots()) {
    const Eigen::VectorXd r = robot->sweepBounds();
    for (int sample = 0; sample < 20; ++sample) {
      const Configuration q = randomConfiguration(*robot, rng), q2 = randomConfiguration(*robot, rng);
      const Eigen::VectorXd dq = (q2 - q).normalized();
      const std::vector<Eigen::Isometry3d> at = robot->linkPoses(q), near = robot->linkPoses(q + 1e-7 * dq);
      const Eigen::VectorXd rho = robot->sweepBoundsAt(at);
      ASSERT_TRUE((rho.array() >= 0.0).all() && (rho.array() <= r.array() + 1e-12).all()) << rho.transpose();
      const double bound = rho.dot(dq.cwiseAbs());
      for (int link = 0; link < robot->linkCount(); ++link) {
        for (const Body& body : robot->linkBodies(link)) {
          for (const Eigen::Vector3d& p : bodyPoints(body)) {
            const double speed = (near[std::size_t(link)] * p - at[std::size_t(link)] * p).norm() / 1e-7;
            ASSERT_LE(speed, bound * (1 + 1e-5) + 1e-9) << robot->linkName(link) << " at " << q.transpose();
          }
        }
      }
      const Eigen::VectorXd rho2 = robot->sweepBoundsAt(robot->linkPoses(q2));
      ASSERT_LE((rho2 - rho).cwiseAbs().maxCoeff(), r.dot((q2 - q).cwiseAbs()) + 1e-12);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Installed, RobotModelConformance,
                         ::testing::ValuesIn(pluginsOfKind(PluginKind::RobotModel)), paramName);

}  // namespace
}  // namespace varplan::test
