#!/usr/bin/python3
"""Turn the benchmark JSON (Google Benchmark) and the jitter JSON into docs/performance.md.

Every number in the generated file comes from this script's inputs: the JSON files of one
bench/run.sh run, the build directory's CMakeCache.txt, lscpu, dpkg-query and uname. The
hand-written notes come from bench/notes.md, where {{key}} placeholders are replaced by numbers
from the same run (keys: see `values` below; an unknown key is an error).
"""

import argparse
import datetime
import json
import os
import re
import statistics
import subprocess
import sys

# the goal rows: (key, what, ours benchmark, ours label, peer benchmark, peer label, goal ratio,
# strict); ratio = peer time / our time, met when ratio >= goal (> goal when strict)
GOALS = [
    ("dyn_kdl", "2-link dynamics: M, C dq, G, J, dJ dq",
     "BM_Dynamics_Ours", "closed form (Planar2Link::compute)",
     "BM_Dynamics_Kdl", "KDL ChainDynParam (JntToMass, JntToCoriolis, JntToGravity) + "
     "ChainJntToJacSolver", 10.0, False),
    ("dyn_mujoco", "2-link dynamics: M, C dq, G, J, dJ dq",
     "BM_Dynamics_Ours", "closed form (Planar2Link::compute)",
     "BM_Dynamics_Mujoco", "MuJoCo mj_forward + mj_fullM + mj_jacSite (mj_forward computes "
     "more: factorised inertia, actuation, passive forces, constraints, qacc)", 10.0, False),
    ("dyn7_kdl", "7-joint dynamics (Panda from URDF, pose task, tool frame): M, C dq, G, "
     "J (6x7), dJ dq",
     "BM_Dynamics7_Ours", "SerialChain::compute",
     "BM_Dynamics7_Kdl", "KDL from the same URDF (kdl_parser): ChainDynParam (JntToMass, "
     "JntToCoriolis, JntToGravity) + ChainJntToJacSolver + ChainJntToJacDotSolver", 5.0, False),
    ("dyn7_mujoco", "7-joint dynamics (Panda from URDF, pose task, tool frame): M, C dq, G, "
     "J (6x7), dJ dq",
     "BM_Dynamics7_Ours", "SerialChain::compute",
     "BM_Dynamics7_MujocoMinimal", "MuJoCo on the same URDF, minimal stages: mj_kinematics, "
     "mj_comPos, mj_crb, mj_comVel, mj_rne, mj_fullM, mj_jacSite (no dJ dq)", 1.5, False),
    ("rs2_closed", "Rule Set 2 inference",
     "BM_RuleSet2_ClosedForm", "closed form (rule_set_2_closed_form)",
     "BM_RuleSet2_Fuzzylite", "fuzzylite Engine::process() on the same rule base (FLL export "
     "imported)", 10.0, False),
    ("rs2_engine", "Rule Set 2 inference",
     "BM_RuleSet2_Engine", "engine (RuleBase::evaluate)",
     "BM_RuleSet2_Fuzzylite", "fuzzylite Engine::process()", 3.0, False),
    ("update", "one fuzzy controller update, dynamics included",
     "BM_FuzzyUpdate_Ours", "FuzzyUnidirectionalController::update",
     "BM_RuleSet2_Fuzzylite", "fuzzylite process() alone", 1.0, True),
    ("step", "one simulation step: RK4, compliant contact, continuous fuzzy control",
     "BM_SimStep_Ours", "Simulator::step, paper scenario, fuzzy_unidirectional, Kelvin-Voigt",
     "BM_SimStep_Mujoco", "MuJoCo mj_step, RK4, same arm, one frictionless sphere-sphere "
     "contact, joint PD", 12.0, False),
    ("step7", "one 7-joint 3-D simulation step: RK4, Kelvin-Voigt on a plane, continuous fuzzy "
     "control in operational space (pose task, null space)",
     "BM_SimStep7_Ours", "Simulator::step, panda-plane-circle, fuzzy_unidirectional",
     "BM_SimStep7_Mujoco", "MuJoCo mj_step, RK4, the same URDF, a tool sphere on a plane "
     "geom (one frictionless contact), joint PD with bias compensation", 3.0, False),
]

