"""Plain GL entry points that moderngl does not wrap (stencil, polygon mode, wrap modes...).

Called through ctypes on the current context's function loader. This is the one module that
talks GL around moderngl's back; moderngl caches some state, so the callers (context.py's
raster-state applier, texture.py) own every piece of state they set here and never set it
through moderngl as well.
"""
import ctypes

_u, _i, _f, _d, _p = ctypes.c_uint, ctypes.c_int, ctypes.c_float, ctypes.c_double, ctypes.c_void_p

# name: (restype, argtypes)
_SIGNATURES = {
    "glEnable": (None, [_u]),
    "glDisable": (None, [_u]),
    "glGetError": (_u, []),
    "glFinish": (None, []),
    "glFlush": (None, []),
    "glViewport": (None, [_i, _i, _i, _i]),
    "glDepthRange": (None, [_d, _d]),
    "glScissor": (None, [_i, _i, _i, _i]),
    "glClearColor": (None, [_f, _f, _f, _f]),
    "glClearDepth": (None, [_d]),
    "glClearStencil": (None, [_i]),
    "glClear": (None, [_u]),
    "glColorMask": (None, [ctypes.c_ubyte] * 4),
    "glDepthMask": (None, [ctypes.c_ubyte]),
    "glDepthFunc": (None, [_u]),
    "glBlendFunc": (None, [_u, _u]),
    "glCullFace": (None, [_u]),
    "glFrontFace": (None, [_u]),
    "glStencilFunc": (None, [_u, _i, _u]),
    "glStencilOp": (None, [_u, _u, _u]),
    "glStencilMask": (None, [_u]),
    "glPolygonMode": (None, [_u, _u]),
    "glPolygonOffset": (None, [_f, _f]),
    "glLineWidth": (None, [_f]),
    "glPointSize": (None, [_f]),
    "glPointParameteri": (None, [_u, _i]),
    "glProvokingVertex": (None, [_u]),
    "glReadPixels": (None, [_i, _i, _i, _i, _u, _u, _p]),
    "glPixelStorei": (None, [_u, _i]),
    "glBindFramebuffer": (None, [_u, _u]),
    "glGenFramebuffers": (None, [_i, ctypes.POINTER(_u)]),
    "glDeleteFramebuffers": (None, [_i, ctypes.POINTER(_u)]),
    "glGenRenderbuffers": (None, [_i, ctypes.POINTER(_u)]),
    "glDeleteRenderbuffers": (None, [_i, ctypes.POINTER(_u)]),
    "glBindRenderbuffer": (None, [_u, _u]),
    "glRenderbufferStorage": (None, [_u, _u, _i, _i]),
    "glFramebufferRenderbuffer": (None, [_u, _u, _u, _u]),
    "glCheckFramebufferStatus": (_u, [_u]),
    "glActiveTexture": (None, [_u]),
    "glBindTexture": (None, [_u, _u]),
    "glTexParameteri": (None, [_u, _u, _i]),
    "glTexParameterf": (None, [_u, _u, _f]),
    "glTexParameterfv": (None, [_u, _u, ctypes.POINTER(_f)]),
    "glCopyTexImage2D": (None, [_u, _i, _u, _i, _i, _i, _i, _i]),
    "glCopyTexSubImage2D": (None, [_u, _i, _i, _i, _i, _i, _i, _i]),
    "glGenerateMipmap": (None, [_u]),
    "glGenTextures": (None, [_i, ctypes.POINTER(_u)]),
    "glDeleteTextures": (None, [_i, ctypes.POINTER(_u)]),
    "glTexImage1D": (None, [_u, _i, _i, _i, _i, _u, _u, _p]),
    "glTexImage2D": (None, [_u, _i, _i, _i, _i, _i, _u, _u, _p]),
    "glTexSubImage1D": (None, [_u, _i, _i, _i, _u, _u, _p]),
    "glTexSubImage2D": (None, [_u, _i, _i, _i, _i, _i, _u, _u, _p]),
    "glGetTexImage": (None, [_u, _i, _u, _u, _p]),
    "glTexImage3D": (None, [_u, _i, _i, _i, _i, _i, _i, _u, _u, _p]),
    "glTexSubImage3D": (None, [_u, _i, _i, _i, _i, _i, _i, _i, _u, _u, _p]),
    # glenv.glsl compiles translated shaders itself for the driver's compile log
    "glCreateShader": (_u, [_u]),
    "glShaderSource": (None, [_u, _i, ctypes.POINTER(ctypes.c_char_p), ctypes.POINTER(_i)]),
    "glCompileShader": (None, [_u]),
    "glGetShaderiv": (None, [_u, _u, ctypes.POINTER(_i)]),
    "glGetShaderInfoLog": (None, [_u, _i, ctypes.POINTER(_i), ctypes.c_char_p]),
    "glDeleteShader": (None, [_u]),
    "glVertexAttrib4f": (None, [_u, _f, _f, _f, _f]),
}


class RawGL:
    """GL functions resolved through `load(name) -> address` (eglGetProcAddress, OSMesaGetProcAddress)."""

    def __init__(self, load):
        self._load = load

    def __getattr__(self, name):
        restype, argtypes = _SIGNATURES[name]
        address = self._load(name)
        if not address:
            raise RuntimeError(f"the GL driver does not provide {name}")
        function = ctypes.CFUNCTYPE(restype, *argtypes)(address)
        setattr(self, name, function)  # resolve once
        return function
