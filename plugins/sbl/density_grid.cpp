#include "density_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace varplan::sbl {

DensityGrid::DensityGrid(std::vector<int> joints, double cell_size)
    : joints_(std::move(joints)), cell_size_(cell_size) {
  if (!(cell_size_ > 0.0)) throw std::invalid_argument("DensityGrid: cell size must be positive");
}

DensityGrid::Key DensityGrid::keyOf(const Eigen::VectorXd& q) const {
  Key key;
  key.reserve(joints_.size());
  for (int j : joints_) key.push_back(static_cast<std::int64_t>(std::floor(q[j] / cell_size_)));
  return key;
}

void DensityGrid::insert(int milestone, const Eigen::VectorXd& q) {
  const Key key = keyOf(q);
  auto it = index_.find(key);
  if (it == index_.end()) {
    it = index_.emplace(key, cells_.size()).first;
    cells_.emplace_back();
    keys_.push_back(key);
  }
  cells_[it->second].push_back(milestone);
}

void DensityGrid::erase(int milestone, const Eigen::VectorXd& q) {
  auto it = index_.find(keyOf(q));
  if (it == index_.end()) throw std::logic_error("DensityGrid::erase: milestone not in the grid");
  const std::size_t slot = it->second;
  std::vector<int>& cell = cells_[slot];
  auto found = std::find(cell.begin(), cell.end(), milestone);
  if (found == cell.end()) throw std::logic_error("DensityGrid::erase: milestone not in its cell");
  *found = cell.back();
  cell.pop_back();
  if (!cell.empty()) return;
  // Keep cells_ dense: move the last cell into the emptied slot.
  index_.erase(it);
  if (slot + 1 != cells_.size()) {
    cells_[slot] = std::move(cells_.back());
    keys_[slot] = std::move(keys_.back());
    index_[keys_[slot]] = slot;
  }
  cells_.pop_back();
  keys_.pop_back();
}

const std::vector<int>& DensityGrid::cellOf(const Eigen::VectorXd& q) const {
  static const std::vector<int> kNone;
  const auto it = index_.find(keyOf(q));
  return it == index_.end() ? kNone : cells_[it->second];
}

int DensityGrid::select(std::mt19937_64& rng) const {
  if (cells_.empty()) throw std::logic_error("DensityGrid::select: no milestones");
  const auto& cell = cells_[std::uniform_int_distribution<std::size_t>(0, cells_.size() - 1)(rng)];
  return cell[std::uniform_int_distribution<std::size_t>(0, cell.size() - 1)(rng)];
}

}  // namespace varplan::sbl
