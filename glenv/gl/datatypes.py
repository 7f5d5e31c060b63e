"""PyOpenGL's array handlers (OpenGL.arrays' ArrayDatatype, GLfloatArray…): conversions of
Python data (numpy arrays, sequences, ctypes arrays, bytes) to typed arrays, their sizes and
data pointers. Arrays come back as numpy arrays, as PyOpenGL's numpy handler gives them."""
import ctypes

from .. import enums as E
from . import _entry
from .._lazy import lazy_numpy

np = lazy_numpy(__name__)

# GL type constant -> numpy dtype name (names: numpy is imported on first use, glenv/_lazy.py)
DTYPES = {E.GL_BYTE: "int8", E.GL_UNSIGNED_BYTE: "uint8", E.GL_SHORT: "int16", E.GL_UNSIGNED_SHORT: "uint16",
          E.GL_INT: "int32", E.GL_UNSIGNED_INT: "uint32", E.GL_FLOAT: "float32", E.GL_DOUBLE: "float64",
          E.GL_HALF_FLOAT: "float16"}


def _dtype(type_code):
    """A GL type constant, a ctypes type or a numpy dtype -> numpy dtype (None: keep the data's)."""
    if type_code is None:
        return None
    if isinstance(type_code, type) and issubclass(type_code, ctypes._SimpleCData):
        return np.dtype(type_code)
    if isinstance(type_code, (int, np.integer)) and int(type_code) in DTYPES:
        return np.dtype(DTYPES[int(type_code)])
    return np.dtype(type_code)


class ArrayDatatype:
    """PyOpenGL's ArrayDatatype: class methods over any array-like value."""

    typeConstant = None
    baseType = None

    @classmethod
    def asArray(cls, value, typeCode=None):
        """`value` as a contiguous numpy array of this type (of `typeCode`'s when given)."""
        dtype = _dtype(typeCode if typeCode is not None else cls.typeConstant)
        if isinstance(value, ctypes.Array):
            value = np.ctypeslib.as_array(value)
        elif isinstance(value, (bytes, bytearray, memoryview)):
            value = np.frombuffer(value, dtype=dtype or np.uint8)
        return np.ascontiguousarray(value, dtype=dtype)

    @classmethod
    def zeros(cls, dims, typeCode=None):
        return np.zeros(dims, dtype=_dtype(typeCode if typeCode is not None else cls.typeConstant) or np.float64)

    @classmethod
    def arrayByteCount(cls, value):
        if isinstance(value, (ctypes.Array, ctypes._SimpleCData)):
            return ctypes.sizeof(value)
        if isinstance(value, (bytes, bytearray, memoryview)):
            return len(value)
        return cls.asArray(value).nbytes

    @classmethod
    def arraySize(cls, value, typeCode=None):
        return int(cls.asArray(value, typeCode).size)

    @classmethod
    def unitSize(cls, value, typeCode=None):
        shape = cls.asArray(value, typeCode).shape
        return shape[-1] if shape else 1

    @classmethod
    def dimensions(cls, value, typeCode=None):
        return cls.asArray(value, typeCode).shape

    @classmethod
    def arrayToGLType(cls, value):
        dtype = cls.asArray(value).dtype
        for constant, candidate in DTYPES.items():
            if np.dtype(candidate) == dtype:
                return constant
        raise TypeError(f"no GL type for an array of {dtype}")

    @classmethod
    def dataPointer(cls, value):
        """The address of the data (of a converted copy kept on the value's numpy array)."""
        if isinstance(value, (ctypes.Array, ctypes._SimpleCData)):
            return ctypes.addressof(value)
        return int(cls.asArray(value).ctypes.data)

    @classmethod
    def voidDataPointer(cls, value):
        return ctypes.c_void_p(cls.dataPointer(value))


def _handler(name, constant, base):
    return type(name, (ArrayDatatype,), {"typeConstant": constant, "baseType": base,
                                         "__doc__": f"PyOpenGL's {name}: arrays of {base.__name__}."})


GLbyteArray = _handler("GLbyteArray", E.GL_BYTE, _entry.GLbyte)
GLubyteArray = GLbooleanArray = _handler("GLubyteArray", E.GL_UNSIGNED_BYTE, _entry.GLubyte)
GLcharArray = GLcharARBArray = _handler("GLcharArray", E.GL_BYTE, _entry.GLchar)
GLshortArray = _handler("GLshortArray", E.GL_SHORT, _entry.GLshort)
GLushortArray = _handler("GLushortArray", E.GL_UNSIGNED_SHORT, _entry.GLushort)
GLintArray = GLsizeiArray = _handler("GLintArray", E.GL_INT, _entry.GLint)
GLuintArray = GLenumArray = _handler("GLuintArray", E.GL_UNSIGNED_INT, _entry.GLuint)
GLfloatArray = GLclampfArray = _handler("GLfloatArray", E.GL_FLOAT, _entry.GLfloat)
GLdoubleArray = GLclampdArray = _handler("GLdoubleArray", E.GL_DOUBLE, _entry.GLdouble)
GLfloat16Array = _handler("GLfloat16Array", E.GL_HALF_FLOAT, _entry.GLhalfNV)
GL_CONSTANT_TO_ARRAY_TYPE = {E.GL_BYTE: GLbyteArray, E.GL_UNSIGNED_BYTE: GLubyteArray, E.GL_SHORT: GLshortArray,
                             E.GL_UNSIGNED_SHORT: GLushortArray, E.GL_INT: GLintArray,
                             E.GL_UNSIGNED_INT: GLuintArray, E.GL_FLOAT: GLfloatArray, E.GL_DOUBLE: GLdoubleArray,
                             E.GL_HALF_FLOAT: GLfloat16Array}
