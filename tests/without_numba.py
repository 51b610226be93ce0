"""Run Python as on a machine without numba: ``python tests/without_numba.py -m MODULE ARGS`` or ``-c CODE ARGS``.

A meta-path hook, installed before anything is imported, makes ``import numba`` (and every
``numba.*``) raise ModuleNotFoundError, exactly as when numba is not installed, so every module of
dustysph takes its numpy path (``HAVE_NUMBA`` false).  ``NUMBA_DISABLE_JIT`` is not the same: numba
still imports, so ``HAVE_NUMBA`` stays true and the compiled code paths run as Python.
"""

import runpy
import sys


class NoNumba:
    def find_spec(self, name, path=None, target=None):
        if name == "numba" or name.startswith("numba."):
            raise ModuleNotFoundError(f"No module named {name!r} (tests/without_numba.py)", name=name)
        return None


sys.meta_path.insert(0, NoNumba())

if __name__ == "__main__":
    mode, target, *rest = sys.argv[1:]
    if mode == "-m":
        sys.argv = [target, *rest]
        runpy.run_module(target, run_name="__main__", alter_sys=True)
    elif mode == "-c":
        sys.argv = ["-c", *rest]
        exec(compile(target, "<string>", "exec"), {"__name__": "__main__"})
    else:
        raise SystemExit("usage: without_numba.py -m MODULE ARGS | -c CODE ARGS")
