"""Logic ops, blend equations / constant colour / separate factors, two-sided stencil and
glDrawBuffer / glReadBuffer against Mesa: frames, glGet values, display-list compilation and
glPushAttrib(GL_COLOR_BUFFER_BIT / GL_STENCIL_BUFFER_BIT / GL_PIXEL_MODE_BIT)."""
import textwrap

import pytest

from test_core_oracle import check

pytestmark = pytest.mark.usefixtures("needs_oracle")

BACKGROUND = """
    flat2d()
    glClearColor(0.2, 0.4, 0.6, 1.0); glClear(GL_COLOR_BUFFER_BIT)
    rgb_quad(-1.1, -0.9, 0.2, 0.9)
"""

SCENES = {
    "logic-op-xor-rubber-band": """
        glEnable(GL_COLOR_LOGIC_OP)
        glLogicOp(GL_XOR)
        glColor3f(1, 1, 1)
        for x0, y0, x1, y1 in ((-0.8, -0.6, 0.6, 0.5), (-0.8, -0.6, 0.6, 0.5), (-0.5, -0.7, 0.9, 0.3)):
            glBegin(GL_LINE_LOOP); glVertex2f(x0, y0); glVertex2f(x1, y0); glVertex2f(x1, y1); glVertex2f(x0, y1); glEnd()
        glBegin(GL_QUADS); glVertex2f(0.4, -0.9); glVertex2f(1.1, -0.9); glVertex2f(1.1, -0.2); glVertex2f(0.4, -0.2); glEnd()
        record('mode', glGetIntegerv(GL_LOGIC_OP_MODE))
        record('enabled', glIsEnabled(GL_COLOR_LOGIC_OP))
        glPushAttrib(GL_COLOR_BUFFER_BIT)
        glLogicOp(GL_INVERT)
        glDisable(GL_COLOR_LOGIC_OP)
        glPopAttrib()
        record('after-pop', (glGetIntegerv(GL_LOGIC_OP_MODE), glIsEnabled(GL_COLOR_LOGIC_OP)))
        lst = glGenLists(1)
        glNewList(lst, GL_COMPILE); glLogicOp(GL_AND_REVERSE); glEndList()
        record('compiled-only', glGetIntegerv(GL_LOGIC_OP_MODE))
        glCallList(lst)
        glColor3f(0.8, 0.3, 0.9)
        glBegin(GL_TRIANGLES); glVertex2f(0.3, 0.0); glVertex2f(1.1, 0.1); glVertex2f(0.7, 0.9); glEnd()
        record('called', glGetIntegerv(GL_LOGIC_OP_MODE))
    """,
    "blend-constant-colour-and-separate": """
        glEnable(GL_BLEND)
        glBlendColor(0.3, 0.6, 0.9, 0.5)
        glBlendFunc(GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR)
        glColor4f(1, 1, 0, 1)
        glBegin(GL_QUADS); glVertex2f(-1, -0.8); glVertex2f(0, -0.8); glVertex2f(0, 0); glVertex2f(-1, 0); glEnd()
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO)
        glColor4f(0, 1, 1, 0.25)
        glBegin(GL_QUADS); glVertex2f(-0.5, -0.3); glVertex2f(0.8, -0.3); glVertex2f(0.8, 0.8); glVertex2f(-0.5, 0.8); glEnd()
        glBlendFunc(GL_CONSTANT_ALPHA, GL_ONE)
        glColor4f(0.9, 0.1, 0.1, 1)
        glBegin(GL_TRIANGLES); glVertex2f(0.2, -0.9); glVertex2f(1.1, -0.9); glVertex2f(0.9, 0.2); glEnd()
        record('funcs', [glGetIntegerv(p) for p in (GL_BLEND_SRC_RGB, GL_BLEND_DST_RGB, GL_BLEND_SRC_ALPHA,
                                                    GL_BLEND_DST_ALPHA, GL_BLEND_SRC, GL_BLEND_DST)])
        glBlendColor(2.0, -1.0, 0.5, 0.25)
        record('colour', glGetFloatv(GL_BLEND_COLOR))
        glPushAttrib(GL_COLOR_BUFFER_BIT)
        glBlendColor(1, 1, 1, 1); glBlendFuncSeparate(GL_ZERO, GL_ZERO, GL_ZERO, GL_ZERO)
        glBlendEquation(GL_MIN)
        glPopAttrib()
        record('after-pop-colour', glGetFloatv(GL_BLEND_COLOR))
        record('after-pop', (glGetIntegerv(GL_BLEND_SRC_ALPHA), glGetIntegerv(GL_BLEND_EQUATION)))
    """,
    "draw-buffer-none-and-front": """
        record('initial', (glGetIntegerv(GL_DRAW_BUFFER), glGetIntegerv(GL_READ_BUFFER), glGetIntegerv(GL_DOUBLEBUFFER)))
        glDrawBuffer(GL_NONE)
        glColor3f(1, 1, 1)
        glBegin(GL_QUADS); glVertex2f(0.3, -0.9); glVertex2f(1.1, -0.9); glVertex2f(1.1, 0.9); glVertex2f(0.3, 0.9); glEnd()
        glClear(GL_COLOR_BUFFER_BIT)
        record('none', (glGetIntegerv(GL_DRAW_BUFFER), glGetIntegerv(GL_DRAW_BUFFER0)))
        lst = glGenLists(1)
        glNewList(lst, GL_COMPILE); glDrawBuffer(GL_BACK); glReadBuffer(GL_BACK); glEndList()
        record('compiled-only', glGetIntegerv(GL_DRAW_BUFFER))
        glCallList(lst)
        glPushAttrib(GL_COLOR_BUFFER_BIT | GL_PIXEL_MODE_BIT)
        glDrawBuffer(GL_NONE); glReadBuffer(GL_FRONT)
        glPopAttrib()
        record('after-pop', (glGetIntegerv(GL_DRAW_BUFFER), glGetIntegerv(GL_READ_BUFFER)))
        glDrawBuffer(GL_BACK_LEFT)
        glColor3f(0.9, 0.8, 0.1)
        glBegin(GL_TRIANGLES); glVertex2f(0.3, -0.9); glVertex2f(1.1, -0.9); glVertex2f(0.7, 0.9); glEnd()
        glDrawBuffers(1, [GL_BACK])
        record('draw-buffers', glGetIntegerv(GL_DRAW_BUFFER))
        # colour-index state of an RGBA context and sample coverage: kept, read back, no drawing effect
        glIndexi(5); glClearIndex(3.5); glIndexMask(0x0F); glSampleCoverage(2.0, GL_TRUE)
        record('index', [glGetFloatv(p) for p in (GL_CURRENT_INDEX, GL_INDEX_CLEAR_VALUE, GL_INDEX_WRITEMASK,
                                                  GL_SAMPLE_COVERAGE_VALUE, GL_SAMPLE_COVERAGE_INVERT)])
    """,
}

