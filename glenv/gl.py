"""GL 1.x entry points in PyOpenGL's spelling: `from glenv.gl import *` replaces `from OpenGL.GL import *`.

Each function validates first and raises GLError (code as Mesa's glGetError gives it) before
touching anything, then mutates the current context's State; draws go to the renderer.
With `error_checking = False` errors are recorded for glGetError instead of raised.
"""
import ctypes
import functools
import math

import numpy as np

from . import enums as E
from . import matrix as M
from .context import _local, current
from .enums import *  # noqa: F401,F403  (PyOpenGL exports every GL_ constant)
from .errors import GLError
from .geometry import Batch, Immediate
from .lists import INHERIT_COLOR, INHERIT_NORMAL, INHERIT_TEXCOORD, DrawOp, ListCompiler
from .shadergen import GLENV_TEXGEN_HINT
from .state import (GLOBAL_CAPS, MAX_ATTRIB_DEPTH, MAX_CLIENT_ATTRIB_DEPTH, MAX_LIGHTS, MAX_LIST_NESTING, MAX_TEXTURE_UNITS, UNIT_CAPS,
                    pop_attrib, push_attrib)

# ctypes GL types, as PyOpenGL exports them
GLboolean, GLbyte, GLubyte = ctypes.c_ubyte, ctypes.c_byte, ctypes.c_ubyte
GLshort, GLushort, GLint, GLuint = ctypes.c_short, ctypes.c_ushort, ctypes.c_int, ctypes.c_uint
GLsizei, GLenum, GLbitfield = ctypes.c_int, ctypes.c_uint, ctypes.c_uint
GLfloat, GLclampf, GLdouble, GLclampd = ctypes.c_float, ctypes.c_float, ctypes.c_double, ctypes.c_double
GLvoid = None
GLchar = ctypes.c_char

error_checking = True  # False: errors are kept for glGetError, as plain GL does

MAX_TEXTURE_SIZE = 16384


# -- errors and context --------------------------------------------------------------------
def _fail(code, function, message):
    """Report a GL error: raise it, or keep the first one for glGetError."""
    if error_checking:
        raise GLError(code, function, message)
    ctx = current()
    if ctx.gl_error == E.GL_NO_ERROR:
        ctx.gl_error = code
    raise _Silenced()


class _Silenced(Exception):
    """Unwinds an erroring call in glGetError mode; never escapes an entry point."""


def _entry(fn, default=None):
    """Entry points that validate: in glGetError mode a failed call returns `default` quietly."""
    @functools.wraps(fn)
    def entry(*args):
        try:
            return fn(*args)
        except _Silenced:
            return default
    return entry


def _entry_zero(fn):
    """As _entry, for queries: a failed call returns 0 (GL_FALSE), as Mesa's do."""
    return _entry(fn, 0)


def _outside_begin(ctx, function):
    """Commands that are not compiled into lists fail between glBegin and glEnd only when no list
    is being compiled: Mesa swaps in its begin/end dispatch table (every such call an error) only
    outside list compilation; while compiling (either mode) they run as usual."""
    if ctx.immediate is not None and ctx.compiler is None:
        _fail(E.GL_INVALID_OPERATION, function, "not allowed between glBegin and glEnd")


def _recorded(fn, inside_begin=False):
    """A state command: compiled into a display list while one is being built (Mesa's save_*)."""
    name = fn.__name__

    @functools.wraps(fn)
    def entry(*args):
        ctx = current()
        compiler = ctx.compiler
        try:
            if not inside_begin and ctx.immediate is not None:
                # compiling: Mesa's ASSERT_OUTSIDE_SAVE_BEGIN_END, a compile error
                _compile_fail(ctx, E.GL_INVALID_OPERATION, name, "not allowed between glBegin and glEnd")
            if compiler is None:
                return fn(ctx, *args)
            compiler.list.add((fn, args))
            if compiler.executes:
                compiler.swap_current(ctx.state)
                try:
                    fn(ctx, *args)
                finally:
                    compiler.swap_current(ctx.state)
        except _Silenced:
            return None
    entry.apply = fn
    return entry


def _enum(value, allowed, function, what="enum"):
    value = int(value)
    if value not in allowed:
        _fail(E.GL_INVALID_ENUM, function, f"{value:#x} is not a valid {what}")
    return value


def _floats(values, count, function):
    """A sequence (tuple, list, numpy or ctypes array) → tuple of `count` floats."""
    try:
        array = np.asarray(values, dtype=np.float64).ravel()
    except (TypeError, ValueError):
        raise TypeError(f"{function}: expected {count} numbers, got {values!r}") from None
    if array.size < count:
        raise TypeError(f"{function}: expected {count} values, got {array.size}")
    return tuple(float(v) for v in array[:count])


def _scalar_or_vector(params):
    try:
        return tuple(float(v) for v in np.asarray(params, dtype=np.float64).ravel())
    except (TypeError, ValueError):
        raise TypeError(f"expected numbers, got {params!r}") from None


# -- enables ------------------------------------------------------------------------------
def _cap_key(ctx, cap, function):
    cap = int(cap)
    if cap in UNIT_CAPS:
        return (cap, ctx.state.active_texture)
    if cap in GLOBAL_CAPS:
        return cap
    if cap in _CLIENT_CAPS:
        return None
    _fail(E.GL_INVALID_ENUM, function, f"{cap:#x} is not a capability")


@_recorded
def glEnable(ctx, cap):
    key = _cap_key(ctx, cap, "glEnable")
    if key is None:  # a client array: the compatibility profile's glEnable enables it too (Mesa)
        ctx.client_enables.add(_client_cap(ctx, cap, "glEnable"))
    else:
        ctx.state.enables[key] = True
        if key == E.GL_COLOR_MATERIAL:
            _track_color_material(ctx)


@_recorded
def glDisable(ctx, cap):
    key = _cap_key(ctx, cap, "glDisable")
    if key is None:
        ctx.client_enables.discard(_client_cap(ctx, cap, "glDisable"))
    else:
        if key == E.GL_COLOR_MATERIAL and ctx.state.enabled(E.GL_COLOR_MATERIAL):
            _track_color_material(ctx)  # the tracked properties keep the last colour
        ctx.state.enables[key] = False


def _track_color_material(ctx):
    """Copy the current colour into the material properties GL_COLOR_MATERIAL tracks.

    GL's materials follow the current colour while tracking is on and keep the last one after
    (Mesa's _mesa_update_color_material): done when tracking starts, stops or changes target,
    and before glGetMaterial reads it; the shaders track per vertex in between.
    """
    state = ctx.state
    mode = state.color_material_mode
    names = ("ambient", "diffuse") if mode == E.GL_AMBIENT_AND_DIFFUSE else (_MATERIAL_VECTOR[mode],)
    faces = {E.GL_FRONT: (state.front_material,), E.GL_BACK: (state.back_material,),
             E.GL_FRONT_AND_BACK: (state.front_material, state.back_material)}[state.color_material_face]
    for material in faces:
        for name in names:
            setattr(material, name, tuple(state.color))


@_entry_zero
def glIsEnabled(cap):
    ctx = current()
    _outside_begin(ctx, "glIsEnabled")
    if int(cap) in _CLIENT_CAPS:
        return E.GL_TRUE if int(cap) in ctx.client_enabled() else E.GL_FALSE
    key = _cap_key(ctx, cap, "glIsEnabled")
    return E.GL_TRUE if ctx.state.enabled(*(key if isinstance(key, tuple) else (key,))) else E.GL_FALSE


# -- matrices -----------------------------------------------------------------------------
def _stack(ctx):
    state = ctx.state
    mode = state.matrix_mode
    if mode == E.GL_MODELVIEW:
        return state.modelview
    if mode == E.GL_PROJECTION:
        return state.projection
    return state.texture_matrices[state.active_texture]


@_recorded
def glMatrixMode(ctx, mode):
    ctx.state.matrix_mode = _enum(mode, (E.GL_MODELVIEW, E.GL_PROJECTION, E.GL_TEXTURE), "glMatrixMode")


@_recorded
def glLoadIdentity(ctx):
    _stack(ctx).top = np.eye(4)


@_recorded
def _load_matrix(ctx, m):
    _stack(ctx).top = m


@_recorded
def _mult_matrix(ctx, m):
    stack = _stack(ctx)
    stack.top = stack.top @ m


def glLoadMatrixf(m):
    _load_matrix(M.from_gl(np.asarray(m, dtype=np.float32)))


def glLoadMatrixd(m):
    _load_matrix(M.from_gl(m))


def glMultMatrixf(m):
    _mult_matrix(M.from_gl(np.asarray(m, dtype=np.float32)))


def glMultMatrixd(m):
    _mult_matrix(M.from_gl(m))


glLoadMatrix, glMultMatrix = glLoadMatrixd, glMultMatrixd


@_recorded
def glPushMatrix(ctx):
    stack = _stack(ctx)
    if stack.depth >= stack.max_depth:
        _fail(E.GL_STACK_OVERFLOW, "glPushMatrix", f"the matrix stack is full ({stack.max_depth})")
    stack.push()


@_recorded
def glPopMatrix(ctx):
    stack = _stack(ctx)
    if stack.depth <= 1:
        _fail(E.GL_STACK_UNDERFLOW, "glPopMatrix", "the matrix stack holds only the current matrix")
    stack.pop()


def glTranslatef(x, y, z):
    _mult_matrix(M.translate(float(np.float32(x)), float(np.float32(y)), float(np.float32(z))))


def glTranslated(x, y, z):
    _mult_matrix(M.translate(float(x), float(y), float(z)))


def glScalef(x, y, z):
    _mult_matrix(M.scale(float(np.float32(x)), float(np.float32(y)), float(np.float32(z))))


def glScaled(x, y, z):
    _mult_matrix(M.scale(float(x), float(y), float(z)))


def glRotatef(angle, x, y, z):
    _mult_matrix(M.rotate(float(angle), float(x), float(y), float(z)))


def glRotated(angle, x, y, z):
    _mult_matrix(M.rotate(float(angle), float(x), float(y), float(z)))


glTranslate, glScale, glRotate = glTranslated, glScaled, glRotated


@_recorded
def glFrustum(ctx, left, right, bottom, top, near, far):
    # compiled into a list as is and validated when executed, as Mesa's save_Frustum does
    if near <= 0 or far <= 0 or left == right or bottom == top or near == far:
        _fail(E.GL_INVALID_VALUE, "glFrustum", "needs near, far > 0 and a non-empty box")
    _mult_matrix.apply(ctx, M.frustum(*map(float, (left, right, bottom, top, near, far))))


