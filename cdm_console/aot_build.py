"""The ahead-of-time build of the kernels: every declared signature into one extension module.

The install runs it (setup.py's build_ext); `python -m cdm_console.aot_build` rebuilds it in place
for an editable install. It imports every kernel source (`jit.kernel_sources`) under numba's JIT,
so each kernel compiles the kernels and laws it calls, and exports each signature a kernel declares
(`aot=` of `jit.njit`) under `jit.export_name`, plus `digest_byte(i)`, the build's `jit.kernel_digest()` byte by byte,
which a process compares with its own sources before it uses the module.
"""

from __future__ import annotations

import importlib
import os
import sys
from typing import Any

from cdm_console import jit


def compiler() -> Any:
    """numba's `CC` for `jit.AOT_MODULE`, with every declared kernel signature exported."""
    os.environ[jit.KERNELS_ENV] = "jit"
    if jit.compiled_module() is not None:
        raise RuntimeError("the kernel build needs numba's JIT kernels; this process already loaded the compiled ones")
    from numba.pycc import CC

    for path in jit.kernel_sources():
        importlib.import_module(".".join(path.relative_to(jit.PACKAGE_DIR.parent).with_suffix("").parts))
    cc = CC(jit.AOT_MODULE.rsplit(".", 1)[1], source_module=jit.AOT_MODULE.rsplit(".", 1)[0])
    cc.output_dir = str(jit.PACKAGE_DIR)
    for function, signatures in jit.declared():
        for index, signature in enumerate(signatures):
            jit.argument_checks(signature)  # a spelling the run-time check does not know fails the build here
            cc.export(jit.export_name(function, index), signature)(function)
    stamp = tuple(bytes.fromhex(jit.kernel_digest()))

    def digest_byte(i: int) -> int:  # pragma: no cover - compiled
        return stamp[i]

    cc.export("digest_byte", "i8(i8)")(digest_byte)
    return cc


def main() -> int:
    """Compile the module next to the package's sources (an editable install's rebuild)."""
    cc = compiler()
    cc.compile()
    print(f"built {jit.AOT_MODULE} in {cc.output_dir} ({len(jit.declared())} kernels, digest "
          f"{jit.kernel_digest()[:12]})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
