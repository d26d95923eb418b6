"""Time `lumbarfdk validate` over the whole catalogue (model build included).

    .venv/bin/python benchmarks/bench_validate.py [--rule ratio-t|min-effort|both] [--max-iter N]

Prints the whole-catalogue wall time and each task's solve time (the first task of each
formulation includes building its NLP), IPOPT status and iterations. ``--max-iter 0`` uses the
solver's own IPOPT limits instead of validate's fail-fast limit.
"""

import argparse
import time

from lumbarfdk._quiet import c_stdout_to_stderr


def run(rule, ipopt_options):
    from lumbarfdk.validation.run import run_validation

    t1 = time.perf_counter()
    with c_stdout_to_stderr():
        res = run_validation(rule=rule, ipopt_options=ipopt_options)
    total = time.perf_counter() - t1
    solved = [r for r in res["tasks"] if "solve_time_s" in r]
    for r in solved:
        print(f"  {r['task']:24s} {r['solve_time_s']:6.1f} s  {r['iterations']:4d} it  {r['ipopt_status']}")
    conv = sum(1 for r in solved if r["converged"])
    print(f"validate ({rule}, IPOPT {ipopt_options or 'solver defaults'}): {len(res['tasks'])} tasks, {len(solved)} "
          f"solved, {conv} converged, whole catalogue {total:.1f} s (solves {sum(r['solve_time_s'] for r in solved):.1f} s, "
          f"slowest {max(r['solve_time_s'] for r in solved):.1f} s)")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rule", default="both", choices=("ratio-t", "min-effort", "both"))
    ap.add_argument("--max-iter", type=int, default=None, help="IPOPT max_iter (default: validate's fail-fast 100)")
    args = ap.parse_args()
    t0 = time.perf_counter()
    import lumbarfdk
    from lumbarfdk.validation.run import FAIL_FAST_IPOPT

    lumbarfdk.load_model()
    print(f"first model load {time.perf_counter() - t0:.1f} s")
    opts = FAIL_FAST_IPOPT if args.max_iter is None else ({"ipopt.max_iter": args.max_iter} if args.max_iter else None)
    for rule in (("ratio-t", "min-effort") if args.rule == "both" else (args.rule,)):
        run(rule, opts)


if __name__ == "__main__":
    main()
