#!/usr/bin/python3
"""results/routes/: the configs scripts/route-report.sh replays, then README.md from its runs.

  route_report.py configs ROUTE.yaml RAW TMP       writes TMP/<run>.yaml from RAW/tune-<law>.json
  route_report.py report  ROUTE.yaml RAW TMP OUT   writes OUT/README.md, OUT/legs.csv, TMP/plot-<run>.dat
"""
import copy
import csv
import json
import math
import pathlib
import sys

import yaml

mode, route_file, raw, tmp = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3]), pathlib.Path(sys.argv[4])
base = yaml.safe_load(route_file.read_text())
laws = ["paper", "lookahead", "ilos", "alos"]


def tuned(law):
    return json.loads((raw / f"tune-{law}.json").read_text())


def design_speed():
    return float(base["route"]["leg_speeds_mps"][0])


def guidance_of(law):
    d = tuned(law)
    g = {"law": law}
    if law == "paper":
        g.update(K1=d["K1"], K2=d["K2"])
    else:
        g.update(d["law_parameters"])
    return g


def runs():
    """name -> guidance block; each also sailed at the design speed throughout (name-const)."""
    r = {law: guidance_of(law) for law in laws}
    p = r["paper"]
    # The fixed distance that equals the tuned look-ahead time's Delta at the design speed.
    r["distance-eq"] = {"law": "lookahead", "lookahead_m": p["K2"] / p["K1"] * design_speed()}
    return r


if mode == "configs":
    for name, g in runs().items():
        for const in (False, True):
            c = copy.deepcopy(base)
            c["guidance"] = g
            if const:
                c["route"]["leg_speeds_mps"] = [design_speed()] * len(c["route"]["leg_speeds_mps"])
            (tmp / f"{name}{'-const' if const else ''}.yaml").write_text(yaml.safe_dump(c, sort_keys=False))
    sys.exit(0)

out = pathlib.Path(sys.argv[5])
wp = base["route"]["waypoints_m"]
legs = [(math.hypot(b[0] - a[0], b[1] - a[1]), math.degrees(math.atan2(b[1] - a[1], b[0] - a[0])) % 360) for a, b in zip(wp, wp[1:])]
settle = 500.0  # criterion.settling_time_s of the route config (the coastal default)


def run_json(name):
    p = raw / f"run-{name}.json"
    return json.loads(p.read_text()) if p.exists() else None


def series(name):
    with open(tmp / f"run-{name}.csv") as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def lookahead_at(g, speed):
    return g["K2"] / g["K1"] * speed if g["law"] == "paper" else g["lookahead_m"]


def leg_stats(name, g):
    rows = series(name)[:-1]  # the last row repeats the final state
    stats = []
    for i, (length, _) in enumerate(legs):
        on = [r for r in rows if int(r["leg"]) == i and r["t_s"] >= (settle if i == 0 else 0.0)]
        turn = [r for r in on if r["along_track_m"] < 0.5 * length] if i > 0 else []
        track = [r for r in on if r["along_track_m"] >= 0.5 * length]
        sp = [r["speed_mps"] for r in on]
        stats.append({
            "leg": i + 1,
            "turn_max_pe_m": max((abs(r["route_error_m"]) for r in turn), default=float("nan")),
            "track_max_pe_m": max((abs(r["route_error_m"]) for r in track), default=float("nan")),
            "speed_min_mps": min(sp, default=float("nan")),
            "speed_mean_mps": sum(sp) / len(sp) if sp else float("nan"),
            "delta_min_m": min((lookahead_at(g, s) for s in sp), default=float("nan")),
            "delta_max_m": max((lookahead_at(g, s) for s in sp), default=float("nan")),
        })
    last = [r for r in rows if r["t_s"] >= rows[-1]["t_s"] - 300.0]
    tail = sum(r["route_error_m"] for r in last) / len(last)
    with open(tmp / f"plot-{name}.dat", "w") as f:
        f.write("t_s,x_m,y_m,cross_track_m,speed_mps,lookahead_m\n")
        for r in rows[::10]:
            f.write(f"{r['t_s']},{r['x_m']},{r['y_m']},{r['route_error_m']},{r['speed_mps']},{lookahead_at(g, r['speed_mps'])}\n")
    return stats, tail


