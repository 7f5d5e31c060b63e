"""The `glenv` command: render | run | convert | bench | info | diff.

    glenv render                      # the built-in default: a teapot in a built-in environment
    glenv run program.py -o out.png   # an unmodified PyOpenGL GLUT program, headless
    glenv convert in.hdr out.png --to cube
    glenv bench
    glenv info [--shaders SCENE]
    glenv diff expected/ actual/ --rms 2 --bad 0.005 -o diffs/

Every failure is one line on stderr ("glenv <command>: ...") and a non-zero exit status
(2 for bad input, 1 for a failed run); no partial output file is ever left behind.
"""
from __future__ import annotations

import argparse
import importlib
import os
import sys

PROG = "glenv"


class _Parser(argparse.ArgumentParser):
    """argparse, with its usage errors as one line and exit status 2."""

    def error(self, message):
        raise _UsageError(f"{self.prog}: {message} (see {self.prog} --help)")


class _UsageError(Exception):
    pass


# The help lines of commands not loaded (the same words as their modules' add_parser).
_STAND_INS = {"render": "render a reflective object in an environment to PNG/EXR",
              "convert": "convert environment maps between layouts"}


def _add_convert(subparsers):
    try:
        module = importlib.import_module("glenv.envmap.cli")
    except ImportError as exc:
        reason = f"convert: unavailable ({exc})"  # `exc` is unbound once the except block ends
        p = subparsers.add_parser("convert", help="convert environment maps (unavailable)")
        p.set_defaults(handler=lambda args: _fail(reason))
        return
    module.add_parser(subparsers)


def _add_bench(subparsers, load):
    """glenv.bench's own parser when the command is `bench` (imported only then: it is the
    heaviest module); otherwise, or when it is missing, a stand-in that says so."""
    if load:
        try:
            module = importlib.import_module("glenv.bench")
        except ModuleNotFoundError as exc:
            if exc.name != "glenv.bench":
                raise
        else:
            if hasattr(module, "add_parser"):
                module.add_parser(subparsers)
                return
    p = subparsers.add_parser("bench", help="speed vs accuracy benchmarks (glenv.bench)", add_help=False)
    p.add_argument("rest", nargs=argparse.REMAINDER)
    p.set_defaults(handler=_bench)


def _bench(args):
    try:
        module = importlib.import_module("glenv.bench")
    except ModuleNotFoundError as exc:
        if exc.name not in ("glenv.bench",):
            raise
        return _fail("bench: the benchmark module (glenv.bench) is not part of this glenv version yet")
    entry = getattr(module, "main", None)
    if entry is None:
        return _fail("bench: glenv.bench has no main()")
    result = entry(list(args.rest))
    return int(result or 0)


def _add_info(subparsers):
    p = subparsers.add_parser("info", help="the GL backend and renderer; --shaders lists a scene's shaders",
                              description="Print glenv's version, the headless backend and GL renderer. "
                                          "--shaders SCENE renders a scene (.toml) or runs a program (.py) "
                                          "and lists each ShaderKey it compiled.")
    p.add_argument("--shaders", metavar="SCENE", default=None,
                   help="a TOML scene or a PyOpenGL GLUT program")
    p.add_argument("--backend", choices=("egl", "osmesa"), default=None)
    p.set_defaults(handler=_info)


def _info(args):
    import glenv
    from glenv.context import Context

    if args.shaders:
        return _info_shaders(args)
    ctx = Context(4, 4, backend=args.backend)
    try:
        info = ctx.mgl.info
        print(f"glenv {glenv.__version__}")
        print(f"backend: {ctx.backend}")
        print(f"renderer: {info.get('GL_RENDERER', '?')}")
        print(f"version: {info.get('GL_VERSION', '?')}")
        print(f"vendor: {info.get('GL_VENDOR', '?')}")
        print(f"max texture size: {info.get('GL_MAX_TEXTURE_SIZE', '?')}")
    finally:
        ctx.close()
    return 0


def _print_keys(keys, label):
    print(f"{label}: {len(keys)} fixed-function program(s)")
    for key in keys:
        describe = getattr(key, "describe", None)
        print(f"  {describe() if describe else key}")


def _info_shaders(args):
    path = args.shaders
    if not os.path.isfile(path):
        return _fail(f"info: {path}: no such file", 2)
    if path.endswith(".py"):
        from glenv import runner

        from glenv.glsl.program import variant_keys

        seen, glsl = [], []
        runner.run(path, frames=1, output=None, inspect=lambda ctx: (
            seen.extend(ctx.renderer.programs.programs), glsl.extend(variant_keys(ctx))))
        _print_keys(seen, os.path.basename(path))
        if glsl:
            print(f"{os.path.basename(path)}: {len(glsl)} translated GLSL program(s) (glenv.glsl)")
            for key in glsl:
                print(f"  {key.describe()}")
        return 0
    from glenv import render

    scene = render.load_scene(path)
    report = render.render_scene(scene, inspect=True)
    _print_keys(report.shader_keys, os.path.basename(path))
    print(f"{os.path.basename(path)}: {len(report.render_programs)} render program(s) (shaders/render/)")
    for description in report.render_programs:
        print(f"  {description}")
    return 0


def _fail(message, code=1):
    print(f"{PROG} {message}", file=sys.stderr)
    return code


def build_parser(argv=()):
    parser = _Parser(prog=PROG, description="OpenGL 1.x fixed-function texturing and environment "
                                            "mapping, headless.")
    from glenv import __version__

    parser.add_argument("--version", action="version", version=f"glenv {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    # A command's module (and what it imports: envmap, the scene renderer...) loads only when
    # that command runs; the others get a stand-in that only lists them. Start-up matters for
    # `glenv run`, which graders call once per program.
    command = argv[0] if argv else None
    known = command in ("render", "run", "convert", "bench", "info", "diff")
    from glenv import batch, runner

    if known and command != "render":
        subparsers.add_parser("render", help=_STAND_INS["render"])
    else:
        from glenv import render

        batch.add_render_arguments(render.add_parser(subparsers))
    batch.add_run_arguments(runner.add_parser(subparsers))
    if known and command != "convert":
        subparsers.add_parser("convert", help=_STAND_INS["convert"])
    else:
        _add_convert(subparsers)
    _add_bench(subparsers, load="bench" in list(argv)[:1])
    _add_info(subparsers)
    from glenv import diffcmd

    diffcmd.add_parser(subparsers)
    return parser


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser(argv)
    try:
        args, extra = parser.parse_known_args(argv)
        if extra:
            where = f"{PROG} {args.command}" if getattr(args, "command", None) else PROG
            raise _UsageError(f"{where}: unrecognized arguments: {' '.join(extra)} (see {where} --help)")
    except _UsageError as exc:
        print(str(exc), file=sys.stderr)
        return 2
    if args.command is None:
        parser.print_help(sys.stderr)
        return 2
    handler = getattr(args, "handler", None)
    func = getattr(args, "func", None)
    from glenv.runner import RunError

    try:
        if handler is not None:
            return int(handler(args) or 0)
        return int(func(args) or 0)
    except RunError as exc:
        print(f"{PROG} {args.command}: {exc}", file=sys.stderr)
        return exc.code
    except KeyboardInterrupt:
        print(f"{PROG} {args.command}: interrupted", file=sys.stderr)
        return 130
    except Exception as exc:  # the one line a user sees; GLENV_DEBUG=1 shows the traceback
        if os.environ.get("GLENV_DEBUG"):
            raise
        text = str(exc).strip().splitlines()
        print(f"{PROG} {args.command}: {type(exc).__name__}: {text[0] if text else ''}".rstrip(": "),
              file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
