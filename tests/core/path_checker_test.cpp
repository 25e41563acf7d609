// The certified continuous check: collisions between free samples are found, and the
// certified least distance brackets a dense sampling of the true one.
#include "varplan/plugin/path_checker.h"

#include <gtest/gtest.h>

#include <random>

#include "support/independent_check.h"
#include "support/planar_fixtures.h"

namespace varplan::test {
namespace {

class PathCheckerTest : public ::testing::Test {
 protected:
  PathCheckerTest() : chain_(makeChain({10, 8})) {
    // A thin post on the 45-degree line, 14 from the base: between the stretched arm
    // pointing right and pointing up; with the elbow folded the arm reaches only 11.7.
    world_.obstacles.push_back(polygonBody({{9.9, 9.9}, {10.1, 9.9}, {10.1, 10.1}, {9.9, 10.1}}));
    backend_ = std::make_unique<planar_polygon::PlanarPolygonBackend>(*chain_, world_, CollisionOptions{});
    checker_ = std::make_unique<PathChecker>(*chain_, *backend_);
  }
  std::unique_ptr<planar_chain::PlanarChainModel> chain_;
  World world_;
  std::unique_ptr<planar_polygon::PlanarPolygonBackend> backend_;
  std::unique_ptr<PathChecker> checker_;
};

TEST_F(PathCheckerTest, FindsACollisionBetweenFreeEnds) {
  const Eigen::Vector2d a(0, 0), b(deg(90), 0);
  ASSERT_TRUE(checker_->isValid(a));
  ASSERT_TRUE(checker_->isValid(b));
  EXPECT_FALSE(checker_->segmentFree(a, b));
  EXPECT_TRUE(checker_->segmentDistance(a, b).collides());
  EXPECT_TRUE(pathCollidesIndependently(chain_->spec(), world_, {a, b}, 1e-3));
}

TEST_F(PathCheckerTest, CertifiesAFreeSegmentAndBracketsItsMinimum) {
  // Folded elbow: the arm sweeps under the post without touching it.
  const Eigen::Vector2d a(0, deg(100)), b(deg(90), deg(100));
  ASSERT_FALSE(pathCollidesIndependently(chain_->spec(), world_, {a, b}, 1e-4));
  EXPECT_TRUE(checker_->segmentFree(a, b));
  const ContinuousDistance certified = checker_->segmentDistance(a, b);
  double sampled = std::numeric_limits<double>::infinity();
  for (int s = 0; s <= 20000; ++s)
    sampled = std::min(sampled, checker_->distance(a + (s / 20000.0) * (b - a)));
  EXPECT_LE(certified.lower_bound, sampled);
  const double tolerance = std::max(PathChecker::kAbsTolerance, PathChecker::kRelTolerance * sampled);
  EXPECT_GE(certified.lower_bound, sampled - tolerance);
  EXPECT_GT(certified.lower_bound, 0.0);
}

TEST_F(PathCheckerTest, AgreesWithTheIndependentCheckOnRandomSegments) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-3.1, 3.1);
  int free = 0, blocked = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const Eigen::Vector2d a(angle(rng), angle(rng)), b(angle(rng), angle(rng));
    if (!checker_->isValid(a) || !checker_->isValid(b)) continue;
    const bool certified_free = checker_->segmentFree(a, b);
    const bool sampled_collides = pathCollidesIndependently(chain_->spec(), world_, {a, b}, 2e-4);
    // Certified free must never be contradicted; a refused segment may graze (distance < 1e-4).
    if (certified_free) {
      EXPECT_FALSE(sampled_collides) << a.transpose() << " -> " << b.transpose();
    }
    if (sampled_collides) {
      EXPECT_FALSE(certified_free);
    }
    (certified_free ? free : blocked)++;
  }
  EXPECT_GT(free, 10);
  EXPECT_GT(blocked, 10);
}

/** segmentKeeps: samples above `sampled`, the proof above `certified`. On the folded-elbow
 *  segment (least distance m): every sample keeps 0.99 m, proved above 0.9 m; asked to sample
 *  above 1.5 m it must refuse, since the proof above 0.9 m refines the pieces near the minimum
 *  below 0.2 m / R while d stays under 1.5 m over a width of at least m / R (Lipschitz). */
