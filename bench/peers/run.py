#!/usr/bin/python3
"""bench/peers harness: maglev against SciPy and Octave peers of the same
models (README.md). Builds nothing: give it a built maglev binary.

  /usr/bin/python3 bench/peers/run.py BUILD/maglev [--repeat 5] [--quick]
      [--cases a,b] [--solvers maglev,BDF,...] [--md FILE] [--work DIR]
      [--export BUILD/bench/peers_export_structure] [--timeout S]
  /usr/bin/python3 bench/peers/run.py BUILD/maglev --calibrate [--cases ...]

Every case is run interleaved (maglev, scipy-BDF, -LSODA, -RK45, -DOP853,
octave-ode15s, -ode45) --repeat times; each run is one process, timed by
its whole wall time, and each peer run's output is checked against the
maglev run of the same round (compare.py). Prints the median times and
the ratio table (peer / maglev), writes them as markdown, and exits 1 if
any agreement check fails (2: a run failed).

--calibrate: for each peer solver, tighten rtol and atol by 10 until the
criterion holds (the TOL table of cases.py), and compare maglev and the
peers with a tight reference (SciPy DOP853 at rtol 1e-12)."""

import argparse
import datetime
import os
import platform
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)

import cases  # noqa: E402
import compare  # noqa: E402

PYTHON = "/usr/bin/python3"
OCTAVE = "octave-cli"


def machine():
    cpu = "?"
    try:
        for ln in open("/proc/cpuinfo"):
            if ln.startswith("model name"):
                cpu = ln.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return cpu, os.cpu_count()


def loadavg():
    try:
        return " ".join(open("/proc/loadavg").read().split()[:3])
    except OSError:
        return "?"


def versions():
    v = {}
    try:
        import numpy
        import scipy
        v["numpy"], v["scipy"] = numpy.__version__, scipy.__version__
    except ImportError:
        pass
    try:
        o = subprocess.run([OCTAVE, "--version"], capture_output=True, text=True).stdout
        v["octave"] = o.split("\n")[0].split("version")[-1].strip()
    except OSError:
        v["octave"] = "missing"
    v["python"] = platform.python_version()
    try:
        v["repository HEAD"] = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"],
                                            capture_output=True, text=True).stdout.strip()
    except OSError:
        pass
    return v


def run_timed(cmd, log, timeout, env):
    """(wall s, cpu s, return code) of one process; stdout/stderr to log."""
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    with open(log, "w") as f:
        try:
            rc = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT, cwd=ROOT, env=env,
                                timeout=timeout).returncode
        except subprocess.TimeoutExpired:
            rc = "timeout"
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    return wall, cpu, rc


class Bench:
    def __init__(self, a):
        self.a = a
        self.maglev = os.path.abspath(a.maglev)
        self.export = os.path.abspath(a.export or os.path.join(os.path.dirname(self.maglev),
                                                               "bench", "peers_export_structure"))
        self.work = a.work or tempfile.mkdtemp(prefix="maglev_peers_")
        self.structure = os.path.join(self.work, "structure")
        # one BLAS thread for every process (maglev included): on a loaded
        # 2-core machine OpenBLAS threads make a 102 x 102 dgetrf 20x slower
        self.env = dict(os.environ)
        if a.blas_threads > 0:
            for k in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS"):
                self.env[k] = str(a.blas_threads)

    def prepare(self, names):
        """Not timed: the FE girder export and the Octave data files."""
        os.makedirs(os.path.join(self.work, "mat"), exist_ok=True)
        for n in names:
            c = cases.CASES[n]
            if c.get("structure") and not os.path.exists(os.path.join(self.structure, "info.txt")):
                if not os.access(self.export, os.X_OK):
                    sys.exit(f"run.py: {self.export} not found (build the bench target "
                             "peers_export_structure, or give --export)")
                r = subprocess.run([self.export, os.path.join(ROOT, "models", c["model"]),
                                    self.structure], capture_output=True, text=True)
                print(r.stdout.strip())
                if r.returncode:
                    sys.exit(f"run.py: structure export failed:\n{r.stderr}")
            r = subprocess.run([PYTHON, os.path.join(HERE, "python", "peer.py"), n, "--export-mat",
                                self.mat(n), "--structure", self.structure],
                               capture_output=True, text=True)
            if r.returncode:
                sys.exit(f"run.py: data export of {n} failed:\n{r.stderr}")

    def mat(self, n):
        return os.path.join(self.work, "mat", n + ".mat")

    def command(self, n, solver, out, tol=None):
        c = cases.CASES[n]
        if solver == "maglev":
            cmd = [self.maglev, "run", os.path.join("models", c["model"]), "--out", out,
                   "--duration", repr(c["duration"])]
            for s in c["set"]:
                cmd += ["--set", s]
            return cmd
        rtol, atol = tol or cases.TOL.get((n, solver), (c["rtol"], c["atol"]))
        if solver in cases.SCIPY:
            cmd = [PYTHON, os.path.join(HERE, "python", "peer.py"), n, solver, out]
            if c.get("structure"):
                cmd += ["--structure", self.structure]
            if (rtol, atol) != (c["rtol"], c["atol"]):
                cmd += ["--rtol", repr(rtol), "--atol", repr(atol)]
            return cmd
        cmd = [OCTAVE, "--norc", "-q", os.path.join(HERE, "octave", "peer.m"), self.mat(n), solver, out]
        if (rtol, atol) != (c["rtol"], c["atol"]):
            cmd += [repr(rtol), repr(atol)]
        return cmd

    def one(self, n, solver, rnd, tol=None):
        out = os.path.join(self.work, "out", n, solver, str(rnd))
        shutil.rmtree(out, ignore_errors=True)
        os.makedirs(os.path.dirname(out), exist_ok=True)
        wall, cpu, rc = run_timed(self.command(n, solver, out, tol), out + ".log", self.a.timeout,
                                  self.env)
        return out, wall, cpu, rc