def fmt(v, d=1):
    if v is None:
        return "–"
    if isinstance(v, float) and math.isnan(v):
        return "NaN"
    return f"{v:.{d}f}"


R = runs()
results = {}
for name, g in R.items():
    for suffix in ("", "-const"):
        n = name + suffix
        j = run_json(n)
        if j is None or not (tmp / f"run-{n}.csv").exists():
            results[n] = None
            continue
        st, tail = leg_stats(n, g)
        results[n] = {"json": j, "legs": st, "tail_pe_m": tail}

with open(out / "legs.csv", "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["run", "speeds", "leg", "turn_max_abs_pe_m", "track_max_abs_pe_m", "speed_min_mps", "speed_mean_mps", "lookahead_min_m", "lookahead_max_m"])
    for n, r in results.items():
        if r is None:
            continue
        for s in r["legs"]:
            w.writerow([n.replace("-const", ""), "design" if n.endswith("-const") else "per-leg", s["leg"], s["turn_max_pe_m"], s["track_max_pe_m"],
                        s["speed_min_mps"], s["speed_mean_mps"], s["delta_min_m"], s["delta_max_m"]])

version = tuned("paper")["version"]
md = ["# Routes with turns and speed: look-ahead time against look-ahead distance, ILOS against ALOS\n"]
md.append(f"Generated by `bash scripts/route-report.sh` (guidance {version}) from `tune-los` and `sim-los` on "
          f"`configs/kvlcc2-route.yaml`; the raw JSON is in `raw/`, per-leg figures in `legs.csv`.\n")
U = design_speed()
sp = base["route"]["leg_speeds_mps"]
md.append("## The scenario (ours; seed 001 has one straight leg)\n")
md.append(f"- Ship: KVLCC2 at full scale (MMG, Yasukawa & Yoshimura 2015), L = 320 m, rudder 35° at 2.32°/s, PD autopilot "
          f"kp 2, kd 60 s (error form, eq. 22), propeller revolutions held at each leg's straight-run value, so the ship "
          f"also slows in every turn by itself.")
md.append("- Route: " + ", ".join(f"leg {i + 1} {c:03.0f}° {l / 1000:.1f} km at {s} m/s" for i, ((l, c), s) in enumerate(zip(legs, sp)))
          + f"; circle of acceptance {base['route']['acceptance_radius_m']:.0f} m (two ship lengths).")
md.append(f"- Current {base['current']['speed_mps']} m/s toward {base['current']['direction_deg']:.0f}°; start 100 m "
          f"to starboard of leg 1; dt {base['simulation']['dt_s']} s, horizon {base['simulation']['horizon_s']:.0f} s; "
          f"coastal criterion with a {base['criterion']['penalty']['corridor_m']:.0f} m corridor counted from "
          f"{settle:.0f} s.")
md.append("- Every law is tuned by the GA (seed 1, 2500 simulations) on this route; the replays run the tuned gains "
          "on the route as configured (speeds per leg) and on the same route sailed at the design speed "
          f"{U} m/s throughout.")
md.append("- The cross-track figures are the signed distance to the route (`criterion.cross_track: route`, the "
          "default on a route of several legs; the criterion scores it too). Pe to the active leg would jump by about "
          "R sin(turn) = 640 sin 60° = 554 m at every switch (the ship is measured against the new leg from 640 m before "
          "the way-point), which no gain can remove. A leg's *turn* is its first half by along-track distance (the "
          "overshoot out of the turn), its *track* the second half. Leg 1's figures start after settling.\n")

md.append("## The tuned laws\n")
md.append("| law | tuned gains | J | Koyama | penalty | max \\|Pe\\| after settling [m] | rudder RMS [°] | saturated [s] | mean Pe, last 300 s [m] | GA wall [s] |")
md.append("|---|---|---|---|---|---|---|---|---|---|")
for law in laws:
    d = tuned(law)
    r = results.get(law)
    g = R[law]
    if law == "paper":
        gains = f"K1 {g['K1']:.3f}, K2 {g['K2']:.1f} s (K2/K1 = {g['K2'] / g['K1']:.1f} s; Delta {g['K2'] / g['K1'] * U:.0f} m at {U} m/s)"
    else:
        gains = ", ".join(f"{k} {v:.4g}" for k, v in d["law_parameters"].items())
    j = r["json"] if r else {}
    md.append(f"| {law} | {gains} | {fmt(d['J'])} | {fmt(d['J_koyama'], 4)} | {fmt(d['penalty'])} | "
              f"{fmt(j.get('max_abs_cross_track_after_settling_m'))} | {fmt(j.get('rudder_rms_deg'), 2)} | "
              f"{fmt(j.get('saturation_time_s'))} | {fmt(r['tail_pe_m'] if r else None, 2)} | {fmt(d['wall_s'])} |")
md.append("")
w = [tuned(l)["warnings"] for l in laws]
for law, ws in zip(laws, w):
    for x in ws:
        md.append(f"- tune-los warned for {law}: {x}")
md.append("")


def leg_table(names, title):
    md.append(title + "\n")
    md.append("| run | speeds | leg | turn max \\|Pe\\| [m] | track max \\|Pe\\| [m] | speed min / mean [m/s] | Delta min–max [m] |")
    md.append("|---|---|---|---|---|---|---|")
    for n in names:
        for suffix, label in (("", "per leg"), ("-const", f"{U} throughout")):
            r = results.get(n + suffix)
            if r is None:
                md.append(f"| {n} | {label} | – | run failed | | | |")
                continue
            for s in r["legs"]:
                md.append(f"| {n} | {label} | {s['leg']} | {fmt(s['turn_max_pe_m'])} | {fmt(s['track_max_pe_m'])} | "
                          f"{fmt(s['speed_min_mps'], 2)} / {fmt(s['speed_mean_mps'], 2)} | {fmt(s['delta_min_m'], 0)}–{fmt(s['delta_max_m'], 0)} |")
    md.append("")


p = R["paper"]
md.append("## Look-ahead time against look-ahead distance\n")
md.append(f"The paper's law keeps a look-ahead *time*, K2/K1 = {p['K2'] / p['K1']:.1f} s: its Delta = K2 u/K1 follows "
          "the speed through the water, so it shortens when the ship slows in a turn or on a slow leg. A fixed Delta "
          f"keeps the distance. `distance-eq` is the fixed Delta that equals the tuned time law's at the design speed "
          f"({R['distance-eq']['lookahead_m']:.0f} m): the two agree wherever the ship sails at {U} m/s and differ only "
          "where it is slower. `lookahead` is the fixed distance tuned on the route.\n")
leg_table(["paper", "distance-eq", "lookahead"], "### Per leg")


def total(n, key):
    r = results.get(n)
    return r["json"].get(key) if r else None


md.append("### Whole run\n")
md.append("| run | speeds | J | Koyama | max \\|Pe\\| after settling [m] | time inside corridor [s] |")
md.append("|---|---|---|---|---|---|")
for n in ["paper", "distance-eq", "lookahead"]:
    for suffix, label in (("", "per leg"), ("-const", f"{U} throughout")):
        md.append(f"| {n} | {label} | {fmt(total(n + suffix, 'J'))} | {fmt(total(n + suffix, 'J_koyama'), 4)} | "
                  f"{fmt(total(n + suffix, 'max_abs_cross_track_after_settling_m'))} | {fmt(total(n + suffix, 'time_inside_corridor_s'), 0)} |")
md.append("")
md.append("![paper law, equal distance, tuned distance](route-lookahead.png)\n")

md.append("## ILOS against ALOS on the same route\n")
md.append("Both integrate the cross-track error into a correction: ILOS (speed-scaled form, `guidance.ilos_form`) into "
          "y_int, ALOS (Fossen 2023) into a crab-angle estimate beta_hat. Their states are carried across way-points, "
          "as MSS's ILOSpsi and ALOSpsi do (no reset at a switch). The last column of the first table is the mean Pe over "
          "the last 300 s, on the last leg, in the current: the steady offset a law leaves. On one straight leg under a "
          "constant current both remove it (tests/test_los_laws.cpp).\n")
leg_table(["ilos", "alos", "lookahead"], "### Per leg")
md.append("![ILOS, ALOS and the tuned fixed distance](route-ilos-alos.png)\n")

md.append("## Reading it\n")
pr, dq = results.get("paper"), results.get("distance-eq")
if pr and dq:
    slow = [i for i, s in enumerate(sp) if s < U]
    rows = []
    for i in slow:
        a, b = pr["legs"][i], dq["legs"][i]
        rows.append(f"leg {i + 1}: turn {fmt(a['turn_max_pe_m'])} against {fmt(b['turn_max_pe_m'])} m, track "
                    f"{fmt(a['track_max_pe_m'])} against {fmt(b['track_max_pe_m'])} m")
    md.append("- On the slow legs the time law (shorter Delta) against the equal-at-design-speed distance: " + "; ".join(rows) + ".")
    a, b = total("paper-const", "J"), total("distance-eq-const", "J")
    md.append(f"- At the design speed throughout, J is {fmt(a)} (time) against {fmt(b)} (distance): what is left between "
              "them there comes from the ship's own slowing in the turns.")
jt, jd, jl = total("paper", "J"), total("distance-eq", "J"), total("lookahead", "J")
if None not in (jt, jd, jl):
    md.append(f"- Tuned on this route, the time law reaches J {fmt(jt)} against {fmt(jl)} for the tuned fixed distance "
              f"(the distance's J is {100 * (jl - jt) / jt:.1f} % higher), and {fmt(jd)} for the distance equal at design speed. "
              f"Time inside the {base['criterion']['penalty']['corridor_m']:.0f} m corridor: {fmt(total('paper', 'time_inside_corridor_s'), 0)} s, "
              f"{fmt(total('lookahead', 'time_inside_corridor_s'), 0)} s and {fmt(total('distance-eq', 'time_inside_corridor_s'), 0)} s: "
              "the distance that suits the design speed is too long on the slow legs, where the ship converges slowly; "
              "the tuner, given one distance for all legs, picks a shorter one and gives up some of the fast legs.")
tails = {n: results[n]["tail_pe_m"] for n in ("lookahead", "ilos", "alos") if results.get(n)}
if len(tails) == 3:
    md.append(f"- The steady offset on the last leg, in the current: {fmt(tails['lookahead'], 1)} m with the fixed distance, "
              f"{fmt(tails['ilos'], 1)} m with ILOS, {fmt(tails['alos'], 1)} m with ALOS: both integral laws remove most of it "
              "on a route too, where the current's angle to the path changes at every leg.")
ja, ji = tuned("alos")["J"], tuned("ilos")["J"]
if ja > tuned("lookahead")["J"]:
    md.append(f"- ALOS contains the fixed-distance law (gamma = 0), yet its GA optimum J {fmt(ja)} is above the fixed "
              f"distance's {fmt(tuned('lookahead')['J'])}: with gamma's optimum at the bottom of its range "
              f"({tuned('alos')['alos_gamma']:.2g} in [0, 1e-3]) the two-gene GA did not converge within 2500 simulations. "
              "The turns teach the crab-angle estimate a wrong lesson (a turn's cross-track error looks like a current), "
              "so the tuner turns adaptation down; a narrower gamma range, or a reset of beta_hat at a switch (not in "
              "Fossen's law, so not done here), are the things to try.")
if ji < tuned("lookahead")["J"]:
    md.append(f"- ILOS improves on the fixed distance: J {fmt(ji)} against {fmt(tuned('lookahead')['J'])}, with a small kappa "
              f"({tuned('ilos')['law_parameters'].get('ilos_kappa', float('nan')):.3g}).")
md.append("- One route, one current, one start, one seed: a direction, not a law of nature. The GA's optimum on each law "
          "is a single run of 2500 simulations; run-to-run spread over seeds is not measured here.")
(out / "README.md").write_text("\n".join(md) + "\n")
