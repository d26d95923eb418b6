"""The reference path's equilibrium Jacobian as compiled C (opt-in: ``compiled=True,
reference=True``, ``lumbarfdk solve --compiled --reference``; the fast path's own library is
:func:`lumbarfdk.fdk.fast_solver.compiled_lengths`).

Each IPOPT iteration of a coupled solve is dominated by the constraint Jacobian, whose costly
block is ``d_xak = dE/d[x; a; k]`` of :meth:`Equilibrium.jacobian` (2.0-2.8 M SX instructions
in CasADi's virtual machine, far too large for a C compiler). :func:`equilibrium_jacobian`
returns a function with exactly the signature and output sparsity of ``d_xak``, computed in
the compact form of :mod:`lumbarfdk.fdk.compact` (directional derivatives of reverse-mode
muscle products, muscles in chunks), generated as C with CasADi's CodeGenerator, compiled
once and loaded with ``casadi.external``.

Cache: the shared library lives in the user's cache directory (``$LUMBARFDK_CACHE_DIR``, else
``$XDG_CACHE_HOME/lumbarfdk``, else ``~/.cache/lumbarfdk``; never inside the installed
package), named by the sha256 of the generated C, the compiler command, its flags and the
CasADi version: another model (a scaled subject, an imported OpenSim model) or another code
version gets its own file. It is compiled into a temporary file next to it and renamed, so an
interrupted compile leaves nothing and concurrent processes are safe. A ``<recipe>.recipe``
file next to it lets later processes find it without generating the C (seconds). ``CC``
chooses the compiler (default ``gcc``), ``LUMBARFDK_CFLAGS`` its flags (default ``-O1``, see
``DEFAULT_CFLAGS``).

A library is checked when a process first loads it: one it has just compiled against the
virtual machine's ``d_xak`` at two random points (derived for that once); one from the cache
against differences of the equilibrium residual (:func:`check_by_differences`), so that a
process with a cached library derives no Jacobian of the muscle paths (IPOPT needs only
``d_xak``; the sensitivities' ``dE/dp`` is derived alone when asked for). A library that does
not load or fails its check is reported, deleted and compiled again, never used.
``LUMBARFDK_CHECK_COMPILED=vm`` checks every load against the virtual machine (the previous
behaviour). The recipe includes the lumbarfdk version: another release never finds this one's
library.
"""

from __future__ import annotations

import hashlib
import os
import shlex
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import casadi as ca
import numpy as np

from lumbarfdk.fdk import compact
from lumbarfdk.fdk.compact import MuscleTerms, muscle_chunks, random_stiffness

# Measured on the 2-core machine (benchmarks/bench_compiled.py, the sagittal Jacobian, machine
# shared): -O0 compiles in 16 s and runs no faster than the VM (9.5 vs 10.8 ms per call); -O1
# 64-92 s, 0.7 GB, 5.7 ms; -O2 174 s, 1.1 GB, 4.0 ms. -O1: the gain for a one-minute compile.
DEFAULT_CFLAGS = ("-O1",)
CHECK_RTOL = 1e-9  # largest difference to the VM Jacobian, relative to its largest entry
# A library loaded from the cache is checked against differences of the residual (derives
# nothing); LUMBARFDK_CHECK_COMPILED=vm checks it against the VM's Jacobian instead (derived: seconds).
DIFFERENCE_RTOL = 1e-6  # |J v - differences|, relative to the largest |J v|
CHECK_ENV = "LUMBARFDK_CHECK_COMPILED"
OPTION = "compiled=True (lumbarfdk solve --compiled)"


class CompileError(RuntimeError):
    """No C compiler, or the compile failed."""


# Common-subexpression elimination in every SX piece: the directional derivatives repeat much
# of the length graphs (the fused muscle pass: 301 k -> 183 k instructions), so the C is
# smaller, compiles faster and runs faster.
CSE = {"cse": True}

