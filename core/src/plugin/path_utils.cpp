#include "varplan/plugin/path_utils.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace varplan {

double pathLength(const Path& path) {
  double length = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) length += (path[k] - path[k - 1]).norm();
  return length;
}

Eigen::VectorXd uniformParameters(std::size_t points) {
  if (points < 2) throw std::invalid_argument("uniformParameters: need at least 2 points");
  return Eigen::VectorXd::LinSpaced(static_cast<Eigen::Index>(points), 0.0, 1.0);
}

std::vector<double> cumulativeLengths(const Path& path) {
  std::vector<double> out{0.0};
  for (std::size_t k = 1; k < path.size(); ++k) out.push_back(out.back() + (path[k] - path[k - 1]).norm());
  return out;
}

PathPoint pointAtLength(const Path& path, const std::vector<double>& cumulative, double s) {
  const auto upper = std::lower_bound(cumulative.begin(), cumulative.end(), s);
  const std::size_t k =
      std::min<std::size_t>(std::max<std::ptrdiff_t>(upper - cumulative.begin(), 1), path.size() - 1);
  const double span = cumulative[k] - cumulative[k - 1];
  const double t = span > 0.0 ? std::clamp((s - cumulative[k - 1]) / span, 0.0, 1.0) : 0.0;
  return {k - 1, path[k - 1] + t * (path[k] - path[k - 1])};
}

namespace {

Path resampleByArcLength(const Path& path, std::size_t points) {
  const std::vector<double> cumulative = cumulativeLengths(path);
  Path out;
  out.reserve(points);
  for (std::size_t i = 0; i < points; ++i) {
    const double s = cumulative.back() * static_cast<double>(i) / static_cast<double>(points - 1);
    out.push_back(pointAtLength(path, cumulative, s).q);
  }
  out.front() = path.front();
  out.back() = path.back();
  return out;
}

}  // namespace

Path resamplePath(const Path& path, std::size_t points) {
  if (path.size() < 2 || points < 2) throw std::invalid_argument("resamplePath: need 2 or more points");
  if (points < path.size()) return resampleByArcLength(path, points);
  const std::size_t segments = path.size() - 1;
  std::vector<double> lengths(segments);
  for (std::size_t k = 0; k < segments; ++k) lengths[k] = (path[k + 1] - path[k]).norm();
  // Each segment is cut into pieces[k] parts; give each extra point to the segment
  // whose parts are currently longest.
  std::vector<std::size_t> pieces(segments, 1);
  for (std::size_t extra = points - path.size(); extra > 0; --extra) {
    std::size_t longest = 0;
    for (std::size_t k = 1; k < segments; ++k) {
      if (lengths[k] / static_cast<double>(pieces[k]) >
          lengths[longest] / static_cast<double>(pieces[longest])) {
        longest = k;
      }
    }
    ++pieces[longest];
  }
  Path out;
  out.reserve(points);
  for (std::size_t k = 0; k < segments; ++k) {
    for (std::size_t p = 0; p < pieces[k]; ++p) {
      const double t = static_cast<double>(p) / static_cast<double>(pieces[k]);
      out.push_back(path[k] + t * (path[k + 1] - path[k]));
    }
  }
  out.push_back(path.back());
  return out;
}

Path densifyPath(const Path& path, double max_step) {
  if (!(max_step > 0.0)) throw std::invalid_argument("densifyPath: max_step must be positive");
  if (path.empty()) return path;
  Path out{path.front()};
  for (std::size_t k = 1; k < path.size(); ++k) {
    const double largest = (path[k] - path[k - 1]).cwiseAbs().maxCoeff();
    const auto parts = static_cast<std::size_t>(std::max(1.0, std::ceil(largest / max_step)));
    for (std::size_t p = 1; p <= parts; ++p) {
      const double t = static_cast<double>(p) / static_cast<double>(parts);
      out.push_back(p == parts ? path[k] : Configuration(path[k - 1] + t * (path[k] - path[k - 1])));
    }
  }
  return out;
}

Path straightPath(const Configuration& a, const Configuration& b, std::size_t points) {
  if (points < 2) throw std::invalid_argument("straightPath: need at least 2 points");
  Path out;
  out.reserve(points);
  for (std::size_t i = 0; i < points; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(points - 1);
    out.push_back(i + 1 == points ? b : Configuration(a + t * (b - a)));
  }
  return out;
}

}  // namespace varplan
