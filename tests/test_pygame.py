"""pygame programs headless: glenv.toolkits.pygame_display in the real pygame's place for the
window, events, keys, mouse and time; the real pygame for Surfaces, fonts and images. Our
program (tests/programs/pygame_texture_font.py: a pygame.draw Surface texture and pygame.font
text) frame for frame against the real pygame window on Mesa's GLX (a private Xvfb)."""
import pytest

import glenv
from glenv.toolkits import pygame_display, toolkit_modules
from glenv.toolkits.session import Session, StopProgram
from toolkit_helpers import assert_same_frames, differs, display, glenv_run, reference  # noqa: F401

pytest.importorskip("moderngl", reason="glenv's contexts need moderngl")


@pytest.fixture
def pg():
    """The real pygame with glenv's window modules, driven by a session made by start(...)."""
    pytest.importorskip("pygame", reason="pygame is an optional extra: pip install 'glenv[pygame]'")
    stack = []

    def start(**options):
        context = toolkit_modules({"pygame"}, Session(**options))
        context.__enter__()
        stack.append(context)
        import pygame

        return pygame
    yield start
    for context in reversed(stack):
        context.__exit__(None, None, None)
    for context in pygame_display.session.backend.contexts:
        context.close()


def test_events_keys_mouse_then_quit(pg):
    pygame = pg(frames=2, keys=[b"x", b"+"], special=[glenv.enums.GLUT_KEY_UP],
                events=[("mouse", 0, 0, 7, 9), ("mouse", 0, 1, 7, 9)])
    pygame.init()
    screen = pygame.display.set_mode((40, 30), pygame.OPENGL | pygame.DOUBLEBUF)
    assert screen.get_size() == (40, 30) == pygame.display.get_surface().get_size()
    assert pygame.display.get_init()
    first = pygame.event.get()
    assert [(e.type, e.key, e.unicode) for e in first if e.type == pygame.KEYDOWN] == [(pygame.KEYDOWN, pygame.K_x, "x")]
    assert pygame.key.get_pressed()[pygame.K_x] and not pygame.key.get_pressed()[pygame.K_y]
    second = pygame.event.get()
    assert [e.type for e in second if e.type in (pygame.KEYUP, pygame.KEYDOWN)] == [pygame.KEYUP, pygame.KEYDOWN]
    plus = [e for e in second if e.type == pygame.KEYDOWN][0]
    assert (plus.key, plus.unicode, bool(plus.mod & pygame.KMOD_SHIFT)) == (pygame.K_EQUALS, "+", True)
    assert pygame.key.get_mods() & pygame.KMOD_SHIFT
    third = pygame.event.get()
    assert [e.key for e in third if e.type == pygame.KEYDOWN] == [pygame.K_UP]
    fourth = pygame.event.get()
    kinds = [e.type for e in fourth]
    assert pygame.MOUSEMOTION in kinds and pygame.MOUSEBUTTONDOWN in kinds
    down = [e for e in fourth if e.type == pygame.MOUSEBUTTONDOWN][0]
    assert (down.button, down.pos) == (1, (7, 9)) and pygame.mouse.get_pos() == (7, 9)
    assert pygame.mouse.get_pressed() == (True, False, False)
    assert [e.type for e in pygame.event.get()] == [pygame.MOUSEBUTTONUP]  # the pointer stayed
    assert pygame.QUIT not in [e.type for e in pygame.event.get()]
    pygame.display.flip()
    pygame.display.flip()
    assert [e.type for e in pygame.event.get()] == [pygame.QUIT]  # after --frames flips
    pygame.display.flip()  # the loop's last turn is allowed
    with pytest.raises(StopProgram):
        pygame.display.flip()


def test_time_is_simulated_and_never_sleeps(pg):
    pygame = pg(frames=10, fps=50.0)
    pygame.display.set_mode((8, 8), pygame.OPENGL | pygame.DOUBLEBUF)
    clock = pygame.time.Clock()
    assert pygame.time.get_ticks() == 0 and clock.tick(30) == 0
    pygame.display.flip()
    assert pygame.time.get_ticks() == 20 and clock.tick() == 20  # a frame at --fps 50
    pygame.display.flip()
    assert clock.tick(25) == 40 and pygame.time.get_ticks() == 60  # capped at 25 fps: 40 ms a frame
    assert pygame.time.delay(1000) == 1000  # returns at once, the clock moves on
    assert pygame.time.get_ticks() == 1060
    pygame.display.flip()
    assert clock.tick() == 1020 and clock.get_fps() == pytest.approx(3000 / 1080, rel=0.01)


