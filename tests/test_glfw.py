"""GLFW programs headless: glenv.toolkits.glfw's window, input script and clock, and our
programs (tests/programs/glfw_*.py) frame for frame against the real glfw window on Mesa's GLX
(a private Xvfb, glenv.toolkits.reference), with the scripted input changing what they draw."""
import pytest

import glenv
from glenv.toolkits import detect, glfw, toolkit_modules
from glenv.toolkits.session import Session, StopProgram
from toolkit_helpers import PROGRAMS, assert_same_frames, differs, display, glenv_run, reference  # noqa: F401

pytest.importorskip("moderngl", reason="glenv's contexts need moderngl")


@pytest.fixture
def headless():
    """glenv.toolkits.glfw driven by a fresh session; windows closed after."""
    def start(**options):
        glfw.begin(Session(**options))
        return glfw
    yield start
    glfw.end()
    for context in glfw.session.backend.contexts:
        context.close()


def test_detect_reads_the_imports():
    assert detect(PROGRAMS / "glfw_callbacks.py") == {"glfw"}
    assert detect(PROGRAMS / "glfw_camelcase.py") == {"glfw"}
    assert detect(PROGRAMS / "pygame_texture_font.py") == {"pygame"}
    assert detect(PROGRAMS / "solids_keys_timer.py") == {"glut"}


def test_window_closes_after_the_frames_and_a_program_that_goes_on_is_stopped(headless):
    g = headless(frames=2)
    assert g.init()
    window = g.create_window(32, 24, "w", None, None)
    g.make_context_current(window)
    seen = []
    g.session.on_frame = lambda index, rgba: seen.append((index, rgba.shape))
    assert not g.window_should_close(window)
    g.swap_buffers(window)
    assert not g.window_should_close(window)
    g.swap_buffers(window)
    assert g.window_should_close(window)
    assert seen == [(0, (24, 32, 4)), (1, (24, 32, 4))]
    g.swap_buffers(window)  # one more frame is allowed (the loop's last turn), not captured
    with pytest.raises(StopProgram):
        g.swap_buffers(window)
    assert len(seen) == 2


def test_keys_one_per_poll_held_for_a_frame_with_char_and_mods(headless):
    g = headless(frames=5, keys=[b"a", b"A", b"\x1b"], special=[glenv.enums.GLUT_KEY_UP])
    g.init()
    window = g.create_window(16, 16, "keys", None, None)
    log = []
    g.set_key_callback(window, lambda w, key, scancode, action, mods: log.append(("key", key, action, mods)))
    g.set_char_callback(window, lambda w, codepoint: log.append(("char", codepoint)))
    g.poll_events()
    assert log == [("key", g.KEY_A, g.PRESS, 0), ("char", ord("a"))]
    assert g.get_key(window, g.KEY_A) == g.PRESS
    log.clear()
    g.poll_events()
    assert log == [("key", g.KEY_A, g.RELEASE, 0), ("key", g.KEY_A, g.PRESS, g.MOD_SHIFT), ("char", ord("A"))]
    g.poll_events()
    g.poll_events()
    assert g.get_key(window, g.KEY_UP) == g.PRESS and g.get_key(window, g.KEY_ESCAPE) == g.RELEASE
    g.poll_events()
    assert g.get_key(window, g.KEY_UP) == g.RELEASE
    log.clear()
    g.poll_events()  # the script is over
    assert log == []


def test_mouse_script_reaches_callbacks_and_queries(headless):
    g = headless(frames=3, events=[("motion", 5, 6), ("mouse", 2, 0, 10, 12), ("mouse", 2, 1, 10, 12),
                                  ("wheel", -1, 10, 12)])
    g.init()
    window = g.create_window(16, 16, "mouse", None, None)
    log = []
    g.set_cursor_pos_callback(window, lambda w, x, y: log.append(("pos", x, y)))
    g.set_mouse_button_callback(window, lambda w, b, action, mods: log.append(("button", b, action)))
    g.set_scroll_callback(window, lambda w, dx, dy: log.append(("scroll", dx, dy)))
    g.poll_events()
    assert log == [("pos", 5.0, 6.0)]
    g.poll_events()
    assert log[1:] == [("pos", 10.0, 12.0), ("button", g.MOUSE_BUTTON_RIGHT, g.PRESS)]
    assert g.get_mouse_button(window, g.MOUSE_BUTTON_RIGHT) == g.PRESS
    assert g.get_cursor_pos(window) == (10.0, 12.0)
    g.poll_events()
    assert log[3:] == [("button", g.MOUSE_BUTTON_RIGHT, g.RELEASE)]  # the pointer stayed
    g.poll_events()
    assert log[4:] == [("scroll", 0.0, -1.0)]