_SOURCES: dict = {}  # (id(eq), held, t12l1_rows) -> (eq, generated C source)
_LOADED: dict = {}  # library path -> the checked casadi.external


def cache_dir() -> Path:
    """Where compiled libraries are kept: ``$LUMBARFDK_CACHE_DIR``, else
    ``$XDG_CACHE_HOME/lumbarfdk``, else ``~/.cache/lumbarfdk``."""
    if os.environ.get("LUMBARFDK_CACHE_DIR"):
        return Path(os.environ["LUMBARFDK_CACHE_DIR"]).expanduser()
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base).expanduser() / "lumbarfdk"


def compiler() -> list[str]:
    """The C compiler command (``$CC``, default ``gcc``)."""
    return shlex.split(os.environ.get("CC") or "gcc")


def cflags() -> list[str]:
    """The compiler flags (``$LUMBARFDK_CFLAGS``, default ``DEFAULT_CFLAGS``)."""
    env = os.environ.get("LUMBARFDK_CFLAGS")
    return shlex.split(env) if env is not None else list(DEFAULT_CFLAGS)


# --------------------------------------------------------------------------- the compact function
def compact_jacobian(eq, held: tuple = (), t12l1_rows: bool = False) -> ca.Function:
    """``(x, a, k, p) -> dE/d[x; a; k]`` as ``Equilibrium.jacobian(held, t12l1_rows)[0]``
    (same inputs, output sparsity and numbers to rounding), as an MX graph of small SX
    functions that generates compact C:

    * x columns: a serial map over the free coordinates' unit directions of the directional
      derivative of E (muscle chunks and the rest: bushings, loads, gravity); held columns zero;
    * a columns: ``-(dl/dq)^T diag(Fmax FL(l))``, with ``dl/dq`` a map over the unit directions
      of q (the 30 coordinates, and the six T12-L1 ones with ``t12l1_rows``);
    * k columns: the rest's (linear in k, small) SX Jacobian.

    Everything is evaluated at ``x`` with the held coordinates at zero, as the VM function
    (which substitutes them before deriving)."""
    d_xak, _ = eq.jacobian(held, t12l1_rows)
    model = eq.model
    x, a, k, p = eq.x, eq.a, eq.k, eq.p
    nq, nm = int(x.numel()), int(a.numel())
    held = sorted(int(i) for i in held)
    free = [i for i in range(nq) if i not in held]
    muscles = MuscleTerms(model, x, a, p[0], p[1], t12l1_virtual=t12l1_rows)
    rest = eq.expressions["tau_b"] - eq.expressions["m_total"]  # bushings, loads, gravity
    if t12l1_rows:
        rest = ca.vertcat(rest, eq.expressions["tau_b12"] - eq.expressions["m_total12"])
    nqd = int(muscles.q.numel())  # 30, or 36 with the T12-L1 coordinates
    v, u = ca.SX.sym("v_direction", nq), ca.SX.sym("u_direction", nqd)

    X, A, K, P = (ca.MX.sym(n, s.sparsity()) for n, s in zip(("x", "a", "k", "p"), (x, a, k, p)))
    V, U = ca.MX.sym("v_direction", nq), ca.MX.sym("u_direction", nqd)
    mask = np.ones(nq)
    mask[held] = 0.0
    Xh = X * ca.DM(mask)  # the held coordinates at zero
    # One pass per free direction gives E's derivative and, shared in the same graph, the
    # derivative of the (Abdomen-coupled) lengths that the a columns need.
    dir_parts, dl_parts, len_parts = [], [], []
    for i, idx in enumerate(muscle_chunks(nm)):
        d_tau, d_l = ca.Function(f"muscle_force_chunk{i}_dir_x", [x, a, p, v],
                                 [ca.jtimes(muscles.tau(idx), x, v), ca.jtimes(muscles.lengths[idx], x, v)], CSE)(X, A, P, V)
        dir_parts.append(d_tau)
        dl_parts.append(d_l)
        len_parts.append(ca.Function(f"muscle_lengths_chunk{i}_dir_q", [x, p, u],
                                     [muscles.length_direction(idx, u)], CSE)(X, P, U))
    dir_parts.append(ca.Function("equilibrium_rest_dir_x", [x, k, p, v], [ca.jtimes(rest, x, v)], CSE)(X, K, P, V))
    e_dir = ca.Function("equilibrium_dir_x", [X, A, K, P, V], [sum(dir_parts), ca.vertcat(*dl_parts)])
    l_dir = ca.Function("muscle_lengths_dir_q", [X, P, U], [ca.vertcat(*len_parts)])
    fmax_fl = ca.Function("muscle_active_force", [x, p], [muscles.fmax_fl], CSE)
    dl_dabd = ca.Function("muscle_lengths_dir_abdomen", [x, p], [muscles.abdomen_direction()], CSE)
    rest_k = ca.Function("equilibrium_rest_jac_k", [x, p], [ca.jacobian(rest, k)], CSE)

    def columns(block, which, n):  # block's columns placed at `which` of n
        return ca.mtimes(block, ca.DM(ca.sparsify(ca.DM(np.eye(n)[which, :]))))

    eye = np.eye(nqd)
    d_e, d_l = e_dir.map(len(free), "serial")(Xh, A, K, P, ca.DM(eye[:nq, free]))
    # At a held Abdomen angle (moment arms): remove the coupling's share of the free directions.
    d_l = d_l - ca.mtimes(dl_dabd(Xh, P), ca.DM(muscles.abdomen_gain[free]).T)
    dl_dq = columns(d_l, free, nqd)  # 210 x nqd: dl/dq at a held Abdomen angle
    others = [i for i in range(nqd) if i not in free]  # held coordinates, T12-L1's
    if others:
        dl_dq = dl_dq + columns(l_dir.map(len(others), "serial")(Xh, P, ca.DM(eye[:, others])), others, nqd)
    d_x = columns(d_e, free, nq)  # held columns zero
    d_a = -ca.mtimes(dl_dq.T, ca.diag(fmax_fl(Xh, P)))
    d_k = rest_k(Xh, P)
    jac = ca.project(ca.horzcat(d_x, d_a, d_k), d_xak.sparsity_out(0))
    return ca.Function(_function_name(held, t12l1_rows), [X, A, K, P], [jac], d_xak.name_in(), d_xak.name_out())


