#include "guidance/opt/problem.hpp"

#include <stdexcept>

namespace guidance::opt {

double BoxProblem::evaluate_gradient(std::span<const double>, std::span<double>) const {
  throw std::logic_error("this problem has no gradient");
}

std::vector<std::pair<std::string, double>> BoxProblem::breakdown(std::span<const double>) const { return {}; }

double BoxProblem::constraint(std::span<const double>) const { throw std::logic_error("this problem has no constraint"); }

}  // namespace guidance::opt
