"""The secondary colour (GL 1.4, EXT_secondary_color): glSecondaryColor*, its array, and the
queries. It rides as the texture-coordinate slot state.SECONDARY_COLOR_SLOT (current,
per vertex, compiled into lists and saved by glPushAttrib(GL_CURRENT_BIT) as the units' own
coordinates are); shadergen adds it after texturing where GL_COLOR_SUM is on, and lighting's
specular term in its place under GL_SEPARATE_SPECULAR_COLOR."""

from .. import enums as E
from .._lazy import lazy_numpy
from ..state import SECONDARY_COLOR_SLOT
from ._entry import _entry
from .arrays import _TYPES, _pointer
from .immediate import _BYTE, _INT, _SHORT, _UBYTE, _UINT, _USHORT, _texcoord

np = lazy_numpy(__name__)


def glSecondaryColor3f(r, g, b):
    _texcoord(SECONDARY_COLOR_SLOT, r, g, b, 1.0)  # stored as given (unclamped), alpha 1, as Mesa


def glSecondaryColor3fv(v):
    glSecondaryColor3f(v[0], v[1], v[2])


glSecondaryColor3d, glSecondaryColor3dv = glSecondaryColor3f, glSecondaryColor3fv


def _integer(convert):
    def color(r, g, b):
        glSecondaryColor3f(convert(r), convert(g), convert(b))

    def color_v(v):
        glSecondaryColor3f(convert(v[0]), convert(v[1]), convert(v[2]))
    return color, color_v


glSecondaryColor3b, glSecondaryColor3bv = _integer(_BYTE)
glSecondaryColor3s, glSecondaryColor3sv = _integer(_SHORT)
glSecondaryColor3i, glSecondaryColor3iv = _integer(_INT)
glSecondaryColor3ub, glSecondaryColor3ubv = _integer(_UBYTE)
glSecondaryColor3us, glSecondaryColor3usv = _integer(_USHORT)
glSecondaryColor3ui, glSecondaryColor3uiv = _integer(_UINT)


@_entry
def glSecondaryColorPointer(size, type, stride, pointer):
    # sizes 3 and 4 as Mesa (size 4's alpha is ignored by the colour sum)
    _pointer("secondarycolor", size, type, stride, pointer, "glSecondaryColorPointer", (3, 4), tuple(_TYPES))


for _name in [name for name in list(globals()) if name.startswith("glSecondaryColor")]:
    globals()[_name + "EXT"] = globals()[_name]


def _array_value(field):
    def query(ctx, state):
        array = ctx.client_arrays.get(("texcoord", SECONDARY_COLOR_SLOT))
        if array is None:
            return ((3, E.GL_FLOAT, 0)[field],)
        gl_type = next(t for t, d in _TYPES.items() if np.dtype(d) == np.dtype(array.dtype))
        return ((array.size, gl_type, array.stride)[field],)
    return query


QUERIES = {  # glGet pname -> f(ctx, state), as query._QUERIES
    E.GL_CURRENT_SECONDARY_COLOR: lambda ctx, state: state.texcoords[SECONDARY_COLOR_SLOT],
    E.GL_LIGHT_MODEL_COLOR_CONTROL: lambda ctx, state: (state.light_model_color_control,),
    E.GL_SECONDARY_COLOR_ARRAY_SIZE: _array_value(0),
    E.GL_SECONDARY_COLOR_ARRAY_TYPE: _array_value(1),
    E.GL_SECONDARY_COLOR_ARRAY_STRIDE: _array_value(2),
}

__all__ = [name for name in dir() if name.startswith("gl")]
