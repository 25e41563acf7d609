// SUNDIALS KINSOL on the finite-difference equations: each relaxation iteration is one
// KINSOL Newton iteration with its line search (KIN_LINESEARCH) on the equilibrated
// equations, the Jacobian assembled analytically into a band matrix (bandwidth 3N - 1,
// so memory and time per iteration grow linearly with the mesh) and factored by
// SUNDIALS' band LU, or (linear_solver: krylov) solved by SUNDIALS' GMRES with J v from the
// assembled Jacobian, right-preconditioned by its joint blocks. The core relaxation loop
// refuses colliding iterates.
#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_spgmr.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "joint_block_preconditioner.h"
#include "varplan/kit/solver/relaxation.h"
#include "varplan/plugin/errors.h"
#include "varplan/plugin/plugin_api.h"

namespace varplan {
namespace {

std::string flagName(long flag) {
  char* name = KINGetReturnFlagName(flag);  // malloc'd by SUNDIALS
  std::string out = name ? name : "unknown";
  std::free(name);
  return out;
}

/** Owns one KINSOL instance for one solve; frees everything in reverse order. */
class KinsolSession {
 public:
  enum class Linear { Band, Dense, Krylov };
  /** GMRES's Krylov space, and the residual it must reach relative to the Newton residual. */
  static constexpr int kKrylovDimension = 50;
  static constexpr double kKrylovTolerance = 1e-6;

  KinsolSession(const BoundaryValueProblem& problem, const FdeLayout& layout, Linear linear,
                double step_tolerance)
      : linear_(linear) {
    const int unknowns = layout.unknowns();
    if (SUNContext_Create(nullptr, &context_) != 0)
      throw std::runtime_error("kinsol: SUNContext_Create failed");
    memory_ = KINCreate(context_);
    u_ = N_VNew_Serial(unknowns, context_);
    uscale_ = N_VNew_Serial(unknowns, context_);
    fscale_ = N_VNew_Serial(unknowns, context_);
    N_VConst(1.0, uscale_);
    if (linear == Linear::Krylov) {
      solver_ = SUNLinSol_SPGMR(u_, SUN_PREC_RIGHT, kKrylovDimension, context_);
      preconditioner_ = std::make_unique<JointBlockPreconditioner>(layout, problem.stateSize() / 2,
                                                                   static_cast<int>(problem.mesh().size()));
    } else if (linear == Linear::Band) {
      matrix_ = SUNBandMatrix(unknowns, layout.upperBandwidth(), layout.lowerBandwidth(), context_);
      solver_ = SUNLinSol_Band(u_, matrix_, context_);
    } else {
      matrix_ = SUNDenseMatrix(unknowns, unknowns, context_);
      solver_ = SUNLinSol_Dense(u_, matrix_, context_);
    }
    if (memory_ == nullptr || u_ == nullptr || (matrix_ == nullptr && linear != Linear::Krylov) ||
        solver_ == nullptr) {
      throw std::runtime_error("kinsol: allocation failed");
    }
    check(KINInit(memory_, &KinsolSession::residual, u_), "KINInit");
    check(KINSetUserData(memory_, this), "KINSetUserData");
    check(KINSetLinearSolver(memory_, solver_, matrix_), "KINSetLinearSolver");
    if (linear == Linear::Krylov) {
      check(KINSetJacTimesVecFn(memory_, &KinsolSession::jacobianTimes), "KINSetJacTimesVecFn");
      check(KINSetPreconditioner(memory_, &KinsolSession::precondition, &KinsolSession::preconditionSolve),
            "KINSetPreconditioner");
      // A fixed, tight forcing term: the step is the band solver's to within it, not an
      // inexact Newton step whose quality would vary with the iteration.
      check(KINSetEtaForm(memory_, KIN_ETACONSTANT), "KINSetEtaForm");
      check(KINSetEtaConstValue(memory_, kKrylovTolerance), "KINSetEtaConstValue");
    } else {
      check(KINSetJacFn(memory_, &KinsolSession::jacobian), "KINSetJacFn");
    }
    check(KINSetErrHandlerFn(memory_, &KinsolSession::quiet, this), "KINSetErrHandlerFn");
    check(KINSetNumMaxIters(memory_, 1), "KINSetNumMaxIters");      // one Newton iteration per call
    check(KINSetMaxSetupCalls(memory_, 1), "KINSetMaxSetupCalls");  // a fresh Jacobian every iteration
    check(KINSetFuncNormTol(memory_, 0.0), "KINSetFuncNormTol");    // convergence is judged by the caller
    // The line search backtracks no further than a step the caller would call converged:
    // with 0 it halves down to nothing on a kinked distance field (dozens of residuals each).
    check(KINSetScaledStepTol(memory_, step_tolerance), "KINSetScaledStepTol");
  }
  ~KinsolSession() {
    KINFree(&memory_);
    SUNLinSolFree(solver_);
    if (matrix_ != nullptr) SUNMatDestroy(matrix_);
    N_VDestroy(fscale_);
    N_VDestroy(uscale_);
    N_VDestroy(u_);
    SUNContext_Free(&context_);
  }
  KinsolSession(const KinsolSession&) = delete;
  KinsolSession& operator=(const KinsolSession&) = delete;