TEST_F(PathCheckerTest, SegmentKeepsSamplesAboveOneLevelAndProvesAnother) {
  const Eigen::Vector2d a(0, deg(100)), b(deg(90), deg(100));
  const double m = checker_->segmentDistance(a, b).lower_bound;
  ASSERT_GT(m, 0.1);
  const double da = checker_->distance(a), db = checker_->distance(b);
  EXPECT_TRUE(checker_->segmentKeeps(a, da, b, db, 0.99 * m, 0.9 * m));
  EXPECT_FALSE(checker_->segmentKeeps(a, da, b, db, 1.5 * m, 0.9 * m));
  EXPECT_FALSE(checker_->segmentFree(a, da, b, db, 1.01 * m + PathChecker::kAbsTolerance));
  EXPECT_THROW(checker_->segmentKeeps(a, da, b, db, 0.5 * m, 0.6 * m), std::invalid_argument);
}

/** pathKeeps: the same two levels over a whole path, and pathFree() is its single level. */
TEST_F(PathCheckerTest, PathKeepsSamplesAboveOneLevelAndProvesAnother) {
  const Path path{Eigen::Vector2d(0, deg(100)), Eigen::Vector2d(deg(45), deg(100)),
                  Eigen::Vector2d(deg(90), deg(100))};
  const double m = checker_->pathDistance(path).lower_bound;
  ASSERT_GT(m, 0.1);
  EXPECT_TRUE(checker_->pathKeeps(path, 0.99 * m, 0.9 * m));
  EXPECT_FALSE(checker_->pathKeeps(path, 1.5 * m, 0.9 * m));
  EXPECT_TRUE(checker_->pathFree(path, 0.9 * m));
  EXPECT_FALSE(checker_->pathFree(path, 1.01 * m + PathChecker::kAbsTolerance));
  EXPECT_FALSE(checker_->pathKeeps({}, 0.0, 0.0));
}

TEST_F(PathCheckerTest, PathKeepsFromAnswersAlikeFromAnySegmentAndNamesOneThatFails) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-3.1, 3.1);
  int kept = 0, refused = 0;
  for (int trial = 0; trial < 120; ++trial) {
    Path path;
    for (int k = 0; k < 4; ++k) path.push_back(Eigen::Vector2d(angle(rng), angle(rng)));
    const double sampled = 0.5, certified = 0.3;
    const bool keeps = checker_->pathKeeps(path, sampled, certified);
    (keeps ? kept : refused) += 1;
    for (std::size_t first :
         {PathVerdict::kNone, std::size_t(0), std::size_t(1), std::size_t(2), std::size_t(7)}) {
      const PathVerdict verdict = checker_->pathKeepsFrom(path, sampled, certified, first);
      EXPECT_EQ(verdict.keeps, keeps) << "trial " << trial << ", first " << first;
      if (verdict.keeps) {
        EXPECT_EQ(verdict.refused_segment, PathVerdict::kNone);
        continue;
      }
      const std::size_t k = verdict.refused_segment;
      ASSERT_LT(k + 1, path.size()) << "trial " << trial;
      EXPECT_FALSE(checker_->segmentKeeps(path[k], checker_->distance(path[k]), path[k + 1],
                                          checker_->distance(path[k + 1]), sampled, certified))
          << "trial " << trial << ", first " << first << ": segment " << k << " keeps";
    }
  }
  EXPECT_GT(kept, 5);
  EXPECT_GT(refused, 5);
  // A single point that refuses ends no segment.
  const PathVerdict lone = checker_->pathKeepsFrom({Eigen::Vector2d(0, deg(100))}, 1e9, 1e9, 0);
  EXPECT_FALSE(lone.keeps);
  EXPECT_EQ(lone.refused_segment, PathVerdict::kNone);
}

TEST_F(PathCheckerTest, PathDistanceStopsRefiningAtEnough) {
  const Path path{Eigen::Vector2d(0, deg(100)), Eigen::Vector2d(deg(45), deg(100)),
                  Eigen::Vector2d(deg(90), deg(100))};
  const double least = checker_->pathDistance(path).lower_bound;
  const double enough = 0.5 * least;
  const ContinuousDistance capped = checker_->pathDistance(path, enough);
  EXPECT_LE(capped.lower_bound, least + 1e-12);
  EXPECT_GE(capped.lower_bound,
            enough - std::max(PathChecker::kAbsTolerance, PathChecker::kRelTolerance * enough));
  EXPECT_LT(capped.evaluations, checker_->pathDistance(path).evaluations);
}

/** A backend whose model of a one-link arm reaches `reach` beyond the link: its distance
 *  falls at (r + reach) per radian toward q = 0.3, where it is -delta (a collision). */
class ReachingBackend final : public CollisionBackend {
 public:
  ReachingBackend(const RobotModel& robot, double reach, double delta)
      : CollisionBackend(robot, World{}, {}), reach_(reach), delta_(delta) {}
  std::string name() const override { return "reaching"; }
  double robotModelReach() const override { return reach_; }

