"""numpy's own BLAS and LAPACK called from compiled kernels: `@`, `np.linalg.svd` and `np.linalg.solve` bit for bit.

The CDSM closed loop turns last-bit differences into one-quantum load-cell readings (tests/golden), so the
compiled controller tick must compute exactly what the Python controllers compute with numpy, not merely
something close. It therefore calls the very library functions numpy calls, with the arguments numpy passes
(numpy's matmul loop chooses dot, gemv or syrk by shape and strides; its linalg copies to Fortran order and
calls gesv / gesdd with a queried workspace). numba's own np.linalg would call scipy's separate copy of LAPACK
(another build, and headless runs keep scipy out). Kernels receive the functions' addresses as an int64 array
(`addresses()`), never a process-specific constant, so they can be cached or compiled ahead of time.
"""

from __future__ import annotations

import ctypes
from functools import cache
from pathlib import Path

import numpy as np

from cdm_console.jit import intrinsic, njit

DDOT, DGEMV, DSYRK, DGESV, DGESDD = range(5)
_SYMBOLS = ("scipy_cblas_ddot64_", "scipy_cblas_dgemv64_", "scipy_cblas_dsyrk64_", "scipy_dgesv_64_",
            "scipy_dgesdd_64_")
"""The symbols of numpy's bundled scipy-openblas64 (64-bit integers), in the order of the indices above."""
ROW_MAJOR, COL_MAJOR, NO_TRANS, TRANS, UPPER = 101, 102, 111, 112, 121


@cache
def addresses() -> np.ndarray | None:
    """int64 addresses of the functions numpy itself calls, or None where numpy uses another BLAS build
    (the compiled tick is then not offered and the Python tick runs)."""
    blas = np.__config__.CONFIG.get("Build Dependencies", {}).get("blas", {})
    if blas.get("name") != "scipy-openblas" or "USE64BITINT" not in blas.get("openblas configuration", ""):
        return None
    libs = sorted((Path(np.__file__).resolve().parent.parent / "numpy.libs").glob("libscipy_openblas64_*"))
    if len(libs) != 1:
        return None
    lib = ctypes.CDLL(str(libs[0]))  # already loaded by numpy: the same copy, the same functions
    try:
        return np.array([ctypes.cast(getattr(lib, name), ctypes.c_void_p).value for name in _SYMBOLS],
                        dtype=np.int64)
    except AttributeError:
        return None


def _lowered(context, builder, typ, value):  # pragma: no cover - compile time
    """An argument as the C function receives it: arrays by their data pointer, numbers as they are."""
    from numba.core import types  # compile time only: a run on the compiled kernels imports no numba

    if isinstance(typ, types.Array):
        return context.make_array(typ)(context, builder, value).data
    plain = types.unliteral(typ)
    return context.cast(builder, value, typ, plain)


def _caller(return_type: str):
    """An intrinsic calling the C function at an int64 address with a tuple of arguments (numba's type name)."""

    def call(typingctx, address, arguments):  # pragma: no cover - compile time
        from llvmlite import ir
        from numba.core import types

        returns = getattr(types, return_type)

        def codegen(context, builder, signature, llargs):
            values = [_lowered(context, builder, typ, builder.extract_value(llargs[1], i))
                      for i, typ in enumerate(arguments.types)]
            result = ir.VoidType() if returns == types.void else context.get_value_type(returns)
            function = builder.inttoptr(llargs[0], ir.FunctionType(result, [v.type for v in values]).as_pointer())
            called = builder.call(function, values)
            return context.get_dummy_value() if returns == types.void else called

        return returns(address, arguments), codegen

    return intrinsic(call)


call_double = _caller("float64")
call_void = _caller("void")


@njit(cache=True)
def dot(fns, x, y):  # pragma: no cover - compiled
    """numpy's `x @ y` (and `x.dot(y)`) for contiguous float64 vectors: 0.0 + ddot, as numpy sums its chunks."""
    return 0.0 + call_double(fns[DDOT], (np.int64(x.shape[0]), x, np.int64(1), y, np.int64(1)))


@njit(cache=True)
def matvec(fns, a, x, out):  # pragma: no cover - compiled
    """numpy's `a @ x` into `out` for a C-contiguous (m, n) matrix `a` (m, n >= 1)."""
    m, n = a.shape
    if m == 1:
        out[0] = dot(fns, a[0], x)
    elif n == 1:
        for i in range(m):
            out[i] = 0.0 + a[i, 0] * x[0]
    else:
        call_void(fns[DGEMV], (np.int32(COL_MAJOR), np.int32(TRANS), np.int64(n), np.int64(m), 1.0, a, np.int64(n),
                               x, np.int64(1), 0.0, out, np.int64(1)))