  ProposedStep step(const RelaxationState& state) {
    state_ = &state;
    const auto n = static_cast<Eigen::Index>(state.x.size());
    std::memcpy(N_VGetArrayPointer(u_), state.x.data(), sizeof(double) * static_cast<std::size_t>(n));
    std::memcpy(N_VGetArrayPointer(fscale_), state.row_scale.data(),
                sizeof(double) * static_cast<std::size_t>(n));
    const int flag = KINSol(memory_, u_, KIN_LINESEARCH, uscale_, fscale_);
    ProposedStep out;
    const Eigen::Map<const Eigen::VectorXd> u(N_VGetArrayPointer(u_), n);
    // KIN_STEP_LT_STPTOL: a step, shorter than the tolerance; the caller judges convergence.
    if (flag == KIN_MAXITER_REACHED || flag == KIN_SUCCESS || (flag == KIN_STEP_LT_STPTOL && u != state.x)) {
      if (u == state.x) {
        out.failure = "KINSOL made no step (" + flagName(flag) + ")";
      } else {
        out.x = u;
      }
    } else if (flag == KIN_LINESEARCH_NONCONV || flag == KIN_STEP_LT_STPTOL || flag == KIN_INITIAL_GUESS_OK) {
      out.failure = "KINSOL: " + flagName(flag) + (message_.empty() ? "" : ": " + message_);
    } else {
      out.failure = "KINSOL: " + flagName(flag) + (message_.empty() ? "" : ": " + message_);
      out.numerical_failure = true;
    }
    state_ = nullptr;
    return out;
  }