def _function_name(held, t12l1_rows) -> str:
    tag = hashlib.sha1(repr((tuple(held), bool(t12l1_rows))).encode()).hexdigest()[:8]
    return f"lumbarfdk_equilibrium_jacobian_xak_{tag}"


# --------------------------------------------------------------------------- generate, compile, load
def equilibrium_jacobian(eq, held: tuple = (), t12l1_rows: bool = False) -> ca.Function:
    """The compiled ``d_xak`` of ``eq.jacobian(held, t12l1_rows)``: compiled on first use
    (about a minute at -O1; a message on stderr), then loaded from the cache; checked against
    the virtual machine's function when first loaded in a process.

    Generating the C takes seconds (the common-subexpression elimination), so a process first
    looks the library up by a *recipe*: the sha256 of everything the C is generated from (the
    model's symbolic lengths, forces and loads as serialized CasADi functions, the source of
    this module and of :mod:`lumbarfdk.fdk.compact`, the variant, compiler, flags and CasADi
    version), recorded next to the library when it is made. Without a recorded recipe the C is
    generated and the library found or compiled by the C's own fingerprint."""
    held = tuple(sorted(int(i) for i in held))
    t12l1_rows = bool(t12l1_rows)
    cc, flags = compiler(), cflags()
    name = _function_name(held, t12l1_rows)
    index = cache_dir() / f"{recipe(eq, held, t12l1_rows, cc, flags)}.recipe"
    lib, compiled_now = _recorded(index), False
    for attempt in range(2):
        if lib is None:
            lib, compiled_now = _find_or_compile(eq, held, t12l1_rows, name, cc, flags)
            _write_atomic(index, lib.name)  # the next process skips generating the C
        if str(lib) in _LOADED:
            return _LOADED[str(lib)]
        f = None
        try:
            _check_whole(lib)  # before the dynamic loader maps it: a truncated library crashes the process there
            f = ca.external(name, str(lib))
            if compiled_now or os.environ.get(CHECK_ENV, "").strip().lower() == "vm":
                check(f, eq.jacobian(held, t12l1_rows)[0], eq.model)  # derives the VM's (seconds)
            else:
                check_by_differences(f, eq, held, t12l1_rows)  # derives nothing
        except RuntimeError as exc:  # a damaged library (unloadable, or wrong values): never used
            if attempt or compiled_now:
                raise
            print(f"lumbarfdk: the cached equilibrium Jacobian {lib} cannot be used ({str(exc).splitlines()[0][:300]}); "
                  "compiling it again", file=sys.stderr, flush=True)
            f = None  # unload it before a new library takes its path
            lib.unlink(missing_ok=True)
            index.unlink(missing_ok=True)
            lib = None
            continue
        _LOADED[str(lib)] = f
        return f
    raise AssertionError("unreachable")


