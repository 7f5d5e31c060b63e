"""EXT_compiled_vertex_array (glLockArraysEXT / glUnlockArraysEXT) against Mesa: its error codes,
the queryable lock range, glPush/PopClientAttrib, display lists (client state: executed at once)
and a frame drawn from locked arrays, through PyOpenGL's own module of the extension."""
import textwrap

from glenv import oracle as O

PROGRAM = '''
import numpy as np
from OpenGL.GL import *
from OpenGL.GL.EXT.compiled_vertex_array import *

def draw():
    def code(name, call):
        call()
        record(name, int(glGetError()))
    def lock():
        return (int(glGetIntegerv(GL_ARRAY_ELEMENT_LOCK_FIRST_EXT)), int(glGetIntegerv(GL_ARRAY_ELEMENT_LOCK_COUNT_EXT)))
    record("init", bool(glInitCompiledVertexArrayEXT()))
    record("listed", b"GL_EXT_compiled_vertex_array" in glGetString(GL_EXTENSIONS))
    record("unlocked", lock())
    code("first-negative", lambda: glLockArraysEXT(-1, 4))
    code("count-zero", lambda: glLockArraysEXT(0, 0))
    code("unlock-unlocked", glUnlockArraysEXT)
    code("lock", lambda: glLockArraysEXT(1, 3))
    record("locked", lock())
    code("lock-again", lambda: glLockArraysEXT(0, 2))
    record("still", lock())
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT)
    code("unlock-inside-push", glUnlockArraysEXT)
    glPopClientAttrib()
    record("after-pop", lock())
    code("unlock", glUnlockArraysEXT)
    code("begin-end", lambda: (glBegin(GL_POINTS), glLockArraysEXT(0, 1), glEnd()))
    record("after-begin-end", lock())
    lists = glGenLists(1)
    glNewList(lists, GL_COMPILE)
    glLockArraysEXT(0, 4)
    glEndList()
    record("compiled-runs-at-once", lock())
    glUnlockArraysEXT()
    glCallList(lists)
    record("call-list", lock())
    quad = np.array([[-0.8, -0.8], [0.6, -0.7], [0.7, 0.8], [-0.6, 0.6]], np.float32)
    colours = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0]], np.float32)
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glVertexPointer(2, GL_FLOAT, 0, quad)
    glColorPointer(3, GL_FLOAT, 0, colours)
    glClear(GL_COLOR_BUFFER_BIT)
    glLockArraysEXT(0, 4)
    glDrawArrays(GL_QUADS, 0, 4)
    glUnlockArraysEXT()
    record("error-at-end", int(glGetError()))
'''


def test_compiled_vertex_arrays_are_mesas(needs_oracle):
    source = textwrap.dedent(PROGRAM)
    comparison = O.compare_programs(source, 32, 24, error_checking=False)
    mesa = comparison.assert_same_records()
    assert mesa["first-negative"] == 0x501 and mesa["lock-again"] == 0x502
    assert mesa["locked"] == (1, 3) and mesa["after-pop"] == (1, 3)
    comparison.assert_close(name="cva-quad")
