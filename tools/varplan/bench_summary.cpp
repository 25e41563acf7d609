#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "varplan/bench.h"

namespace varplan::cli {
namespace {

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const double at = q * double(values.size() - 1);
  const std::size_t lo = std::size_t(at), hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (at - double(lo)) * (values[hi] - values[lo]);
}

std::string spread(const std::vector<double>& values, int digits) {
  if (values.empty()) return "-";
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << quantile(values, 0.5) << " [" << quantile(values, 0.25)
      << ", " << quantile(values, 0.75) << "]";
  return out.str();
}

double number(const nlohmann::json& row, const char* key) {
  return row.contains(key) && row[key].is_number() ? row[key].get<double>() : 0.0;
}

struct Cell {
  int runs = 0, successes = 0;
  std::vector<double> length, clearance, seed_s, optimizer_s, wall_s, motion_s;
};

}  // namespace

std::string benchSummary(const std::vector<nlohmann::json>& rows, const std::vector<std::string>& problems,
                         const std::vector<Pipeline>& pipelines) {
  std::map<std::pair<std::string, std::string>, Cell> cells;
  for (const nlohmann::json& row : rows) {
    Cell& cell = cells[{row["problem"].get<std::string>(), row["pipeline"].get<std::string>()}];
    ++cell.runs;
    cell.wall_s.push_back(number(row, "wall_s"));
    if (row["status"] != "success") continue;
    ++cell.successes;
    cell.length.push_back(number(row, "path_length"));
    cell.clearance.push_back(number(row, "least_distance"));
    cell.seed_s.push_back(number(row, "seed_s"));
    cell.optimizer_s.push_back(number(row, "optimizer_s"));
    if (row.contains("motion_time_s") && row["motion_time_s"].is_number())
      cell.motion_s.push_back(number(row, "motion_time_s"));
  }
  std::ostringstream summary;
  summary
      << "| problem | pipeline | success | length, median [IQR] | least distance, median [IQR] | seed s | "
         "optimiser s | wall s | motion s (--trajectory) |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& name : problems) {
    for (const Pipeline& pipeline : pipelines) {
      const Cell& c = cells[{name, pipeline.first}];
      summary << "| " << name << " | " << pipeline.first << " | " << c.successes << "/" << c.runs << " | "
              << spread(c.length, 2) << " | " << spread(c.clearance, 4) << " | " << spread(c.seed_s, 2)
              << " | " << spread(c.optimizer_s, 2) << " | " << spread(c.wall_s, 2) << " | "
              << spread(c.motion_s, 2) << " |\n";
    }
  }
  return summary.str();
}

}  // namespace varplan::cli