# informative pairs, no goal
EXTRA = [
    ("dyn_kdl_jacdot", "ours vs KDL with ChainJntToJacDotSolver too (all that ours computes)",
     "BM_Dynamics_Ours", "BM_Dynamics_KdlWithJacDot"),
    ("dyn_mujoco_min", "ours vs MuJoCo's minimal stages (mj_kinematics, mj_comPos, mj_crb, "
     "mj_comVel, mj_rne) + mj_fullM + mj_jacSite", "BM_Dynamics_Ours",
     "BM_Dynamics_MujocoMinimal"),
    ("dyn6_kdl", "6-joint UR5e from URDF (pose task, tool 0.1 m past tool0): ours vs KDL, the "
     "same solvers as the 7-joint goal row", "BM_Dynamics6_Ours", "BM_Dynamics6_Kdl"),
    ("dyn6_mujoco", "6-joint UR5e from URDF: ours vs MuJoCo's minimal stages as in the 7-joint "
     "goal row", "BM_Dynamics6_Ours", "BM_Dynamics6_MujocoMinimal"),
]

# parts of one Simulator::step in the callgrind profile: (key, label, pattern on the function)
PROFILE_PARTS = [
    ("step", "Simulator::step, the whole step", r"fuzzyforce::Simulator::step\(\)"),
    ("update", "FuzzyUnidirectionalController::update (the controller, every stage)",
     r"FuzzyUnidirectionalController::update\("),
    ("compute", "Planar2Link::compute (the plant; the controller reuses its RobotData)",
     r"Planar2Link::compute\("),
    ("task_space", "compute_task_space (J^-1, M_r, C_r r_dot, G_r)", r"compute_task_space\("),
    ("closed_form", "rule_set_2_closed_form", r"rule_set_2_closed_form\("),
    ("accelerations", "Simulator::accelerations_sized (the solve for qdd)",
     r"Simulator::accelerations_sized<"),
    ("llt", "Eigen::LLT::compute (the generic factorisation of M)", r"Eigen::LLT<.*::compute<"),
    ("sincos", "libm sincos", r":__sincos"),
    ("exp", "libm exp", r":__ieee754_exp|:__exp\b|:exp@"),
]

LINEARITY_LIMIT = 1.2
PACKAGES = ["libeigen3-dev", "libbenchmark-dev", "liborocos-kdl-dev", "libmujoco-dev",
            "libfuzzylite-dev", "libfmt-dev", "libyaml-cpp-dev", "libgtest-dev"]


def run(cmd):
    try:
        return subprocess.run(cmd, capture_output=True, text=True, check=False).stdout.strip()
    except OSError:
        return ""


def lscpu_field(text, name):
    for line in text.splitlines():
        if line.split(":", 1)[0].strip() == name:
            return line.split(":", 1)[1].strip()
    return "unknown"


def cmake_cache(build):
    cache = {}
    path = os.path.join(build, "CMakeCache.txt")
    with open(path, encoding="utf-8") as f:
        for line in f:
            m = re.match(r"^([A-Za-z0-9_]+):[A-Z]+=(.*)$", line.rstrip("\n"))
            if m:
                cache[m.group(1)] = m.group(2)
    return cache


