"""Window toolkits besides GLUT for `glenv run`: GLFW (the `glfw` package) and pygame.

detect(path) says which toolkits a program imports; toolkit_modules(toolkits, session) makes
`import glfw` / pygame's window modules glenv's headless ones while a program runs (GLUT's are
glenv.compat's business). Each toolkit's module comment says what its window does; the
scripted input and the clock are glenv.toolkits.session's, shared by all of them.
"""
import ast
import contextlib

from .session import GlenvBackend, ScriptError, Session, StopProgram  # noqa: F401

SUPPORTED = ("GLUT", "GLFW", "pygame")  # the window toolkits `glenv run` drives
HELP = """\
toolkits: GLUT (OpenGL.GLUT), GLFW (import glfw; glfw.GLFW too) and pygame (pygame.display.set_mode
  with OPENGL), chosen by what the program imports. A GLFW or pygame program gets one input event
  per event pump (glfw.poll_events, pygame.event.get...), keys held for one frame; its window
  closes after --frames swaps (glfw.swap_buffers, pygame.display.flip: QUIT, window_should_close).
  pygame is an optional extra: pip install 'glenv[pygame]'."""
_FIRST_CALLS = {"glfw": ("glfw.create_window", "glfw.swap_buffers"),
                "pygame": ("pygame.display.set_mode(size, OPENGL | DOUBLEBUF)", "pygame.display.flip")}
_ROOTS = {"glfw": "glfw", "pygame": "pygame", "OpenGL.GLUT": "glut"}


def detect(path):
    """The toolkits the program at `path` imports, among "glut", "glfw", "pygame" (imports
    inside functions count; the program's own helper modules are not followed)."""
    with open(path, "rb") as f:
        tree = ast.parse(f.read(), filename=str(path))
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names = [node.module] + [f"{node.module}.{alias.name}" for alias in node.names]
        else:
            continue
        for name in names:
            for root, toolkit in _ROOTS.items():
                if name == root or name.startswith(root + "."):
                    found.add(toolkit)
    return found


class RunSession(Session):
    """A Session for `glenv run`: `toolkits` the program's (GLFW, pygame; empty for GLUT)."""

    def __init__(self, toolkits, create_context=None, **options):
        super().__init__(backend=GlenvBackend(create_context), **options)
        self.toolkits = set(toolkits)

    def no_frame(self):
        """Why no frame came, in one clause."""
        toolkit = sorted(self.toolkits)[0]
        opened, shown = _FIRST_CALLS[toolkit]
        if not self.contexts:
            return f"it never opened a window ({opened}) and made its context current"
        return f"it never showed a frame ({shown})"


def session_for(script, create_context=None, **options):
    """The toolkit session of the program at `script` (Session's options): its `toolkits`
    are those of GLFW and pygame it imports, none for a GLUT program."""
    return RunSession(detect(script) & {"glfw", "pygame"}, create_context, **options)


@contextlib.contextmanager
def toolkit_modules(toolkits, session):
    """While active, the headless modules of `toolkits` ("glfw", "pygame"; others ignored) are
    what the program imports, all driven by `session` (glenv.toolkits.session.Session)."""
    from ..compat import mapped_modules

    with contextlib.ExitStack() as stack:
        mapping = {}
        if "glfw" in toolkits:
            from . import glfw

            glfw.begin(session)
            stack.callback(glfw.end)
            mapping.update({"glfw": glfw, "glfw.GLFW": glfw.GLFW})
        if "pygame" in toolkits:
            from . import pygame_display

            # a backend with real windows (glenv.toolkits.reference) names its SDL driver
            saved = pygame_display.prepare_environment(getattr(session.backend, "sdl_video_driver", None) or "dummy")
            stack.callback(pygame_display.restore_environment, saved)
            try:
                import pygame
            except ImportError as error:
                raise ImportError(f"this program uses pygame, which cannot be imported ({error}); "
                                  "install it: pip install 'glenv[pygame]'", name="pygame") from None
            mapping.update(pygame_display.install(pygame, session))
            stack.callback(pygame_display.uninstall)
        stack.enter_context(mapped_modules(mapping))
        yield

