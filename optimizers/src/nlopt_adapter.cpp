#include "guidance/opt/nlopt_adapter.hpp"

#include <nlopt.hpp>

#include <cmath>
#include <limits>

#include "guidance/config.hpp"
#include "guidance/opt/ga.hpp"

namespace guidance::opt {

namespace {

std::string joined_names() {
  std::string s;
  for (const auto& n : nlopt_algorithm_names()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

bool known(const std::string& name, nlopt::algorithm& out) {
  for (int a = 0; a < nlopt::NUM_ALGORITHMS; ++a) {
    if (name == nlopt_algorithm_to_string(static_cast<nlopt_algorithm>(a))) {
      out = static_cast<nlopt::algorithm>(a);
      return true;
    }
  }
  return false;
}

bool needs_gradient(const std::string& n) { return n.size() > 1 && n[1] == 'D'; }
bool needs_local(const std::string& n) { return n.starts_with("G_MLSL") || n.starts_with("AUGLAG") || n.starts_with("LD_AUGLAG") || n.starts_with("LN_AUGLAG"); }
bool supports_constraint(const std::string& n) {
  return n == "LN_COBYLA" || n == "GN_ISRES" || n == "LD_MMA" || n == "LD_CCSAQ" || n == "LD_SLSQP" || n.find("AUGLAG") != std::string::npos || n == "GN_AGS";
}

struct Context {
  const BoxProblem* problem;
  Tracker* tracker;
  int calls = 0;
};

double objective(unsigned d, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  if (stop_requested().load()) throw nlopt::forced_stop();
  double J = 0.0;
  if (grad) J = c->problem->evaluate_gradient({x, d}, {grad, d});
  else c->problem->evaluate({x, d}, {&J, 1});
  if (!std::isfinite(J)) J = 1e15;  // NLopt must never see NaN
  c->tracker->record({x, d}, {&J, 1}, d);
  c->tracker->iteration(++c->calls, J);
  return J;
}

double constraint_fn(unsigned d, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  if (grad) {  // central differences: the constraint is a max over samples, not smooth
    std::vector<double> xp(x, x + d);
    for (unsigned i = 0; i < d; ++i) {
      const double h = 1e-6 * std::max(1.0, std::abs(x[i]));
      xp[i] = x[i] + h;
      const double fp = c->problem->constraint(xp);
      xp[i] = x[i] - h;
      const double fm = c->problem->constraint(xp);
      xp[i] = x[i];
      grad[i] = (fp - fm) / (2 * h);
    }
  }
  return c->problem->constraint({x, d});
}

}  // namespace

std::vector<std::string> nlopt_algorithm_names() {
  std::vector<std::string> names;
  for (int a = 0; a < nlopt::NUM_ALGORITHMS; ++a) names.emplace_back(nlopt_algorithm_to_string(static_cast<nlopt_algorithm>(a)));
  return names;
}

void validate(const NloptOptions& o, const BoxProblem& p) {
  nlopt::algorithm a = nlopt::LN_SBPLX;
  if (!known(o.algorithm, a)) throw ConfigError("optimizer", "nlopt:" + o.algorithm, "unknown NLopt algorithm; allowed: nlopt:NAME with NAME one of " + joined_names());
  if (needs_local(o.algorithm) && !known(o.local_algorithm, a))
    throw ConfigError("nlopt.local_algorithm", o.local_algorithm, "unknown NLopt algorithm; allowed: " + joined_names());
  if (needs_gradient(o.algorithm) && !p.has_gradient())
    throw ConfigError("optimizer", "nlopt:" + o.algorithm, "needs a gradient that this problem does not provide");
  if (o.max_evaluations < 1) throw ConfigError("nlopt.max_evaluations", std::to_string(o.max_evaluations), "must be >= 1");
  if (o.corridor_constraint && !supports_constraint(o.algorithm))
    throw ConfigError("optimizer", "nlopt:" + o.algorithm,
                      "does not take inequality constraints; use nlopt:LN_COBYLA, nlopt:GN_ISRES, nlopt:LD_MMA, nlopt:LD_SLSQP or an AUGLAG variant");
}

OptimResult run_nlopt(const BoxProblem& problem, const NloptOptions& o, ProgressCallback progress) {
  validate(o, problem);
  const unsigned d = static_cast<unsigned>(problem.dimension());
  nlopt::algorithm alg = nlopt::LN_SBPLX, local_alg = nlopt::LN_SBPLX;
  known(o.algorithm, alg);
  nlopt::srand(o.seed);  // NLopt's generator is per thread: seed the one that runs it
  nlopt::opt opt(alg, d);
  opt.set_lower_bounds(problem.lower());
  opt.set_upper_bounds(problem.upper());
  opt.set_maxeval(static_cast<int>(o.max_evaluations));
  opt.set_xtol_rel(o.xtol_rel);
  if (needs_local(o.algorithm)) {
    known(o.local_algorithm, local_alg);
    nlopt::opt local(local_alg, d);
    local.set_xtol_rel(o.local_xtol_rel);
    local.set_maxeval(static_cast<int>(o.local_max_evaluations));
    opt.set_local_optimizer(local);
  }
  Tracker tracker(std::move(progress));
  Context ctx{&problem, &tracker};
  opt.set_min_objective(objective, &ctx);
  if (o.corridor_constraint) opt.add_inequality_constraint(constraint_fn, &ctx, 1e-6);

  // Start point: seeded uniform in the box (local methods then differ by seed, like the GA).
  Rng rng(o.seed ^ 0x9e3779b97f4a7c15ULL);
  std::vector<double> x(d);
  for (unsigned i = 0; i < d; ++i) x[i] = rng.uniform(problem.lower()[i], problem.upper()[i]);

  std::string termination;
  double f = std::numeric_limits<double>::quiet_NaN();
  bool returned = false;
  try {
    const nlopt::result r = opt.optimize(x, f);
    returned = true;
    termination = nlopt_result_to_string(static_cast<nlopt_result>(r));
  } catch (const nlopt::roundoff_limited&) {
    termination = "ROUNDOFF_LIMITED";  // the tracker still holds the best point
  } catch (const nlopt::forced_stop&) {
    termination = "FORCED_STOP";
  } catch (const std::invalid_argument& e) {
    throw ConfigError("optimizer", "nlopt:" + o.algorithm, std::string("rejected by NLopt: ") + e.what());
  }
  OptimResult res = tracker.finish("nlopt:" + o.algorithm, o.seed, termination);
  if (o.corridor_constraint) {
    // The lowest J seen may be infeasible; NLopt's own answer respects the constraint.
    res.optimizer += "+corridor";
    if (returned) {
      res.x = x;
      res.J = f;
    }
  }
  return res;
}

}  // namespace guidance::opt
