"""Where the points of a run are solved: in this process, on local processes, on dask.

Every executor runs the same task, :func:`run_point` ``(id, spec, warm_state) -> record``
(or another module-level function of the same signature given as ``task``, e.g. the samples
of :mod:`lumbarfdk.uncertainty.sampling`):
the worker loads the model once per process (cached by model options), restores the
warm-start state it is given, solves, and returns the point record (solution, the new
warm-start state, timings). The client (:func:`lumbarfdk.experiments.runner.execute`) writes
every record to ``DIR/points/`` itself, so workers need no shared file system, and hands
each point its predecessor's state -- results are identical point for point whatever the
executor.

* ``serial``  -- in this process (``--jobs 1``);
* ``process`` -- a pool of ``--jobs`` local processes (default: one per CPU), started with
  ``spawn``; a worker that dies (killed, crashed) is replaced and its points are retried
  (a point that kills its worker three times is recorded as failed);
* ``dask``    -- a dask.distributed cluster: ``--scheduler ADDRESS`` (e.g. ``tcp://host:8786``),
  or a new ``LocalCluster`` of ``--jobs`` single-threaded worker processes. Needs the
  optional extra ``lumbarfdk[dask]``. Dask reschedules the tasks of a worker that dies.

Within one process, solves are serialized by a lock (the CasADi/IPOPT solver objects are
not thread-safe); give dask workers one thread each (``dask worker --nthreads 1``) and
scale with processes.
"""

from __future__ import annotations

import json
import os
import socket
import threading
import time
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor
from concurrent.futures import wait as futures_wait
from concurrent.futures.process import BrokenProcessPool

from lumbarfdk.experiments.schema import WARM_START_METHODS

EXECUTORS = ("process", "serial", "dask")

_LOCK = threading.RLock()
_MODELS: dict = {}


class WorkerDied(Exception):
    """The process solving a point died (killed, crashed, out of memory)."""


# =========================================================================== worker side
def _model_key(options: dict) -> str:
    return json.dumps(options, sort_keys=True)


def load_model(options: dict):
    """The model for these options, loaded once per process."""
    key = _model_key(options)
    with _LOCK:
        if key not in _MODELS:
            import lumbarfdk

            _MODELS[key] = lumbarfdk.load_model(
                subject=dict(options["subject"]), scaled=options["scaled"], passive=options["passive"],
                symmetric_muscles=options["symmetric_muscles"],
            )
        return _MODELS[key]


def init_worker(setups: list[dict] | None = None, ignore_sigint: bool = True, environ: dict | None = None):
    """Process-pool initializer: ignore Ctrl-C (the client stops the workers), load the models
    and build the solvers (``setups``: ``{"model": options, "method": name}``) once."""
    if ignore_sigint:
        import signal

        signal.signal(signal.SIGINT, signal.SIG_IGN)
    os.environ.update(environ or {})
    for setup in setups or []:
        try:
            model = load_model(setup["model"])
            from lumbarfdk import fdk

            s = fdk.solver(model, setup["method"], setup.get("compiled", False), reference=setup.get("reference", False))
            if hasattr(s, "prepare"):
                s.prepare()  # build the sagittal NLP of the solver's own path now, in parallel on every worker
        except Exception:  # noqa: BLE001 -- the point itself will report the problem
            pass


def setups_of(specs) -> list[dict]:
    """Unique (model, method, compiled, reference) of node specs, for :func:`init_worker`."""
    uniq = {}
    for spec in specs:
        setup = {"model": spec["model"], "method": spec["method"], "compiled": bool(spec.get("compiled")),
                 "reference": bool(spec.get("reference"))}
        uniq[json.dumps(setup, sort_keys=True)] = setup
    return list(uniq.values())


THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