 private:
  static void check(int flag, const char* call) {
    if (flag != KIN_SUCCESS)
      throw std::runtime_error(std::string("kinsol: ") + call + " failed: " + flagName(flag));
  }
  static void quiet(int, const char*, const char*, char* message, void* self) {
    static_cast<KinsolSession*>(self)->message_ = message ? message : "";
  }
  static int residual(N_Vector u, N_Vector f, void* self) {
    auto& session = *static_cast<KinsolSession*>(self);
    const RelaxationState& state = *session.state_;
    const Eigen::Map<const Eigen::VectorXd> x(N_VGetArrayPointer(u), state.x.size());
    // KINSOL starts by evaluating the iterate the relaxation loop has just evaluated.
    const Eigen::VectorXd r =
        x == state.x ? state.residual : fdeResidual(state.problem, state.layout.unpack(x, state.fixed));
    std::memcpy(N_VGetArrayPointer(f), r.data(), sizeof(double) * static_cast<std::size_t>(r.size()));
    return r.allFinite() ? 0 : 1;
  }
  /** dE/dx at u: the relaxation loop's own where it has assembled it, else assembled here once
   *  per u (GMRES asks J v many times at one u). */
  const Eigen::SparseMatrix<double>& jacobianAt(N_Vector u) {
    const RelaxationState& state = *state_;
    const Eigen::Map<const Eigen::VectorXd> x(N_VGetArrayPointer(u), state.x.size());
    if (x == state.x) return state.jacobian;
    if (fresh_at_.size() != x.size() || fresh_at_ != x) {
      fresh_ = fdeJacobian(state.problem, state.layout, state.layout.unpack(x, state.fixed));
      fresh_at_ = x;
    }
    return fresh_;
  }
  static int jacobianTimes(N_Vector v, N_Vector jv, N_Vector u, sunbooleantype*, void* self) {
    auto& session = *static_cast<KinsolSession*>(self);
    const Eigen::SparseMatrix<double>& jac = session.jacobianAt(u);
    const Eigen::Map<const Eigen::VectorXd> in(N_VGetArrayPointer(v), jac.cols());
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(jv), jac.rows()) = jac * in;
    return 0;
  }
  static int precondition(N_Vector u, N_Vector, N_Vector, N_Vector, void* self) {
    auto& session = *static_cast<KinsolSession*>(self);
    return session.preconditioner_->setup(session.jacobianAt(u)) ? 0 : 1;
  }
  static int preconditionSolve(N_Vector, N_Vector, N_Vector, N_Vector, N_Vector v, void* self) {
    static_cast<KinsolSession*>(self)->preconditioner_->solve(N_VGetArrayPointer(v));
    return 0;
  }
  static int jacobian(N_Vector u, N_Vector, SUNMatrix J, void* self, N_Vector, N_Vector) {
    auto& session = *static_cast<KinsolSession*>(self);
    const Eigen::SparseMatrix<double>& jac = session.jacobianAt(u);
    SUNMatZero(J);
    for (int column = 0; column < jac.outerSize(); ++column) {
      for (Eigen::SparseMatrix<double>::InnerIterator it(jac, column); it; ++it) {
        if (session.linear_ == Linear::Band) {
          SM_ELEMENT_B(J, it.row(), column) = it.value();
        } else {
          SM_ELEMENT_D(J, it.row(), column) = it.value();
        }
      }
    }
    return 0;
  }

  SUNContext context_ = nullptr;
  void* memory_ = nullptr;
  N_Vector u_ = nullptr, uscale_ = nullptr, fscale_ = nullptr;
  SUNMatrix matrix_ = nullptr;
  SUNLinearSolver solver_ = nullptr;
  Linear linear_;
  std::unique_ptr<JointBlockPreconditioner> preconditioner_;  ///< Krylov only
  Eigen::SparseMatrix<double> fresh_;  ///< dE/dx away from the loop's iterate, at fresh_at_
  Eigen::VectorXd fresh_at_;
  const RelaxationState* state_ = nullptr;
  std::string message_;
};

class KinsolSolver final : public BvpSolver {
 protected:
  BvpResult doSolve(const BoundaryValueProblem& problem, const Eigen::MatrixXd& initial,
                    const BvpOptions& options, const ParameterSet& parameters) override {
    const FdeLayout layout(problem);
    const std::string linear = parameters.getString("linear_solver");
    const auto kind = linear == "band"    ? KinsolSession::Linear::Band
                      : linear == "dense" ? KinsolSession::Linear::Dense
                                          : KinsolSession::Linear::Krylov;
    const double dense_bytes = 8.0 * double(layout.unknowns()) * double(layout.unknowns());
    if (kind == KinsolSession::Linear::Dense &&
        dense_bytes > kMaxJacobianBytes) {  // checked before allocating, not after
      throw InputError("bvp_solver.kinsol.linear_solver",
                       "dense would need " + std::to_string(std::llround(dense_bytes / (1 << 20))) +
                           " MiB for " + std::to_string(layout.unknowns()) +
                           " unknowns (the limit is 1024 MiB): use band, or fewer variational.mesh_points");
    }
    KinsolSession session(problem, layout, kind, options.tolerance);
    return relax(problem, initial, options,
                 [&session](const RelaxationState& state) { return session.step(state); });
  }
};

}  // namespace
}  // namespace varplan

VARPLAN_REGISTER_PLUGINS(registrar) {
  registrar.addBvpSolver(
      "kinsol", "SUNDIALS KINSOL Newton with line search on the finite-difference equations (band LU)",
      {varplan::ParameterSpec{"linear_solver", std::string("band"),
                              "band (LU, linear in the mesh), dense, or krylov (GMRES preconditioned by "
                              "each joint's block)"}
           .oneOf({"band", "dense", "krylov"})},
      [] { return std::make_unique<varplan::KinsolSolver>(); });
}
