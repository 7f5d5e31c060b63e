"""`OpenGL.arrays.vbo`: PyOpenGL's VBO helper over glenv.gl's buffer objects.

VBO(data, usage, target) keeps a client array; bind() creates the buffer on first use, binds
it and copies the data in (the whole array the first time or after set_array, the slices
assigned since otherwise); `vbo + offset` is a pointer into it for glXxxPointer.
"""
import numpy as np

from ... import gl as _gl
from ...gl.datatypes import ArrayDatatype


def _constant(value):
    """PyOpenGL lets usage and target be spelled as strings ('GL_STATIC_DRAW')."""
    if isinstance(value, bytes):
        value = value.decode()
    if isinstance(value, str):
        return getattr(_gl, value if value.startswith("GL_") else "GL_" + value)
    return int(value)


class VBO:
    """PyOpenGL's OpenGL.arrays.vbo.VBO."""

    copied = False

    def __init__(self, data, usage="GL_DYNAMIC_DRAW", target="GL_ARRAY_BUFFER", size=None):
        self.usage = usage
        self.set_array(data, size)
        self.target = target
        self.buffers = []
        self._copy_segments = []

    def set_array(self, data, size=None):
        """Replace the whole array (copied to the GL at the next bind)."""
        self.data = data
        self.copied = False
        if size is not None:
            self.size = size
        elif data is not None:
            self.size = ArrayDatatype.arrayByteCount(data)

    def __setitem__(self, index, array):
        """Assign a slice of the array; the bytes go to the GL at the next bind."""
        if not isinstance(index, slice) or (index.step or 1) != 1:
            raise NotImplementedError("a VBO updates contiguous slices only")
        data = np.asarray(array)
        start, stop, _ = index.indices(len(self.data))
        self.data[index] = data
        if self.copied and self.buffers:
            row = ArrayDatatype.arrayByteCount(self.data[0])
            self._copy_segments.append((start * row, (stop - start) * row, np.ascontiguousarray(self.data[start:stop])))

    def __len__(self):
        return len(self.data)

    def __getattr__(self, key):
        if key in ("data", "usage", "target", "buffers", "copied", "_copy_segments", "size"):
            raise AttributeError(key)
        return getattr(self.data, key)

    def __array__(self, dtype=None, copy=None):
        return np.asarray(self.data, dtype=dtype)

    def create_buffers(self):
        assert not self.buffers, "Already created the buffer"
        self.buffers = [int(_gl.glGenBuffers(1))]
        self.target, self.usage = _constant(self.target), _constant(self.usage)
        return self.buffers

    def copy_data(self):
        """Bring the GL's copy up to date (glBufferData, or glBufferSubData per assigned slice)."""
        assert self.buffers, "Should do create_buffers before copy_data"
        if self.copied:
            while self._copy_segments:
                start, size, data = self._copy_segments.pop(0)
                _gl.glBufferSubData(self.target, start, size, data)
        else:
            _gl.glBufferData(self.target, self.size, self.data, self.usage)
            self.copied = True

    def delete(self):
        while self.buffers:
            _gl.glDeleteBuffers([self.buffers.pop(0)])

    def __int__(self):
        if not self.buffers:
            self.create_buffers()
        return self.buffers[0]

    def bind(self):
        if not self.buffers:
            self.create_buffers()
        _gl.glBindBuffer(self.target, self.buffers[0])
        self.copy_data()

    def unbind(self):
        _gl.glBindBuffer(_constant(self.target), 0)

    def __add__(self, other):
        return VBOOffset(self, getattr(other, "offset", other))

    __enter__ = bind

    def __exit__(self, exc_type=None, exc_val=None, exc_tb=None):
        self.unbind()
        return False


class VBOOffset:
    """`vbo + offset`: a byte offset into the VBO's buffer, for glXxxPointer."""

    def __init__(self, vbo, offset):
        self.vbo, self.offset = vbo, int(offset)

    def __getattr__(self, key):
        if key == "vbo":
            raise AttributeError(key)
        return getattr(self.vbo, key)

    def __add__(self, other):
        return VBOOffset(self.vbo, self.offset + int(getattr(other, "offset", other)))


def mapVBO(vbo, access=0x88BA):
    """The bound VBO's buffer mapped as a writable uint8 numpy array (unmap with glUnmapBuffer)."""
    import ctypes

    address = _gl.glMapBuffer(vbo.target, access)
    return np.frombuffer((ctypes.c_ubyte * vbo.size).from_address(address), np.uint8)