def _check_whole(lib: Path) -> None:
    """Raise RuntimeError unless ``lib`` is a whole ELF shared object (Linux): every segment the
    loader maps and the section table lie inside the file. Elsewhere nothing is checked here."""
    if not sys.platform.startswith("linux"):
        return
    import struct

    data = lib.read_bytes()
    if len(data) < 64 or data[:4] != b"\x7fELF" or data[4] != 2 or data[5] != 1:
        raise RuntimeError("not a 64-bit little-endian ELF shared object")
    phoff, shoff = struct.unpack_from("<QQ", data, 0x20)
    phentsize, phnum, shentsize, shnum = struct.unpack_from("<HHHH", data, 0x36)
    if phoff + phnum * phentsize > len(data) or shoff + shnum * shentsize > len(data):
        raise RuntimeError(f"truncated ({len(data)} bytes)")
    for i in range(phnum):  # Elf64_Phdr: p_type, p_flags, p_offset, p_vaddr, p_paddr, p_filesz, ...
        _, _, offset, _, _, filesz = struct.unpack_from("<IIQQQQ", data, phoff + i * phentsize)
        if offset + filesz > len(data):
            raise RuntimeError(f"truncated ({len(data)} bytes; a segment ends at {offset + filesz})")


def _find_or_compile(eq, held, t12l1_rows, name, cc, flags) -> tuple:
    """``(library, compiled_now)``: the library of the generated C's fingerprint, compiled if missing."""
    source = _generated(eq, held, t12l1_rows)
    fingerprint = hashlib.sha256("\0".join([source, shlex.join(cc), shlex.join(flags), ca.__version__]).encode())
    lib = cache_dir() / f"{fingerprint.hexdigest()}.so"
    if lib.is_file():
        return lib, False
    what = f" of {eq.model.n_q - len(held)} free coordinates{' with the T12-L1 rows' if t12l1_rows else ''}"
    compile_library(source, name, lib, cc, flags, what)
    return lib, True


def recipe(eq, held, t12l1_rows, cc, flags) -> str:
    """sha256 of everything the generated C depends on (see :func:`equilibrium_jacobian`)."""
    x, a, k, p = eq.x, eq.a, eq.k, eq.p
    muscles = MuscleTerms(eq.model, x, a, p[0], p[1], t12l1_virtual=t12l1_rows)
    pieces = ca.Function("recipe", [x, a, k, p, muscles.held_symbols],
                         [muscles.lengths, muscles.fmax_fl, muscles.force, muscles.lengths_held,
                          eq.expressions["tau_b"], eq.expressions["m_total"], eq.expressions["tau_b12"],
                          eq.expressions["m_total12"], eq.model.abdomen_angle(x)])
    h = hashlib.sha256(pieces.serialize().encode())
    for module in (__file__, compact.__file__):
        h.update(Path(module).read_bytes())
    h.update("\0".join([repr((held, t12l1_rows)), shlex.join(cc), shlex.join(flags), ca.__version__,
                        package_version()]).encode())
    return h.hexdigest()


