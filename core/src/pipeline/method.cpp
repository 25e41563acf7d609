#include "varplan/pipeline/method.h"

namespace varplan {

std::string toString(Formulation formulation) {
  return formulation == Formulation::Paper ? "paper" : "penalty";
}

std::string toString(PotentialKind potential) {
  return potential == PotentialKind::Paper ? "paper" : "smooth";
}

std::optional<Formulation> parseFormulation(const std::string& word) {
  if (word == "paper") return Formulation::Paper;
  if (word == "penalty") return Formulation::Penalty;
  return std::nullopt;
}

std::optional<PotentialKind> parsePotential(const std::string& word) {
  if (word == "paper") return PotentialKind::Paper;
  if (word == "smooth") return PotentialKind::Smooth;
  return std::nullopt;
}

std::string toString(HessianKind hessian) {
  return hessian == HessianKind::FiniteDifferences ? "finite_differences" : "gauss_newton";
}

std::optional<HessianKind> parseHessian(const std::string& word) {
  if (word == "finite_differences") return HessianKind::FiniteDifferences;
  if (word == "gauss_newton") return HessianKind::GaussNewton;
  return std::nullopt;
}

std::string toString(PipelinePreset pipeline) {
  return pipeline == PipelinePreset::Paper ? "paper" : "default";
}

std::optional<PipelinePreset> parsePipeline(const std::string& word) {
  if (word == "default") return PipelinePreset::Default;
  if (word == "paper") return PipelinePreset::Paper;
  return std::nullopt;
}

}  // namespace varplan