def fmt_t(x):
    return "—" if x is None else (f"{x:.3g}" if x < 10 else f"{x:.1f}")


def fmt_r(x):
    return "—" if x is None else (f"{x:.2g}" if x < 10 else f"{x:.0f}")


def timing(b, names, solvers, report):
    """Interleaved rounds; report(rounds done, medians, CPU medians, worst
    agreement, loads) after each round."""
    wall = {(n, s): [] for n in names for s in solvers}
    cpu = {(n, s): [] for n in names for s in solvers}
    worst = {(n, s): 0.0 for n in names for s in solvers if s != "maglev"}
    failed, disagree = [], []
    load0, loads = loadavg(), []
    for rnd in range(b.a.repeat):
        for n in names:
            mdir = None
            for s in solvers:
                out, w, c, rc = b.one(n, s, rnd)
                loads.append(float(loadavg().split()[0]))
                ok = rc == 0
                msg = ""
                if ok and s == "maglev":
                    mdir = out
                elif ok and mdir:
                    try:
                        res = compare.agreement(mdir, out, list(cases.CASES[n]["channels"]))
                        e = max(r[0] for r in res.values())
                        worst[(n, s)] = max(worst[(n, s)], e)
                        msg = f"agreement {e:.2e}"
                        if not e < compare.CRITERION:
                            disagree.append((n, s, e))
                            msg += " FAIL"
                    except (ValueError, OSError) as ex:
                        disagree.append((n, s, str(ex)))
                        msg = f"comparison failed: {ex}"
                if ok:
                    wall[(n, s)].append(w)
                    cpu[(n, s)].append(c)
                else:
                    failed.append((n, s, rc))
                    msg = f"FAILED ({rc}), see {out}.log"
                print(f"[{rnd + 1}/{b.a.repeat}] {n:10s} {s:7s} {w:8.3f} s wall {c:8.3f} s cpu  {msg}",
                      flush=True)
        med = {k: (statistics.median(v) if v else None) for k, v in wall.items()}
        medc = {k: (statistics.median(v) if v else None) for k, v in cpu.items()}
        report(rnd + 1, med, medc, worst, (load0, loadavg(), min(loads), max(loads)))
    return failed, disagree


def tables(names, solvers, med, medc, worst, info):
    peers = [s for s in solvers if s != "maglev"]
    sp = [s for s in peers if s in cases.SCIPY]
    oc = [s for s in peers if s in cases.OCTAVE]
    lines = []
    head = "| case | " + " | ".join(("maglev" if s == "maglev" else
                                     ("scipy " if s in cases.SCIPY else "octave ") + s)
                                    for s in solvers) + " |"
    lines += ["Median whole-process wall time (s; CPU time in parentheses):", "", head,
              "|" + "---|" * (len(solvers) + 1)]
    for n in names:
        lines.append(f"| {n} | " + " | ".join(
            f"{fmt_t(med[(n, s)])} ({fmt_t(medc[(n, s)])})" if med[(n, s)] is not None else "—"
            for s in solvers) + " |")
    ratios = {}
    for title, tm in (("wall", med), ("CPU", medc)):
        lines += ["", f"Ratio peer {title} time / maglev {title} time (> 1: maglev faster):", "",
                  "| case | " + " | ".join(peers) + (" | best SciPy" if sp else "")
                  + (" | best Octave" if oc else "") + " |",
                  "|" + "---|" * (len(peers) + 1 + bool(sp) + bool(oc))]
        for n in names:
            m = tm.get((n, "maglev"))
            r = {s: (tm[(n, s)] / m if m and tm[(n, s)] else None) for s in peers}
            ratios[(title, n)] = r
            row = [fmt_r(r[s]) for s in peers]
            for grp in (sp, oc):
                if grp:
                    v = [(r[s], s) for s in grp if r[s] is not None]
                    row.append(f"**{fmt_r(min(v)[0])}** ({min(v)[1]})" if v else "—")
            lines.append(f"| {n} | " + " | ".join(row) + " |")
    if peers:
        lines += ["", "Largest agreement error over all rounds, max|peer - maglev| / peak "
                  f"(criterion < {compare.CRITERION:g}):", "",
                  "| case | " + " | ".join(peers) + " |", "|" + "---|" * (len(peers) + 1)]
        for n in names:
            lines.append(f"| {n} | " + " | ".join(f"{worst[(n, s)]:.1e}" for s in peers) + " |")
    return "\n".join(lines), ratios