def test_timer_events_follow_the_clock(pg):
    pygame = pg(frames=10, fps=10.0)
    pygame.display.set_mode((8, 8), pygame.OPENGL | pygame.DOUBLEBUF)
    pygame.time.set_timer(pygame.USEREVENT, 150)
    counts = []
    for _ in range(4):
        counts.append(sum(e.type == pygame.USEREVENT for e in pygame.event.get()))
        pygame.display.flip()
    assert counts == [0, 0, 1, 1]  # pumps at 0, 100, 200, 300 ms; the timer is due at 150 and 300


def test_gl_attributes_and_info(pg):
    pygame = pg(frames=1, size=(50, 20))
    pygame.display.gl_set_attribute(pygame.GL_DEPTH_SIZE, 24)
    screen = pygame.display.set_mode((100, 100), pygame.OPENGL | pygame.DOUBLEBUF)
    assert screen.get_size() == (50, 20)  # --size overrides
    # as SDL's window on Mesa's GLX: the deepest depth buffer, no stencil or alpha unless asked
    assert [pygame.display.gl_get_attribute(a) for a in (pygame.GL_DEPTH_SIZE, pygame.GL_STENCIL_SIZE,
                                                          pygame.GL_ALPHA_SIZE)] == [32, 0, 0]
    assert pygame.display.gl_get_attribute(pygame.GL_DOUBLEBUFFER) == 1
    info = pygame.display.Info()
    assert (info.current_w, info.current_h) == (50, 20)
    assert glenv.current_context() is not None and glenv.current_context().width == 50
    pygame.Surface((4, 4)).convert()  # the dummy driver has a video mode: convert works
    with pytest.raises(pygame.error, match="OPENGL"):
        pygame.display.set_mode((10, 10))


def test_real_submodules_come_back(pg):
    import pygame

    real_display = pygame.display
    pg(frames=1)
    assert pygame.display is not real_display and pygame.display.flip is pygame_display.flip
    pygame_display.uninstall()
    assert pygame.display is real_display


def test_texture_and_font_program_matches_the_real_pygame_window(display, tmp_path):
    pytest.importorskip("pygame", reason="pygame is an optional extra: pip install 'glenv[pygame]'")
    frames, inputs = 4, [("special", "LEFT,RIGHT"), ("mouse", "left click 120 90")]
    ours = glenv_run(tmp_path, "pygame_texture_font.py", frames, inputs)
    mesa = reference(display, "pygame_texture_font.py", frames, inputs)
    assert not mesa.error
    # alpha too: neither window has an alpha buffer (SDL's default GL_ALPHA_SIZE is 0), so it reads 255
    assert_same_frames(ours, mesa.frames)
    quiet = glenv_run(tmp_path / "quiet", "pygame_texture_font.py", frames)
    assert differs(quiet[frames - 1], ours[frames - 1])  # the keys and the click show
    # the font's text is there: white pixels right of the painted square
    assert (ours[frames - 1][15:40, 95:150, :3] > 200).all(axis=2).sum() > 50


def test_an_event_driven_loop_gets_its_frames_and_a_waiting_one_ends(pg):
    pygame = pg(frames=3, keys=[b"k"])
    pygame.display.set_mode((8, 8), pygame.OPENGL | pygame.DOUBLEBUF)
    seen = []
    while True:  # draws on every event, as a program blocked in event.wait does
        event = pygame.event.wait()
        seen.append(pygame.event.event_name(event.type))
        if event.type == pygame.QUIT:
            break
        pygame.display.flip()
    assert seen[:2] == ["KeyDown", "TextInput"] and seen[-1] == "Quit"
    assert pygame.display.get_surface() is not None
    waits = 0
    pygame = pg(frames=3)
    pygame.display.set_mode((8, 8), pygame.OPENGL | pygame.DOUBLEBUF)
    while pygame.event.wait().type != pygame.QUIT:  # never draws: closed, not blocked forever
        waits += 1
    assert waits == 3


def test_set_mode_again_keeps_the_context(pg):
    pygame = pg(frames=2)
    pygame.display.set_mode((20, 10), pygame.OPENGL | pygame.DOUBLEBUF)
    context = glenv.current_context()
    screen = pygame.display.set_mode((30, 16), pygame.OPENGL | pygame.DOUBLEBUF)  # a resize, as SDL's
    assert glenv.current_context() is context and (context.width, context.height) == (30, 16)
    assert screen.get_size() == (30, 16) and pygame.display.Info().current_w == 30
    assert pygame.display.set_mode((0, 0), pygame.OPENGL).get_size() == pygame.display.get_desktop_sizes()[0]
