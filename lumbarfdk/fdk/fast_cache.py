"""The fast path's functions, built once and kept in the user's cache directory.

:func:`cached_library` turns a list of CasADi functions into a shared library named by a
*recipe* (the sha256 of everything the functions are generated from, computed without
generating them), and returns the loaded ``casadi.external`` functions;
:func:`cached_functions` keeps the same functions serialized for CasADi's virtual machine
(``casadi.FileSerializer``: loading them takes a tenth of building them). Both:

* a library is written to a temporary file next to its final name and renamed (atomic: an
  interrupted compile leaves nothing);
* a lock file serializes the compiles of one recipe: a second process waits, then finds the
  library (two processes compiling at once never corrupt the cache, and it compiles once);
* a ``<recipe>.json`` record holds the sha256 of the library's bytes: a library whose bytes
  differ (truncated, overwritten, corrupt) or that has no record is deleted and rebuilt,
  never loaded; a library of another recipe (another model, code or compiler) is simply not
  used (stale);
* every loaded library is checked by the caller's ``check`` (against the SX reference).

The directory, compiler and flags are those of :mod:`lumbarfdk.fdk.compiled`
(``$LUMBARFDK_CACHE_DIR``, ``$CC``, ``$LUMBARFDK_FAST_CFLAGS``, default ``-O1``).
"""

from __future__ import annotations

import fcntl
import hashlib
import json
import os
import shlex
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Callable

import casadi as ca

from lumbarfdk.fdk.compiled import CompileError, _write_atomic, cache_dir, compiler

DEFAULT_CFLAGS = ("-O1",)


def cflags() -> list[str]:
    env = os.environ.get("LUMBARFDK_FAST_CFLAGS")
    return shlex.split(env) if env is not None else list(DEFAULT_CFLAGS)


def sha256_file(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def recipe_of(*parts) -> str:
    """sha256 of the parts (strings or bytes), with the compiler, flags and CasADi version."""
    h = hashlib.sha256()
    for part in (*parts, shlex.join(compiler()), shlex.join(cflags()), ca.__version__):
        h.update(part if isinstance(part, bytes) else str(part).encode())
        h.update(b"\0")
    return h.hexdigest()


def _valid(lib: Path, record: Path) -> bool:
    try:
        doc = json.loads(record.read_text())
        return lib.is_file() and doc.get("sha256") == sha256_file(lib)
    except (OSError, ValueError):
        return False


def _cached_file(root: Path, stem: str, suffix: str, recipe: str, names: list[str], make: Callable[[Path], dict]) -> Path:
    """The file ``root/stem.suffix``, made by ``make(path)`` (which writes it atomically and
    returns what the record adds) when it is missing or does not match its sha256 record."""
    root.mkdir(parents=True, exist_ok=True)
    path, record = root / f"{stem}{suffix}", root / f"{stem}.json"
    if not _valid(path, record):
        with open(root / f"{stem}.lock", "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)  # one build per recipe; the others wait for it
            try:
                if not _valid(path, record):  # still missing, stale record or corrupt: rebuild
                    path.unlink(missing_ok=True)
                    record.unlink(missing_ok=True)
                    extra = make(path)
                    _write_atomic(record, json.dumps({"sha256": sha256_file(path), "recipe": recipe, "names": names,
                                                      "casadi": ca.__version__, **extra}))
            finally:
                fcntl.flock(lock, fcntl.LOCK_UN)
    return path


def cached_library(recipe: str, build: Callable[[], list], names: list[str], check: Callable[[dict], None] | None = None,
                   what: str = "the fast path's kernels", directory: Path | None = None) -> dict:
    """``{name: casadi.external}`` of the library of ``recipe``, compiled from ``build()`` (the
    CasADi functions, called only when the library must be made) on first use."""
    root = Path(directory) if directory is not None else cache_dir()
    lib = _cached_file(root, f"fast-{recipe[:32]}", ".so", recipe, names,
                       lambda path: {"compile_s": round(_compile(build(), path, what), 1)})
    loaded = {n: ca.external(n, str(lib)) for n in names}
    if check is not None:
        check(loaded)
    return loaded


def cached_functions(recipe: str, build: Callable[[], list], names: list[str], check: Callable[[dict], None] | None = None,
                     directory: Path | None = None) -> dict:
    """``{name: casadi.Function}`` of ``build()`` (called only when the cache has no valid copy),
    serialized once per recipe and loaded from the cache afterwards, for the virtual machine."""
    root = Path(directory) if directory is not None else cache_dir()

    def make(path: Path) -> dict:
        t0 = time.perf_counter()
        functions = build()
        fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}-", suffix=".tmp", dir=path.parent)
        os.close(fd)
        try:
            serializer = ca.FileSerializer(tmp)
            serializer.pack(functions)
            del serializer  # closes the file
            os.replace(tmp, path)
        finally:
            Path(tmp).unlink(missing_ok=True)
        return {"build_s": round(time.perf_counter() - t0, 2)}

    path = _cached_file(root, f"fast-vm-{recipe[:32]}", ".casadi", recipe, names, make)
    loaded = {f.name(): f for f in ca.FileDeserializer(str(path)).unpack()}
    if sorted(loaded) != sorted(names):
        raise RuntimeError(f"the cached functions {path} hold {sorted(loaded)}, not {sorted(names)}")
    if check is not None:
        check(loaded)
    return loaded


def _compile(functions: list, lib: Path, what: str) -> float:
    cc, flags = compiler(), cflags()
    if not cc or shutil.which(cc[0]) is None:
        raise CompileError(f"the fast path needs a C compiler to build {what} once: {shlex.join(cc) or '(empty CC)'!r} "
                           "was not found; install gcc (or set CC), or solve with reference=True")
    print(f"lumbarfdk: compiling {what} (one time, {shlex.join([*cc, *flags])}) into {lib} ...", file=sys.stderr, flush=True)
    t0 = time.perf_counter()
    fd, tmp_so = tempfile.mkstemp(prefix=f".{lib.stem}-", suffix=".so.tmp", dir=lib.parent)
    os.close(fd)
    try:
        with tempfile.TemporaryDirectory(prefix="lumbarfdk-fast-") as tmp:
            cg = ca.CodeGenerator("lumbarfdk_fast.c", {"with_header": False})
            for f in functions:
                cg.add(f)
            cg.generate(tmp + os.sep)
            cmd = [*cc, *flags, "-fPIC", "-shared", str(Path(tmp) / "lumbarfdk_fast.c"), "-o", tmp_so, "-lm"]
            proc = subprocess.run(cmd, capture_output=True, text=True)
        if proc.returncode != 0:
            raise CompileError(f"compiling {what} failed ({shlex.join(cmd)}):\n{proc.stderr[-4000:]}")
        os.replace(tmp_so, lib)
    finally:
        Path(tmp_so).unlink(missing_ok=True)
    seconds = time.perf_counter() - t0
    print(f"lumbarfdk: ... done in {seconds:.0f} s", file=sys.stderr, flush=True)
    return seconds
