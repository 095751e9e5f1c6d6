// The Ipopt back end of calibrate(): one bound-constrained least-squares fit
//   min f(p) = 0.5 sum r_i(p)^2 / N,  lower <= p <= upper  (and mu_k - mu_s <= 0 when both free)
// with the gradient J^T r / N and the Gauss-Newton Hessian J^T J / N from finite differences of
// the simulator (calibrate.cpp). Dividing by N keeps f O(1) whatever the record length, so
// Ipopt's absolute tolerances mean the same on every test.
#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "calibrate_internal.hpp"

namespace plinth::detail {
namespace {

using Ipopt::Index;
using Ipopt::Number;

class CalibrationNlp : public Ipopt::TNLP {
 public:
  CalibrationNlp(const ResidualModel& model, std::vector<double> start, LocalFit& out, const CalibrationOptions& options)
      : model_(model), start_(std::move(start)), out_(out), options_(options) {
    mu_k_ = model.index_of(CalibrationParameter::MuK);
    mu_s_ = model.index_of(CalibrationParameter::MuS);
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    n = static_cast<Index>(model_.parameters());
    m = has_constraint() ? 1 : 0;
    nnz_jac_g = has_constraint() ? 2 : 0;
    nnz_h_lag = n * (n + 1) / 2;
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    for (Index j = 0; j < n; ++j) {
      x_l[j] = model_.lower()[static_cast<std::size_t>(j)];
      x_u[j] = model_.upper()[static_cast<std::size_t>(j)];
    }
    if (m == 1) {
      g_l[0] = -2e19;  // Ipopt's "minus infinity" (nlp_lower_bound_inf is -1e19)
      g_u[0] = 0.0;
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    if (!init_x) return false;
    for (Index j = 0; j < n; ++j) x[j] = start_[static_cast<std::size_t>(j)];
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    if (!ensure_residuals(n, x)) return false;
    f = 0.5 * cost_ / static_cast<double>(model_.residual_count());
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
    if (!ensure_jacobian(n, x)) return false;
    const auto N = static_cast<double>(model_.residual_count());
    for (Index j = 0; j < n; ++j) {
      double s = 0.0;
      const auto& col = jac_[static_cast<std::size_t>(j)];
      for (std::size_t i = 0; i < col.size(); ++i) s += col[i] * r_[i];
      g[j] = s / N;
    }
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    if (m == 1) g[0] = x[mu_k_] - x[mu_s_];
    return true;
  }

  bool eval_jac_g(Index, const Number*, bool, Index m, Index, Index* row, Index* col, Number* values) override {
    if (m == 0) return true;
    if (values == nullptr) {
      row[0] = 0;
      col[0] = mu_k_;
      row[1] = 0;
      col[1] = mu_s_;
    } else {
      values[0] = 1.0;
      values[1] = -1.0;
    }
    return true;
  }

  // Gauss-Newton: the second-derivative term sum r_i H_i is dropped (small near a good fit,
  // and it keeps the Hessian positive semi-definite). The constraint is linear: no term.
  bool eval_h(Index n, const Number* x, bool, Number obj_factor, Index, const Number*, bool, Index, Index* row,
              Index* col, Number* values) override {
    if (values == nullptr) {
      Index k = 0;
      for (Index a = 0; a < n; ++a)
        for (Index b = 0; b <= a; ++b) {
          row[k] = a;
          col[k] = b;
          ++k;
        }
      return true;
    }
    if (!ensure_jacobian(n, x)) return false;
    const auto N = static_cast<double>(model_.residual_count());
    Index k = 0;
    for (Index a = 0; a < n; ++a)
      for (Index b = 0; b <= a; ++b) {
        const auto& ca = jac_[static_cast<std::size_t>(a)];
        const auto& cb = jac_[static_cast<std::size_t>(b)];
        double s = 0.0;
        for (std::size_t i = 0; i < ca.size(); ++i) s += ca[i] * cb[i];
        values[k++] = obj_factor * s / N;
      }
    return true;
  }

  // Once per Ipopt iteration: this start's share of its iteration limit, for the progress.
  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number, Number, Number, Number,
                             Number, Index, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    if (options_.progress && options_.max_iterations > 0) {
      options_.progress("fit", std::min(1.0, static_cast<double>(iter) / options_.max_iterations));
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    out_.x.assign(x, x + n);
    out_.converged = status == Ipopt::SUCCESS || status == Ipopt::STOP_AT_ACCEPTABLE_POINT;
    if (ensure_residuals(n, x)) {
      out_.cost = cost_;
      out_.usable = std::isfinite(cost_);
    }
  }

 private:
  bool has_constraint() const { return mu_k_ >= 0 && mu_s_ >= 0; }

  bool same_point(Index n, const Number* x, const std::vector<double>& at) const {
    if (at.size() != static_cast<std::size_t>(n)) return false;
    for (Index j = 0; j < n; ++j)
      if (at[static_cast<std::size_t>(j)] != x[j]) return false;
    return true;
  }

  // Residuals and Jacobian are cached at the last point: Ipopt asks for f, grad f and the
  // Hessian at the same x, and each costs simulations.
  bool ensure_residuals(Index n, const Number* x) {
    if (same_point(n, x, r_at_)) return r_ok_;
    r_at_.assign(x, x + n);
    const auto r = model_.residuals(r_at_);
    r_ok_ = r.has_value();
    if (r_ok_) {
      r_ = *r;
      cost_ = 0.0;
      for (double v : r_) cost_ += v * v;
      r_ok_ = std::isfinite(cost_);
    }
    return r_ok_;
  }

  bool ensure_jacobian(Index n, const Number* x) {
    if (!ensure_residuals(n, x)) return false;
    if (same_point(n, x, jac_at_)) return jac_ok_;
    jac_at_.assign(x, x + n);
    const auto j = model_.jacobian(jac_at_);
    jac_ok_ = j.has_value();
    if (jac_ok_) jac_ = *j;
    return jac_ok_;
  }

  const ResidualModel& model_;
  std::vector<double> start_;
  LocalFit& out_;
  const CalibrationOptions& options_;
  int mu_k_ = -1, mu_s_ = -1;
  std::vector<double> r_at_, r_, jac_at_;
  std::vector<std::vector<double>> jac_;
  double cost_ = NAN;
  bool r_ok_ = false, jac_ok_ = false;
};

std::string status_text(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "converged";
    case Ipopt::Solved_To_Acceptable_Level: return "converged to an acceptable level";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "search direction became too small";
    case Ipopt::Maximum_Iterations_Exceeded: return "maximum iterations reached";
    case Ipopt::Restoration_Failed: return "restoration phase failed";
    case Ipopt::Error_In_Step_Computation: return "error in step computation";
    case Ipopt::Invalid_Number_Detected: return "invalid number (a simulation failed)";
    case Ipopt::Infeasible_Problem_Detected: return "infeasible";
    case Ipopt::Diverging_Iterates: return "diverging iterates";
    default: return "Ipopt status " + std::to_string(static_cast<int>(s));
  }
}

}  // namespace

LocalFit solve_local(const ResidualModel& model, const std::vector<double>& start, const CalibrationOptions& options) {
  LocalFit fit;
  fit.x = start;
  Ipopt::SmartPtr<Ipopt::TNLP> nlp = new CalibrationNlp(model, start, fit, options);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("max_iter", options.max_iterations);
  app->Options()->SetNumericValue("tol", options.tolerance);
  app->Options()->SetStringValue("hessian_approximation", "exact");  // our Gauss-Newton J^T J
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  // The misfit has small steps where a stick/slip or impact crosses a history sub-sample, so
  // the gradient never reaches tol exactly at the optimum: stop as "acceptable" once the
  // objective changes by less than 1e-9 (relative) over three iterations.
  app->Options()->SetNumericValue("acceptable_tol", 1e10);
  app->Options()->SetNumericValue("acceptable_dual_inf_tol", 1e10);
  app->Options()->SetNumericValue("acceptable_obj_change_tol", 1e-9);
  app->Options()->SetIntegerValue("acceptable_iter", 3);
  // No bound relaxation: the simulator rejects e > 1 or mu < 0 even by 1e-8.
  app->Options()->SetNumericValue("bound_relax_factor", 0.0);
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    fit.status = "Ipopt failed to initialise";
    return fit;
  }
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  fit.status = status_text(status);
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); Ipopt::IsValid(stats)) {
    fit.iterations = stats->IterationCount();
  }
  return fit;
}

}  // namespace plinth::detail