def test_size_override_is_reported_as_a_resize(headless):
    g = headless(frames=1, size=(40, 30))
    g.init()
    window = g.create_window(64, 64, "resized", None, None)
    sizes = []
    g.set_framebuffer_size_callback(window, lambda w, width, height: sizes.append((width, height)))
    assert g.get_framebuffer_size(window) == g.get_window_size(window) == (40, 30)
    g.poll_events()
    g.poll_events()
    assert sizes == [(40, 30)]  # once, at the first pump


def test_clock_follows_the_swaps_and_set_time(headless):
    g = headless(frames=10, fps=50.0)
    g.init()
    window = g.create_window(8, 8, "clock", None, None)
    g.make_context_current(window)
    assert g.get_time() == 0.0
    g.swap_buffers(window)
    g.swap_buffers(window)
    assert g.get_time() == pytest.approx(0.04)
    g.set_time(10.0)
    g.swap_buffers(window)
    assert g.get_time() == pytest.approx(10.02)


def test_monitors_versions_and_hints(headless):
    g = headless()
    g.init()
    monitor = g.get_primary_monitor()
    assert g.get_monitors() == [monitor]
    mode = g.get_video_mode(monitor)
    assert (mode.size.width, mode.size.height, mode.bits.red, mode.refresh_rate) == (1920, 1080, 8, 60)
    assert (1024, 768) in [(m.size.width, m.size.height) for m in g.get_video_modes(monitor)]
    assert g.get_version()[:2] == (3, 4)
    window = g.create_window(8, 8, "hints", None, None)
    assert (g.get_window_attrib(window, g.DEPTH_BITS), g.get_window_attrib(window, g.STENCIL_BITS),
            g.get_window_attrib(window, g.ALPHA_BITS)) == (24, 8, 8)  # GLFW's defaults
    errors = []
    g.set_error_callback(lambda code, text: errors.append(code))
    assert g.create_window(0, 8, "bad", None, None) is None
    assert errors == [g.INVALID_VALUE]


def test_each_window_has_its_own_context_and_detaching_leaves_none(headless):
    g = headless(frames=1)
    g.init()
    first, second = g.create_window(8, 8, "1", None, None), g.create_window(12, 10, "2", None, None)
    g.make_context_current(first)
    one = glenv.current_context()
    g.make_context_current(second)
    two = glenv.current_context()
    assert one is not two and (two.width, two.height) == (12, 10)
    assert g.get_current_context() is second
    g.make_context_current(None)
    assert glenv.current_context() is None and g.get_current_context() is None


def test_camelcase_module_has_the_real_names():
    real = pytest.importorskip("glfw.GLFW", reason="the glfw package lists the names to compare with")
    from glenv.toolkits.glfw import GLFW

    names = [n for n in dir(real) if n.startswith("GLFW_") or n.startswith("glfw")]
    missing = [n for n in names if not hasattr(GLFW, n) and "Vulkan" not in n and "Instance" not in n
               and "Gamepad" not in n and "Joystick" not in n and n != "glfwInitAllocator"
               and "PhysicalDevice" not in n and "Surface" not in n]
    assert missing == []
    assert all(getattr(GLFW, n) == getattr(real, n) for n in names if n.startswith("GLFW_") and hasattr(GLFW, n))


# -- our programs under glenv run against the real glfw window on Mesa ------------------

