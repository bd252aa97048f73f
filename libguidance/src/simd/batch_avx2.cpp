// Four candidates per AVX2 register through the same templates as the scalar
// path (los_heading, pd_rudder_command, apply_rudder_limits, rk4_step), on the
// cross-track form of the Nomoto plant. Differences from the scalar path come
// only from libmvec's sin/atan (at most 3-4 ulp from libm).
#include "batch_avx2.hpp"

#include <omp.h>

#include "pack4.hpp"

namespace guidance::simd {

namespace {

struct LaneSums {
  Pack4 psi2, d2, pen, pe2, max_pe, max_pe_settled, n_sat, n_inside;
};

void run_chunk(const PreparedScenario& ps, const FastLeg& leg, const NomotoCrossTrackPlant& plant, const LosGains<double>* c,
               std::size_t m, RunResult<double>* out) {
  const Scenario& sc = ps.scenario;
  const double dt = sc.simulation.dt_s;
  const double u = plant.speed_mps();
  const std::int64_t n = ps.steps;
  const CriterionOptions& co = sc.criterion;
  const double sat_level = sc.ship.rudder_max_rad * (1.0 - 1e-12);

  // Lanes past m repeat the last candidate; their results are dropped.
  alignas(32) double k1[4], k2[4], la[4], ka[4];
  for (std::size_t i = 0; i < 4; ++i) {
    const LosGains<double>& g = c[i < m ? i : m - 1];
    k1[i] = g.K1;
    k2[i] = g.K2;
    la[i] = g.lookahead_m;
    ka[i] = g.kappa;
  }
  const LosGains<Pack4> gains{Pack4::load(k1), Pack4::load(k2), Pack4::load(la), Pack4::load(ka)};

  NomotoCrossTrackPlant::State<Pack4> s{Pack4(leg.initial_cross_track_m), Pack4(sc.initial.psi_rad), Pack4(sc.initial.r_radps)};
  Pack4 delta_prev(sc.initial.delta_rad), y_int(0.0);
  LaneSums a{};
  const Pack4 corridor(co.penalty.corridor_m), zero(0.0), one(1.0), sat(sat_level);
  const bool quadratic = co.penalty.form == PenaltyForm::quadratic;
  const bool path_minus_heading = co.heading_error == HeadingErrorDef::path_minus_heading;

  for (std::int64_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    const Pack4 pe = s[0];
    const Pack4 psi_d = los_heading(sc.los.law, gains, u, leg.course, pe, y_int);
    const Pack4 cmd = pd_rudder_command(sc.autopilot, psi_d, s[1], s[2]);
    const Pack4 delta = apply_rudder_limits(ps.rudder, cmd, delta_prev, dt);
    const Pack4 psi_e = path_minus_heading ? ssa(leg.course - s[1]) : ssa(psi_d - s[1]);

    a.psi2 += psi_e * psi_e;
    a.d2 += delta * delta;
    const Pack4 ape = abs(pe);
    const Pack4 excess = select(greater(ape - corridor, zero), zero, ape - corridor);
    a.pen += quadratic ? excess * excess : excess;
    a.max_pe = select(less(a.max_pe, ape), a.max_pe, ape);
    a.pe2 += ape * ape;
    if (t >= co.settling_time_s) a.max_pe_settled = select(less(a.max_pe_settled, ape), a.max_pe_settled, ape);
    a.n_sat += select(greater_equal(abs(delta), sat), zero, one);
    a.n_inside += select(less_equal(ape, corridor), zero, one);

    if (sc.los.law == LosLaw::ilos) y_int = y_int + dt * integral_los_rate(gains, u, pe, y_int);
    s = rk4_step(plant, s, delta, ps.current, dt);
    delta_prev = delta;
  }

  alignas(32) double psi2[4], d2[4], pen[4], pe2[4], mx[4], mxs[4], nsat[4], nin[4], pe_end[4], psi_end[4], r_end[4], yi[4];
  a.psi2.store(psi2);
  a.d2.store(d2);
  a.pen.store(pen);
  a.pe2.store(pe2);
  a.max_pe.store(mx);
  a.max_pe_settled.store(mxs);
  a.n_sat.store(nsat);
  a.n_inside.store(nin);
  s[0].store(pe_end);
  s[1].store(psi_end);
  s[2].store(r_end);
  y_int.store(yi);
  const double nd = static_cast<double>(n);
  for (std::size_t i = 0; i < m; ++i) {
    RunResult<double>& r = out[i];
    r.cost.mean_heading_error_sq = psi2[i] / nd;
    r.cost.mean_rudder_sq = d2[i] / nd;
    r.cost.J_koyama = co.w_heading * psi2[i] / nd + co.w_rudder * d2[i] / nd;
    r.cost.penalty = co.penalty.enabled ? co.penalty.weight * (pen[i] / nd) / co.penalty.scale : 0.0;
    r.cost.J = r.cost.J_koyama + r.cost.penalty;
    r.metrics = Metrics{};
    r.metrics.max_abs_cross_track_m = mx[i];
    r.metrics.rms_cross_track_m = std::sqrt(pe2[i] / nd);
    r.metrics.final_cross_track_m = pe_end[i];
    r.metrics.max_abs_cross_track_after_settling_m = mxs[i];
    r.metrics.rudder_rms_rad = std::sqrt(d2[i] / nd);
    r.metrics.saturation_time_s = nsat[i] * dt;
    r.metrics.time_inside_corridor_s = nin[i] * dt;
    r.metrics.final_integral_state_m = yi[i];
    const bool finite = std::isfinite(r.cost.J) && std::isfinite(pe_end[i]) && std::isfinite(psi_end[i]) && std::isfinite(r_end[i]);
    if (!finite) {
      r.metrics.diverged = true;
      r.cost.J = kDivergedCost;
    }
  }
}

}  // namespace

void evaluate_avx2(const PreparedScenario& ps, const FastLeg& leg, const NomotoCrossTrackPlant& plant,
                   const LosGains<double>* candidates, std::size_t n, RunResult<double>* out, int threads) {
  const auto chunks = static_cast<std::ptrdiff_t>((n + 3) / 4);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads) if (chunks > 1)
  for (std::ptrdiff_t c = 0; c < chunks; ++c) {
    const std::size_t first = static_cast<std::size_t>(c) * 4;
    const std::size_t left = n - first;
    run_chunk(ps, leg, plant, candidates + first, left < 4 ? left : 4, out + first);
  }
}

}  // namespace guidance::simd