def load_benchmarks(path):
    """Per run_name: medians and spread over the repetitions (iteration entries only)."""
    with open(path, encoding="utf-8") as f:
        data = json.load(f)
    runs = {}
    for b in data["benchmarks"]:
        name = b.get("run_name", b["name"])
        if b.get("run_type", "iteration") != "iteration":
            continue
        r = runs.setdefault(name, {"cpu": [], "real": [], "iterations": [], "counters": {},
                                   "error": None, "unit": b.get("time_unit", "ns")})
        if b.get("error_occurred"):
            r["error"] = b.get("error_message", "error")
            continue
        scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b.get("time_unit", "ns")]
        r["cpu"].append(b["cpu_time"] * scale)
        r["real"].append(b["real_time"] * scale)
        r["iterations"].append(b["iterations"])
        known = {"name", "run_name", "run_type", "repetitions", "repetition_index", "threads",
                 "iterations", "real_time", "cpu_time", "time_unit", "family_index",
                 "per_family_instance_index", "aggregate_name", "aggregate_unit",
                 "error_occurred", "error_message", "label"}
        for k, v in b.items():
            if k not in known and isinstance(v, (int, float)):
                r["counters"].setdefault(k, []).append(float(v))
    out = {}
    for name, r in runs.items():
        if r["error"] or not r["cpu"]:
            out[name] = {"error": r["error"] or "no result"}
            continue
        cpu_med = statistics.median(r["cpu"])
        out[name] = {
            "cpu_min": min(r["cpu"]),
            "real_min": min(r["real"]),
            "cpu": cpu_med,
            "real": statistics.median(r["real"]),
            "cpu_cv": (statistics.pstdev(r["cpu"]) / statistics.mean(r["cpu"])
                       if len(r["cpu"]) > 1 else 0.0),
            "reps": len(r["cpu"]),
            "iterations": int(statistics.median(r["iterations"])),
            "counters": {k: statistics.median(v) for k, v in r["counters"].items()},
        }
    return data["context"], out


def load_profile(path):
    """Inclusive instruction counts of PROFILE_PARTS from callgrind_annotate --inclusive=yes."""
    if not path or not os.path.exists(path) or os.path.getsize(path) == 0:
        return None
    totals = {key: 0 for key, _, _ in PROFILE_PARTS}
    line_re = re.compile(r"^\s*([\d,]+)\s+\(\s*[\d.]+%\)\s+(.*)$")
    with open(path, encoding="utf-8", errors="replace") as f:
        for line in f:
            m = line_re.match(line)
            if not m:
                continue
            ir, fn = int(m.group(1).replace(",", "")), m.group(2)
            if "PROGRAM TOTALS" in fn:
                continue
            for key, _, pattern in PROFILE_PARTS:
                if re.search(pattern, fn):
                    totals[key] += ir
    return totals if totals["step"] > 0 else None


