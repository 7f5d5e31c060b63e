"""Dev-time: write glenv/data/pyopengl_{gl,extensions}.json.gz, the names PyOpenGL's GL modules export.

    python tools/pyopengl_names.py [--pyopengl PATH ...] [--out-dir glenv/data]

For each PyOpenGL given (a folder holding the OpenGL package, e.g. one made by
`pip install --no-deps --target /tmp/pyo310 PyOpenGL==3.1.10`; the installed one by default)
a child process imports OpenGL.GL and every OpenGL.GL.<FAMILY>.<name> module (no context is
needed: PyOpenGL resolves entry points on first call) and lists their gl* functions and GL_*
constants. The files hold the union over the PyOpenGLs given:

    pyopengl_gl.json.gz, OpenGL.GL's own namespace (what a star import of glenv.gl reads):
    {"versions": ["3.1.10", "4.0.0"],
     "constants": {"GL_FOO": value, ...},
     "functions": {"GL 3.0": "glBindFramebuffer ...", "GL_ARB_imaging": "...", "PyOpenGL": "..."}}

    pyopengl_extensions.json.gz, every OpenGL.GL.<FAMILY>.<name> module, and OpenGL.GL's
    helper modules as "GL.<name>" (read on the first import of one glenv.gl.extensions does
    not table):
    {"versions": [...], "constants": {the constants OpenGL.GL lacks},
     "modules": {"NV.fog_distance": "glInitFogDistanceNV GL_FOG_DISTANCE_MODE_NV ...", ...}}

Names only (space-separated, sorted) plus one value per constant keeps it small; glenv.gl
builds the modules from it on first use (glenv/gl/extensions.py).
"""
import argparse
import gzip
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_DIR = os.path.join(ROOT, "glenv", "data")
FILES = ("pyopengl_gl.json.gz", "pyopengl_extensions.json.gz")  # glenv/gl/extensions.py reads them

# run in a child per PyOpenGL, so that two versions never meet in one process
CHILD = r"""
import importlib, json, os, sys
import OpenGL
from OpenGL import version
import OpenGL.GL as GL

def names(module):
    found = {}
    for name, value in vars(module).items():
        if name.startswith("GL_") and isinstance(value, (int, float)) and not isinstance(value, bool):
            found[name] = int(value) if float(value).is_integer() else float(value)
        elif name.startswith("gl") and callable(value):
            found[name] = None
    return found

out = {"version": version.__version__, "GL": names(GL), "modules": {}}
base = os.path.dirname(GL.__file__)
# OpenGL.GL's own helper modules (framebufferobjects, images, pointers…), as "GL.<name>"
for file in sorted(os.listdir(base)):
    if file.endswith(".py") and file != "__init__.py":
        found = names(importlib.import_module(f"OpenGL.GL.{file[:-3]}"))
        if found:
            out["modules"][f"GL.{file[:-3]}"] = found
for family in sorted(os.listdir(base)):
    folder = os.path.join(base, family)
    if not (os.path.isdir(folder) and os.path.exists(os.path.join(folder, "__init__.py"))):
        continue
    for file in sorted(os.listdir(folder)):
        if not file.endswith(".py") or file == "__init__.py":
            continue
        short = file[:-3]
        try:
            module = importlib.import_module(f"OpenGL.GL.{family}.{short}")
        except Exception as exc:  # a module PyOpenGL itself cannot import is left out, and said so
            print(f"PyOpenGL {version.__version__}: skipped OpenGL.GL.{family}.{short}: {type(exc).__name__}: {exc}",
                  file=sys.stderr)
            continue
        out["modules"][f"{family}.{short}"] = names(module)
json.dump(out, sys.stdout)
"""


def collect(path):
    env = dict(os.environ)
    if path:
        env["PYTHONPATH"] = path + os.pathsep + env.get("PYTHONPATH", "")
    done = subprocess.run([sys.executable, "-c", CHILD], capture_output=True, text=True, env=env, cwd="/")
    if done.returncode:
        raise SystemExit(f"pyopengl_names: PyOpenGL at {path or 'site-packages'} failed:\n{done.stderr[-2000:]}")
    sys.stderr.write(done.stderr)
    return json.loads(done.stdout)