def single_thread_environment() -> None:
    """One BLAS/OpenMP thread for the solver libraries of this process (if casadi is not
    loaded yet) and of every process it starts.

    Why: casadi's bundled OpenBLAS (under IPOPT/MUMPS) fixes its thread count when it is
    loaded, and that count changes the last digits of a solution (about 1e-12 relative).
    Dask starts its workers with these variables set to 1; with 1 everywhere a point gives
    the same bits in this process, on a process-pool worker and on a dask worker. Set the
    variables yourself before importing casadi to choose otherwise."""
    for var in THREAD_VARIABLES:
        os.environ.setdefault(var, "1")


def solver_blas_threads() -> int | None:
    """Threads of the casadi OpenBLAS loaded in this process (None if not loaded or unknown)."""
    import ctypes

    try:
        with open("/proc/self/maps", encoding="utf-8") as fh:
            paths = {line.split()[-1] for line in fh if "casadi-tp-openblas" in line}
    except OSError:
        return None
    for path in paths:
        try:
            return int(ctypes.CDLL(path).openblas_get_num_threads())
        except (OSError, AttributeError):
            continue
    return None


def worker_environment() -> dict:
    """Thread variables for worker processes: the same solver BLAS threads as this process
    (so workers reproduce its results bit for bit), else 1."""
    n = solver_blas_threads()
    if n is None:
        single_thread_environment()
        return {var: os.environ[var] for var in THREAD_VARIABLES}
    return {var: str(n) for var in THREAD_VARIABLES}


def get_warm_state(solver, posture, formulation) -> dict | None:
    """The solver's last converged primal/dual solution for this posture's problem, as lists."""
    return solver.get_warm_state(posture, formulation) if hasattr(solver, "get_warm_state") else None


def set_warm_state(solver, posture, state: dict, formulation) -> None:
    """Make ``state`` (from :func:`get_warm_state`) the starting point of the next solve."""
    if hasattr(solver, "set_warm_state"):
        solver.set_warm_state(posture, state, formulation)


def start_of(solver) -> str | None:
    """Where the solver's last solve started: ``cold``, ``previous solution`` or ``secant step``
    (the sweep predictor, :mod:`lumbarfdk.fdk.predictor`); None for the ``paper`` loop."""
    coupled = getattr(solver, "coupled", solver)  # the fixed-point solver starts from a coupled solve
    return getattr(coupled, "last_start", None)


def reset_history(solver) -> None:
    """Forget what earlier solves left in the solver (beyond the warm start we hand it), so a
    point's result does not depend on which points its process solved before. The ``paper``
    solver's cached QP solvers start from the previous QP's working set (about 1e-11 N differences)."""
    if hasattr(solver, "reset_history"):
        solver.reset_history()


def _jsonable(obj):
    return json.loads(json.dumps(obj, default=_to_builtin))


def _to_builtin(o):
    import numpy as np

    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    raise TypeError(f"not JSON serializable: {type(o).__name__}")