def fmt_time(ns):
    if ns >= 1e9:
        return f"{ns / 1e9:.3g} s"
    if ns >= 1e6:
        return f"{ns / 1e6:.4g} ms"
    if ns >= 1e3:
        return f"{ns / 1e3:.4g} us"
    return f"{ns:.4g} ns"


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--build", required=True, help="the benchmark build directory")
    ap.add_argument("--bench-json", required=True)
    ap.add_argument("--jitter-json", required=True)
    ap.add_argument("--notes", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--repetitions", type=int, required=True)
    ap.add_argument("--step-profile", default="", help="callgrind_annotate output (optional)")
    args = ap.parse_args()

    context, res = load_benchmarks(args.bench_json)
    with open(args.jitter_json, encoding="utf-8") as f:
        jitter = json.load(f)
    cache = cmake_cache(args.build)
    lscpu = run(["lscpu"])
    compiler = cache.get("CMAKE_CXX_COMPILER", "c++")
    compiler_version = run([compiler, "--version"]).splitlines()
    compiler_version = compiler_version[0] if compiler_version else "unknown"
    build_type = cache.get("CMAKE_BUILD_TYPE", "")
    flags = " ".join(x for x in [cache.get("CMAKE_CXX_FLAGS", ""),
                                 cache.get(f"CMAKE_CXX_FLAGS_{build_type.upper()}", "")] if x)
    versions = []
    for p in PACKAGES:
        v = run(["dpkg-query", "-W", "-f=${Version}", p])
        versions.append(f"{p} {v if v else 'not installed'}")

    values = {}

    def get(name, field="cpu"):
        # exact name, or the one benchmark whose name extends it ("BM_RunScenario/10/...")
        r = res.get(name)
        if r is None:
            longer = [n for n in res if n.startswith(name + "/")]
            r = res[longer[0]] if len(longer) == 1 else None
        if r is None or "error" in r:
            return None
        return r[field]

    lines = []
    w = lines.append
    w("# Performance")
    w("")
    w("Generated by `bench/run.sh` (`bench/make_report.py`) from one run; do not edit by hand.")
    w("Hand-written notes live in `bench/notes.md` and are copied into the last section.")
    w("")
    w("## Run")
    w("")
    w(f"- date: {context.get('date', 'unknown')}")
    w(f"- machine: {lscpu_field(lscpu, 'Model name')}, {lscpu_field(lscpu, 'CPU(s)')} logical "
      f"CPUs ({lscpu_field(lscpu, 'Core(s) per socket')} cores per socket, "
      f"{lscpu_field(lscpu, 'Thread(s) per core')} threads per core), "
      f"{context.get('mhz_per_cpu', '?')} MHz as reported by Google Benchmark")
    load = context.get("load_avg")
    if load:
        w(f"- load average when the benchmarks started: {', '.join(f'{x:.2f}' for x in load)} "
          "(the machine is shared; see the CPU/wall columns)")
    w(f"- kernel: {run(['uname', '-sr'])}")
    w(f"- compiler: {compiler_version}")
    w(f"- build type and flags: {build_type}, `{flags}`, C++20")
    w(f"- libraries: {'; '.join(versions)}")
    w(f"- Google Benchmark library build type: {context.get('library_build_type', 'unknown')} "
      "(Debian's package; it affects only the timing loop's bookkeeping, which every row shares)")
    w(f"- statistic: median over {args.repetitions} repetitions of the CPU time per iteration "
      "(CPU time, not wall time, so that other processes on the shared machine inflate the "
      "numbers less); every pair is measured in the same process run on the same precomputed "
      "random inputs, with the repetitions of all benchmarks randomly interleaved "
      "(`--benchmark_enable_random_interleaving`) so that a change of load during the run hits "
      "ours and the peer alike; the end-to-end runs have the repetitions listed in their rows")
    w("")

    w("## Goals")
    w("")
    w("| row | ours | median (CPU) | peer | median (CPU) | ratio peer/ours (from the medians; "
      "from the fastest repetitions) | goal | met (medians) |")
    w("|---|---|---|---|---|---|---|---|")
    missed = []
    for key, what, ours, ours_label, peer, peer_label, goal, strict in GOALS:
        t_ours, t_peer = get(ours), get(peer)
        if t_ours is None or t_peer is None:
            why = res.get(ours if t_ours is None else peer, {}).get("error", "not built")
            w(f"| {what} | {ours_label} | - | {peer_label} | - | - | "
              f"{'>' if strict else '>='} {goal:g}x | not measured ({why}) |")
            missed.append((key, what, f"not measured ({why})"))
            continue
        ratio = t_peer / t_ours
        ratio_fast = get(peer, "cpu_min") / get(ours, "cpu_min")
        values[f"ratio_fast.{key}"] = f"{ratio_fast:.3g}"
        met = ratio > goal if strict else ratio >= goal
        values[f"ours_ns.{key}"] = f"{t_ours:.4g}"
        values[f"peer_ns.{key}"] = f"{t_peer:.4g}"
        values[f"ratio.{key}"] = f"{ratio:.3g}"
        goal_text = "ours faster" if strict and goal == 1.0 else f">= {goal:g}x"
        w(f"| {what} | {ours_label} | {fmt_time(t_ours)} | {peer_label} | {fmt_time(t_peer)} | "
          f"{ratio:.3g}x; {ratio_fast:.3g}x | {goal_text} | "
          f"{'yes' if met else '**NO, missed**'} |")
        if not met:
            missed.append((key, what, f"ratio {ratio:.3g}x against a goal of {goal_text}"))

    # end to end
    t10, t100 = get("BM_RunScenario/10"), get("BM_RunScenario/100")
    r10, r100 = get("BM_RunScenario/10", "real"), get("BM_RunScenario/100", "real")
    if t10 is not None:
        rtf_wall, rtf_cpu = 10.0 / (r10 * 1e-9), 10.0 / (t10 * 1e-9)
        values["rtf.wall"] = f"{rtf_wall:.3g}"
        values["rtf.cpu"] = f"{rtf_cpu:.3g}"
        values["run10.cpu_ms"] = f"{t10 * 1e-6:.4g}"
        rtf_met = rtf_cpu >= 250.0
        if not rtf_met:
            missed.append(("rtf", "the paper's 10 s scenario",
                           f"real-time factor {rtf_cpu:.3g} (CPU) against a goal of >= 250"))
        w(f"| the paper's 10 s scenario at dt 1e-4, no file output | run_scenario, "
          f"huang2003-fuzzy.yaml | {fmt_time(t10)} | - | - | real-time factor {rtf_cpu:.3g} "
          f"(CPU), {rtf_wall:.3g} (wall) | real-time factor >= 250 (CPU) | "
          f"{'yes' if rtf_met else 'no'} |")
    else:
        w("| the paper's 10 s scenario | run_scenario | - | - | - | - | - | not measured |")
        missed.append(("run", "run_scenario", "not measured"))
    # the sweep of bench/run.sh: N paper runs with --jobs 1 and --jobs 2 (wall seconds)
    sweep_path = os.path.join(args.build, "sweep_jobs.txt")
    if os.path.exists(sweep_path):
        with open(sweep_path, encoding="utf-8") as f:
            sw = dict(line.split("=", 1) for line in f.read().split() if "=" in line)
        j1, j2, n = float(sw["jobs1"]), float(sw["jobs2"]), int(sw["runs"])
        speedup = j1 / j2
        values["sweep.speedup"] = f"{speedup:.3g}"
        sweep_met = speedup >= 1.8
        if not sweep_met:
            missed.append(("sweep", "sweep on 2 jobs",
                           f"speed-up {speedup:.3g}x against a goal of >= 1.8x"))
        w(f"| a sweep of {n} paper runs ({sw['duration']} s each), wall time | fuzzyforce sweep "
          f"--jobs 2 | {j2:.3g} s | --jobs 1 | {j1:.3g} s | {speedup:.3g}x (load average "
          f"before: {sw['load']}) | >= 1.8x | {'yes' if sweep_met else 'no'} |")
    if t10 is not None and t100 is not None:
        # noise on a shared machine only adds time: compare the fastest repetition of each
        m10, m100 = get("BM_RunScenario/10", "cpu_min"), get("BM_RunScenario/100", "cpu_min")
        lin_cpu, lin_med = m100 / (10.0 * m10), t100 / (10.0 * t10)
        reps10 = get("BM_RunScenario/10", "reps")
        reps100 = get("BM_RunScenario/100", "reps")
        values["linearity.cpu"] = f"{lin_cpu:.3g}"
        values["linearity.median"] = f"{lin_med:.3g}"
        values["run100.cpu_ms"] = f"{t100 * 1e-6:.4g}"
        ok = 1.0 / LINEARITY_LIMIT <= lin_cpu <= LINEARITY_LIMIT
        w(f"| cost linear in duration | run_scenario 100 s, fastest of {reps100} (CPU) | "
          f"{fmt_time(m100)} | 10 x the 10 s run, fastest of {reps10} (CPU) | "
          f"{fmt_time(10 * m10)} | {lin_cpu:.3g} (from the medians: {lin_med:.3g}) | "
          f"within {LINEARITY_LIMIT:g}x | {'yes' if ok else '**NO, missed**'} |")
        if not ok:
            missed.append(("linearity", "cost linear in duration",
                           f"100 s costs {lin_cpu:.3g} x 10 times the 10 s run"))
    w("")
    if missed:
        w("**Goals missed in this run:** " + "; ".join(f"{what}: {why}" for _, what, why in missed)
          + ". See the notes below for why and what would close the gap.")
    else:
        w("Every goal is met in this run.")
    w("")

    w("## Informative comparisons (no goal)")
    w("")
    w("| comparison | ours (CPU) | peer (CPU) | ratio peer/ours |")
    w("|---|---|---|---|")
    for key, what, ours, peer in EXTRA:
        t_ours, t_peer = get(ours), get(peer)
        if t_ours is None or t_peer is None:
            w(f"| {what} | - | - | not measured |")
            continue
        values[f"ratio.{key}"] = f"{t_peer / t_ours:.3g}"
        w(f"| {what} | {fmt_time(t_ours)} | {fmt_time(t_peer)} | {t_peer / t_ours:.3g}x |")
    w("")

    w("## Every benchmark")
    w("")
    w("| benchmark | median CPU | median wall | CPU spread (cv) | repetitions | iterations | "
      "counters |")
    w("|---|---|---|---|---|---|---|")
    for name in sorted(res):
        r = res[name]
        if "error" in r:
            w(f"| {name} | error: {r['error']} | | | | | |")
            continue
        counters = ", ".join(f"{k} = {v:.4g}" for k, v in sorted(r["counters"].items()))
        w(f"| {name} | {fmt_time(r['cpu'])} | {fmt_time(r['real'])} | {100 * r['cpu_cv']:.1f}% | "
          f"{r['reps']} | {r['iterations']} | {counters} |")
    w("")

    w("## Where a simulation step goes (instruction counts)")
    w("")
    profile = load_profile(args.step_profile)
    run10 = res.get(next((n for n in res if n.startswith("BM_RunScenarioOnce/10/")), ""), {})
    steps = run10.get("counters", {}).get("steps") if "error" not in run10 else None
    if profile and steps:
        w(f"Callgrind (`BM_RunScenarioOnce`), the 10 s paper scenario ({steps:.0f} steps), "
          "collection restricted to "
          "Simulator::step; inclusive instructions per step, which do not depend on the load "
          "of the machine. A function called from several places is summed over all its calls.")
        w("")
        w("| part | instructions per step | share of the step |")
        w("|---|---|---|")
        for key, label, _ in PROFILE_PARTS:
            per_step = profile[key] / steps
            share = 100.0 * profile[key] / profile["step"]
            values[f"ir.{key}"] = f"{per_step:.0f}"
            values[f"ir_pct.{key}"] = f"{share:.0f}"
            w(f"| {label} | {per_step:.0f} | {share:.1f}% |")
    else:
        w("Not measured in this run (valgrind not installed, or the profile is missing).")
    w("")

    w("## Worst-case timing of one controller update")
    w("")
    w(f"{jitter['updates']} calls of FuzzyUnidirectionalController::update "
      f"(after {jitter['warmup']} warm-up calls), each timed alone with "
      "std::chrono::steady_clock, inputs cycled from a ring of random states "
      f"(`ff_jitter`). Ordinary process: no real-time priority, no CPU pinning, "
      "shared machine, so the far tail shows the OS, not the code.")
    w("")
    w("| min | median | mean | p99 | p99.9 | p99.99 | max | calls over 10 us | clock pair "
      "overhead |")
    w("|---|---|---|---|---|---|---|---|---|")
    w(f"| {jitter['min_ns']} ns | {jitter['median_ns']} ns | {jitter['mean_ns']:.4g} ns | "
      f"{jitter['p99_ns']} ns | {jitter['p999_ns']} ns | {jitter['p9999_ns']} ns | "
      f"{fmt_time(jitter['max_ns'])} | {jitter['over_10us']} | {jitter['clock_overhead_ns']} ns |")
    w("")
    for k in ["median_ns", "p99_ns", "p999_ns", "p9999_ns", "max_ns", "over_10us"]:
        values[f"jitter.{k}"] = f"{jitter[k]:.4g}" if isinstance(jitter[k], float) \
            else str(jitter[k])
    values["jitter.max_us"] = f"{jitter['max_ns'] / 1e3:.4g}"

    w("## Notes")
    w("")
    w("_Hand-written in `bench/notes.md`; every number in them is filled in from this run._")
    w("")
    with open(args.notes, encoding="utf-8") as f:
        notes = f.read()

    def sub(m):
        key = m.group(1)
        if key not in values:
            sys.exit(f"bench/notes.md: unknown placeholder {{{{{key}}}}}; known: "
                     + ", ".join(sorted(values)))
        return values[key]

    w(re.sub(r"\{\{([a-z0-9_.]+)\}\}", sub, notes).rstrip())
    w("")

    with open(args.out, "w", encoding="utf-8") as f:
        f.write("\n".join(lines))
    print(f"wrote {args.out}: {len(missed)} goal(s) missed")


if __name__ == "__main__":
    main()
