// The one interface every optimiser sees: a bounded box, a batch objective, and
// optionally a gradient, least-squares residuals and one inequality constraint.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace guidance::opt {

class BoxProblem {
 public:
  virtual ~BoxProblem() = default;

  virtual std::size_t dimension() const = 0;
  virtual const std::vector<double>& lower() const = 0;
  virtual const std::vector<double>& upper() const = 0;
  virtual std::vector<std::string> names() const = 0;

  // J of every candidate; xs holds candidates one after another (n*dimension values).
  virtual void evaluate(std::span<const double> xs, std::span<double> J) const = 0;

  // J and dJ/dx at one point (forward-mode autodiff). Default: unsupported.
  virtual bool has_gradient() const { return false; }
  virtual double evaluate_gradient(std::span<const double> x, std::span<double> grad) const;

  // Named parts of J (and other figures) at x, for results. Default: none.
  virtual std::vector<std::pair<std::string, double>> breakdown(std::span<const double> x) const;

  // A single inequality constraint c(x) <= 0 (e.g. the corridor). Default: none.
  virtual bool has_constraint() const { return false; }
  virtual double constraint(std::span<const double> x) const;
};

}  // namespace guidance::opt
