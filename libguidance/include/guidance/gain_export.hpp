// Tuned gains in the forms an autopilot loads: plain YAML/JSON, ROS 2 parameters,
// and a dependency-free C++ header with the LOS + PD step function.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "guidance/scenario.hpp"

namespace guidance {

// law, K1, K2, lookahead_m (Delta), ilos_kappa, speed_mps, kp, kd_s, rudder limits.
nlohmann::json gains_json(const Scenario& s);
std::string gains_yaml(const Scenario& s);

// `node:` / `ros__parameters:` YAML; every float is written with a decimal point
// (ROS 2 would otherwise type 14 as an integer and refuse it for a double parameter).
std::string ros2_params_yaml(const Scenario& s, const std::string& node_name = "los_autopilot");

// A header-only C++17 file: constexpr gains and tuned_los::step(), the same
// guidance law, PD autopilot and steering-gear limits as the library, with no
// dependency beyond <cmath>.
std::string cpp_gains_header(const Scenario& s);

// Shortest round-trip text of a double that always contains a '.' (1.0, 2.5e-05 -> 2.5e-05 stays, 3e-05 -> 3.0e-05).
std::string float_literal(double v);

}  // namespace guidance
