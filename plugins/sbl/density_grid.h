#pragma once
/** \file
 * \brief The coarse grid over projected joints with which SBL estimates milestone density.
 */
#include <cstdint>
#include <map>
#include <random>
#include <vector>

#include <Eigen/Core>

namespace varplan::sbl {

/** \brief Milestones binned by the cell of their projection on a few joints.
 *
 * Picking a non-empty cell uniformly and then a milestone of that cell uniformly
 * selects milestone m with probability proportional to 1 / (milestones in m's cell):
 * the P(m) = 1/d(m) of Sanchez and Latombe, with d(m) the local density.
 */
class DensityGrid {
 public:
  DensityGrid(std::vector<int> joints, double cell_size);

  void insert(int milestone, const Eigen::VectorXd& q);
  void erase(int milestone, const Eigen::VectorXd& q);
  bool empty() const { return cells_.empty(); }
  /** \brief The milestones in the cell of q's projection (empty if none). */
  const std::vector<int>& cellOf(const Eigen::VectorXd& q) const;
  /** \brief A milestone drawn with probability inversely proportional to its cell's count. */
  int select(std::mt19937_64& rng) const;

 private:
  using Key = std::vector<std::int64_t>;
  Key keyOf(const Eigen::VectorXd& q) const;

  std::vector<int> joints_;
  double cell_size_;
  std::vector<std::vector<int>> cells_;  ///< non-empty cells only
  std::vector<Key> keys_;                ///< the key of each cell in cells_
  std::map<Key, std::size_t> index_;     ///< cell key to its place in cells_ (ordered: deterministic)
};

}  // namespace varplan::sbl
