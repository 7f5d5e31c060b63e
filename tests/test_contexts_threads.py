"""Many glenv contexts at once, switching, closing, and one context per thread.

The rules (docs/reliability.md): each Context belongs to the thread that created it; glenv.gl
calls act on the context current *on the calling thread*; using a closed context, or another
thread's context, raises glenv.ContextError with a sentence that says which.
"""
import threading

import numpy as np
import pytest

import glenv
from glenv import enums as E

gl = pytest.importorskip("glenv.gl", reason="glenv.gl needs moderngl")


@pytest.fixture(scope="module", autouse=True)
def need_a_context():
    try:
        glenv.Context(1, 1).close()
    except glenv.ContextError as error:
        pytest.skip(f"no headless GL here: {error}")


def draw_quad(color, clear=(0.0, 0.0, 0.0, 1.0)):
    """Clear, then a full-frame quad of `color`; the frame is all `color` when it worked."""
    gl.glClearColor(*clear)
    gl.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT)
    gl.glColor3f(*color)
    gl.glBegin(E.GL_QUADS)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        gl.glVertex2f(x, y)
    gl.glEnd()


def rgb(color):
    return tuple(int(round(c * 255)) for c in color)


def assert_frame_is(ctx, color):
    frame = ctx.read_pixels()
    assert frame.shape == (ctx.height, ctx.width, 4)
    expected = np.array(rgb(color) + (255,), dtype=np.uint8)
    wrong = (frame != expected).any(axis=2)
    assert not wrong.any(), f"{ctx}: {wrong.sum()} pixels are not {tuple(expected)}, e.g. {frame[wrong][0]}"


COLORS = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (0, 1, 1), (1, 0, 1), (1, 1, 1), (0.5, 0.5, 0.5)]


def test_many_contexts_alive_at_once_keep_their_own_frames_and_state():
    contexts = []
    try:
        for index, color in enumerate(COLORS):
            ctx = glenv.Context(8 + index, 6 + index)  # different sizes, too
            contexts.append(ctx)
            assert glenv.current_context() is ctx  # a new context is current
            gl.glMatrixMode(E.GL_MODELVIEW)
            gl.glTranslatef(float(index), 0.0, 0.0)  # per-context state to check later
            if index % 2:
                gl.glEnable(E.GL_LIGHTING)
            draw_quad(color) if index % 2 == 0 else None
        # switch back to each in turn: its own state, its own frame
        for index, (ctx, color) in enumerate(zip(contexts, COLORS)):
            ctx.make_current()
            assert glenv.current_context() is ctx
            assert gl.glGetFloatv(E.GL_MODELVIEW_MATRIX)[3][0] == pytest.approx(index)
            assert bool(gl.glIsEnabled(E.GL_LIGHTING)) == bool(index % 2)
            gl.glLoadIdentity()
            gl.glDisable(E.GL_LIGHTING)
            draw_quad(color)
        # read back in reverse order, each switch included
        for ctx, color in reversed(list(zip(contexts, COLORS))):
            assert_frame_is(ctx, color)
    finally:
        for ctx in contexts:
            ctx.close()
    assert all(ctx.closed for ctx in contexts)
    assert glenv.current_context() is None


def test_switching_back_and_forth_between_draws():
    a, b = glenv.Context(16, 16), glenv.Context(16, 16)
    try:
        for round_ in range(5):
            a.make_current()
            draw_quad((1, 0, 0), clear=(0, 0, round_ / 10, 1))
            b.make_current()
            draw_quad((0, 1, 0))
            assert_frame_is(a, (1, 0, 0))  # reading `a` makes it current again
            assert glenv.current_context() is a
            assert_frame_is(b, (0, 1, 0))
    finally:
        a.close()
        b.close()


def test_closing_one_context_leaves_the_others_working():
    contexts = [glenv.Context(12, 12) for _ in range(4)]
    try:
        for ctx, color in zip(contexts, COLORS):
            ctx.make_current()
            draw_quad(color)
        contexts[1].close()
        contexts[2].make_current()
        contexts[0].close()  # closing a context that is not current must not disturb the current one
        assert glenv.current_context() is contexts[2]
        draw_quad((0.5, 0.5, 0.5))
        assert_frame_is(contexts[2], (0.5, 0.5, 0.5))
        contexts[3].make_current()
        draw_quad((0, 1, 1))
        assert_frame_is(contexts[3], (0, 1, 1))
        assert_frame_is(contexts[2], (0.5, 0.5, 0.5))
        # a new context after closes works too
        with glenv.Context(10, 10) as fresh:
            draw_quad((1, 0, 1))
            assert_frame_is(fresh, (1, 0, 1))
        assert fresh.closed
    finally:
        for ctx in contexts:
            ctx.close()


def test_a_closed_context_raises_a_clear_context_error():
    ctx = glenv.Context(8, 8)
    draw_quad((1, 0, 0))
    list_name = gl.glGenLists(1)
    gl.glNewList(list_name, E.GL_COMPILE)
    draw_quad((0, 1, 0))
    gl.glEndList()
    ctx.close()
    ctx.close()  # closing twice is harmless
    assert ctx.closed and "closed" in repr(ctx)
    with pytest.raises(glenv.ContextError, match="closed"):
        ctx.make_current()
    with pytest.raises(glenv.ContextError, match="closed"):
        ctx.read_pixels()
    with pytest.raises(glenv.ContextError, match="closed"):
        ctx.check_usable()
    # with the closed context gone, GL calls (its display list too) say that no context is current
    assert glenv.current_context() is None
    for call in (lambda: gl.glCallList(list_name), lambda: gl.glEnable(E.GL_LIGHTING), gl.glGetError,
                 lambda: gl.glGetFloatv(E.GL_MODELVIEW_MATRIX)):
        with pytest.raises(glenv.ContextError, match="no current glenv context"):
            call()