def run_point(payload) -> dict:
    """Solve one point: ``payload = (id, spec, warm_state or None)`` -> point record."""
    nid, spec, warm = payload
    t0 = time.perf_counter()
    worker = {"host": socket.gethostname(), "pid": os.getpid(), "thread": threading.current_thread().name,
              "blas_threads": solver_blas_threads()}
    solve_s = None
    with _LOCK:
        try:
            from lumbarfdk import fdk
            from lumbarfdk.joints import Stiffness
            from lumbarfdk.posture import Posture

            model = load_model(spec["model"])
            posture = Posture(**spec["posture"])
            stiffness = Stiffness.from_dict(spec["stiffness"])
            from lumbarfdk.fdk.formulation import Formulation

            method = spec["method"]
            options = spec.get("formulation") or {}
            formulation = Formulation(rule=options.get("rule", "ratio-t"), t12l1=options.get("t12l1", "locked"),
                                      axes=options.get("axes"), fuse=tuple(options.get("fuse", ())))
            compiled = bool(spec.get("compiled"))  # coupled only (lumbarfdk.fdk.compiled)
            reference = bool(spec.get("reference"))  # coupled: the reference path instead of the fast one
            s = fdk.solver(model, method, compiled, stiffness.joints, reference=reference)  # one solver per joint model
            reset_history(s)
            use_warm = warm is not None and method in WARM_START_METHODS
            if use_warm:
                set_warm_state(s, posture, warm, formulation)
            sol = fdk.solve(model, posture, stiffness, method=method, warm_start=use_warm, compiled=compiled,
                            reference=reference,
                            **formulation.to_dict())
            d = _jsonable(sol.to_dict())
            solve_s = d.get("solve_time_s")
            ok = bool(sol.converged)
            rec = {
                "status": "ok" if ok else "failed",
                "reason": "" if ok else f"not converged: {sol.message}",
                "solution": d,
                "warm_state": get_warm_state(s, posture, formulation) if (ok and method in WARM_START_METHODS) else None,
                "warm_started": use_warm,
                "start": start_of(s),
            }
        except Exception as exc:  # recorded, the sweep goes on
            rec = {"status": "failed", "reason": f"{type(exc).__name__}: {exc}", "solution": None,
                   "warm_state": None, "warm_started": False}
    rec.update(id=nid, spec=spec, timing={"wall_s": time.perf_counter() - t0, "solve_s": solve_s}, worker=worker)
    return rec


# =========================================================================== executors
class SerialExecutor:
    kind = "serial"
    capacity = 1

    def __init__(self, task=None):
        self._pending: dict = {}
        self._n = 0
        self.task = task or run_point

    def limit(self, n_points: int):
        pass

    def start(self, specs):
        pass  # models load lazily, once, in this process

    def submit(self, payload):
        self._n += 1
        self._pending[self._n] = payload
        return self._n

    def wait(self, handles):
        h = handles[0]
        payload = self._pending.pop(h)
        try:
            return [(h, self.task(payload))]
        except Exception as exc:  # noqa: BLE001 -- run_point records its own errors
            return [(h, exc)]

    def close(self, cancel: bool = False):
        self._pending.clear()

    def info(self) -> dict:
        return {"kind": self.kind, "workers": 1}


class ProcessExecutor:
    kind = "process"

    def __init__(self, jobs: int | None = None, task=None, start_method: str = "spawn"):
        self.jobs = max(1, int(jobs or os.cpu_count() or 1))
        self.task = task or run_point
        # "fork" (POSIX; opt-in): the workers start as copies of this process, with the model and
        # the problems it has built, instead of loading and building them again.
        self.start_method = start_method
        self.pool = None
        self.generation = 0
        self._gen: dict = {}
        self._models: list = []
        self.restarts = 0

    @property
    def capacity(self) -> int:
        return self.jobs

    def limit(self, n_points: int):
        self.jobs = max(1, min(self.jobs, n_points))

    def _new_pool(self):
        import multiprocessing as mp

        self.generation += 1
        env = worker_environment()
        os.environ.update(env)  # spawned workers inherit it before they load casadi (no effect here if loaded)
        self.pool = ProcessPoolExecutor(max_workers=self.jobs, mp_context=mp.get_context(self.start_method),
                                        initializer=init_worker, initargs=(self._models, True, env))

    def start(self, specs):
        self._models = setups_of(specs)
        self._new_pool()

    def submit(self, payload):
        f = self.pool.submit(self.task, payload)
        self._gen[f] = self.generation
        return f

    def wait(self, handles):
        done, _ = futures_wait(handles, return_when=FIRST_COMPLETED)
        out, broken = [], False
        for f in done:
            gen = self._gen.pop(f, self.generation)
            try:
                out.append((f, f.result()))
            except BrokenProcessPool as exc:
                out.append((f, WorkerDied(str(exc) or "a worker process terminated abruptly")))
                broken = broken or gen == self.generation
            except Exception as exc:  # noqa: BLE001
                out.append((f, exc))
        if broken:
            self.restarts += 1
            self._shutdown(terminate=True)
            self._new_pool()
        return out

    def _shutdown(self, terminate: bool):
        if self.pool is None:
            return
        if terminate:
            for p in list(getattr(self.pool, "_processes", {}).values() or []):
                try:
                    p.terminate()
                except Exception:  # noqa: BLE001
                    pass
        self.pool.shutdown(wait=True, cancel_futures=True)
        self.pool = None

    def close(self, cancel: bool = False):
        self._shutdown(terminate=cancel)

    def info(self) -> dict:
        return {"kind": self.kind, "workers": self.jobs, "start_method": self.start_method, "pool_restarts": self.restarts}


