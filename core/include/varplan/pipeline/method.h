#pragma once
/** \file
 * \brief The choices of the variational method that a problem file names: the form of the
 *  Euler-Lagrange equation and the potential.
 */
#include <optional>
#include <string>

namespace varplan {

/** \brief paper: W q'' = -dP/dq, the paper's sign; penalty: W q'' = +dP/dq (docs/variational.md). */
enum class Formulation { Paper, Penalty };
/** \brief paper: P = c1 exp(-c2 (d/d0)^2); smooth: a C1 penalty growing with penetration depth. */
enum class PotentialKind { Paper, Smooth };
/** \brief How the relaxation's Jacobian takes the potential's second derivative in q:
 *  finite_differences: P'' g g^T + P' H_d, H_d by central differences of the distance gradient
 *  (2N more distance queries per mesh point); gauss_newton: P'' g g^T alone (no extra query). */
enum class HessianKind { FiniteDifferences, GaussNewton };

/** \brief The top-level `pipeline` key: `default` (OMPL RRTConnect seed, shortcut shortener,
 *  relaxation with a potential derived from the clearance) or `paper` (SBL seed, no shortener,
 *  the paper's constants). Single keys override either. */
enum class PipelinePreset { Default, Paper };

/** \brief The problem file's words: "paper", "penalty"; "paper", "smooth"; "default", "paper". */
std::string toString(Formulation formulation);
std::string toString(PotentialKind potential);
std::optional<Formulation> parseFormulation(const std::string& word);
std::optional<PotentialKind> parsePotential(const std::string& word);
/** \brief "finite_differences", "gauss_newton". */
std::string toString(HessianKind hessian);
std::optional<HessianKind> parseHessian(const std::string& word);
std::string toString(PipelinePreset pipeline);
std::optional<PipelinePreset> parsePipeline(const std::string& word);

}  // namespace varplan