def test_closing_the_current_context_while_another_is_open():
    other, current = glenv.Context(8, 8), glenv.Context(8, 8)
    try:
        current.close()
        assert glenv.current_context() is None  # no silent fallback to `other`
        with pytest.raises(glenv.ContextError):
            gl.glClear(E.GL_COLOR_BUFFER_BIT)
        other.make_current()
        draw_quad((0, 0, 1))
        assert_frame_is(other, (0, 0, 1))
    finally:
        other.close()


def run_in_thread(target):
    """Run target() in a new thread; return what it returned, re-raise what it raised."""
    outcome = {}

    def body():
        try:
            outcome["value"] = target()
        except BaseException as error:  # handed to the caller, which re-raises it
            outcome["error"] = error

    thread = threading.Thread(target=body)
    thread.start()
    thread.join(timeout=30)
    assert not thread.is_alive(), "the thread hung"
    if "error" in outcome:
        raise outcome["error"]
    return outcome.get("value")


def test_a_context_per_thread_works():
    results, errors = {}, []
    barrier = threading.Barrier(4)

    def worker(index):
        try:
            with glenv.Context(16, 8) as ctx:
                barrier.wait(timeout=20)  # all four alive at once
                for frame in range(10):
                    shade = (index + 1) / 4
                    draw_quad((shade, 1 - shade, frame / 9))
                    gl.glMatrixMode(E.GL_MODELVIEW)
                    gl.glRotatef(10.0, 0, 0, 1)
                results[index] = (ctx.read_pixels(), gl.glGetIntegerv(E.GL_MODELVIEW_STACK_DEPTH),
                                  gl.glGetFloatv(E.GL_MODELVIEW_MATRIX).copy(), threading.get_ident() == ctx.owner_thread)
            assert glenv.current_context() is None
        except BaseException as error:  # collected and re-raised in the test's thread
            errors.append((index, error))

    threads = [threading.Thread(target=worker, args=(i,)) for i in range(4)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(timeout=60)
    assert not any(thread.is_alive() for thread in threads), "a worker hung"
    assert not errors, errors
    for index in range(4):
        frame, depth, modelview, owned = results[index]
        shade = (index + 1) / 4
        expected = np.array(rgb((shade, 1 - shade, 1.0)) + (255,), dtype=np.uint8)
        assert (frame == expected).all(axis=2).all(), f"thread {index}: {frame[0, 0]} != {expected}"
        assert depth == 1 and owned
        angle = np.radians(100.0)
        assert modelview[0][0] == pytest.approx(np.cos(angle), abs=1e-5)


def test_the_current_context_is_per_thread():
    ctx = glenv.Context(8, 8)
    try:
        assert run_in_thread(glenv.current_context) is None
        with pytest.raises(glenv.ContextError, match="no current glenv context"):
            run_in_thread(lambda: gl.glEnable(E.GL_LIGHTING))
        assert glenv.current_context() is ctx
        assert not gl.glIsEnabled(E.GL_LIGHTING)
    finally:
        ctx.close()


def test_calling_into_another_threads_context_is_a_context_error():
    ctx = glenv.Context(8, 8)
    try:
        draw_quad((1, 0, 0))
        for use in (ctx.make_current, ctx.read_pixels, ctx.check_usable, ctx.close):
            with pytest.raises(glenv.ContextError, match="another thread"):
                run_in_thread(use)
        # nothing the other thread tried touched it
        assert not ctx.closed and glenv.current_context() is ctx
        draw_quad((0, 1, 0))
        assert_frame_is(ctx, (0, 1, 0))
    finally:
        ctx.close()


def test_a_context_made_in_a_thread_cannot_be_used_by_the_thread_it_is_handed_to():
    handed, done = {}, threading.Event()

    def owner():
        handed["ctx"] = glenv.Context(8, 8)
        draw_quad((0, 0, 1))
        handed["ready"].set()
        done.wait(timeout=30)
        handed["frame"] = handed["ctx"].read_pixels()
        handed["ctx"].close()

    handed["ready"] = threading.Event()
    thread = threading.Thread(target=owner)
    thread.start()
    try:
        assert handed["ready"].wait(timeout=30)
        ctx = handed["ctx"]
        assert ctx.owner_thread != threading.get_ident()
        for use in (ctx.make_current, ctx.read_pixels, ctx.close):
            with pytest.raises(glenv.ContextError, match="another thread"):
                use()
    finally:
        done.set()
        thread.join(timeout=30)
    assert not thread.is_alive() and ctx.closed
    assert (handed["frame"] == (0, 0, 255, 255)).all()  # the owner still had it intact


def test_soak_smoke():
    """A short run of benchmarks/soak.py: textures, lists and contexts created and deleted
    leave nothing behind, and the last frame equals the first (memory is checked by the full
    soak only: a few hundred frames are all warm-up)."""
    import importlib.util
    from pathlib import Path

    path = Path(__file__).resolve().parent.parent / "benchmarks" / "soak.py"
    spec = importlib.util.spec_from_file_location("glenv_soak", path)
    soak = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(soak)
    soak.SIZE = (32, 32)
    result = soak.soak(frames=240, warmup=60, texture_every=5, list_every=3, context_every=60)
    assert result["created_and_deleted"]["contexts"] == 4
    assert result["created_and_deleted"]["display lists"] == 80
    problems = [p for p in soak.verdict(result, max_growth_mb=float("inf"))]
    assert not problems, problems
    assert result["last_frame_equals_first"]
    assert glenv.current_context() is None
