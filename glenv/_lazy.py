"""numpy on first use, for the modules `import glenv.gl` loads (issue 13): numpy's import (and the
threads its BLAS starts) costs more than the rest of glenv's, and a program needs it only once it
draws. Such a module writes `np = lazy_numpy(__name__)` instead of `import numpy as np`; the first
attribute taken from the proxy imports numpy and rebinds the global `np` of every module holding
the proxy to the real module, so later uses are plain global lookups. sys.modules['numpy'] is never
replaced: code outside glenv imports the real numpy, when it asks."""
import sys
import threading
import types

_lock = threading.Lock()
_registered = []  # the modules that asked, in order (the tests check each one's `np`)
_numpy = None  # numpy, once load_numpy has handed it out


class _LazyNumpy:
    __slots__ = ()

    def __getattr__(self, name):
        return getattr(load_numpy(), name)

    def __repr__(self):
        return "<numpy, imported by glenv on first use>"


_PROXY = _LazyNumpy()


def lazy_numpy(module_name):
    """What the module `module_name` binds to its global `np`: numpy itself if already loaded."""
    with _lock:
        _registered.append(module_name)
        numpy = sys.modules.get("numpy")
        if numpy is not None and not getattr(numpy.__spec__, "_initializing", False):
            return numpy
        return _PROXY


def load_numpy():
    """Import numpy (once, whichever thread asks first) and rebind every module's proxy `np`."""
    global _numpy
    if _numpy is None:
        with _lock:
            if _numpy is None:
                import numpy

                # the registered modules, and any that took the proxy by `import *`
                for module in list(sys.modules.values()):
                    if isinstance(module, types.ModuleType) and module.__dict__.get("np") is _PROXY:
                        module.np = numpy
                _numpy = numpy
    return _numpy


def registered():
    """The modules that bound `np` through lazy_numpy."""
    with _lock:
        return tuple(_registered)