@njit(cache=True)
def matvec_transposed(fns, b, x, out):  # pragma: no cover - compiled
    """numpy's `b.T @ x` into `out` for a C-contiguous (n, m) matrix `b` (its transpose is an F-ordered view)."""
    n, m = b.shape
    if m == 1:
        out[0] = dot(fns, b[:, 0].copy(), x)
    elif n == 1:
        for i in range(m):
            out[i] = 0.0 + b[0, i] * x[0]
    else:
        call_void(fns[DGEMV], (np.int32(ROW_MAJOR), np.int32(TRANS), np.int64(n), np.int64(m), 1.0, b, np.int64(m),
                               x, np.int64(1), 0.0, out, np.int64(1)))


@njit(cache=True)
def gram(fns, a, out):  # pragma: no cover - compiled
    """numpy's `a @ a.T` into the (k, k) `out` for a C-contiguous (k, n) matrix: a dot for k = 1, else syrk
    on the upper triangle, mirrored."""
    k, n = a.shape
    if k == 1:
        out[0, 0] = dot(fns, a[0], a[0])
        return
    call_void(fns[DSYRK], (np.int32(ROW_MAJOR), np.int32(UPPER), np.int32(NO_TRANS), np.int64(k), np.int64(n), 1.0,
                           a, np.int64(n), 0.0, out, np.int64(k)))
    for i in range(k):
        for j in range(i + 1, k):
            out[j, i] = out[i, j]


@njit(cache=True)
def solve(fns, g, r):  # pragma: no cover - compiled
    """numpy's `np.linalg.solve(g, r)` for a (k, k) `g`: (x, ok); ok False where numpy raises LinAlgError."""
    k = g.shape[0]
    a = g.T.copy()  # Fortran order, as numpy linearises it
    x = r.copy()
    ipiv = np.zeros(k, dtype=np.int64)
    dims = np.array([k, 1, k, k, 0], dtype=np.int64)  # n, nrhs, lda, ldb, info
    call_void(fns[DGESV], (dims[0:], dims[1:], a, dims[2:], ipiv, x, dims[3:], dims[4:]))
    return x, dims[4] == 0


@njit(cache=True, aot=("i8(i8[:], i8, i8)",))
def svd_workspace(fns, m, n):  # pragma: no cover - compiled
    """The workspace numpy's `np.linalg.svd` queries for an (m, n) matrix with full matrices (jobz 'A')."""
    query = np.zeros(1)
    _gesdd(fns, np.zeros((n, m)), np.zeros(min(m, n)), np.zeros((m, m)), np.zeros((n, n)), query, -1)
    return max(1, int(query[0]))


@njit(cache=True)
def svd(fns, a, lwork):  # pragma: no cover - compiled
    """numpy's `np.linalg.svd(a)` (full matrices) for a C-contiguous (m, n) `a`: (u, s, vt, ok), C-ordered;
    ok False where numpy raises LinAlgError (no convergence)."""
    m, n = a.shape
    fortran = a.T.copy()  # column-major a, as numpy linearises it
    s = np.zeros(min(m, n))
    u_f = np.zeros((m, m))  # Fortran u: u_f[j, i] = u[i, j]
    vt_f = np.zeros((n, n))
    ok = _gesdd(fns, fortran, s, u_f, vt_f, np.zeros(lwork), lwork)
    return u_f.T.copy(), s, vt_f.T.copy(), ok


@njit(cache=True)
def _gesdd(fns, fortran, s, u_f, vt_f, work, lwork):  # pragma: no cover - compiled
    """dgesdd with jobz 'A' on the column-major (m, n) matrix held in `fortran` (shape (n, m)); info == 0."""
    n, m = fortran.shape
    jobz = np.array([ord("A")], dtype=np.uint8)
    ints = np.array([m, n, max(m, 1), max(m, 1), n, lwork, 0], dtype=np.int64)  # m, n, lda, ldu, ldvt, lwork, info
    iwork = np.zeros(8 * min(m, n), dtype=np.int64)
    call_void(fns[DGESDD], (jobz, ints[0:], ints[1:], fortran, ints[2:], s, u_f, ints[3:], vt_f, ints[4:], work,
                            ints[5:], iwork, ints[6:]))
    return ints[6] == 0
