"""PyOpenGL's typed image entry points (OpenGL.GL.images), made from one table: the suffix
implies the pixel type, as in glReadPixelsub(x, y, w, h, GL_RGBA) or glTexImage2Df(target,
level, internalformat, border, format, pixels).

Readers (glReadPixels…, glGetTexImage…) take the base function's arguments with `type`
defaulting to the suffix's, and return what it does (bytes for ub, else an array shaped
(width, height[, channels])). Writers (glDrawPixels…, glTexImage…, glTexSubImage…) drop
`type` and the dimensions: the pixels become an array of the suffix's dtype and its shape
gives width, height, depth in that order, as PyOpenGL's arrayType.dimensions does (its images
are indexed [x][y], the way glReadPixels returns them).
"""
from .. import enums as E
from .._lazy import lazy_numpy
from .drawpix import glDrawPixels
from .pixels import _TYPES, glReadPixels
from .texture import glGetTexImage, glTexImage1D, glTexImage2D, glTexImage3D, glTexSubImage1D, glTexSubImage2D, \
    glTexSubImage3D

np = lazy_numpy(__name__)

SUFFIXES = {"b": "GL_BYTE", "d": "GL_DOUBLE", "f": "GL_FLOAT", "i": "GL_INT", "s": "GL_SHORT",
            "ub": "GL_UNSIGNED_BYTE", "ui": "GL_UNSIGNED_INT", "us": "GL_UNSIGNED_SHORT"}
# base function -> its GL arguments (writers) or None (readers: every suffix, `type` a default)
TABLE = {
    glReadPixels: None,
    glGetTexImage: None,
    glDrawPixels: "width height format type pixels",
    glTexImage1D: "target level internalformat width border format type pixels",
    glTexImage2D: "target level internalformat width height border format type pixels",
    glTexImage3D: "target level internalformat width height depth border format type pixels",
    glTexSubImage1D: "target level xoffset width format type pixels",
    glTexSubImage2D: "target level xoffset yoffset width height format type pixels",
    glTexSubImage3D: "target level xoffset yoffset zoffset width height depth format type pixels",
}
_DIMENSIONS = ("width", "height", "depth")


def _reader(base, gl_type):
    if base is glReadPixels:
        def typed(x, y, width, height, format, type=gl_type, array=None, outputType=bytes):
            return glReadPixels(x, y, width, height, format, type, array)
    else:
        def typed(target, level, format, type=gl_type, array=None, outputType=bytes):
            return glGetTexImage(target, level, format, type, array, outputType)
    return typed


def _writer(base, gl_type, arguments):
    gl_arguments = arguments.split()
    taken = [name for name in gl_arguments if name not in _DIMENSIONS and name != "type"]
    dtype = _TYPES[gl_type][0]
    rank = sum(name in _DIMENSIONS for name in gl_arguments)

    def typed(*args):
        if len(args) != len(taken):
            raise TypeError(f"{typed.__name__}({', '.join(taken)}) takes {len(taken)} arguments, got {len(args)}")
        given = dict(zip(taken, args))
        pixels = np.ascontiguousarray(given["pixels"], dtype)
        if pixels.ndim < rank:
            raise TypeError(f"{typed.__name__}: pixels of shape {pixels.shape} give no {_DIMENSIONS[pixels.ndim]}")
        given.update(zip(_DIMENSIONS, pixels.shape), type=gl_type, pixels=pixels)
        return base(*(given[name] for name in gl_arguments))
    return typed


def _make():
    made = {}
    for base, arguments in TABLE.items():
        for suffix, type_name in SUFFIXES.items():
            gl_type = getattr(E, type_name)
            if arguments is None:
                typed = _reader(base, gl_type)
            elif suffix == "d":  # PyOpenGL has no double writers
                continue
            else:
                typed = _writer(base, gl_type, arguments)
            typed.__name__ = typed.__qualname__ = base.__name__ + suffix
            typed.__doc__ = f"{base.__name__} with type {type_name} (PyOpenGL's OpenGL.GL.images)"
            made[typed.__name__] = typed
    return made


_MADE = _make()
globals().update(_MADE)
__all__ = sorted(_MADE)