BLEND_EQUATIONS = ["GL_FUNC_ADD", "GL_FUNC_SUBTRACT", "GL_FUNC_REVERSE_SUBTRACT", "GL_MIN", "GL_MAX"]


@pytest.mark.parametrize("name", list(SCENES))
def test_fragment_ops(name):
    check(textwrap.dedent(BACKGROUND) + textwrap.dedent(SCENES[name]), f"fragment-{name}")


@pytest.mark.parametrize("alpha", ["GL_FUNC_ADD", "GL_MAX"])
@pytest.mark.parametrize("rgb", BLEND_EQUATIONS)
def test_blend_equation(rgb, alpha):
    body = textwrap.dedent(BACKGROUND) + textwrap.dedent(f"""
        glEnable(GL_BLEND)
        glBlendFunc(GL_ONE, GL_ONE)
        glBlendEquationSeparate({rgb}, {alpha})
        glColor4f(0.5, 0.3, 0.9, 0.6)
        glBegin(GL_QUADS); glVertex2f(-0.6, -0.7); glVertex2f(0.9, -0.7); glVertex2f(0.9, 0.7); glVertex2f(-0.6, 0.7); glEnd()
        record('equation', (glGetIntegerv(GL_BLEND_EQUATION), glGetIntegerv(GL_BLEND_EQUATION_ALPHA)))
        glDisable(GL_BLEND)
        glColor3f(1, 1, 1)
        glBegin(GL_LINES); glVertex2f(-1, 0.95); glVertex2f(1, 0.95); glEnd()  # the frame is not all clear colour
    """)
    check(body, f"blend-equation-{rgb}-{alpha}")


