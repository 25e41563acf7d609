// Circular blends at the corners of a polyline (Kunz and Stilman 2012, section IV).
#include "varplan/kit/trajectory/blended_path.h"

#include <algorithm>
#include <cmath>

namespace varplan {
namespace {

constexpr double kSamePoint = 1e-12;  // points closer than this (internal units) are one
// A smaller turn is passed without a blend or a stop (its arc's centre, r / cos(angle / 2) away,
// could not be placed accurately): the speed keeps its size and turns by the angle.
constexpr double kStraightAngle = 1e-4;
constexpr double kReversal = 1e-6;  // a turn within this of pi cannot be blended

Path withoutRepeats(const Path& points) {
  Path out;
  for (const Configuration& q : points) {
    if (out.empty() || (q - out.back()).norm() > kSamePoint) out.push_back(q);
  }
  return out;
}

}  // namespace

void BlendedPath::addStraight(const Eigen::VectorXd& from, const Eigen::VectorXd& to, bool stop_at_start) {
  const double length = (to - from).norm();
  PathPiece piece;
  piece.start = length_;
  piece.length = length;
  piece.origin = from;
  piece.x = length > 0.0 ? Eigen::VectorXd((to - from) / length) : Eigen::VectorXd::Zero(from.size());
  piece.stop_at_start = stop_at_start;
  pieces_.push_back(std::move(piece));
  length_ += length;
}

BlendedPath::BlendedPath(const Path& input, double max_deviation) {
  const Path p = withoutRepeats(input);
  if (p.size() < 2) return;
  Eigen::VectorXd cursor = p.front();  // where the next straight piece begins
  bool stop = false;                   // whether it begins at an unblended corner
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const double before = (p[i] - p[i - 1]).norm(), after = (p[i + 1] - p[i]).norm();
    const Eigen::VectorXd y1 = (p[i] - p[i - 1]) / before, y2 = (p[i + 1] - p[i]) / after;
    const double angle = std::acos(std::clamp(y1.dot(y2), -1.0, 1.0));
    const bool straight = angle < kStraightAngle;  // passed through, at speed
    const double half = angle / 2.0;
    const double reach =
        straight
            ? 0.0
            : std::min({before / 2.0, after / 2.0, max_deviation * std::sin(half) / (1.0 - std::cos(half))});
    if (straight || !(max_deviation > 0.0) || angle > M_PI - kReversal || !(reach > kSamePoint)) {
      addStraight(cursor, p[i], stop);  // the path goes through the point itself
      cursor = p[i];
      stop = !straight;  // an unblended corner: the motion rests there
      continue;
    }
    addStraight(cursor, p[i] - reach * y1, stop);
    stop = false;
    PathPiece arc;
    arc.arc = true;
    arc.start = length_;
    arc.radius = reach / std::tan(half);
    arc.length = arc.radius * angle;
    arc.origin = p[i] + (y2 - y1).normalized() * (arc.radius / std::cos(half));
    arc.x = (p[i] - reach * y1 - arc.origin) / arc.radius;
    arc.y = y1;
    pieces_.push_back(std::move(arc));
    length_ += pieces_.back().length;
    cursor = p[i] + reach * y2;
  }
  addStraight(cursor, p.back(), stop);
}

PathPoint BlendedPath::at(std::size_t index, double s) const {
  const PathPiece& piece = pieces_.at(index);
  const double u = std::clamp(s - piece.start, 0.0, piece.length);
  PathPoint point;
  if (!piece.arc) {
    point.q = piece.origin + u * piece.x;
    point.dq = piece.x;
    point.ddq = Eigen::VectorXd::Zero(piece.x.size());
    return point;
  }
  const double phase = u / piece.radius, c = std::cos(phase), s_ = std::sin(phase);
  point.q = piece.origin + piece.radius * (c * piece.x + s_ * piece.y);
  point.dq = c * piece.y - s_ * piece.x;
  point.ddq = -(c * piece.x + s_ * piece.y) / piece.radius;
  return point;
}

}  // namespace varplan