@_recorded
def glOrtho(ctx, left, right, bottom, top, near, far):
    if left == right or bottom == top or near == far:
        _fail(E.GL_INVALID_VALUE, "glOrtho", "needs a non-empty box")
    _mult_matrix.apply(ctx, M.ortho(*map(float, (left, right, bottom, top, near, far))))


@_recorded
def glViewport(ctx, x, y, width, height):
    if width < 0 or height < 0:
        _fail(E.GL_INVALID_VALUE, "glViewport", "negative width or height")
    limit = 16384
    # Mesa clamps the origin to its viewport bounds range [-32768, 32767] (llvmpipe)
    x, y = (min(max(int(v), -32768), 32767) for v in (x, y))
    ctx.state.viewport = (x, y, min(int(width), limit), min(int(height), limit))


@_recorded
def glDepthRange(ctx, near, far):
    ctx.state.depth_range = (min(max(float(near), 0.0), 1.0), min(max(float(far), 0.0), 1.0))


glDepthRanged = glDepthRange


# -- raster state -------------------------------------------------------------------------
_COMPARE = (E.GL_NEVER, E.GL_LESS, E.GL_EQUAL, E.GL_LEQUAL, E.GL_GREATER, E.GL_NOTEQUAL, E.GL_GEQUAL, E.GL_ALWAYS)
_BLEND_FACTORS = (E.GL_ZERO, E.GL_ONE, E.GL_SRC_COLOR, E.GL_ONE_MINUS_SRC_COLOR, E.GL_DST_COLOR,
                  E.GL_ONE_MINUS_DST_COLOR, E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA, E.GL_DST_ALPHA,
                  E.GL_ONE_MINUS_DST_ALPHA, E.GL_SRC_ALPHA_SATURATE, E.GL_CONSTANT_COLOR,
                  E.GL_ONE_MINUS_CONSTANT_COLOR, E.GL_CONSTANT_ALPHA, E.GL_ONE_MINUS_CONSTANT_ALPHA)
_STENCIL_OPS = (E.GL_KEEP, E.GL_ZERO, E.GL_REPLACE, E.GL_INCR, E.GL_DECR, E.GL_INVERT, E.GL_INCR_WRAP,
                E.GL_DECR_WRAP)
_FACES = (E.GL_FRONT, E.GL_BACK, E.GL_FRONT_AND_BACK)


@_recorded
def glClearColor(ctx, r, g, b, a):
    ctx.state.clear_color = tuple(min(max(float(v), 0.0), 1.0) for v in (r, g, b, a))


@_recorded
def glClearDepth(ctx, depth):
    ctx.state.clear_depth = min(max(float(depth), 0.0), 1.0)


glClearDepthf = glClearDepth


@_recorded
def glClearStencil(ctx, s):
    ctx.state.clear_stencil = int(s)


@_recorded
def glClear(ctx, mask):
    allowed = E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT | E.GL_STENCIL_BUFFER_BIT | E.GL_ACCUM_BUFFER_BIT
    if int(mask) & ~allowed:
        _fail(E.GL_INVALID_VALUE, "glClear", f"unknown bits in mask {int(mask):#x}")
    ctx.renderer.clear(ctx.state, int(mask))


@_recorded
def glDepthFunc(ctx, func):
    ctx.state.depth_func = _enum(func, _COMPARE, "glDepthFunc")


@_recorded
def glDepthMask(ctx, flag):
    ctx.state.depth_mask = bool(flag)


@_recorded
def glColorMask(ctx, r, g, b, a):
    ctx.state.color_mask = (bool(r), bool(g), bool(b), bool(a))


@_recorded
def glBlendFunc(ctx, src, dst):
    ctx.state.blend_func = (_enum(src, _BLEND_FACTORS, "glBlendFunc"), _enum(dst, _BLEND_FACTORS, "glBlendFunc"))


@_recorded
def glAlphaFunc(ctx, func, ref):
    ctx.state.alpha_func = (_enum(func, _COMPARE, "glAlphaFunc"), min(max(float(ref), 0.0), 1.0))


@_recorded
def glCullFace(ctx, mode):
    ctx.state.cull_face_mode = _enum(mode, _FACES, "glCullFace")


@_recorded
def glFrontFace(ctx, mode):
    ctx.state.front_face = _enum(mode, (E.GL_CW, E.GL_CCW), "glFrontFace")


@_recorded
def glScissor(ctx, x, y, width, height):
    if width < 0 or height < 0:
        _fail(E.GL_INVALID_VALUE, "glScissor", "negative width or height")
    ctx.state.scissor_box = (int(x), int(y), int(width), int(height))


@_recorded
def glStencilFunc(ctx, func, ref, mask):
    ref = min(max(int(ref), 0), 255)  # GL clamps ref to [0, 2^stencil_bits - 1]
    ctx.state.stencil_func = (_enum(func, _COMPARE, "glStencilFunc"), ref, int(mask) & 0xFFFFFFFF)


@_recorded
def glStencilOp(ctx, sfail, dpfail, dppass):
    ctx.state.stencil_op = tuple(_enum(v, _STENCIL_OPS, "glStencilOp") for v in (sfail, dpfail, dppass))


@_recorded
def glStencilMask(ctx, mask):
    ctx.state.stencil_writemask = int(mask) & 0xFFFFFFFF


@_recorded
def glShadeModel(ctx, mode):
    ctx.state.shade_model = _enum(mode, (E.GL_FLAT, E.GL_SMOOTH), "glShadeModel")


@_recorded
def glPolygonMode(ctx, face, mode):
    face = _enum(face, _FACES, "glPolygonMode", "face")
    mode = _enum(mode, (E.GL_POINT, E.GL_LINE, E.GL_FILL), "glPolygonMode", "mode")
    front, back = ctx.state.polygon_mode
    ctx.state.polygon_mode = (mode if face != E.GL_BACK else front, mode if face != E.GL_FRONT else back)


@_recorded
def glPolygonOffset(ctx, factor, units):
    ctx.state.polygon_offset = (float(factor), float(units))


@_recorded
def glLineWidth(ctx, width):
    if width <= 0:
        _fail(E.GL_INVALID_VALUE, "glLineWidth", "width must be positive")
    ctx.state.line_width = float(width)


@_recorded
def glPointSize(ctx, size):
    if size <= 0:
        _fail(E.GL_INVALID_VALUE, "glPointSize", "size must be positive")
    ctx.state.point_size = float(size)


_FOG_MODES = (E.GL_LINEAR, E.GL_EXP, E.GL_EXP2)


@_recorded
def _fog(ctx, pname, params):
    state = ctx.state
    if pname == E.GL_FOG_MODE:
        state.fog_mode = _enum(params[0], _FOG_MODES, "glFog", "fog mode")
    elif pname == E.GL_FOG_DENSITY:
        if params[0] < 0:
            _fail(E.GL_INVALID_VALUE, "glFog", "negative fog density")
        state.fog_density = params[0]
    elif pname == E.GL_FOG_START:
        state.fog_start = params[0]
    elif pname == E.GL_FOG_END:
        state.fog_end = params[0]
    elif pname == E.GL_FOG_COLOR:
        if len(params) < 4:
            raise TypeError("glFog(GL_FOG_COLOR) needs 4 values")
        state.fog_color = tuple(min(max(v, 0.0), 1.0) for v in params[:4])
    elif pname in (E.GL_FOG_INDEX, E.GL_FOG_COORD_SRC):
        pass  # colour-index fog and fog coordinates are not modelled; accepted as GL does
    else:
        _fail(E.GL_INVALID_ENUM, "glFog", f"{int(pname):#x} is not a fog parameter")


def glFogf(pname, param):
    _fog(int(pname), (float(param), 0.0, 0.0, 0.0))  # padded as Mesa's _mesa_Fogf


def glFogfv(pname, params):
    _fog(int(pname), _scalar_or_vector(params))


glFogi, glFog, glFogv = glFogf, glFogfv, glFogfv  # Mesa's _mesa_Fogi goes through Fogfv: no colour conversion


def _int_to_float(values):
    """Integer colour components as Mesa's INT_TO_FLOAT: (2c + 1) / (2^32 - 1)."""
    return tuple((2.0 * v + 1.0) / 4294967295.0 for v in values)


def glFogiv(pname, params):
    values = _scalar_or_vector(params)
    _fog(int(pname), _int_to_float(values) if int(pname) == E.GL_FOG_COLOR else values)


_HINT_TARGETS = (E.GL_PERSPECTIVE_CORRECTION_HINT, E.GL_POINT_SMOOTH_HINT, E.GL_LINE_SMOOTH_HINT,
                 E.GL_POLYGON_SMOOTH_HINT, E.GL_FOG_HINT, E.GL_GENERATE_MIPMAP_HINT,
                 E.GL_TEXTURE_COMPRESSION_HINT, E.GL_FRAGMENT_SHADER_DERIVATIVE_HINT, GLENV_TEXGEN_HINT)


@_recorded
def glHint(ctx, target, mode):
    target = _enum(target, _HINT_TARGETS, "glHint", "hint target")
    ctx.state.hints[target] = _enum(mode, (E.GL_FASTEST, E.GL_NICEST, E.GL_DONT_CARE), "glHint", "hint mode")


@_recorded
def glPushAttrib(ctx, mask):
    if len(ctx.state.attrib_stack) >= MAX_ATTRIB_DEPTH:
        _fail(E.GL_STACK_OVERFLOW, "glPushAttrib", f"the attribute stack is full ({MAX_ATTRIB_DEPTH})")
    # GL_TEXTURE_BIT also saves the parameters of every bound texture object
    textures = ctx.textures.bound_parameters(ctx.state) if int(mask) & E.GL_TEXTURE_BIT else None
    push_attrib(ctx.state, int(mask), textures)


@_recorded
def glPopAttrib(ctx):
    if not ctx.state.attrib_stack:
        _fail(E.GL_STACK_UNDERFLOW, "glPopAttrib", "the attribute stack is empty")
    textures = pop_attrib(ctx.state)
    if textures is not None:
        ctx.textures.restore_parameters(textures)


@_entry
def glFinish():
    ctx = current()
    _outside_begin(ctx, "glFinish")
    ctx.raw.glFinish()


@_entry
def glFlush():
    ctx = current()
    _outside_begin(ctx, "glFlush")
    ctx.raw.glFlush()


