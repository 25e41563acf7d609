#pragma once
// The relaxation benchmarks' scene: a planar chain of total reach 60 swings a quarter turn
// along a wavy seed that the relaxation straightens; its one obstacle is far away, so every
// iteration does the same work and times compare across sizes.
#include <cmath>
#include <memory>
#include <numbers>

#include "support/planar_fixtures.h"
#include "varplan/plugin/path_checker.h"
#include "varplan/plugin/path_utils.h"

namespace varplan::test {

struct SwingScene {
  std::unique_ptr<planar_chain::PlanarChainModel> chain;
  World world;
  std::unique_ptr<planar_polygon::PlanarPolygonBackend> backend;
  std::unique_ptr<PathChecker> checker;
  Path seed;

  SwingScene(int dof, int points) {
    chain = makeChain(std::vector<double>(static_cast<std::size_t>(dof), 60.0 / dof));
    world.obstacles.push_back(square(150, 150, 3));
    backend = std::make_unique<planar_polygon::PlanarPolygonBackend>(*chain, world, CollisionOptions{});
    checker = std::make_unique<PathChecker>(*chain, *backend);
    Configuration goal = Configuration::Zero(dof);
    goal[0] = deg(90);
    seed = straightPath(Configuration::Zero(dof), goal, static_cast<std::size_t>(points));
    for (std::size_t k = 1; k + 1 < seed.size(); ++k) {
      const double wave = std::sin(3.0 * std::numbers::pi * static_cast<double>(k) / (seed.size() - 1));
      seed[k] += Configuration::Constant(dof, 0.3 * wave / dof);  // small bends: no self-collision
    }
  }
};

}  // namespace varplan::test