def _version_key(module):
    """VERSION.GL_1_2_images -> (1, 2, 1): the order features are looked up in."""
    parts = module.split(".", 1)[1].split("_")[1:]
    return int(parts[0]), int(parts[1]), len(parts)


def _feature(module):
    """What a null function of `module` names: "GL 3.0", or the extension, "GL_ARB_imaging"."""
    family, short = module.split(".", 1)
    if family == "VERSION":
        major, minor = short.split("_")[1:3]
        return f"GL {major}.{minor}"
    return f"GL_{family}_{short}"


def merge(dumps):
    """The two files' contents: OpenGL.GL's namespace (read by a star import) and the
    extension modules (read by the first import of one glenv does not table)."""
    constants, versions, gl, modules = {}, {}, {}, {}
    for dump in dumps:
        for module_names in [dump["GL"], *dump["modules"].values()]:
            for name, value in module_names.items():
                if value is None:
                    continue
                if constants.get(name, value) != value:  # the later PyOpenGL's value wins (give the newest last)
                    print(f"pyopengl_names: {name} is {constants[name]} in PyOpenGL {versions[name]}, "
                          f"{value} in {dump['version']}", file=sys.stderr)
                constants[name], versions[name] = value, dump["version"]
        gl.update(dump["GL"])
        for module, module_names in dump["modules"].items():
            modules.setdefault(module, {}).update(module_names)
    # each OpenGL.GL function by the feature it belongs to: the first core version with it, else
    # the first extension, else PyOpenGL itself (its own helpers, e.g. glReadPixelsub)
    order = sorted((m for m in modules if m.startswith("VERSION.")), key=_version_key)
    order += sorted(m for m in modules if not m.startswith(("VERSION.", "GL.")))
    owner = {}
    for module in order:
        for name in modules[module]:
            owner.setdefault(name, _feature(module))
    features = {}
    for name in sorted(n for n in gl if n.startswith("gl")):
        features.setdefault(owner.get(name, "PyOpenGL"), []).append(name)
    all_versions = sorted({dump["version"] for dump in dumps})
    gl_constants = {name: constants[name] for name in sorted(gl) if name.startswith("GL_")}
    gl_data = {"versions": all_versions, "constants": gl_constants,
               "functions": {feature: " ".join(names) for feature, names in sorted(features.items())}}
    ext_data = {"versions": all_versions,
                "constants": {name: value for name, value in sorted(constants.items()) if name not in gl_constants},
                "modules": {module: " ".join(sorted(names)) for module, names in sorted(modules.items())}}
    return gl_data, ext_data


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--pyopengl", action="append", default=None,
                    help="a folder holding a PyOpenGL (repeat for the union); default: the installed one")
    ap.add_argument("--out-dir", default=DEFAULT_DIR)
    args = ap.parse_args(argv)
    parts = merge([collect(path) for path in (args.pyopengl or [""])])
    paths = [os.path.join(args.out_dir, name) for name in FILES]
    sys.path.insert(0, ROOT)
    from glenv.atomic import atomic_outputs

    with atomic_outputs(paths) as tmps:
        for tmp, data in zip(tmps, parts):
            with open(tmp, "wb") as f:
                f.write(gzip.compress(json.dumps(data, separators=(",", ":")).encode(), 9, mtime=0))
    gl_data, ext_data = parts
    print(f"PyOpenGL {', '.join(gl_data['versions'])}: OpenGL.GL {len(gl_data['constants'])} constants, "
          f"{sum(len(v.split()) for v in gl_data['functions'].values())} functions; {len(ext_data['modules'])} "
          f"modules; " + ", ".join(f"{name} {os.path.getsize(path)} bytes" for name, path in zip(FILES, paths)))


if __name__ == "__main__":
    main()