def glGetError():
    ctx = current()
    if ctx.immediate is not None and (ctx.compiler is None or ctx.compiler.executes):
        # Mesa's ASSERT_OUTSIDE_BEGIN_END_WITH_RETVAL: the call itself is the error, kept for later
        # (a glBegin compiled under GL_COMPILE only is not an executing one)
        if ctx.gl_error == E.GL_NO_ERROR:
            ctx.gl_error = E.GL_INVALID_OPERATION
        return E.GL_NO_ERROR
    code, ctx.gl_error = ctx.gl_error, E.GL_NO_ERROR
    return code


_STRINGS = {E.GL_VENDOR: b"glenv", E.GL_RENDERER: None, E.GL_VERSION: b"1.5 glenv",
            E.GL_EXTENSIONS: b"GL_ARB_texture_cube_map GL_ARB_multitexture GL_EXT_texture_env_add "
                             b"GL_ARB_texture_env_combine GL_ARB_texture_mirrored_repeat GL_SGIS_generate_mipmap",
            E.GL_SHADING_LANGUAGE_VERSION: b"1.10"}


@_entry
def glGetString(name):
    ctx = current()
    _outside_begin(ctx, "glGetString")
    name = _enum(name, _STRINGS, "glGetString")
    if name == E.GL_RENDERER:
        return f"glenv on {ctx.mgl.info['GL_RENDERER']}".encode()
    return _STRINGS[name]


# -- current vertex attributes and immediate mode -------------------------------------------
_PRIMITIVES = (E.GL_POINTS, E.GL_LINES, E.GL_LINE_LOOP, E.GL_LINE_STRIP, E.GL_TRIANGLES, E.GL_TRIANGLE_STRIP,
               E.GL_TRIANGLE_FAN, E.GL_QUADS, E.GL_QUAD_STRIP, E.GL_POLYGON)


@_entry
def glBegin(mode):
    ctx = current()
    if ctx.immediate is not None:
        _compile_fail(ctx, E.GL_INVALID_OPERATION, "glBegin", "glBegin inside glBegin/glEnd")
    if int(mode) not in _PRIMITIVES:
        _compile_fail(ctx, E.GL_INVALID_ENUM, "glBegin", f"{int(mode):#x} is not a valid primitive mode")
    ctx.immediate = Immediate(int(mode))


def _compile_fail(ctx, code, function, message):
    """An error found while compiling a list (Mesa's _mesa_compile_error): it is stored in the
    list and raised each time the list runs, and raised now too unless under GL_COMPILE."""
    compiler = ctx.compiler
    if compiler is not None:
        compiler.list.add((_deferred_error, (code, function, message)))
        if not compiler.executes:
            raise _Silenced()
    _fail(code, function, message)


def _deferred_error(ctx, code, function, message):
    _fail(code, function, message)


@_entry
def glEnd():
    ctx = current()
    immediate = ctx.immediate
    if immediate is None:
        if ctx.compiler is not None:  # Mesa compiles the glEnd; it fails where the list runs
            ctx.compiler.list.add((_deferred_error, (E.GL_INVALID_OPERATION, "glEnd", "glEnd without glBegin")))
            if not ctx.compiler.executes:
                return
        _fail(E.GL_INVALID_OPERATION, "glEnd", "glEnd without glBegin")
    ctx.immediate = None
    normal = ctx.state.normal
    ctx.state.normal = (float(normal[0]), float(normal[1]), float(normal[2]))  # glNormal3f stored it raw
    if immediate.vertices:
        _submit(ctx, immediate.to_batch(MAX_TEXTURE_UNITS), immediate.mode)
        if ctx.compiler is not None:
            state = ctx.state
            _record_current(ctx, state.color, state.normal, state.texcoords)


def _record_current(ctx, color, normal, texcoords):
    """After a list's glEnd, the attributes it set stay current (GL semantics)."""
    ctx.compiler.list.add((_set_current.apply, (color, normal, tuple(texcoords))))


@_recorded
def _set_current(ctx, color, normal, texcoords):
    state = ctx.state
    if not math.isnan(color[0]):
        state.color = color
    if not math.isnan(normal[0]):
        state.normal = normal
    state.texcoords = [old if math.isnan(new[0]) else new for old, new in zip(state.texcoords, texcoords)]


_set_current.apply.sets_current = True  # lists.DisplayList merges these ops


def _submit(ctx, batch, mode=None):
    """Draw a batch now, or compile it into the list being built (and draw it if executing).

    `mode`: the GL primitive when it came from glBegin or glDrawArrays. Mesa's display lists
    replay GL_QUADS as indexed triangles, split (v0,v1,v3),(v1,v2,v3) like glDrawElements,
    while GL_COMPILE_AND_EXECUTE draws them now as immediate mode does, (v0,v1,v2),(v0,v2,v3).
    """
    if batch.empty:
        return
    compiler = ctx.compiler
    if compiler is None:
        ctx.renderer.draw(ctx.state, batch)
        batch.release()
        return
    recorded = batch
    if mode == E.GL_QUADS:
        recorded = Batch.from_primitive(mode, batch.positions, batch.normals, batch.colors, batch.texcoords,
                                        indexed=True)
    op = DrawOp(recorded)
    if compiler.executes:
        now = op if recorded is batch else DrawOp(batch)
        compiler.swap_current(ctx.state)
        try:
            ctx.renderer.draw(ctx.state, now.batch_for(ctx.state))
        finally:
            compiler.swap_current(ctx.state)
            if now is not op:
                now.release()
    compiler.list.add(op)


def _attribute_recorder(ctx, name, value):
    """Outside glBegin/glEnd while compiling, an attribute change is a list command too."""
    if ctx.immediate is not None:
        return  # inside glBegin/glEnd the batch itself captures it
    args = (value if name == "color" else INHERIT_COLOR, value if name == "normal" else INHERIT_NORMAL,
            tuple(ctx.state.texcoords) if name == "texcoord" else (INHERIT_TEXCOORD,) * MAX_TEXTURE_UNITS)
    compiler = ctx.compiler
    compiler.list.add((_set_current.apply, args))
    if compiler.executes:
        compiler.swap_current(ctx.state)
        _set_current.apply(ctx, *args)
        compiler.swap_current(ctx.state)


# The per-vertex entry points are the immediate-mode hot path: the current context comes
# straight from the thread-local (current() only when there is none, to raise ContextError),
# and Immediate.add is inlined. Numbers are checked when glEnd converts them.
def glVertex4f(x, y, z, w):
    try:
        ctx = _local.context
        immediate = ctx.immediate
    except AttributeError:
        immediate = current().immediate
    if immediate is not None:
        immediate.add(ctx.state, x, y, z, w)


