// Every collision-backend plugin, on the bundled problems it can take: the distance and the
// boolean check agree, gradients match finite differences, padding lowers obstacle
// distances by exactly the padding, the closest bodies are named, and a distance asked only
// below a bound is exact below it.
#include <map>

#include "conformance/conformance.h"
#include "support/finite_difference.h"

namespace varplan::test {
namespace {

// One line per collision-backend plugin: the problems its suite plans in (3D backends take
// planar problems too, extruded).
const std::vector<std::string> kPlanar{"problems/planar/six_link_five_obstacles.yaml"};
const std::vector<std::string> kAll{"problems/planar/six_link_five_obstacles.yaml",
                                    "problems/spatial/seven_dof_shelf.yaml",
                                    "problems/spatial/iiwa_shelf.yaml"};
const std::map<std::string, std::vector<std::string>> kSampleProblems{
    {"planar_polygon", kPlanar}, {"fcl", kAll}, {"bullet", kAll}, {"spheres", kAll}};

struct Loaded {
  Problem problem;
  Scene scene;
};

class CollisionBackendConformance : public ::testing::TestWithParam<std::string> {
 protected:
  std::vector<Loaded> scenes() const {
    std::vector<Loaded> out;
    const auto found = kSampleProblems.find(GetParam());
    if (found == kSampleProblems.end()) {
      ADD_FAILURE() << "collision plugin '" << GetParam() << "' has no sample problem in kSampleProblems";
      return out;
    }
    for (const std::string& file : found->second) {
      Problem problem = loadProblem(sourceFile(file), {"plugins.collision=" + GetParam()});
      Scene scene = buildScene(problem, installedPlugins());
      out.push_back({std::move(problem), std::move(scene)});
    }
    return out;
  }
};

TEST_P(CollisionBackendConformance, DistanceAndBooleanCheckAgree) {
  std::mt19937 rng(3);
  for (const Loaded& s : scenes()) {
    int free = 0, colliding = 0;
    for (int sample = 0; sample < 200; ++sample) {
      const Configuration q = randomConfiguration(*s.scene.robot, rng);
      const DistanceResult d = s.scene.backend->distance(q);
      const bool collides = s.scene.backend->inCollision(q);
      if (d.distance > 1e-6) {
        EXPECT_FALSE(collides) << s.problem.file << " d=" << d.distance;
      }
      if (d.distance < -1e-6 || (d.distance <= 0.0 && !d.depth_known)) {
        EXPECT_TRUE(collides) << s.problem.file;
      }
      (d.distance > 0.0 ? free : colliding) += 1;
      const DistanceResult again = s.scene.backend->distance(q);
      EXPECT_EQ(again.distance, d.distance)
          << s.problem.file << " sample " << sample << ": not deterministic";
    }
    EXPECT_GT(free, 0) << s.problem.file;
    EXPECT_GT(colliding, 0) << s.problem.file << ": the samples should hit obstacles too";
  }
}

TEST_P(CollisionBackendConformance, DistanceBelowIsExactBelowItsBoundAndAtLeastItAbove) {
  std::mt19937 rng(7);
  for (const Loaded& s : scenes()) {
    const CollisionBackend& backend = *s.scene.backend;
    int below = 0, above = 0;
    for (int sample = 0; sample < 200; ++sample) {
      const Configuration q = randomConfiguration(*s.scene.robot, rng);
      const std::vector<Eigen::Isometry3d> poses = s.scene.robot->linkPoses(q);
      const double exact = backend.distanceAt(poses).distance;
      for (double enough : {exact - 0.05, exact - 1e-6, exact + 1e-6, exact + 0.05, 0.0, 0.1}) {
        const DistanceResult bounded = backend.distanceBelowAt(poses, enough);
        if (exact < enough) {
          EXPECT_EQ(bounded.distance, exact)
              << s.problem.file << " sample " << sample << " enough " << enough;
          ++below;
        } else {
          EXPECT_GE(bounded.distance, enough) << s.problem.file << " sample " << sample << " exact " << exact;
          ++above;
        }
      }
    }
    EXPECT_GT(below, 100);
    EXPECT_GT(above, 100);
  }
}

bool samePair(const DistanceResult& x, const DistanceResult& y) {
  auto key = [](const BodyRef& r) { return std::tuple(int(r.kind), r.index, r.body); };
  return key(x.body_a) == key(y.body_a) && key(x.body_b) == key(y.body_b);
}

TEST_P(CollisionBackendConformance, GradientsMatchFiniteDifferencesWhereTheClosestPairHolds) {
  std::mt19937 rng(5);
  for (const Loaded& s : scenes()) {
    const CollisionBackend& backend = *s.scene.backend;
    int compared = 0;
    for (int sample = 0; sample < 300 && compared < 20; ++sample) {
      const Configuration q = randomConfiguration(*s.scene.robot, rng);
      const DistanceResult d = backend.distance(q, true);
      if (d.distance < 1e-3) continue;
      constexpr double h = 1e-6;
      bool same = true;
      for (int j = 0; j < q.size() && same; ++j) {
        Configuration plus = q, minus = q;
        plus[j] += h;
        minus[j] -= h;
        same = samePair(backend.distance(plus), d) && samePair(backend.distance(minus), d);
      }
      if (!same) continue;
      const Eigen::VectorXd numeric = centralGradient(
          [&backend](const Eigen::VectorXd& x) { return backend.distance(x).distance; }, q, h);
      EXPECT_LT((d.gradient - numeric).cwiseAbs().maxCoeff(), 1e-4 * (1.0 + numeric.norm()))
          << s.problem.file << ": " << backend.describe(d) << "\n"
          << d.gradient.transpose() << "\nvs\n"
          << numeric.transpose();
      ++compared;
    }
    EXPECT_GE(compared, 5) << s.problem.file << ": too few free samples with a stable closest pair";
  }
}

TEST_P(CollisionBackendConformance, PaddingLowersObstacleDistancesByThePadding) {
  std::mt19937 rng(9);
  constexpr double kPadding = 0.005;  // below the spheres backend's 9 mm from the seven-DOF base to the table
  for (const Loaded& s : scenes()) {
    CollisionOptions options;
    options.padding = kPadding;
    const auto padded =
        installedPlugins().createCollisionBackend(GetParam(), *s.scene.robot, s.problem.world, options);
    int compared = 0;
    for (int sample = 0; sample < 100; ++sample) {
      const Configuration q = randomConfiguration(*s.scene.robot, rng);
      const DistanceResult bare = s.scene.backend->distance(q), inflated = padded->distance(q);
      if (bare.distance <= kPadding || bare.body_b.kind != BodyRef::Kind::Obstacle ||
          !samePair(bare, inflated))
        continue;
      EXPECT_NEAR(inflated.distance, bare.distance - kPadding, 1e-9) << s.problem.file;
      ++compared;
    }
    EXPECT_GT(compared, 0) << s.problem.file;
  }
}

TEST_P(CollisionBackendConformance, NamesTheClosestBodies) {
  std::mt19937 rng(13);
  for (const Loaded& s : scenes()) {
    const Configuration q = randomConfiguration(*s.scene.robot, rng);
    const DistanceResult d = s.scene.backend->distance(q);
    ASSERT_EQ(d.body_a.kind, BodyRef::Kind::RobotLink);
    const std::string words = s.scene.backend->describe(d);
    EXPECT_NE(words.find(s.scene.robot->linkName(d.body_a.index)), std::string::npos) << words;
    EXPECT_EQ(s.scene.backend->name(), GetParam());
  }
}

INSTANTIATE_TEST_SUITE_P(Installed, CollisionBackendConformance,
                         ::testing::ValuesIn(pluginsOfKind(PluginKind::CollisionBackend)), paramName);

}  // namespace
}  // namespace varplan::test
