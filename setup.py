"""Packaging: the `cdm_console` packages, the top-level robots/ and static/ mapped into the package, and
the kernels compiled ahead of time.

`robots/` and `static/` stay at the top of the repository (they are the robot files and the
console's static files); a built wheel carries them as `cdm_console/robots/` and
`cdm_console/static/`, which `cdm_console.resources` finds. The extension module `cdm_console.aot`
holds every kernel signature declared with `@njit(aot=...)`, compiled by numba's pycc
(`cdm_console/aot_build.py`; numba and numpy are build requirements). Where that build fails (no C
compiler, say) the install goes on without it and runs use numba's JIT, saying so once each.
Everything else is in pyproject.toml.
"""

import os
import sys
from pathlib import Path

from setuptools import Extension, find_packages, setup
from setuptools.command.build_ext import build_ext

DATA = {"cdm_console.robots": "robots", "cdm_console.static": "static"}
KERNELS = "cdm_console.aot"
_COPIED = ("sources", "depends", "define_macros", "include_dirs", "libraries", "library_dirs", "extra_compile_args",
           "extra_link_args", "extra_objects")


class BuildKernels(build_ext):
    """build_ext that compiles the kernels with numba's pycc, or warns and leaves them out when it cannot."""

    def build_extensions(self) -> None:
        self.check_extensions_list(self.extensions)
        sys.path.insert(0, str(Path(__file__).resolve().parent))  # the kernels are this source tree's
        for ext in list(self.extensions):
            if ext.name != KERNELS:
                self.build_extension(ext)
                continue
            if _jit_only():
                self.extensions.remove(ext)
                self.announce("the ahead-of-time kernels were not built: the environment asks for the JIT", level=2)
                continue
            try:
                self._build_kernels(ext)
            except Exception as exc:  # any failure leaves the JIT kernels, which need no build
                self.extensions.remove(ext)  # nothing to copy or install for it
                self.warn(f"the ahead-of-time kernels were not built ({type(exc).__name__}: {exc}); runs will use "
                          "numba's JIT kernels")

    def _build_kernels(self, ext: Extension) -> None:
        """numba's LLVM pass makes the kernels' object files; the C compiler links them with numba's helpers."""
        from cdm_console.aot_build import compiler

        compiled = compiler().distutils_extension()
        compiled._prepare_object_files(self)
        for name in _COPIED:
            setattr(ext, name, getattr(compiled, name))
        self.build_extension(ext)


def _jit_only() -> bool:
    """Whether the build environment asks for numba's JIT kernels only (`jit.KERNELS_ENV`=jit), as a run can."""
    from cdm_console import jit

    return os.environ.get(jit.KERNELS_ENV) == "jit"


setup(
    packages=[*find_packages(include=["cdm_console", "cdm_console.*"]), *DATA],
    package_dir=DATA,
    package_data={name: ["**/*"] for name in DATA},
    ext_modules=[Extension(KERNELS, sources=[])],
    cmdclass={"build_ext": BuildKernels},
)