def glVertex3f(x, y, z):
    try:
        ctx = _local.context
        immediate = ctx.immediate
    except AttributeError:
        immediate = current().immediate
    if immediate is not None:
        s = ctx.state
        immediate.vertices.extend((x, y, z, 1.0))
        normals = immediate.normals
        normals.extend(s.normal)
        if s.color is not immediate.color:
            immediate.color = s.color
            immediate.color_runs.append((len(normals) // 3 - 1, s.color))
        if s.texcoords is not immediate.texcoords:
            immediate.texcoords = s.texcoords
            immediate.texcoord_runs.append((len(normals) // 3 - 1, tuple(s.texcoords)))


def glVertex2f(x, y):
    glVertex4f(x, y, 0.0, 1.0)


def glVertex2fv(v):
    glVertex4f(v[0], v[1], 0.0, 1.0)


def glVertex3fv(v):
    glVertex3f(v[0], v[1], v[2])


def glVertex4fv(v):
    glVertex4f(v[0], v[1], v[2], v[3])


def glVertex(*args):
    v = args[0] if len(args) == 1 else args
    n = len(v)
    glVertex4f(v[0], v[1], v[2] if n > 2 else 0.0, v[3] if n > 3 else 1.0)


glVertex2d = glVertex2i = glVertex2s = glVertex2f
glVertex3d = glVertex3i = glVertex3s = glVertex3f
glVertex4d = glVertex4i = glVertex4s = glVertex4f
glVertex2dv = glVertex2iv = glVertex2sv = glVertex2fv
glVertex3dv = glVertex3iv = glVertex3sv = glVertex3fv
glVertex4dv = glVertex4iv = glVertex4sv = glVertex4fv


def glRectf(x1, y1, x2, y2):
    """A rectangle in z = 0, drawn as Mesa's vbo_exec_Rectf does: one GL_QUADS quad."""
    glBegin(E.GL_QUADS)
    glVertex4f(x1, y1, 0.0, 1.0)
    glVertex4f(x2, y1, 0.0, 1.0)
    glVertex4f(x2, y2, 0.0, 1.0)
    glVertex4f(x1, y2, 0.0, 1.0)
    glEnd()


def glRectfv(v1, v2):
    glRectf(v1[0], v1[1], v2[0], v2[1])


glRectd = glRecti = glRects = glRect = glRectf
glRectdv = glRectiv = glRectsv = glRectfv


def glNormal3f(x, y, z):
    try:
        ctx = _local.context
        if ctx.immediate is not None:
            # inside glBegin/glEnd (the hot path) glEnd's conversion checks the numbers
            ctx.state.normal = (x, y, z)
            return
        ctx.state.normal = (x + 0.0, y + 0.0, z + 0.0)  # floats (TypeError for non-numbers), cheaper than float()
    except AttributeError:
        current().state  # raises ContextError
    if ctx.compiler is not None:
        _attribute_recorder(ctx, "normal", ctx.state.normal)


def glNormal3fv(v):
    glNormal3f(v[0], v[1], v[2])


def glNormal(*args):
    v = args[0] if len(args) == 1 else args
    glNormal3f(v[0], v[1], v[2])


glNormal3d = glNormal3f
glNormal3dv = glNormal3fv


# Integer attributes are normalized as Mesa's vbo does it: signed (2c + 1) / (2^n - 1)
# (BYTE_TO_FLOAT, SHORT_TO_FLOAT, INT_TO_FLOAT), unsigned c / (2^n - 1).
def _signed(bits):
    scale = 1.0 / (2.0 ** bits - 1.0)
    return lambda c: (2.0 * c + 1.0) * scale


def _unsigned(bits):
    scale = 1.0 / (2.0 ** bits - 1.0)
    return lambda c: c * scale


_BYTE, _SHORT, _INT = _signed(8), _signed(16), _signed(32)
_UBYTE, _USHORT, _UINT = _unsigned(8), _unsigned(16), _unsigned(32)


def _integer_normal(convert):
    def normal(x, y, z):
        glNormal3f(convert(x), convert(y), convert(z))

    def normal_v(v):
        glNormal3f(convert(v[0]), convert(v[1]), convert(v[2]))
    return normal, normal_v


glNormal3b, glNormal3bv = _integer_normal(_BYTE)
glNormal3s, glNormal3sv = _integer_normal(_SHORT)
glNormal3i, glNormal3iv = _integer_normal(_INT)


def glColor4f(r, g, b, a):
    ctx = current()
    ctx.state.color = (float(r), float(g), float(b), float(a))
    if ctx.compiler is not None:
        _attribute_recorder(ctx, "color", ctx.state.color)


def glColor3f(r, g, b):
    glColor4f(r, g, b, 1.0)


def glColor3fv(v):
    glColor4f(v[0], v[1], v[2], 1.0)


def glColor4fv(v):
    glColor4f(v[0], v[1], v[2], v[3])


def glColor3ub(r, g, b):
    glColor4f(r / 255.0, g / 255.0, b / 255.0, 1.0)


def glColor4ub(r, g, b, a):
    glColor4f(r / 255.0, g / 255.0, b / 255.0, a / 255.0)


def glColor3ubv(v):
    glColor3ub(v[0], v[1], v[2])


def glColor4ubv(v):
    glColor4ub(v[0], v[1], v[2], v[3])


def glColor(*args):
    v = args[0] if len(args) == 1 else args
    glColor4f(v[0], v[1], v[2], v[3] if len(v) > 3 else 1.0)


glColor3d = glColor3f
glColor4d = glColor4f
glColor3dv = glColor3fv
glColor4dv = glColor4fv


def _integer_color(convert):
    def color3(r, g, b):
        glColor4f(convert(r), convert(g), convert(b), 1.0)

    def color4(r, g, b, a):
        glColor4f(convert(r), convert(g), convert(b), convert(a))

    def color3v(v):
        glColor4f(convert(v[0]), convert(v[1]), convert(v[2]), 1.0)

    def color4v(v):
        glColor4f(convert(v[0]), convert(v[1]), convert(v[2]), convert(v[3]))
    return color3, color4, color3v, color4v


glColor3b, glColor4b, glColor3bv, glColor4bv = _integer_color(_BYTE)
glColor3s, glColor4s, glColor3sv, glColor4sv = _integer_color(_SHORT)
glColor3i, glColor4i, glColor3iv, glColor4iv = _integer_color(_INT)
glColor3us, glColor4us, glColor3usv, glColor4usv = _integer_color(_USHORT)
glColor3ui, glColor4ui, glColor3uiv, glColor4uiv = _integer_color(_UINT)


def _texcoord(unit, s, t, r, q):
    ctx = current()
    texcoords = list(ctx.state.texcoords)
    texcoords[unit] = (float(s), float(t), float(r), float(q))
    ctx.state.texcoords = texcoords
    if ctx.compiler is not None:
        _attribute_recorder(ctx, "texcoord", None)


def glTexCoord1f(s):
    _texcoord(0, s, 0.0, 0.0, 1.0)


def glTexCoord2f(s, t):
    _texcoord(0, s, t, 0.0, 1.0)


def glTexCoord3f(s, t, r):
    _texcoord(0, s, t, r, 1.0)


def glTexCoord4f(s, t, r, q):
    _texcoord(0, s, t, r, q)


def glTexCoord(*args):
    v = args[0] if len(args) == 1 and not isinstance(args[0], (int, float)) else args
    v = list(v) + [0.0] * (3 - len(v))
    _texcoord(0, v[0], v[1], v[2], v[3] if len(v) > 3 else 1.0)


def glTexCoord1fv(v):
    glTexCoord1f(v[0])


def glTexCoord2fv(v):
    glTexCoord2f(v[0], v[1])


def glTexCoord3fv(v):
    glTexCoord3f(v[0], v[1], v[2])


def glTexCoord4fv(v):
    glTexCoord4f(v[0], v[1], v[2], v[3])


glTexCoord1d = glTexCoord1i = glTexCoord1s = glTexCoord1f
glTexCoord2d = glTexCoord2i = glTexCoord2s = glTexCoord2f
glTexCoord3d = glTexCoord3i = glTexCoord3s = glTexCoord3f
glTexCoord4d = glTexCoord4i = glTexCoord4s = glTexCoord4f
glTexCoord1dv = glTexCoord1fv
glTexCoord2dv = glTexCoord2iv = glTexCoord2fv
glTexCoord3dv = glTexCoord3iv = glTexCoord3fv
glTexCoord4dv = glTexCoord4iv = glTexCoord4fv


def _unit_of(target, function):
    unit = int(target) - E.GL_TEXTURE0
    if not 0 <= unit < MAX_TEXTURE_UNITS:
        _fail(E.GL_INVALID_ENUM, function, f"{int(target):#x} is not a texture unit")
    return unit


@_entry
def glMultiTexCoord4f(target, s, t, r, q):
    # Mesa does not validate the target (no error, as in vbo_exec_MultiTexCoord*): the unit is
    # its low 3 bits; units glenv does not have are ignored
    unit = int(target) & 0x7
    if unit < MAX_TEXTURE_UNITS:
        _texcoord(unit, s, t, r, q)


def glMultiTexCoord1f(target, s):
    glMultiTexCoord4f(target, s, 0.0, 0.0, 1.0)


def glMultiTexCoord2f(target, s, t):
    glMultiTexCoord4f(target, s, t, 0.0, 1.0)


def glMultiTexCoord3f(target, s, t, r):
    glMultiTexCoord4f(target, s, t, r, 1.0)


def glMultiTexCoord2fv(target, v):
    glMultiTexCoord4f(target, v[0], v[1], 0.0, 1.0)


def glMultiTexCoord3fv(target, v):
    glMultiTexCoord4f(target, v[0], v[1], v[2], 1.0)


def glMultiTexCoord4fv(target, v):
    glMultiTexCoord4f(target, v[0], v[1], v[2], v[3])


glMultiTexCoord1d = glMultiTexCoord1f
glMultiTexCoord2d = glMultiTexCoord2f
glMultiTexCoord3d = glMultiTexCoord3f
glMultiTexCoord4d = glMultiTexCoord4f
glMultiTexCoord2dv = glMultiTexCoord2fv
glMultiTexCoord3dv = glMultiTexCoord3fv
glMultiTexCoord4dv = glMultiTexCoord4fv


@_recorded
def glActiveTexture(ctx, texture):
    ctx.state.active_texture = _unit_of(texture, "glActiveTexture")


@_entry
def glClientActiveTexture(texture):
    ctx = current()
    _outside_begin(ctx, "glClientActiveTexture")
    ctx.state.client_active_texture = _unit_of(texture, "glClientActiveTexture")


# -- lighting -----------------------------------------------------------------------------
_LIGHT_VECTOR = {E.GL_AMBIENT: 4, E.GL_DIFFUSE: 4, E.GL_SPECULAR: 4, E.GL_POSITION: 4, E.GL_SPOT_DIRECTION: 3}
_LIGHT_SCALAR = (E.GL_SPOT_EXPONENT, E.GL_SPOT_CUTOFF, E.GL_CONSTANT_ATTENUATION, E.GL_LINEAR_ATTENUATION,
                 E.GL_QUADRATIC_ATTENUATION)


@_recorded
def _light(ctx, light, pname, params):
    index = int(light) - E.GL_LIGHT0
    if not 0 <= index < MAX_LIGHTS:
        _fail(E.GL_INVALID_ENUM, "glLight", f"{int(light):#x} is not a light")
    pname = int(pname)
    if pname not in _LIGHT_VECTOR and pname not in _LIGHT_SCALAR:
        _fail(E.GL_INVALID_ENUM, "glLight", f"{pname:#x} is not a light parameter")
    count = _LIGHT_VECTOR.get(pname, 1)
    if len(params) < count:
        raise TypeError(f"glLight({pname:#x}) needs {count} values")
    value = params[0]
    if pname == E.GL_SPOT_EXPONENT and not 0 <= value <= 128:
        _fail(E.GL_INVALID_VALUE, "glLight", "GL_SPOT_EXPONENT must be in [0, 128]")
    if pname == E.GL_SPOT_CUTOFF and not (0 <= value <= 90 or value == 180):
        _fail(E.GL_INVALID_VALUE, "glLight", "GL_SPOT_CUTOFF must be in [0, 90] or 180")
    if pname in (E.GL_CONSTANT_ATTENUATION, E.GL_LINEAR_ATTENUATION, E.GL_QUADRATIC_ATTENUATION) and value < 0:
        _fail(E.GL_INVALID_VALUE, "glLight", "attenuation must not be negative")
    target = ctx.state.lights[index]
    if pname == E.GL_POSITION:
        # transformed by the modelview in force now, as GL does at call time
        target.position = tuple(float(v) for v in ctx.state.modelview.top @ np.asarray(params[:4]))
    elif pname == E.GL_SPOT_DIRECTION:
        target.spot_direction = tuple(float(v) for v in ctx.state.modelview.top[:3, :3] @ np.asarray(params[:3]))
    elif pname in _LIGHT_VECTOR:
        setattr(target, {E.GL_AMBIENT: "ambient", E.GL_DIFFUSE: "diffuse", E.GL_SPECULAR: "specular"}[pname],
                tuple(params[:4]))
    elif pname == E.GL_SPOT_EXPONENT:
        target.spot_exponent = value
    elif pname == E.GL_SPOT_CUTOFF:
        target.spot_cutoff = value
    else:
        k = list(target.attenuation)
        k[(E.GL_CONSTANT_ATTENUATION, E.GL_LINEAR_ATTENUATION, E.GL_QUADRATIC_ATTENUATION).index(pname)] = value
        target.attenuation = tuple(k)


def glLightf(light, pname, param):
    # Mesa's _mesa_Lightf: the value padded to four with zeros, so vector pnames are accepted too
    _light(light, pname, (float(param), 0.0, 0.0, 0.0))


def glLightfv(light, pname, params):
    _light(light, pname, _scalar_or_vector(params))


def glLightiv(light, pname, params):
    values = _scalar_or_vector(params)
    if int(pname) in (E.GL_AMBIENT, E.GL_DIFFUSE, E.GL_SPECULAR):
        values = _int_to_float(values)  # integer colours map [-2^31, 2^31) to [-1, 1]
    _light(light, pname, values)


def glLighti(light, pname, param):
    glLightiv(light, pname, (int(param), 0, 0, 0))  # Mesa's _mesa_Lighti: through Lightiv


def glLight(light, pname, params):
    if isinstance(params, (int, float, np.number)):
        glLightf(light, pname, params)
    else:
        glLightfv(light, pname, params)


_MATERIAL_VECTOR = {E.GL_AMBIENT: "ambient", E.GL_DIFFUSE: "diffuse", E.GL_SPECULAR: "specular",
                    E.GL_EMISSION: "emission"}


def _recorded_anywhere(fn):
    """_recorded for the commands GL allows between glBegin and glEnd too (glMaterial)."""
    return _recorded(fn, inside_begin=True)


@_recorded_anywhere
def _material(ctx, face, pname, params):
    # Between glBegin and glEnd GL changes the material per vertex; glenv applies the change
    # to the whole primitive (the batch is drawn at glEnd with the material then current).
    face = _enum(face, _FACES, "glMaterial", "face")
    pname = int(pname)
    if pname not in _MATERIAL_VECTOR and pname not in (E.GL_SHININESS, E.GL_AMBIENT_AND_DIFFUSE,
                                                       E.GL_COLOR_INDEXES):
        _fail(E.GL_INVALID_ENUM, "glMaterial", f"{pname:#x} is not a material parameter")
    if pname == E.GL_SHININESS and not 0 <= params[0] <= 128:
        _fail(E.GL_INVALID_VALUE, "glMaterial", "GL_SHININESS must be in [0, 128]")
    if pname != E.GL_SHININESS and pname != E.GL_COLOR_INDEXES and len(params) < 4:
        raise TypeError("glMaterial colours need 4 values")
    state = ctx.state
    targets = {E.GL_FRONT: (state.front_material,), E.GL_BACK: (state.back_material,),
               E.GL_FRONT_AND_BACK: (state.front_material, state.back_material)}[face]
    for material in targets:
        if pname == E.GL_SHININESS:
            material.shininess = params[0]
        elif pname == E.GL_AMBIENT_AND_DIFFUSE:
            material.ambient = material.diffuse = tuple(params[:4])
        elif pname in _MATERIAL_VECTOR:
            setattr(material, _MATERIAL_VECTOR[pname], tuple(params[:4]))


def glMaterialf(face, pname, param):
    # vector pnames read (param, 0, 0, 0): glenv's pick (Mesa reads past the one value)
    _material(face, pname, (float(param), 0.0, 0.0, 0.0))


def glMaterialfv(face, pname, params):
    _material(face, pname, _scalar_or_vector(params))


glMateriali = glMaterialf


def glMaterialiv(face, pname, params):
    values = _scalar_or_vector(params)
    if int(pname) in (E.GL_AMBIENT, E.GL_DIFFUSE, E.GL_SPECULAR, E.GL_EMISSION, E.GL_AMBIENT_AND_DIFFUSE):
        values = _int_to_float(values)
    _material(face, pname, values)


def glMaterial(face, pname, params):
    if isinstance(params, (int, float, np.number)):
        glMaterialf(face, pname, params)
    else:
        glMaterialfv(face, pname, params)


@_recorded
def _light_model(ctx, pname, params):
    state = ctx.state
    if pname == E.GL_LIGHT_MODEL_AMBIENT:
        if len(params) < 4:
            raise TypeError("GL_LIGHT_MODEL_AMBIENT needs 4 values")
        state.light_model_ambient = tuple(params[:4])
    elif pname == E.GL_LIGHT_MODEL_LOCAL_VIEWER:
        state.light_model_local_viewer = params[0] != 0.0
    elif pname == E.GL_LIGHT_MODEL_TWO_SIDE:
        state.light_model_two_side = params[0] != 0.0
    elif pname == E.GL_LIGHT_MODEL_COLOR_CONTROL:
        _enum(params[0], (E.GL_SINGLE_COLOR, E.GL_SEPARATE_SPECULAR_COLOR), "glLightModel")
    else:
        _fail(E.GL_INVALID_ENUM, "glLightModel", f"{int(pname):#x} is not a light model parameter")


def glLightModelf(pname, param):
    _light_model(int(pname), (float(param), 0.0, 0.0, 0.0))  # padded as Mesa's _mesa_LightModelf


def glLightModelfv(pname, params):
    _light_model(int(pname), _scalar_or_vector(params))


def glLightModeli(pname, param):
    glLightModeliv(pname, (int(param), 0, 0, 0))  # Mesa's _mesa_LightModeli: through LightModeliv


def glLightModeliv(pname, params):
    values = _scalar_or_vector(params)
    _light_model(int(pname), _int_to_float(values) if int(pname) == E.GL_LIGHT_MODEL_AMBIENT else values)


def glLightModel(pname, params):
    if isinstance(params, (int, float, np.number)):
        glLightModelf(pname, params)
    else:
        glLightModelfv(pname, params)


@_recorded
def glColorMaterial(ctx, face, mode):
    face = _enum(face, _FACES, "glColorMaterial", "face")
    mode = _enum(mode, (E.GL_EMISSION, E.GL_AMBIENT, E.GL_DIFFUSE, E.GL_SPECULAR, E.GL_AMBIENT_AND_DIFFUSE),
                 "glColorMaterial", "mode")
    tracking = ctx.state.enabled(E.GL_COLOR_MATERIAL)
    if tracking:
        _track_color_material(ctx)  # the properties tracked so far keep the last colour
    ctx.state.color_material_face, ctx.state.color_material_mode = face, mode
    if tracking:
        _track_color_material(ctx)


# -- client arrays ------------------------------------------------------------------------
_CLIENT_CAPS = {E.GL_VERTEX_ARRAY: "vertex", E.GL_NORMAL_ARRAY: "normal", E.GL_COLOR_ARRAY: "color",
                E.GL_TEXTURE_COORD_ARRAY: "texcoord", E.GL_INDEX_ARRAY: "index", E.GL_EDGE_FLAG_ARRAY: "edge"}
_TYPES = {E.GL_BYTE: np.int8, E.GL_UNSIGNED_BYTE: np.uint8, E.GL_SHORT: np.int16, E.GL_UNSIGNED_SHORT: np.uint16,
          E.GL_INT: np.int32, E.GL_UNSIGNED_INT: np.uint32, E.GL_FLOAT: np.float32, E.GL_DOUBLE: np.float64}


class ClientArray:
    """A glXxxPointer: data converted to an (n, size) float array when drawn."""

    __slots__ = ("size", "dtype", "stride", "data")

    def __init__(self, size, dtype, stride, data):
        self.size, self.dtype, self.stride, self.data = size, dtype, stride, data

    def rows(self, normalized=False):
        itemsize = np.dtype(self.dtype).itemsize
        raw = _as_bytes(self.data, self.dtype)
        stride = self.stride or self.size * itemsize
        count = (len(raw) - self.size * itemsize) // stride + 1 if len(raw) >= self.size * itemsize else 0
        view = np.lib.stride_tricks.as_strided(np.frombuffer(raw, dtype=np.uint8), (count, self.size * itemsize),
                                               (stride, 1))
        values = np.ascontiguousarray(view).view(self.dtype).reshape(count, self.size).astype(np.float64)
        if normalized and np.issubdtype(self.dtype, np.integer):
            values /= np.iinfo(self.dtype).max
        return values


def _as_bytes(data, dtype):
    if isinstance(data, (bytes, bytearray, memoryview)):
        return bytes(data)
    if isinstance(data, ctypes.Array):
        return bytes(memoryview(data).cast("B"))
    array = np.asarray(data)
    if array.dtype != dtype and not (array.dtype.kind == "V"):
        array = array.astype(dtype)
    return np.ascontiguousarray(array).tobytes()


def _pointer(kind, size, type_, stride, data, function, sizes, types):
    ctx = current()
    _outside_begin(ctx, function)
    # Mesa's order (validate_array, then validate_array_format): stride, type, size
    if int(stride) < 0:
        _fail(E.GL_INVALID_VALUE, function, "negative stride")
    dtype = _TYPES.get(int(type_))
    if dtype is None or int(type_) not in types:
        _fail(E.GL_INVALID_ENUM, function, f"{int(type_):#x} is not a valid type")
    if int(size) not in sizes:
        _fail(E.GL_INVALID_VALUE, function, f"size {size} is not one of {sizes}")
    key = kind if kind != "texcoord" else ("texcoord", ctx.state.client_active_texture)
    ctx.client_arrays[key] = ClientArray(int(size), dtype, int(stride), data)


_FLOATISH = (E.GL_SHORT, E.GL_INT, E.GL_FLOAT, E.GL_DOUBLE)


@_entry
def glVertexPointer(size, type, stride, pointer):
    _pointer("vertex", size, type, stride, pointer, "glVertexPointer", (2, 3, 4), _FLOATISH)


@_entry
def glNormalPointer(type, stride, pointer):
    _pointer("normal", 3, type, stride, pointer, "glNormalPointer", (3,), (E.GL_BYTE,) + _FLOATISH)


@_entry
def glColorPointer(size, type, stride, pointer):
    _pointer("color", size, type, stride, pointer, "glColorPointer", (3, 4), tuple(_TYPES))


@_entry
def glTexCoordPointer(size, type, stride, pointer):
    _pointer("texcoord", size, type, stride, pointer, "glTexCoordPointer", (1, 2, 3, 4), _FLOATISH)


def glVertexPointerf(pointer):
    a = np.asarray(pointer, dtype=np.float32)
    glVertexPointer(a.shape[-1], E.GL_FLOAT, 0, a)


def glNormalPointerf(pointer):
    glNormalPointer(E.GL_FLOAT, 0, np.asarray(pointer, dtype=np.float32))


def glColorPointerf(pointer):
    a = np.asarray(pointer, dtype=np.float32)
    glColorPointer(a.shape[-1], E.GL_FLOAT, 0, a)


def glTexCoordPointerf(pointer):
    a = np.asarray(pointer, dtype=np.float32)
    glTexCoordPointer(a.shape[-1], E.GL_FLOAT, 0, a)


glVertexPointerd, glNormalPointerd, glColorPointerd, glTexCoordPointerd = (
    glVertexPointerf, glNormalPointerf, glColorPointerf, glTexCoordPointerf)


def _client_cap(ctx, cap, function):
    cap = int(cap)
    if cap not in _CLIENT_CAPS:
        _fail(E.GL_INVALID_ENUM, function, f"{cap:#x} is not a client array")
    kind = _CLIENT_CAPS[cap]
    return kind if kind != "texcoord" else ("texcoord", ctx.state.client_active_texture)


@_entry
def glEnableClientState(cap):
    ctx = current()
    _outside_begin(ctx, "glEnableClientState")
    ctx.client_enables.add(_client_cap(ctx, cap, "glEnableClientState"))


@_entry
def glDisableClientState(cap):
    ctx = current()
    _outside_begin(ctx, "glDisableClientState")
    ctx.client_enables.discard(_client_cap(ctx, cap, "glDisableClientState"))


def _gather(ctx, order):
    """Vertex data for the array elements `order` (a numpy index array), as a Batch's arrays."""
    state, arrays, enabled = ctx.state, ctx.client_arrays, ctx.client_enables
    n = len(order)
    positions = np.zeros((n, 4))
    positions[:, 3] = 1.0
    rows = arrays["vertex"].rows()[order]
    positions[:, :rows.shape[1]] = rows

    def attribute(kind, current_value, width, normalized):
        if kind in enabled and kind in arrays:
            values = arrays[kind].rows(normalized)[order]
            out = np.tile(np.asarray(current_value if kind != "color" else (0, 0, 0, 1.0), dtype=np.float64), (n, 1))
            if kind == "normal" or kind == "color":
                out[:, :values.shape[1]] = values
            else:
                out[:] = (0.0, 0.0, 0.0, 1.0)
                out[:, :values.shape[1]] = values
            return out
        return np.tile(np.asarray(current_value, dtype=np.float64), (n, 1))

    normals = attribute("normal", state.normal, 3, True)
    colors = attribute("color", state.color, 4, True)
    texcoords = np.stack([attribute(("texcoord", u), state.texcoords[u], 4, False) for u in range(MAX_TEXTURE_UNITS)])
    return positions, normals, colors, texcoords


def _check_draw(ctx, mode, count, function):
    _outside_begin(ctx, function)
    # count before mode, as Mesa's validate_DrawArrays/Elements; while compiling these are
    # compile errors (Mesa's save_DrawArrays, which checks the mode first): stored in the list,
    # raised now unless GL_COMPILE
    checks = [(int(count) < 0, E.GL_INVALID_VALUE, "negative count"),
              (int(mode) not in _PRIMITIVES, E.GL_INVALID_ENUM, f"{int(mode):#x} is not a valid primitive mode")]
    for failed, code, message in (checks[::-1] if ctx.compiler is not None else checks):
        if failed:
            _compile_fail(ctx, code, function, message)
    return int(mode)


@_entry
def glDrawArrays(mode, first, count):
    ctx = current()
    mode = _check_draw(ctx, mode, count, "glDrawArrays")
    # A negative first is no error in Mesa's compatibility profile (it reads before the array:
    # undefined); glenv accepts it too and draws nothing, having nothing there to read.
    if "vertex" not in ctx.client_enables or int(count) == 0 or int(first) < 0:
        return
    order = np.arange(int(first), int(first) + int(count))
    _submit(ctx, Batch.from_primitive(mode, *_gather(ctx, order)), mode)


@_entry
def glDrawElements(mode, count, type, indices):
    ctx = current()
    mode = _check_draw(ctx, mode, count, "glDrawElements")
    dtype = {E.GL_UNSIGNED_BYTE: np.uint8, E.GL_UNSIGNED_SHORT: np.uint16, E.GL_UNSIGNED_INT: np.uint32}.get(int(type))
    if dtype is None:
        _fail(E.GL_INVALID_ENUM, "glDrawElements", f"{int(type):#x} is not an index type")
    if "vertex" not in ctx.client_enables or int(count) == 0:
        return
    order = np.frombuffer(_as_bytes(indices, dtype), dtype=dtype)[:int(count)].astype(np.int64)
    _submit(ctx, Batch.from_primitive(mode, *_gather(ctx, order), indexed=True))


def _draw_elements_typed(gl_type, dtype):
    def draw(mode, indices):
        array = np.asarray(indices, dtype=dtype).ravel()
        glDrawElements(mode, len(array), gl_type, array)
    return draw


glDrawElementsui = _draw_elements_typed(E.GL_UNSIGNED_INT, np.uint32)
glDrawElementsus = _draw_elements_typed(E.GL_UNSIGNED_SHORT, np.uint16)
glDrawElementsub = _draw_elements_typed(E.GL_UNSIGNED_BYTE, np.uint8)


@_entry
def glArrayElement(i):
    # As Mesa's _mesa_ArrayElement: each enabled array's attribute call, then the vertex; outside
    # glBegin/glEnd the attributes still become current (only the vertex does nothing).
    ctx = current()
    if "vertex" not in ctx.client_arrays:
        return
    enabled = ctx.client_enables
    positions, normals, colors, texcoords = _gather(ctx, np.array([int(i)]))
    if "normal" in enabled:
        glNormal3f(*normals[0])
    if "color" in enabled:
        glColor4f(*colors[0])
    for unit in range(MAX_TEXTURE_UNITS):
        if ("texcoord", unit) in enabled:
            _texcoord(unit, *texcoords[unit][0])
    if ctx.immediate is not None and "vertex" in enabled:
        glVertex4f(*positions[0])


# format: (texcoord size, color size, color is ubyte, normal, vertex size)
_INTERLEAVED = {
    E.GL_V2F: (0, 0, False, False, 2), E.GL_V3F: (0, 0, False, False, 3),
    E.GL_C4UB_V2F: (0, 4, True, False, 2), E.GL_C4UB_V3F: (0, 4, True, False, 3),
    E.GL_C3F_V3F: (0, 3, False, False, 3), E.GL_N3F_V3F: (0, 0, False, True, 3),
    E.GL_C4F_N3F_V3F: (0, 4, False, True, 3), E.GL_T2F_V3F: (2, 0, False, False, 3),
    E.GL_T4F_V4F: (4, 0, False, False, 4), E.GL_T2F_C4UB_V3F: (2, 4, True, False, 3),
    E.GL_T2F_C3F_V3F: (2, 3, False, False, 3), E.GL_T2F_N3F_V3F: (2, 0, False, True, 3),
    E.GL_T2F_C4F_N3F_V3F: (2, 4, False, True, 3), E.GL_T4F_C4F_N3F_V4F: (4, 4, False, True, 4),
}


@_entry
def glInterleavedArrays(format, stride, pointer):
    ctx = current()
    _outside_begin(ctx, "glInterleavedArrays")
    if int(stride) < 0:  # before the format, as Mesa's _mesa_InterleavedArrays
        _fail(E.GL_INVALID_VALUE, "glInterleavedArrays", "negative stride")
    layout = _INTERLEAVED.get(int(format))
    if layout is None:
        _fail(E.GL_INVALID_ENUM, "glInterleavedArrays", f"{int(format):#x} is not an interleaved format")
    tex, col, col_ubyte, normal, vert = layout
    col_bytes = 4 if col_ubyte else col * 4
    size = tex * 4 + col_bytes + (12 if normal else 0) + vert * 4
    stride = int(stride) or size
    raw = _as_bytes(pointer, np.float32)
    unit = ctx.state.client_active_texture
    offset = 0

    def place(kind, count, dtype, width):
        nonlocal offset
        ctx.client_arrays[kind] = ClientArray(count, dtype, stride, raw[offset:])
        ctx.client_enables.add(kind)
        offset += width

    for kind in ("vertex", "normal", "color", ("texcoord", unit)):
        ctx.client_enables.discard(kind)
    if tex:
        place(("texcoord", unit), tex, np.float32, tex * 4)
    if col:
        place("color", col, np.uint8 if col_ubyte else np.float32, col_bytes)
    if normal:
        place("normal", 3, np.float32, 12)
    place("vertex", vert, np.float32, vert * 4)


# -- display lists ------------------------------------------------------------------------
@_entry_zero
def glGenLists(count):
    ctx = current()
    _outside_begin(ctx, "glGenLists")
    if int(count) < 0:
        _fail(E.GL_INVALID_VALUE, "glGenLists", "negative range")
    if int(count) == 0:
        return 0
    first = ctx.next_list
    ctx.next_list += int(count)
    for name in range(first, first + int(count)):
        ctx.lists.setdefault(name, None)  # reserved, still empty
    return first


@_entry
def glNewList(name, mode):
    ctx = current()
    _outside_begin(ctx, "glNewList")
    if ctx.compiler is not None:  # checked first: Mesa's save_NewList fails whatever the arguments
        _fail(E.GL_INVALID_OPERATION, "glNewList", "glNewList inside glNewList")
    if int(name) == 0:
        _fail(E.GL_INVALID_VALUE, "glNewList", "list name 0")
    mode = _enum(mode, (E.GL_COMPILE, E.GL_COMPILE_AND_EXECUTE), "glNewList", "mode")
    ctx.compiler = ListCompiler(int(name), mode, ctx.state)


@_entry
def glEndList():
    ctx = current()
    _outside_begin(ctx, "glEndList")
    compiler = ctx.compiler
    if compiler is None:
        _fail(E.GL_INVALID_OPERATION, "glEndList", "glEndList without glNewList")
    ctx.compiler = None
    if ctx.immediate is not None:
        ctx.immediate = None  # a glBegin compiled (GL_COMPILE) without its glEnd: the list ends it
    compiler.finish(ctx.state)
    old = ctx.lists.get(compiler.name)
    if old is not None:
        old.release()
    ctx.lists[compiler.name] = compiler.list
    ctx.next_list = max(ctx.next_list, compiler.name + 1)


def _execute_list(ctx, name, depth):
    display_list = ctx.lists.get(name)
    if display_list is None:
        return
    if depth > MAX_LIST_NESTING:
        return  # GL stops nesting silently at the limit
    state = ctx.state
    for op in display_list.ops:
        if isinstance(op, DrawOp):
            ctx.renderer.draw(state, op.batch_for(state))
        elif op[0] is _call_list_apply:
            _execute_list(ctx, op[1][0], depth + 1)
        else:
            try:
                op[0](ctx, *op[1])
            except (_Silenced, GLError):
                if error_checking:
                    raise


def _call_list_apply(ctx, name):
    _execute_list(ctx, name, 1)


def _call_list(ctx, name, function):
    _outside_begin(ctx, function)
    if ctx.compiler is not None:
        ctx.compiler.list.add((_call_list_apply, (name,)))
        if not ctx.compiler.executes:
            return
    if name == 0 and function == "glCallList":
        # Mesa's _mesa_CallList; glCallLists and nested calls skip list 0 silently
        _fail(E.GL_INVALID_VALUE, "glCallList", "list name 0")
    _execute_list(ctx, name, 1)


@_entry
def glCallList(name):
    _call_list(current(), int(name), "glCallList")


@_entry
def glCallLists(*args):
    """glCallLists(lists) as PyOpenGL's, or glCallLists(n, type, lists)."""
    ctx = current()
    if len(args) == 3:
        count, type_, lists = args
        dtype = _TYPES.get(int(type_))
        if dtype is None:
            _fail(E.GL_INVALID_ENUM, "glCallLists", f"{int(type_):#x} is not a list-name type")
        if isinstance(lists, (bytes, str)):
            lists = list(lists.encode() if isinstance(lists, str) else lists)
        names = np.asarray(lists).astype(dtype).ravel()[:int(count)]
    else:
        lists = args[0]
        if isinstance(lists, (bytes, str)):
            lists = list(lists.encode() if isinstance(lists, str) else lists)
        names = np.asarray(lists).ravel()
    for name in names:
        _call_list(ctx, ctx.list_base + int(name), "glCallLists")


@_recorded
def glListBase(ctx, base):
    ctx.list_base = int(base)


@_entry
def glDeleteLists(first, count):
    ctx = current()
    _outside_begin(ctx, "glDeleteLists")
    if int(count) < 0:
        _fail(E.GL_INVALID_VALUE, "glDeleteLists", "negative range")
    for name in range(int(first), int(first) + int(count)):
        display_list = ctx.lists.pop(name, None)
        if display_list is not None:
            display_list.release()


@_entry_zero
def glIsList(name):
    ctx = current()
    _outside_begin(ctx, "glIsList")
    # names from glGenLists are lists already (empty ones), as in Mesa
    return E.GL_TRUE if int(name) in ctx.lists else E.GL_FALSE


# -- queries ------------------------------------------------------------------------------
_QUERIES = {  # glGet pname -> f(ctx, state): its value as a tuple (or a 4x4 matrix)
    E.GL_MODELVIEW_MATRIX: lambda ctx, state: M.to_gl(state.modelview.top),
    E.GL_PROJECTION_MATRIX: lambda ctx, state: M.to_gl(state.projection.top),
    E.GL_TEXTURE_MATRIX: lambda ctx, state: M.to_gl(state.texture_matrices[state.active_texture].top),
    E.GL_MODELVIEW_STACK_DEPTH: lambda ctx, state: (state.modelview.depth,),
    E.GL_PROJECTION_STACK_DEPTH: lambda ctx, state: (state.projection.depth,),
    E.GL_TEXTURE_STACK_DEPTH: lambda ctx, state: (state.texture_matrices[state.active_texture].depth,),
    E.GL_ATTRIB_STACK_DEPTH: lambda ctx, state: (len(state.attrib_stack),),
    E.GL_MATRIX_MODE: lambda ctx, state: (state.matrix_mode,),
    E.GL_VIEWPORT: lambda ctx, state: state.viewport,
    E.GL_DEPTH_RANGE: lambda ctx, state: state.depth_range,
    E.GL_CURRENT_COLOR: lambda ctx, state: state.color,
    E.GL_CURRENT_NORMAL: lambda ctx, state: state.normal,
    E.GL_CURRENT_TEXTURE_COORDS: lambda ctx, state: state.texcoords[state.active_texture],
    E.GL_COLOR_CLEAR_VALUE: lambda ctx, state: state.clear_color,
    E.GL_DEPTH_CLEAR_VALUE: lambda ctx, state: (state.clear_depth,),
    E.GL_STENCIL_CLEAR_VALUE: lambda ctx, state: (state.clear_stencil,),
    E.GL_DEPTH_FUNC: lambda ctx, state: (state.depth_func,),
    E.GL_DEPTH_WRITEMASK: lambda ctx, state: (state.depth_mask,),
    E.GL_COLOR_WRITEMASK: lambda ctx, state: state.color_mask,
    E.GL_BLEND_SRC: lambda ctx, state: (state.blend_func[0],),
    E.GL_BLEND_DST: lambda ctx, state: (state.blend_func[1],),
    E.GL_ALPHA_TEST_FUNC: lambda ctx, state: (state.alpha_func[0],),
    E.GL_ALPHA_TEST_REF: lambda ctx, state: (state.alpha_func[1],),
    E.GL_CULL_FACE_MODE: lambda ctx, state: (state.cull_face_mode,),
    E.GL_FRONT_FACE: lambda ctx, state: (state.front_face,),
    E.GL_SCISSOR_BOX: lambda ctx, state: state.scissor_box,
    E.GL_STENCIL_FUNC: lambda ctx, state: (state.stencil_func[0],),
    E.GL_STENCIL_REF: lambda ctx, state: (state.stencil_func[1],),
    E.GL_STENCIL_VALUE_MASK: lambda ctx, state: (state.stencil_func[2],),
    E.GL_STENCIL_FAIL: lambda ctx, state: (state.stencil_op[0],),
    E.GL_STENCIL_PASS_DEPTH_FAIL: lambda ctx, state: (state.stencil_op[1],),
    E.GL_STENCIL_PASS_DEPTH_PASS: lambda ctx, state: (state.stencil_op[2],),
    E.GL_STENCIL_WRITEMASK: lambda ctx, state: (state.stencil_writemask,),
    E.GL_SHADE_MODEL: lambda ctx, state: (state.shade_model,),
    E.GL_POLYGON_MODE: lambda ctx, state: state.polygon_mode,
    E.GL_LINE_WIDTH: lambda ctx, state: (state.line_width,),
    E.GL_POINT_SIZE: lambda ctx, state: (state.point_size,),
    E.GL_FOG_MODE: lambda ctx, state: (state.fog_mode,),
    E.GL_FOG_DENSITY: lambda ctx, state: (state.fog_density,),
    E.GL_FOG_START: lambda ctx, state: (state.fog_start,),
    E.GL_FOG_END: lambda ctx, state: (state.fog_end,),
    E.GL_FOG_COLOR: lambda ctx, state: state.fog_color,
    E.GL_LIGHT_MODEL_AMBIENT: lambda ctx, state: state.light_model_ambient,
    E.GL_LIGHT_MODEL_LOCAL_VIEWER: lambda ctx, state: (state.light_model_local_viewer,),
    E.GL_LIGHT_MODEL_TWO_SIDE: lambda ctx, state: (state.light_model_two_side,),
    E.GL_COLOR_MATERIAL_FACE: lambda ctx, state: (state.color_material_face,),
    E.GL_COLOR_MATERIAL_PARAMETER: lambda ctx, state: (state.color_material_mode,),
    E.GL_ACTIVE_TEXTURE: lambda ctx, state: (E.GL_TEXTURE0 + state.active_texture,),
    E.GL_CLIENT_ACTIVE_TEXTURE: lambda ctx, state: (E.GL_TEXTURE0 + state.client_active_texture,),
    E.GL_TEXTURE_BINDING_1D: lambda ctx, state: (state.units[state.active_texture].bindings[E.GL_TEXTURE_1D],),
    E.GL_TEXTURE_BINDING_2D: lambda ctx, state: (state.units[state.active_texture].bindings[E.GL_TEXTURE_2D],),
    E.GL_TEXTURE_BINDING_3D: lambda ctx, state: (state.units[state.active_texture].bindings[E.GL_TEXTURE_3D],),
    E.GL_TEXTURE_BINDING_CUBE_MAP: lambda ctx, state: (state.units[state.active_texture].bindings[E.GL_TEXTURE_CUBE_MAP],),
    E.GL_LIST_BASE: lambda ctx, state: (ctx.list_base,),
    E.GL_LIST_INDEX: lambda ctx, state: (ctx.compiler.name if ctx.compiler else 0,),
    E.GL_LIST_MODE: lambda ctx, state: (ctx.compiler.mode if ctx.compiler else 0,),
    E.GL_MAX_LIGHTS: lambda ctx, state: (MAX_LIGHTS,),
    E.GL_MAX_TEXTURE_UNITS: lambda ctx, state: (MAX_TEXTURE_UNITS,),
    E.GL_MAX_TEXTURE_SIZE: lambda ctx, state: (MAX_TEXTURE_SIZE,),
    E.GL_MAX_CUBE_MAP_TEXTURE_SIZE: lambda ctx, state: (MAX_TEXTURE_SIZE,),
    E.GL_MAX_MODELVIEW_STACK_DEPTH: lambda ctx, state: (state.modelview.max_depth,),
    E.GL_MAX_PROJECTION_STACK_DEPTH: lambda ctx, state: (state.projection.max_depth,),
    E.GL_MAX_TEXTURE_STACK_DEPTH: lambda ctx, state: (state.texture_matrices[0].max_depth,),
    E.GL_MAX_ATTRIB_STACK_DEPTH: lambda ctx, state: (MAX_ATTRIB_DEPTH,),
    E.GL_MAX_LIST_NESTING: lambda ctx, state: (MAX_LIST_NESTING,),
    E.GL_MAX_VIEWPORT_DIMS: lambda ctx, state: (16384, 16384),
    # the rest as Mesa's llvmpipe reports them (glGet round-trips compare against it)
    E.GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: lambda ctx, state: (MAX_CLIENT_ATTRIB_DEPTH,),
    E.GL_MAX_3D_TEXTURE_SIZE: lambda ctx, state: (2048,),
    E.GL_MAX_CLIP_PLANES: lambda ctx, state: (8,),
    E.GL_MAX_ELEMENTS_VERTICES: lambda ctx, state: (3000,),
    E.GL_MAX_ELEMENTS_INDICES: lambda ctx, state: (3000,),
    E.GL_MAX_EVAL_ORDER: lambda ctx, state: (30,),
    E.GL_MAX_PIXEL_MAP_TABLE: lambda ctx, state: (256,),
    E.GL_MAX_NAME_STACK_DEPTH: lambda ctx, state: (64,),
    E.GL_SUBPIXEL_BITS: lambda ctx, state: (8,),
    E.GL_POINT_SIZE_RANGE: lambda ctx, state: (1.0, 255.0),
    E.GL_LINE_WIDTH_RANGE: lambda ctx, state: (1.0, 255.0),
    E.GL_ALIASED_POINT_SIZE_RANGE: lambda ctx, state: (1.0, 255.0),
    E.GL_ALIASED_LINE_WIDTH_RANGE: lambda ctx, state: (1.0, 255.0),
    E.GL_RED_BITS: lambda ctx, state: (8,), E.GL_GREEN_BITS: lambda ctx, state: (8,), E.GL_BLUE_BITS: lambda ctx, state: (8,),
    E.GL_ALPHA_BITS: lambda ctx, state: (8,), E.GL_DEPTH_BITS: lambda ctx, state: (24,), E.GL_STENCIL_BITS: lambda ctx, state: (8,),
    # found answering INVALID_ENUM where Mesa answers (tests/test_fuzz_errors.py's state read-back)
    E.GL_POLYGON_OFFSET_FACTOR: lambda ctx, state: (state.polygon_offset[0],),
    E.GL_POLYGON_OFFSET_UNITS: lambda ctx, state: (state.polygon_offset[1],),
    E.GL_MAX_TEXTURE_COORDS: lambda ctx, state: (MAX_TEXTURE_UNITS,),
    E.GL_MAX_TEXTURE_IMAGE_UNITS: lambda ctx, state: (MAX_TEXTURE_UNITS,),
    E.GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS: lambda ctx, state: (MAX_TEXTURE_UNITS,),
    E.GL_RGBA_MODE: lambda ctx, state: (1,), E.GL_INDEX_MODE: lambda ctx, state: (0,), E.GL_DOUBLEBUFFER: lambda ctx, state: (0,),
    E.GL_RENDER_MODE: lambda ctx, state: (E.GL_RENDER,), E.GL_SAMPLE_BUFFERS: lambda ctx, state: (0,), E.GL_AUX_BUFFERS: lambda ctx, state: (0,),
}


def _query(ctx, pname):
    """The value of a glGet parameter as a tuple (or a 4×4 matrix array), or None if unknown."""
    state = ctx.state
    p = int(pname)
    for kind, pnames in _ARRAY_QUERIES.items():
        if p in pnames:
            key = kind if kind != "texcoord" else ("texcoord", state.client_active_texture)
            return _array_query(ctx, key, pnames.index(p))
    getter = _QUERIES.get(p)
    if getter is not None:
        return getter(ctx, state)
    if p in GLOBAL_CAPS or p in UNIT_CAPS:
        key = (p, state.active_texture) if p in UNIT_CAPS else p
        return (state.enabled(*(key if isinstance(key, tuple) else (key,))),)
    hint = state.hints.get(p) if p in _HINT_TARGETS else None
    if p in _HINT_TARGETS:
        return (hint or E.GL_DONT_CARE,)
    from .gltex import texture_query  # pixel store and texture limits live with the textures

    return texture_query(ctx, p)


_ARRAY_QUERIES = {  # client array -> its glGet pnames for (size, type, stride)
    "vertex": (E.GL_VERTEX_ARRAY_SIZE, E.GL_VERTEX_ARRAY_TYPE, E.GL_VERTEX_ARRAY_STRIDE),
    "normal": (None, E.GL_NORMAL_ARRAY_TYPE, E.GL_NORMAL_ARRAY_STRIDE),
    "color": (E.GL_COLOR_ARRAY_SIZE, E.GL_COLOR_ARRAY_TYPE, E.GL_COLOR_ARRAY_STRIDE),
    "texcoord": (E.GL_TEXTURE_COORD_ARRAY_SIZE, E.GL_TEXTURE_COORD_ARRAY_TYPE, E.GL_TEXTURE_COORD_ARRAY_STRIDE),
}


def _array_query(ctx, key, field):
    """(size, GL type, stride) of a client array as glGet reports it; GL's defaults when unset."""
    array = ctx.client_arrays.get(key)
    if array is None:
        return ((3 if key == "normal" else 4, E.GL_FLOAT, 0)[field],)
    gl_type = next(t for t, d in _TYPES.items() if np.dtype(d) == np.dtype(array.dtype))
    return ((array.size, gl_type, array.stride)[field],)


def _get(pname, function, dtype, convert):
    ctx = current()
    _outside_begin(ctx, function)
    value = _query(ctx, pname)
    if value is None:
        _fail(E.GL_INVALID_ENUM, function, f"{int(pname):#x} is not a queryable parameter")
    array = np.asarray(value)
    if array.shape == (4, 4):
        return array.astype(dtype)
    array = convert(np.asarray(value, dtype=np.float64)).astype(dtype)
    return array[0] if array.size == 1 else array


# glGet values of normalized type (Mesa's TYPE_FLOATN / DOUBLEN)
_NORMALIZED = frozenset({E.GL_CURRENT_COLOR, E.GL_COLOR_CLEAR_VALUE, E.GL_FOG_COLOR, E.GL_LIGHT_MODEL_AMBIENT,
                         E.GL_DEPTH_RANGE, E.GL_DEPTH_CLEAR_VALUE, E.GL_ALPHA_TEST_REF, E.GL_CURRENT_NORMAL})


def _to_int(values):
    rounded = np.round(values)
    return np.where(rounded > 2**31 - 1, rounded - 2**32, rounded)  # masks such as 0xFFFFFFFF read back as -1


@_entry
def glGetFloatv(pname):
    return _get(pname, "glGetFloatv", np.float32, lambda v: v)


@_entry
def glGetDoublev(pname):
    return _get(pname, "glGetDoublev", np.float64, lambda v: v)


@_entry
def glGetIntegerv(pname):
    pname_value = int(pname)
    if pname_value in _NORMALIZED:  # [-1, 1] maps to the integer range, truncated (Mesa's FLOAT_TO_INT)
        return _get(pname, "glGetIntegerv", np.int32, lambda v: np.trunc(v * 2147483647.0).clip(-2**31, 2**31 - 1))
    return _get(pname, "glGetIntegerv", np.int32, _to_int)


@_entry
def glGetBooleanv(pname):
    return _get(pname, "glGetBooleanv", np.uint8, lambda v: v != 0)


glGetFloat, glGetDouble, glGetInteger, glGetBoolean = glGetFloatv, glGetDoublev, glGetIntegerv, glGetBooleanv


@_entry
def glGetLightfv(light, pname):
    ctx = current()
    _outside_begin(ctx, "glGetLightfv")
    index = int(light) - E.GL_LIGHT0
    if not 0 <= index < MAX_LIGHTS:
        _fail(E.GL_INVALID_ENUM, "glGetLightfv", f"{int(light):#x} is not a light")
    target = ctx.state.lights[index]
    values = {E.GL_AMBIENT: target.ambient, E.GL_DIFFUSE: target.diffuse, E.GL_SPECULAR: target.specular,
              E.GL_POSITION: target.position, E.GL_SPOT_DIRECTION: target.spot_direction,
              E.GL_SPOT_EXPONENT: target.spot_exponent, E.GL_SPOT_CUTOFF: target.spot_cutoff,
              E.GL_CONSTANT_ATTENUATION: target.attenuation[0], E.GL_LINEAR_ATTENUATION: target.attenuation[1],
              E.GL_QUADRATIC_ATTENUATION: target.attenuation[2]}
    if int(pname) not in values:
        _fail(E.GL_INVALID_ENUM, "glGetLightfv", f"{int(pname):#x} is not a light parameter")
    value = np.asarray(values[int(pname)], dtype=np.float32)
    return value if value.ndim else np.float32(value)


@_entry
def glGetMaterialfv(face, pname):
    ctx = current()
    _outside_begin(ctx, "glGetMaterialfv")
    face = _enum(face, (E.GL_FRONT, E.GL_BACK), "glGetMaterialfv", "face")
    if ctx.state.enabled(E.GL_COLOR_MATERIAL):
        _track_color_material(ctx)
    material = ctx.state.front_material if face == E.GL_FRONT else ctx.state.back_material
    values = {E.GL_AMBIENT: material.ambient, E.GL_DIFFUSE: material.diffuse, E.GL_SPECULAR: material.specular,
              E.GL_EMISSION: material.emission, E.GL_SHININESS: material.shininess}
    if int(pname) not in values:
        _fail(E.GL_INVALID_ENUM, "glGetMaterialfv", f"{int(pname):#x} is not a material parameter")
    value = np.asarray(values[int(pname)], dtype=np.float32)
    return value if value.ndim else np.float32(value)


_COLOR_PNAMES = (E.GL_AMBIENT, E.GL_DIFFUSE, E.GL_SPECULAR, E.GL_EMISSION)


def _as_integers(pname, value):
    """glGet*iv: colours as Mesa's FLOAT_TO_INT (truncated), other values rounded."""
    if value is None:
        return None
    v = np.asarray(value, dtype=np.float64)
    v = np.trunc(v * 2147483647.0) if int(pname) in _COLOR_PNAMES else np.round(v)
    v = v.clip(-2**31, 2**31 - 1).astype(np.int32)
    return v if v.ndim else np.int32(v)


def glGetLightiv(light, pname):
    return _as_integers(pname, glGetLightfv(light, pname))


def glGetMaterialiv(face, pname):
    return _as_integers(pname, glGetMaterialfv(face, pname))


# -- framebuffer readback -----------------------------------------------------------------
_READ_FORMATS = (E.GL_RGBA, E.GL_RGB, E.GL_RED, E.GL_GREEN, E.GL_BLUE, E.GL_ALPHA, E.GL_LUMINANCE,
                 E.GL_DEPTH_COMPONENT, E.GL_STENCIL_INDEX)


@_entry
def glReadPixels(x, y, width, height, format, type, array=None):
    """As PyOpenGL: bytes for GL_UNSIGNED_BYTE, else an ndarray shaped (width, height[, channels])."""
    ctx = current()
    _outside_begin(ctx, "glReadPixels")
    fmt = _enum(format, _READ_FORMATS, "glReadPixels", "format")
    gl_type = _enum(type, (E.GL_UNSIGNED_BYTE, E.GL_FLOAT, E.GL_UNSIGNED_INT), "glReadPixels", "type")
    if width < 0 or height < 0:
        _fail(E.GL_INVALID_VALUE, "glReadPixels", "negative width or height")
    dtype = {E.GL_UNSIGNED_BYTE: np.uint8, E.GL_FLOAT: np.float32, E.GL_UNSIGNED_INT: np.uint32}[gl_type]
    pixels = ctx.renderer.read_pixels(int(x), int(y), int(width), int(height), fmt, dtype)
    if gl_type == E.GL_UNSIGNED_BYTE:
        return pixels.tobytes()
    channels = pixels.shape[2]
    shape = (int(width), int(height)) + ((channels,) if channels > 1 else ())
    return pixels.reshape(shape)


glReadPixelsub = glReadPixels


def glReadPixelsf(x, y, width, height, format):
    return glReadPixels(x, y, width, height, format, E.GL_FLOAT)
from .gltex import *  # noqa