def package_version() -> str:
    """lumbarfdk's installed version (part of the recipe: another release never finds this one's library)."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("lumbarfdk")
    except PackageNotFoundError:
        return "unknown"


def _recorded(index: Path) -> Path | None:
    """The library a recipe file names, if both exist."""
    try:
        lib = index.parent / index.read_text().strip()
    except OSError:
        return None
    return lib if lib.suffix == ".so" and lib.is_file() else None


def _write_atomic(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}-", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "w") as fh:
            fh.write(text)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _generated(eq, held, t12l1_rows) -> str:
    """The generated C of the compact function (once per process and variant)."""
    key = (id(eq), held, t12l1_rows)
    entry = _SOURCES.get(key)
    if entry is None or entry[0] is not eq:
        f = compact_jacobian(eq, held, t12l1_rows)
        with tempfile.TemporaryDirectory(prefix="lumbarfdk-codegen-") as tmp:
            cg = ca.CodeGenerator(f"{f.name()}.c", {"with_header": False})
            cg.add(f)
            cg.generate(tmp + os.sep)
            source = (Path(tmp) / f"{f.name()}.c").read_text()
        entry = _SOURCES[key] = (eq, source)
    return entry[1]


def compile_library(source: str, name: str, lib: Path, cc: list[str], flags: list[str], what: str = "") -> float:
    """Compile ``source`` into the shared library ``lib`` (atomically); returns seconds.
    ``what``: the variant, for the message."""
    exe = shutil.which(cc[0]) if cc else None
    if exe is None:
        raise CompileError(
            f"{OPTION} needs a C compiler to build the equilibrium Jacobian once: {shlex.join(cc) or '(empty CC)'!r} "
            "was not found; install gcc (or set CC to a C compiler), or solve without the option")
    lib.parent.mkdir(parents=True, exist_ok=True)
    shown = str(lib).replace(str(Path.home()), "~", 1)
    print(f"lumbarfdk: compiling the equilibrium Jacobian{what} (one time, {shlex.join([*cc, *flags])}, "
          f"about a minute at -O1) into {shown} ...",
          file=sys.stderr, flush=True)
    t0 = time.perf_counter()
    fd, tmp_so = tempfile.mkstemp(prefix=f".{name}-", suffix=".so.tmp", dir=lib.parent)
    os.close(fd)
    src = Path(tmp_so).with_suffix(".c")
    try:
        src.write_text(source)
        cmd = [*cc, *flags, "-fPIC", "-shared", str(src), "-o", tmp_so, "-lm"]
        proc = subprocess.run(cmd, capture_output=True, text=True)
        if proc.returncode != 0:
            raise CompileError(f"{OPTION}: compiling the equilibrium Jacobian failed ({shlex.join(cmd)}):\n"
                               f"{proc.stderr[-4000:]}")
        os.replace(tmp_so, lib)
    finally:
        for leftover in (tmp_so, src):
            Path(leftover).unlink(missing_ok=True)
    seconds = time.perf_counter() - t0
    print(f"lumbarfdk: ... done in {seconds:.0f} s", file=sys.stderr, flush=True)
    return seconds


def check(compiled: ca.Function, vm: ca.Function, model, n: int = 2, seed: int = 2024) -> float:
    """Raise unless ``compiled`` equals the virtual machine's ``vm`` (same sparsity; values to
    ``CHECK_RTOL`` of the largest entry) at ``n`` random points; returns the largest relative
    difference."""
    if compiled.sparsity_out(0) != vm.sparsity_out(0):
        raise RuntimeError("the compiled equilibrium Jacobian's sparsity differs from the virtual machine's; "
                           "delete the cache directory " + str(cache_dir()))
    worst = 0.0
    for args in random_points(model, n, seed):
        j1, j2 = (np.asarray(ca.DM(f(*args)).nonzeros()) for f in (compiled, vm))
        worst = max(worst, float(np.max(np.abs(j1 - j2)) / max(1.0, float(np.max(np.abs(j2))))))
    if not worst <= CHECK_RTOL:
        raise RuntimeError(f"the compiled equilibrium Jacobian differs from the virtual machine's by {worst:.3g} "
                           f"(relative; allowed {CHECK_RTOL:g}); delete the cache directory {cache_dir()}")
    return worst


def check_by_differences(compiled: ca.Function, eq, held, t12l1_rows, n: int = 2, seed: int = 2024) -> float:
    """Raise unless ``compiled`` is the Jacobian of the equilibrium residual (and the T12-L1
    rows) with ``held`` at zero: ``J v`` against Richardson-extrapolated central differences of
    the residual along a random direction of ``(x, a, k)`` at ``n`` random points (about 20
    residual evaluations, milliseconds; the check of a library loaded from the cache, which
    derives nothing). Returns the largest difference relative to the largest ``|J v|``."""
    held = list(held)
    rng = np.random.default_rng(seed + 1)
    worst = 0.0
    for x, a, k, p in random_points(eq.model, n, seed):
        x = np.array(x, float)
        x[held] = 0.0
        vx = rng.uniform(-1.0, 1.0, x.size) * np.tile([1e-2, 1e-2, 1e-2, 1e-3, 1e-3, 1e-3], x.size // 6)
        vx[held] = 0.0
        va, vk = rng.uniform(-0.1, 0.1, a.size), k * rng.uniform(-0.1, 0.1, k.size)
        jv = np.asarray(ca.DM(compiled(x, a, k, p)).full()) @ np.concatenate([vx, va, vk])

        def central(h):
            plus, minus = (_residual_rows(eq, x + s * h * vx, a + s * h * va, k + s * h * vk, p, t12l1_rows)
                           for s in (1.0, -1.0))
            return (plus - minus) / (2.0 * h)

        differences = (4.0 * central(0.5e-3) - central(1e-3)) / 3.0  # O(h^4)
        worst = max(worst, float(np.max(np.abs(jv - differences)) / max(1.0, float(np.max(np.abs(jv))))))
    if not worst <= DIFFERENCE_RTOL:
        raise RuntimeError(f"the compiled equilibrium Jacobian differs from differences of the residual by {worst:.3g} "
                           f"(relative; allowed {DIFFERENCE_RTOL:g})")
    return worst


def _residual_rows(eq, x, a, k, p, t12l1_rows) -> np.ndarray:
    """The rows the Jacobian is of: the equilibrium residual, then the six T12-L1 generalized forces."""
    rows = np.asarray(eq.residual(x, a, k, p)).ravel()
    if t12l1_rows:  # muscles + bushing + loads - gravity, as Equilibrium's residual12
        tau_m, tau_b, tau_e, g = (np.asarray(v).ravel() for v in eq.t12l1(x, a, k, p))
        rows = np.concatenate([rows, tau_m + tau_b + tau_e - g])
    return rows


def random_points(model, n: int, seed: int) -> list[tuple]:
    """``n`` random ``(x, a, k, p)`` inside the model's ranges, with loads held at a position."""
    rng = np.random.default_rng(seed)
    lo, hi = model.coordinate_limits()
    points = []
    for _ in range(n):
        k = random_stiffness(rng)
        p = np.array([rng.uniform(-0.1, 0.2), rng.uniform(-0.1, 0.3), rng.uniform(0, 150), rng.uniform(0, 5),
                      rng.uniform(0.2, 0.5), rng.uniform(0.0, 0.6), rng.uniform(0, 10), rng.uniform(0, 10), 1.0, 0.0])
        points.append((0.5 * rng.uniform(lo, hi), rng.uniform(0.0, 1.0, model.n_muscles), k, p))
    return points