 protected:
  DistanceResult doDistance(const std::vector<Eigen::Isometry3d>& poses, QueryContext&) const override {
    const Eigen::Matrix3d& r = poses[0].linear();
    const double q = std::atan2(r(1, 0), r(0, 0));
    DistanceResult result;
    result.distance = (robot().sweepBounds()[0] + reach_) * std::abs(q - 0.3) - delta_;
    return result;
  }

 private:
  double reach_, delta_;
};

/** Without the model's reach the Lipschitz bound of the segment 0 -> 1 rad would be
 *  (d0 + d1 - r) / 2 = reach / 2 - delta > 0: certified free without a sample, though the
 *  model collides at 0.3. With it the checker refines and refuses. */
TEST(PathCheckerModelReach, ABackendsReachBeyondTheBodiesWidensTheSweep) {
  const auto chain = makeChain({10});
  const double reach = 0.4, delta = 0.1;
  const ReachingBackend backend(*chain, reach, delta);
  const PathChecker checker(*chain, backend);
  const Eigen::VectorXd a = Eigen::VectorXd::Zero(1), b = Eigen::VectorXd::Ones(1);
  ASSERT_GT(checker.distance(a), 0.0);
  ASSERT_GT(checker.distance(b), 0.0);
  ASSERT_LT(checker.distance(Eigen::VectorXd::Constant(1, 0.3)), 0.0);
  const double r = chain->sweepBounds()[0];
  ASSERT_GT(0.5 * (checker.distance(a) + checker.distance(b) - r), 0.0);  // the unwidened bound
  EXPECT_FALSE(checker.segmentFree(a, b));
  EXPECT_LE(checker.segmentDistance(a, b).lower_bound, 0.0);
}

TEST_F(PathCheckerTest, PathDistanceIsTheLeastOverSegments) {
  const Path path{Eigen::Vector2d(0, deg(100)), Eigen::Vector2d(deg(45), deg(100)),
                  Eigen::Vector2d(deg(90), deg(100))};
  const ContinuousDistance whole = checker_->pathDistance(path);
  const double first = checker_->segmentDistance(path[0], path[1]).lower_bound;
  const double second = checker_->segmentDistance(path[1], path[2]).lower_bound;
  EXPECT_DOUBLE_EQ(whole.lower_bound, std::min(first, second));
  EXPECT_TRUE(checker_->pathFree(path));
}

TEST_F(PathCheckerTest, AStoppedCheckerRefusesWhatItCannotFinish) {
  // A free segment (the folded elbow under the post) needs more than a few evaluations to
  // certify; once the stop condition holds, the limited checker refuses it and a segment
  // distance keeps a bound that is still below the true one.
  const Eigen::Vector2d a(0, deg(100)), b(deg(90), deg(100));
  ASSERT_TRUE(checker_->segmentFree(a, b));
  CancelToken cancelled;
  cancelled.cancel();
  const PathChecker stopped = checker_->withStop(Termination(0.0, &cancelled));
  EXPECT_FALSE(stopped.segmentFree(a, b));
  const ContinuousDistance certified = checker_->segmentDistance(a, b);
  const ContinuousDistance cut_short = stopped.segmentDistance(a, b);
  EXPECT_LE(cut_short.evaluations, PathChecker::kEvaluationsPerStopCheck + 2);
  EXPECT_LT(cut_short.evaluations, certified.evaluations);
  EXPECT_LE(cut_short.lower_bound, certified.lower_bound);
  // Not stopped: the same answers as the checker it came from.
  CancelToken never;
  const PathChecker running = checker_->withStop(Termination(0.0, &never));
  EXPECT_TRUE(running.segmentFree(a, b));
  EXPECT_EQ(running.segmentDistance(a, b).lower_bound, certified.lower_bound);
}

TEST(PathCheckerLimits, OutsideTheLimitsIsInvalid) {
  auto chain = makeChain({5, 5}, 2.0, {{-1, 1}, {-1, 1}});
  planar_polygon::PlanarPolygonBackend backend(*chain, World{}, {});
  PathChecker checker(*chain, backend);
  EXPECT_TRUE(checker.isValid(Eigen::Vector2d(0.5, 0.5)));
  EXPECT_FALSE(checker.isValid(Eigen::Vector2d(1.5, 0.5)));
  EXPECT_FALSE(checker.pathFree({Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 1.2)}));
}

}  // namespace
}  // namespace varplan::test