def test_two_sided_stencil():
    body = """
        flat2d()
        glClearColor(0, 0, 0, 1); glClearStencil(0); glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
        glEnable(GL_STENCIL_TEST)
        glStencilFunc(GL_ALWAYS, 0, 0xFF)
        glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_KEEP, GL_INCR)
        glStencilOpSeparate(GL_BACK, GL_KEEP, GL_KEEP, GL_REPLACE)
        glStencilFuncSeparate(GL_BACK, GL_ALWAYS, 5, 0xFF)
        glStencilMaskSeparate(GL_BACK, 0x0F)
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
        glBegin(GL_QUADS)  # counter-clockwise: front
        glVertex2f(-1, -0.8); glVertex2f(0.2, -0.8); glVertex2f(0.2, 0.8); glVertex2f(-1, 0.8)
        glEnd()
        glBegin(GL_QUADS)  # clockwise: back
        glVertex2f(-0.2, -0.6); glVertex2f(-0.2, 0.6); glVertex2f(1.0, 0.6); glVertex2f(1.0, -0.6)
        glEnd()
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
        for ref, colour in ((1, (1, 0, 0)), (5, (0, 1, 0)), (0, (0, 0, 1))):
            glStencilFunc(GL_EQUAL, ref, 0xFF)
            glColor3f(*colour)
            glBegin(GL_QUADS); glVertex2f(-1.2, -1); glVertex2f(1.2, -1); glVertex2f(1.2, 1); glVertex2f(-1.2, 1); glEnd()
        record('back', [glGetIntegerv(p) for p in (GL_STENCIL_BACK_FUNC, GL_STENCIL_BACK_REF, GL_STENCIL_BACK_VALUE_MASK,
                                                   GL_STENCIL_BACK_FAIL, GL_STENCIL_BACK_PASS_DEPTH_FAIL,
                                                   GL_STENCIL_BACK_PASS_DEPTH_PASS, GL_STENCIL_BACK_WRITEMASK)])
        glPushAttrib(GL_STENCIL_BUFFER_BIT)
        glStencilFuncSeparate(GL_FRONT_AND_BACK, GL_NEVER, 3, 1)
        glStencilMaskSeparate(GL_FRONT, 0)
        glPopAttrib()
        record('after-pop', [glGetIntegerv(p) for p in (GL_STENCIL_FUNC, GL_STENCIL_BACK_FUNC, GL_STENCIL_WRITEMASK,
                                                        GL_STENCIL_BACK_REF)])
        lst = glGenLists(1)
        glNewList(lst, GL_COMPILE); glStencilFuncSeparate(GL_BACK, GL_GEQUAL, 9, 3); glEndList()
        record('compiled-only', glGetIntegerv(GL_STENCIL_BACK_FUNC))
        glCallList(lst)
        record('called', (glGetIntegerv(GL_STENCIL_BACK_FUNC), glGetIntegerv(GL_STENCIL_BACK_REF)))
    """
    check(textwrap.dedent(body), "two-sided-stencil")


def test_multi_draw():
    body = """
        flat2d()
        vertices = np.array([[-1.0 + 0.25 * i, -0.8 + 1.6 * (i % 2)] for i in range(9)], np.float32)
        colours = np.array([[1 - i / 8, i / 8, 0.5] for i in range(9)], np.float32)
        glEnableClientState(GL_VERTEX_ARRAY); glVertexPointer(2, GL_FLOAT, 0, vertices)
        glEnableClientState(GL_COLOR_ARRAY); glColorPointer(3, GL_FLOAT, 0, colours)
        glMultiDrawArrays(GL_TRIANGLE_STRIP, [0, 4], [4, 5], 2)
        glTranslatef(0.0, 0.0, 0.0)
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
        import ctypes
        first, second = np.array([0, 2, 1], np.uint32), np.array([5, 7, 8], np.uint32)
        pointers = (ctypes.c_void_p * 2)(first.ctypes.data, second.ctypes.data)  # a C program's GLvoid *[]
        glMultiDrawElements(GL_TRIANGLES, np.array([3, 3], np.int32), GL_UNSIGNED_INT, pointers, 2)
    """
    check(textwrap.dedent(body), "multi-draw")