CASES = {
    "glfw_callbacks.py": (5, [("keys", "ca"), ("special", "RIGHT"), ("mouse", "left click 40 30, wheel up 40 30")]),
    "glfw_camelcase.py": (4, [("keys", "a"), ("special", "LEFT,UP")]),
    "glfw_two_windows.py": (3, [("keys", "r")]),
    "glfw_render_thread.py": (4, []),
    "glfw_resize.py": (3, [("keys", "r")]),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_program_matches_the_real_glfw_window(name, display, tmp_path):
    pytest.importorskip("glfw", reason="the reference runs the real glfw package")
    frames, inputs = CASES[name]
    ours = glenv_run(tmp_path, name, frames, inputs)
    second = glfw._state.windows[-1].last_frame  # the last window's (the second of two)
    mesa = reference(display, name, frames, inputs)
    assert not mesa.error
    assert_same_frames(ours, mesa.frames)
    assert_same_frames({0: second}, [(0, mesa.windows[-1])])
    if inputs:  # the input changed what was drawn (in the second window, for two windows)
        quiet = glenv_run(tmp_path / "quiet", name, frames)
        if name == "glfw_two_windows.py":
            assert differs(glfw._state.windows[1].last_frame, second)
        else:
            assert differs(quiet[frames - 1], ours[frames - 1])
    else:  # animated by glfw.get_time
        assert differs(ours[0], ours[frames - 1])


def test_a_resized_window_keeps_its_context(tmp_path):
    ours = glenv_run(tmp_path, "glfw_resize.py", 2, [("keys", "r")])  # resized at the first poll
    assert ours[0].shape == ours[1].shape == (64, 96, 4)
    assert glenv_run(tmp_path / "quiet", "glfw_resize.py", 1)[0].shape == (48, 64, 4)
    yellow = (ours[1][..., :3] == (255, 200, 0)).all(axis=2)
    assert yellow.sum() > 200  # the texture made before the resize


def test_size_option_overrides_the_window(tmp_path):
    ours = glenv_run(tmp_path, "glfw_callbacks.py", 2, size=(64, 40))
    assert ours[1].shape == (40, 64, 4)


def test_toolkit_modules_restore_sys_modules():
    import sys

    before = sys.modules.get("glfw")
    with toolkit_modules({"glfw"}, Session()):
        import glfw as mapped

        assert mapped is glfw
        from glfw.GLFW import glfwInit
        assert glfwInit is glfw.init
    assert sys.modules.get("glfw") is before


def test_wait_events_with_nothing_left_exposes_then_closes_an_idle_program(headless):
    g = headless(frames=2)
    g.init()
    window = g.create_window(8, 8, "refresh", None, None)
    g.make_context_current(window)
    g.set_window_refresh_callback(window, lambda w: g.swap_buffers(w))  # draws on expose
    while not g.window_should_close(window):
        g.wait_events()
    assert g.session.captured == 2
    g = headless(frames=5)
    g.init()
    window = g.create_window(8, 8, "idle", None, None)
    waits = 0
    while not g.window_should_close(window):  # never draws: closed, not blocked forever
        g.wait_events()
        waits += 1
    assert waits == 4


def test_reference_command_writes_frames_as_glenv_run_does(display, tmp_path):
    pytest.importorskip("glfw", reason="the reference runs the real glfw package")
    from glenv.toolkits import reference as ref

    out = tmp_path / "ref%d.png"
    args = [str(PROGRAMS / "glfw_callbacks.py"), "--frames", "2", "--keys", "c", "-o", str(out)]
    assert ref.main(args) == 0
    ours = glenv_run(tmp_path, "glfw_callbacks.py", 2, [("keys", "c")])
    from glenv import imagediff

    imagediff.assert_images_close(ours[1], imagediff.load_png(tmp_path / "ref1.png"), name="reference-cli")
    assert ref.main([str(PROGRAMS / "solids_keys_timer.py"), "-o", str(tmp_path / "x.png")]) == 1
    assert not (tmp_path / "x.png").exists()


@pytest.mark.parametrize("source, option, code, says", [
    ("import glfw\nglfw.init()\n", [], 1, "never opened a window (glfw.create_window)"),
    ("import glfw\nglfw.init()\nw = glfw.create_window(8, 8, 't', None, None)\nglfw.make_context_current(w)\n",
     [], 1, "never showed a frame (glfw.swap_buffers)"),
    ("import glfw\nglfw.init()\nw = glfw.create_window(8, 8, 't', None, None)\n"
     "while not glfw.window_should_close(w):\n    glfw.poll_events()\n    glfw.swap_buffers(w)\n",
     ["--menu", "1"], 2, "no GLUT menus"),
    ("import glfw\nglfw.init()\nwhile True:\n    glfw.poll_events()\n", ["--timeout", "0.5"], 124, "did not finish"),
])
def test_failures_are_one_line(tmp_path, capsys, source, option, code, says):
    from glenv import cli

    program = tmp_path / "prog.py"
    program.write_text(source)
    out = tmp_path / "out.png"
    assert cli.main(["run", str(program), "-o", str(out), *option]) == code
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and says in err[0], err
    assert not out.exists()