def calibrate(b, names, solvers):
    """Tightest-needed tolerances, and everyone against a tight reference."""
    tol = {}
    for n in names:
        c = cases.CASES[n]
        mdir, _, _, rc = b.one(n, "maglev", "cal")
        if rc:
            print(f"{n}: maglev failed ({rc})")
            continue
        rdir, _, _, rc = b.one(n, "DOP853", "ref", (1e-12, 1e-12 * c["atol"] / c["rtol"]))
        ref = compare.agreement(rdir, mdir, list(c["channels"])) if rc == 0 else None
        print(f"{n}: maglev vs reference (DOP853 rtol 1e-12): "
              + (f"{max(r[0] for r in ref.values()):.2e}" if ref else f"reference failed ({rc})"))
        for s in solvers:
            if s == "maglev":
                continue
            rt, at = c["rtol"], c["atol"]
            while rt >= 1e-13:
                out, w, _, rc = b.one(n, s, "cal", (rt, at))
                if rc:
                    print(f"  {s}: rtol {rt:g} failed ({rc})")
                    break
                e = max(r[0] for r in compare.agreement(mdir, out, list(c["channels"])).values())
                eref = max(r[0] for r in compare.agreement(rdir, out, list(c["channels"])).values()) \
                    if ref else float("nan")
                print(f"  {s:7s} rtol {rt:.0e} atol {at:.0e}: vs maglev {e:.2e}, vs reference "
                      f"{eref:.2e}, {w:.2f} s")
                if e < compare.CRITERION:
                    if (rt, at) != (c["rtol"], c["atol"]):
                        tol[(n, s)] = (rt, at)
                    break
                rt, at = rt / 10, at / 10
    print("TOL = {")
    for k, v in tol.items():
        print(f"    {k!r}: ({v[0]:.0e}, {v[1]:.0e}),")
    print("}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("maglev", help="path of a built maglev binary")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--quick", action="store_true", help="one round of the short cases")
    ap.add_argument("--cases", help="comma-separated case names (default: all)")
    ap.add_argument("--solvers", help="comma-separated: maglev and peers (default: all)")
    ap.add_argument("--export", help="peers_export_structure binary (default: next to maglev)")
    ap.add_argument("--work", help="work directory (default: a new temporary one)")
    ap.add_argument("--md", help="write the tables as markdown to this file")
    ap.add_argument("--timeout", type=float, default=3600, help="s per run (default 3600)")
    ap.add_argument("--blas-threads", type=int, default=1,
                    help="OPENBLAS_NUM_THREADS / OMP_NUM_THREADS of every run (default 1; "
                         "0: leave the environment)")
    ap.add_argument("--calibrate", action="store_true")
    a = ap.parse_args()
    names = a.cases.split(",") if a.cases else [n for n in cases.CASES
                                                 if cases.CASES[n]["quick"] or not a.quick]
    if a.quick:
        a.repeat = 1
    solvers = a.solvers.split(",") if a.solvers else ["maglev"] + cases.SCIPY + cases.OCTAVE
    for n in names:
        if n not in cases.CASES:
            sys.exit(f"run.py: unknown case '{n}' (cases: {', '.join(cases.CASES)})")
    if not os.access(a.maglev, os.X_OK):
        sys.exit(f"run.py: {a.maglev} is not an executable")
    if "maglev" not in solvers:
        solvers = ["maglev"] + solvers
    b = Bench(a)
    print(f"work directory {b.work}")
    b.prepare(names)
    if a.calibrate:
        calibrate(b, names, solvers)
        return 0
    cpu, ncpu = machine()
    date = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    v = versions()

    def report(done, med, medc, worst, load):
        txt, _ = tables(names, solvers, med, medc, worst, None)
        hdr = (f"{date}; {ncpu} CPUs ({cpu}); load average {load[0]} before, {load[1]} after "
               f"(1-min load {load[2]:.2f}-{load[3]:.2f} after the runs); "
               f"{done} of {a.repeat} interleaved round(s); BLAS threads "
               f"{a.blas_threads if a.blas_threads > 0 else 'default'}; "
               + ", ".join(f"{k} {x}" for k, x in v.items()))
        if done == a.repeat:
            print()
            print(hdr)
            print()
            print(txt)
        if a.md:
            with open(a.md + ".tmp", "w") as f:
                f.write(hdr + "\n\n" + txt + "\n")
            os.replace(a.md + ".tmp", a.md)

    failed, disagree = timing(b, names, solvers, report)
    tol_used = [f"{n}/{s}: rtol {cases.TOL[(n, s)][0]:g}, atol {cases.TOL[(n, s)][1]:g}"
                for n in names for s in solvers if (n, s) in cases.TOL]
    if tol_used:
        print("\ntightened peer tolerances: " + "; ".join(tol_used))
    for n, s, rc in failed:
        print(f"FAILED: {n} {s} ({rc})")
    for n, s, e in disagree:
        print(f"AGREEMENT FAILED: {n} {s}: {e}")
    if disagree:
        return 1
    return 2 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