class DaskExecutor:
    kind = "dask"

    def __init__(self, scheduler: str | None = None, client=None, jobs: int | None = None, task=None):
        self.task = task or run_point
        try:
            import distributed
        except ImportError:
            raise ValueError("--executor dask needs dask.distributed: pip install 'lumbarfdk[dask]' "
                             "(or pip install 'dask[distributed]')") from None
        self._distributed = distributed
        self._own_client = client is None
        self._cluster = None
        self.scheduler = scheduler
        if client is None:
            if scheduler:
                try:
                    client = distributed.Client(scheduler, timeout="30s")
                except (OSError, TimeoutError) as exc:
                    raise ValueError(f"--scheduler {scheduler!r}: cannot connect to a dask scheduler ({exc})") from None
            else:
                self._cluster = distributed.LocalCluster(n_workers=max(1, int(jobs or os.cpu_count() or 1)),
                                                         threads_per_worker=1, processes=True,
                                                         dashboard_address=None,
                                                         env=worker_environment())
                client = distributed.Client(self._cluster)
        self.client = client

    @property
    def capacity(self) -> int:
        try:
            return max(1, 2 * sum(self.client.nthreads().values()))
        except Exception:  # noqa: BLE001
            return 2

    def limit(self, n_points: int):
        pass

    def start(self, specs):
        pass  # each worker loads its model at its first point (cached per process)

    def submit(self, payload):
        return self.client.submit(self.task, payload, pure=False)

    def wait(self, handles):
        done = self._distributed.wait(handles, return_when="FIRST_COMPLETED").done
        out = []
        for f in done:
            if f.status == "finished":
                out.append((f, f.result()))
            else:
                exc = f.exception()
                if type(exc).__name__ == "KilledWorker":
                    exc = WorkerDied(str(exc))
                out.append((f, exc))
        return out

    def close(self, cancel: bool = False):
        if self._own_client:
            self.client.close()
            if self._cluster is not None:
                self._cluster.close()

    def info(self) -> dict:
        try:
            workers = len(self.client.scheduler_info().get("workers", {}))
        except Exception:  # noqa: BLE001
            workers = None
        return {"kind": self.kind, "workers": workers,
                "scheduler": self.scheduler or getattr(self.client, "scheduler", None) and str(self.client.scheduler.address)}


def make(kind: str = "process", jobs: int | None = None, scheduler: str | None = None, client=None, task=None,
         start_method: str = "spawn"):
    """An executor of ``kind``; ``task`` (default :func:`run_point`): the module-level function it
    runs on each payload; ``start_method`` of the ``process`` pool's workers (``spawn``, or
    ``fork`` to start them as copies of this process)."""
    if kind not in EXECUTORS:
        raise ValueError(f"--executor {kind!r}: allowed values are {list(EXECUTORS)}")
    if jobs is not None and (not isinstance(jobs, int) or jobs < 1):
        raise ValueError(f"--jobs {jobs!r}: must be a whole number >= 1")
    if scheduler and kind != "dask":
        raise ValueError("--scheduler needs --executor dask")
    if kind == "dask":
        return DaskExecutor(scheduler=scheduler, client=client, jobs=jobs, task=task)
    if kind == "serial" or jobs == 1:
        return SerialExecutor(task=task)
    return ProcessExecutor(jobs, task=task, start_method=start_method)
