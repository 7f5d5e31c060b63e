"""GLUT geometry: freeglut 3.4's solids and wireframes, in PyOpenGL's spelling.

A port of freeglut's ``src/fg_geometry.c`` and ``src/fg_teapot.c`` / ``fg_teapot_data.h``:
the same vertex and normal arrays (float32, computed with the same float32/float64
arithmetic as the C code, glibc's double ``sin``/``cos``), the same index arrays and the
same draw calls (freeglut's GL 1.1 path: client vertex/normal/texcoord arrays drawn with
glDrawArrays / glDrawElements, client state enabled and then disabled again, as freeglut
does).  When the GL module has no glDrawElements, the identical primitives go out through
glBegin/glEnd instead (freeglut's own GL 1.0 path).  The teapot keeps freeglut's caches
too: its normals come from the first call's size.  tests/test_glu_shapes.py compares all of
it with the real libglut on Mesa.

Every GL call goes through the module attribute ``_gl`` looked up at call time; it defaults
to ``glenv.gl`` (imported on first use).  Setting ``glenv.shapes._gl = OpenGL.GL`` draws
the same geometry on a real GL.
"""
import math

import numpy as np

from . import enums as _enums

__all__ = [
    "glutSolidSphere", "glutWireSphere", "glutSolidCube", "glutWireCube",
    "glutSolidTorus", "glutWireTorus", "glutSolidCone", "glutWireCone",
    "glutSolidCylinder", "glutWireCylinder", "glutSolidTeapot", "glutWireTeapot",
    "glutSolidDodecahedron", "glutWireDodecahedron", "glutSolidOctahedron",
    "glutWireOctahedron", "glutSolidTetrahedron", "glutWireTetrahedron",
    "glutSolidIcosahedron", "glutWireIcosahedron", "glutSolidRhombicDodecahedron",
    "glutWireRhombicDodecahedron", "glutSolidSierpinskiSponge", "glutWireSierpinskiSponge",
]

# The GL module the shapes draw through; None means glenv.gl, imported on first use.
_gl = None
# None: client arrays when the GL module has glDrawElements, else glBegin/glEnd.
# True / False force one path (the tests run both against freeglut).
USE_CLIENT_ARRAYS = None


def _GL():
    global _gl
    if _gl is None:
        from . import gl as _glmod

        _gl = _glmod
    return _gl


F = np.float32
_GL_TRIANGLES = _enums.GL_TRIANGLES
_GL_TRIANGLE_STRIP = _enums.GL_TRIANGLE_STRIP
_GL_LINE_LOOP = _enums.GL_LINE_LOOP
_GL_LINE_STRIP = _enums.GL_LINE_STRIP
_GL_LINES = _enums.GL_LINES


def _f32(seq):
    return np.ascontiguousarray(np.asarray(seq, dtype=np.float32))


def _u16(seq):
    # GLushort stores wrap modulo 2**16, as in freeglut past 65535 vertices
    return np.ascontiguousarray((np.asarray(seq, dtype=np.int64) & 0xFFFF).astype(np.uint16))


def _arrays(gl):
    if USE_CLIENT_ARRAYS is None:
        return hasattr(gl, "glDrawElements")
    return USE_CLIENT_ARRAYS


# ---------------------------------------------------------------------------------------
# Drawing (fghDrawGeometrySolid11 / Wire11, and the GL 1.0 versions)


def _draw_solid(vertices, normals, texcs, idx, num_parts, num_per_part):
    """vertices, normals: (N, 3) float32; texcs: (N, 2) float32 or None; idx: uint16 or None."""
    gl = _GL()
    if _arrays(gl):
        gl.glEnableClientState(_enums.GL_VERTEX_ARRAY)
        gl.glEnableClientState(_enums.GL_NORMAL_ARRAY)
        gl.glVertexPointer(3, _enums.GL_FLOAT, 0, vertices)
        gl.glNormalPointer(_enums.GL_FLOAT, 0, normals)
        if texcs is not None:
            gl.glEnableClientState(_enums.GL_TEXTURE_COORD_ARRAY)
            gl.glTexCoordPointer(2, _enums.GL_FLOAT, 0, texcs)
        if idx is None:
            gl.glDrawArrays(_GL_TRIANGLES, 0, len(vertices))
        elif num_parts > 1:
            for i in range(num_parts):
                gl.glDrawElements(_GL_TRIANGLE_STRIP, num_per_part, _enums.GL_UNSIGNED_SHORT,
                                  idx[i * num_per_part:(i + 1) * num_per_part])
        else:
            gl.glDrawElements(_GL_TRIANGLES, num_per_part, _enums.GL_UNSIGNED_SHORT, idx)
        gl.glDisableClientState(_enums.GL_VERTEX_ARRAY)
        gl.glDisableClientState(_enums.GL_NORMAL_ARRAY)
        if texcs is not None:
            gl.glDisableClientState(_enums.GL_TEXTURE_COORD_ARRAY)
        return
    glBegin, glEnd, glNormal3f, glVertex3f = gl.glBegin, gl.glEnd, gl.glNormal3f, gl.glVertex3f
    glTexCoord2f = gl.glTexCoord2f
    V, N = vertices.tolist(), normals.tolist()
    T = texcs.tolist() if texcs is not None else None

    def emit(indices):
        for k in indices:
            if T is not None:
                glTexCoord2f(*T[k])
            glNormal3f(*N[k])
            glVertex3f(*V[k])

    if idx is None:
        glBegin(_GL_TRIANGLES)
        emit(range(len(V)))
        glEnd()
    elif num_parts > 1:
        I = idx.tolist()
        for i in range(num_parts):
            glBegin(_GL_TRIANGLE_STRIP)
            emit(I[i * num_per_part:(i + 1) * num_per_part])
            glEnd()
    else:
        glBegin(_GL_TRIANGLES)
        emit(idx[:num_per_part].tolist())
        glEnd()


def _draw_wire(vertices, normals, idx, num_parts, num_per_part, mode, idx2=None, num_parts2=0,
               num_per_part2=0):
    gl = _GL()
    if _arrays(gl):
        gl.glEnableClientState(_enums.GL_VERTEX_ARRAY)
        gl.glEnableClientState(_enums.GL_NORMAL_ARRAY)
        gl.glVertexPointer(3, _enums.GL_FLOAT, 0, vertices)
        gl.glNormalPointer(_enums.GL_FLOAT, 0, normals)
        if idx is None:
            for i in range(num_parts):
                gl.glDrawArrays(mode, i * num_per_part, num_per_part)
        else:
            for i in range(num_parts):
                gl.glDrawElements(mode, num_per_part, _enums.GL_UNSIGNED_SHORT,
                                  idx[i * num_per_part:(i + 1) * num_per_part])
        if idx2 is not None:
            for i in range(num_parts2):
                gl.glDrawElements(_GL_LINE_LOOP, num_per_part2, _enums.GL_UNSIGNED_SHORT,
                                  idx2[i * num_per_part2:(i + 1) * num_per_part2])
        gl.glDisableClientState(_enums.GL_VERTEX_ARRAY)
        gl.glDisableClientState(_enums.GL_NORMAL_ARRAY)
        return
    glBegin, glEnd, glNormal3f, glVertex3f = gl.glBegin, gl.glEnd, gl.glNormal3f, gl.glVertex3f
    V, N = vertices.tolist(), normals.tolist()

    def strip(m, indices):
        glBegin(m)
        for k in indices:
            glNormal3f(*N[k])
            glVertex3f(*V[k])
        glEnd()

    I = list(range(len(V))) if idx is None else idx.tolist()
    for i in range(num_parts):
        strip(mode, I[i * num_per_part:(i + 1) * num_per_part])
    if idx2 is not None:
        I2 = idx2.tolist()
        for i in range(num_parts2):
            strip(_GL_LINE_LOOP, I2[i * num_per_part2:(i + 1) * num_per_part2])


# ---------------------------------------------------------------------------------------
# Polyhedra (faces expanded so every vertex carries its face normal)

_VERT4_DECOMP = (0, 1, 2, 0, 2, 3)            # quad: 2 triangles
_VERT5_DECOMP = (0, 1, 2, 0, 2, 4, 4, 2, 3)   # pentagon: 3 triangles


class _Polyhedron:
    def __init__(self, v, n, vi, edges):
        v, n = _f32(v).reshape(-1, 3), _f32(n).reshape(-1, 3)
        faces = len(vi) // edges
        self.faces, self.edges = faces, edges
        self.verts = _f32([v[vi[k]] for k in range(len(vi))])
        self.norms = _f32([n[k // edges] for k in range(len(vi))])
        decomp = {3: None, 4: _VERT4_DECOMP, 5: _VERT5_DECOMP}[edges]
        self.idx = None if decomp is None else _u16(
            [f * edges + d for f in range(faces) for d in decomp])

    def draw(self, wire, verts=None):
        verts = self.verts if verts is None else verts
        if wire:
            _draw_wire(verts, self.norms, None, self.faces, self.edges, _GL_LINE_LOOP)
        elif self.idx is None:
            _draw_solid(verts, self.norms, None, None, 1, 0)
        else:
            _draw_solid(verts, self.norms, None, self.idx, 1, len(self.idx))


_CUBE = _Polyhedron(
    [.5, .5, .5, -.5, .5, .5, -.5, -.5, .5, .5, -.5, .5,
     .5, -.5, -.5, .5, .5, -.5, -.5, .5, -.5, -.5, -.5, -.5],
    [0, 0, 1, 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1, 0, 0, 0, -1],
    [0, 1, 2, 3, 0, 3, 4, 5, 0, 5, 6, 1, 1, 6, 7, 2, 7, 4, 3, 2, 4, 7, 6, 5], 4)

_DODECAHEDRON = _Polyhedron(
    [0.0, 1.61803398875, 0.61803398875, -1.0, 1.0, 1.0, -0.61803398875, 0.0, 1.61803398875,
     0.61803398875, 0.0, 1.61803398875, 1.0, 1.0, 1.0, 0.0, 1.61803398875, -0.61803398875,
     1.0, 1.0, -1.0, 0.61803398875, 0.0, -1.61803398875, -0.61803398875, 0.0, -1.61803398875,
     -1.0, 1.0, -1.0, 0.0, -1.61803398875, 0.61803398875, 1.0, -1.0, 1.0,
     -1.0, -1.0, 1.0, 0.0, -1.61803398875, -0.61803398875, -1.0, -1.0, -1.0,
     1.0, -1.0, -1.0, 1.61803398875, -0.61803398875, 0.0, 1.61803398875, 0.61803398875, 0.0,
     -1.61803398875, 0.61803398875, 0.0, -1.61803398875, -0.61803398875, 0.0],
    [0.0, 0.525731112119, 0.850650808354, 0.0, 0.525731112119, -0.850650808354,
     0.0, -0.525731112119, 0.850650808354, 0.0, -0.525731112119, -0.850650808354,
     0.850650808354, 0.0, 0.525731112119, -0.850650808354, 0.0, 0.525731112119,
     0.850650808354, 0.0, -0.525731112119, -0.850650808354, 0.0, -0.525731112119,
     0.525731112119, 0.850650808354, 0.0, 0.525731112119, -0.850650808354, 0.0,
     -0.525731112119, 0.850650808354, 0.0, -0.525731112119, -0.850650808354, 0.0],
    [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 3, 2, 12, 13, 14, 8, 7, 15,
     3, 11, 16, 17, 4, 2, 1, 18, 19, 12, 7, 6, 17, 16, 15, 8, 14, 19, 18, 9,
     17, 6, 5, 0, 4, 16, 11, 10, 13, 15, 18, 1, 0, 5, 9, 19, 14, 13, 10, 12], 5)

_ICOSAHEDRON = _Polyhedron(
    [1.0, 0.0, 0.0, 0.447213595500, 0.894427191000, 0.0,
     0.447213595500, 0.276393202252, 0.850650808354, 0.447213595500, -0.723606797748, 0.525731112119,
     0.447213595500, -0.723606797748, -0.525731112119, 0.447213595500, 0.276393202252, -0.850650808354,
     -0.447213595500, -0.894427191000, 0.0, -0.447213595500, -0.276393202252, 0.850650808354,
     -0.447213595500, 0.723606797748, 0.525731112119, -0.447213595500, 0.723606797748, -0.525731112119,
     -0.447213595500, -0.276393202252, -0.850650808354, -1.0, 0.0, 0.0],
    [0.760845213037948, 0.470228201835026, 0.341640786498800,
     0.760845213036861, -0.179611190632978, 0.552786404500000,
     0.760845213033849, -0.581234022404097, 0.0,
     0.760845213036861, -0.179611190632978, -0.552786404500000,
     0.760845213037948, 0.470228201835026, -0.341640786498800,
     0.179611190628666, 0.760845213037948, 0.552786404498399,
     0.179611190634277, -0.290617011204044, 0.894427191000000,
     0.179611190633958, -0.940456403667806, 0.0,
     0.179611190634278, -0.290617011204044, -0.894427191000000,
     0.179611190628666, 0.760845213037948, -0.552786404498399,
     -0.179611190633958, 0.940456403667806, 0.0,
     -0.179611190634277, 0.290617011204044, 0.894427191000000,
     -0.179611190628666, -0.760845213037948, 0.552786404498399,
     -0.179611190628666, -0.760845213037948, -0.552786404498399,
     -0.179611190634277, 0.290617011204044, -0.894427191000000,
     -0.760845213036861, 0.179611190632978, -0.552786404500000,
     -0.760845213033849, 0.581234022404097, 0.0,
     -0.760845213036861, 0.179611190632978, 0.552786404500000,
     -0.760845213037948, -0.470228201835026, 0.341640786498800,
     -0.760845213037948, -0.470228201835026, -0.341640786498800],
    [0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0, 5, 1, 1, 8, 2, 2, 7, 3, 3, 6, 4, 4, 10, 5, 5, 9, 1,
     1, 9, 8, 2, 8, 7, 3, 7, 6, 4, 6, 10, 5, 10, 9, 11, 9, 10, 11, 8, 9, 11, 7, 8, 11, 6, 7,
     11, 10, 6], 3)

_OCTAHEDRON = _Polyhedron(
    [1, 0, 0, 0, 1, 0, 0, 0, 1, -1, 0, 0, 0, -1, 0, 0, 0, -1],
    [s * 0.577350269189 for n in
     [(1, 1, 1), (1, 1, -1), (1, -1, 1), (1, -1, -1), (-1, 1, 1), (-1, 1, -1), (-1, -1, 1), (-1, -1, -1)]
     for s in n],
    [0, 1, 2, 0, 5, 1, 0, 2, 4, 0, 4, 5, 3, 2, 1, 3, 1, 5, 3, 4, 2, 3, 5, 4], 3)

_RHOMBIC_DODECAHEDRON = _Polyhedron(
    [0.0, 0.0, 1.0, 0.707106781187, 0.0, 0.5, 0.0, 0.707106781187, 0.5,
     -0.707106781187, 0.0, 0.5, 0.0, -0.707106781187, 0.5, 0.707106781187, 0.707106781187, 0.0,
     -0.707106781187, 0.707106781187, 0.0, -0.707106781187, -0.707106781187, 0.0,
     0.707106781187, -0.707106781187, 0.0, 0.707106781187, 0.0, -0.5, 0.0, 0.707106781187, -0.5,
     -0.707106781187, 0.0, -0.5, 0.0, -0.707106781187, -0.5, 0.0, 0.0, -1.0],
    [0.353553390594, 0.353553390594, 0.5, -0.353553390594, 0.353553390594, 0.5,
     -0.353553390594, -0.353553390594, 0.5, 0.353553390594, -0.353553390594, 0.5,
     0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0, 0.0,
     0.353553390594, 0.353553390594, -0.5, -0.353553390594, 0.353553390594, -0.5,
     -0.353553390594, -0.353553390594, -0.5, 0.353553390594, -0.353553390594, -0.5],
    [0, 1, 5, 2, 0, 2, 6, 3, 0, 3, 7, 4, 0, 4, 8, 1, 5, 10, 6, 2, 6, 11, 7, 3,
     7, 12, 8, 4, 8, 9, 5, 1, 5, 9, 13, 10, 6, 10, 13, 11, 7, 11, 13, 12, 8, 12, 13, 9], 4)

_TETRAHEDRON = _Polyhedron(
    [1.0, 0.0, 0.0, -0.333333333333, 0.942809041582, 0.0,
     -0.333333333333, -0.471404520791, 0.816496580928,
     -0.333333333333, -0.471404520791, -0.816496580928],
    [-1.0, 0.0, 0.0, 0.333333333333, -0.942809041582, 0.0,
     0.333333333333, 0.471404520791, -0.816496580928,
     0.333333333333, 0.471404520791, 0.816496580928],
    [1, 3, 2, 0, 2, 3, 0, 3, 1, 0, 1, 2], 3)


def glutSolidCube(size):
    _CUBE.draw(False, _CUBE.verts * F(size))


def glutWireCube(size):
    _CUBE.draw(True, _CUBE.verts * F(size))


def glutSolidDodecahedron():
    _DODECAHEDRON.draw(False)


def glutWireDodecahedron():
    _DODECAHEDRON.draw(True)


def glutSolidIcosahedron():
    _ICOSAHEDRON.draw(False)


def glutWireIcosahedron():
    _ICOSAHEDRON.draw(True)


def glutSolidOctahedron():
    _OCTAHEDRON.draw(False)


def glutWireOctahedron():
    _OCTAHEDRON.draw(True)


def glutSolidRhombicDodecahedron():
    _RHOMBIC_DODECAHEDRON.draw(False)


def glutWireRhombicDodecahedron():
    _RHOMBIC_DODECAHEDRON.draw(True)


def glutSolidTetrahedron():
    _TETRAHEDRON.draw(False)


def glutWireTetrahedron():
    _TETRAHEDRON.draw(True)


def _sponge(num_levels, offset, scale, out_v, out_n):
    """fghSierpinskiSpongeGenerate: 4**levels tetrahedra, offsets kept in double."""
    tv, tn = _TETRA_V, _TETRA_N
    if num_levels == 0:
        base = F(offset[0]), F(offset[1]), F(offset[2])
        for k in range(len(_TETRA_VI)):
            out_v.append([base[c] + scale * tv[_TETRA_VI[k], c] for c in range(3)])
            out_n.append(tn[k // 3])
        return
    scale = scale / F(2)
    for i in range(4):
        local = [offset[c] + float(scale * tv[i, c]) for c in range(3)]
        _sponge(num_levels - 1, local, scale, out_v, out_n)


_TETRA_V = _f32([1.0, 0.0, 0.0, -0.333333333333, 0.942809041582, 0.0,
                 -0.333333333333, -0.471404520791, 0.816496580928,
                 -0.333333333333, -0.471404520791, -0.816496580928]).reshape(4, 3)
_TETRA_N = _f32([-1.0, 0.0, 0.0, 0.333333333333, -0.942809041582, 0.0,
                 0.333333333333, 0.471404520791, -0.816496580928,
                 0.333333333333, 0.471404520791, 0.816496580928]).reshape(4, 3)
_TETRA_VI = (1, 3, 2, 0, 2, 3, 0, 3, 1, 0, 1, 2)


def _sierpinski(num_levels, offset, scale, wire):
    num_levels = int(num_levels)
    if num_levels < 0:
        return
    verts, norms = [], []
    offset = [float(c) for c in offset]
    _sponge(num_levels, offset, F(scale), verts, norms)
    verts, norms = _f32(verts), _f32(norms)
    if wire:
        _draw_wire(verts, norms, None, len(verts) // 3, 3, _GL_LINE_LOOP)
    else:
        _draw_solid(verts, norms, None, None, 1, 0)


def glutSolidSierpinskiSponge(num_levels, offset, scale):
    _sierpinski(num_levels, offset, scale, False)


def glutWireSierpinskiSponge(num_levels, offset, scale):
    _sierpinski(num_levels, offset, scale, True)


# ---------------------------------------------------------------------------------------
# Shapes with a circular cross-section


def _circle_table(n, half_circle):
    """fghCircleTable: |n|+1 samples; the last repeats the first (or is cos pi)."""
    size = abs(n)
    angle = F(1 if half_circle else 2) * F(math.pi) / F(n if n != 0 else 1)
    sint = np.zeros(size + 1, dtype=np.float32)
    cost = np.zeros(size + 1, dtype=np.float32)
    sint[0], cost[0] = 0.0, 1.0
    for i in range(1, size):
        a = float(angle * F(i))  # float product, then the double sin
        sint[i] = math.sin(a)
        cost[i] = math.cos(a)
    if half_circle:
        sint[size], cost[size] = 0.0, -1.0
    else:
        sint[size], cost[size] = sint[0], cost[0]
    return sint, cost


def _sphere(radius, slices, stacks, wire):
    radius, slices, stacks = F(radius), int(slices), int(stacks)
    if slices <= 0 or stacks < 2:
        return
    n_vert = slices * (stacks - 1) + 2
    sint1, cost1 = _circle_table(-slices, False)
    sint2, cost2 = _circle_table(stacks, True)
    x = cost1[None, :slices] * sint2[1:stacks, None]  # [stack i, slice j]
    y = sint1[None, :slices] * sint2[1:stacks, None]
    z = np.broadcast_to(cost2[1:stacks, None], x.shape)
    ring_n = np.stack([x, y, z], axis=-1).reshape(-1, 3)
    normals = _f32(np.concatenate([[[0, 0, 1]], ring_n, [[0, 0, -1]]]))
    vertices = _f32(np.concatenate([[[0, 0, radius]], ring_n * radius, [[0, 0, -radius]]]))

    if wire:
        slice_idx = []
        for i in range(slices):
            slice_idx += [0] + [1 + i + j * slices for j in range(stacks - 1)] + [n_vert - 1]
        stack_idx = [1 + i * slices + j for i in range(stacks - 1) for j in range(slices)]
        _draw_wire(vertices, normals, _u16(slice_idx), slices, stacks + 1, _GL_LINE_STRIP,
                   _u16(stack_idx), stacks - 1, slices)
        return
    idx = []
    for j in range(slices):          # top stack
        idx += [j + 1, 0]
    idx += [1, 0]
    for i in range(stacks - 2):      # middle stacks
        offset = 1 + i * slices
        for j in range(slices):
            idx += [offset + j + slices, offset + j]
        idx += [offset + slices, offset]
    offset = 1 + (stacks - 2) * slices   # bottom stack
    for j in range(slices):
        idx += [n_vert - 1, offset + j]
    idx += [n_vert - 1, offset]
    _draw_solid(vertices, normals, None, _u16(idx), stacks, (slices + 1) * 2)


def _cone(base, height, slices, stacks, wire):
    base, height, slices, stacks = F(base), F(height), int(slices), int(stacks)
    z, r = F(0), base
    z_step = height / F(stacks if stacks > 0 else 1)
    r_step = base / F(stacks if stacks > 0 else 1)
    hyp = math.sqrt(float(height * height + base * base))  # float sum, double sqrt
    cosn, sinn = F(float(height) / hyp), F(float(base) / hyp)
    if slices <= 0 or stacks < 1:
        return
    n_vert = slices * (stacks + 2) + 1
    sint, cost = _circle_table(-slices, False)
    sint, cost = sint[:slices], cost[:slices]
    zeros, ones = np.zeros(slices, np.float32), np.ones(slices, np.float32)
    verts = [np.array([[0, 0, z]], np.float32), np.stack([cost * r, sint * r, zeros + z], -1)]
    norms = [np.array([[0, 0, -1]], np.float32), np.stack([zeros, zeros, -ones], -1)]
    side_n = np.stack([cost * cosn, sint * cosn, zeros + sinn], -1)
    for _ in range(stacks + 1):
        verts.append(np.stack([cost * r, sint * r, zeros + z], -1))
        norms.append(side_n)
        z = z + z_step   # accumulated in float, as freeglut does
        r = r - r_step
    vertices, normals = _f32(np.concatenate(verts)), _f32(np.concatenate(norms))
    assert len(vertices) == n_vert

    if wire:
        stack_idx = [1 + (i + 1) * slices + j for i in range(stacks) for j in range(slices)]
        slice_idx = []
        for i in range(slices):
            slice_idx += [1 + i + slices, 1 + i + (stacks + 1) * slices]
        _draw_wire(vertices, normals, _u16(slice_idx), 1, slices * 2, _GL_LINES,
                   _u16(stack_idx), stacks, slices)
        return
    idx = []
    for j in range(slices):
        idx += [0, j + 1]
    idx += [0, 1]
    for i in range(stacks):
        offset = 1 + (i + 1) * slices
        for j in range(slices):
            idx += [offset + j, offset + j + slices]
        idx += [offset, offset + slices]
    _draw_solid(vertices, normals, None, _u16(idx), stacks + 1, (slices + 1) * 2)


def _cylinder(radius, height, slices, stacks, wire):
    radius, height, slices, stacks = F(radius), F(height), int(slices), int(stacks)
    z_step = height / F(stacks if stacks > 0 else 1)
    if slices <= 0 or stacks < 1:
        return
    n_vert = slices * (stacks + 3) + 2
    sint, cost = _circle_table(-slices, False)
    sint, cost = sint[:slices], cost[:slices]
    zeros, ones = np.zeros(slices, np.float32), np.ones(slices, np.float32)
    z = F(0)
    verts = [np.array([[0, 0, 0]], np.float32), np.stack([cost * radius, sint * radius, zeros + z], -1)]
    norms = [np.array([[0, 0, -1]], np.float32), np.stack([zeros, zeros, -ones], -1)]
    for _ in range(stacks + 1):
        verts.append(np.stack([cost * radius, sint * radius, zeros + z], -1))
        norms.append(np.stack([cost, sint, zeros], -1))
        z = z + z_step
    z = z - z_step
    verts.append(np.stack([cost * radius, sint * radius, zeros + z], -1))
    norms.append(np.stack([zeros, zeros, ones], -1))
    verts.append(np.array([[0, 0, height]], np.float32))
    norms.append(np.array([[0, 0, 1]], np.float32))
    vertices, normals = _f32(np.concatenate(verts)), _f32(np.concatenate(norms))
    assert len(vertices) == n_vert

    if wire:
        stack_idx = [1 + (i + 1) * slices + j for i in range(stacks + 1) for j in range(slices)]
        slice_idx = []
        for i in range(slices):
            slice_idx += [1 + i + slices, 1 + i + (stacks + 1) * slices]
        _draw_wire(vertices, normals, _u16(slice_idx), 1, slices * 2, _GL_LINES,
                   _u16(stack_idx), stacks + 1, slices)
        return
    idx = []
    for j in range(slices):
        idx += [0, j + 1]
    idx += [0, 1]
    for i in range(stacks):
        offset = 1 + (i + 1) * slices
        for j in range(slices):
            idx += [offset + j, offset + j + slices]
        idx += [offset, offset + slices]
    offset = 1 + (stacks + 2) * slices
    for j in range(slices):
        idx += [offset + j, n_vert - 1]
    idx += [offset, n_vert - 1]
    _draw_solid(vertices, normals, None, _u16(idx), stacks + 2, (slices + 1) * 2)


def _torus(inner, outer, sides, rings, wire):
    iradius, oradius, sides, rings = F(inner), F(outer), int(sides), int(rings)
    if sides < 2 or rings < 2:
        return
    spsi, cpsi = _circle_table(rings, False)
    sphi, cphi = _circle_table(-sides, False)
    cpsi, spsi = cpsi[:rings, None], spsi[:rings, None]   # [ring j, side i]
    cphi, sphi = cphi[None, :sides], sphi[None, :sides]
    rad = oradius + cphi * iradius
    shape = (rings, sides)
    vertices = np.stack([cpsi * rad, spsi * rad, np.broadcast_to(sphi * iradius, shape)], -1)
    normals = np.stack([cpsi * cphi, spsi * cphi, np.broadcast_to(sphi, shape)], -1)
    vertices, normals = _f32(vertices.reshape(-1, 3)), _f32(normals.reshape(-1, 3))

    if wire:
        ring_idx = [j * sides + i for j in range(rings) for i in range(sides)]
        side_idx = [j * sides + i for i in range(sides) for j in range(rings)]
        _draw_wire(vertices, normals, _u16(ring_idx), rings, sides, _GL_LINE_LOOP,
                   _u16(side_idx), sides, rings)
        return
    idx = []
    for i in range(sides):
        ioff = -i if i == sides - 1 else 1
        for j in range(rings):
            offset = j * sides + i
            idx += [offset, offset + ioff]
        idx += [i, i + ioff]
    _draw_solid(vertices, normals, None, _u16(idx), sides, (rings + 1) * 2)


def glutSolidSphere(radius, slices, stacks):
    _sphere(radius, slices, stacks, False)


def glutWireSphere(radius, slices, stacks):
    _sphere(radius, slices, stacks, True)


def glutSolidCone(base, height, slices, stacks):
    _cone(base, height, slices, stacks, False)


def glutWireCone(base, height, slices, stacks):
    _cone(base, height, slices, stacks, True)


def glutSolidCylinder(radius, height, slices, stacks):
    _cylinder(radius, height, slices, stacks, False)


def glutWireCylinder(radius, height, slices, stacks):
    _cylinder(radius, height, slices, stacks, True)


def glutSolidTorus(innerRadius, outerRadius, nsides, rings):
    _torus(innerRadius, outerRadius, nsides, rings, False)


def glutWireTorus(innerRadius, outerRadius, nsides, rings):
    _torus(innerRadius, outerRadius, nsides, rings, True)


# ---------------------------------------------------------------------------------------
# Teapot (fg_teapot.c): 10 input Bezier patches, the first 6 rotated into all four
# quadrants, the last 4 mirrored across the x-y plane; 8x8 samples per patch (solid),
# 10x10 (wire).

_SOLID_N_SUBDIV = 8
_WIRE_N_SUBDIV = 10

_PATCHDATA_TEAPOT = [
    [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15],            # rim
    [12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27],  # body
    [24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39],
    [40, 41, 42, 40, 43, 44, 45, 46, 47, 47, 47, 47, 48, 49, 50, 51],  # lid
    [48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63],
    [64, 64, 64, 64, 65, 66, 67, 68, 69, 70, 71, 72, 39, 38, 37, 36],  # bottom
    [73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88],  # handle
    [85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100],
    [101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116],  # spout
    [113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128],
]

_CPDATA_TEAPOT = np.array([
    (1.40000, 0.00000, 2.40000), (1.40000, -0.78400, 2.40000), (0.78400, -1.40000, 2.40000),
    (0.00000, -1.40000, 2.40000), (1.33750, 0.00000, 2.53125), (1.33750, -0.74900, 2.53125),
    (0.74900, -1.33750, 2.53125), (0.00000, -1.33750, 2.53125), (1.43750, 0.00000, 2.53125),
    (1.43750, -0.80500, 2.53125), (0.80500, -1.43750, 2.53125), (0.00000, -1.43750, 2.53125),
    (1.50000, 0.00000, 2.40000), (1.50000, -0.84000, 2.40000), (0.84000, -1.50000, 2.40000),
    (0.00000, -1.50000, 2.40000), (1.75000, 0.00000, 1.87500), (1.75000, -0.98000, 1.87500),
    (0.98000, -1.75000, 1.87500), (0.00000, -1.75000, 1.87500), (2.00000, 0.00000, 1.35000),
    (2.00000, -1.12000, 1.35000), (1.12000, -2.00000, 1.35000), (0.00000, -2.00000, 1.35000),
    (2.00000, 0.00000, 0.90000), (2.00000, -1.12000, 0.90000), (1.12000, -2.00000, 0.90000),
    (0.00000, -2.00000, 0.90000), (2.00000, 0.00000, 0.45000), (2.00000, -1.12000, 0.45000),
    (1.12000, -2.00000, 0.45000), (0.00000, -2.00000, 0.45000), (1.50000, 0.00000, 0.22500),
    (1.50000, -0.84000, 0.22500), (0.84000, -1.50000, 0.22500), (0.00000, -1.50000, 0.22500),
    (1.50000, 0.00000, 0.15000), (1.50000, -0.84000, 0.15000), (0.84000, -1.50000, 0.15000),
    (0.00000, -1.50000, 0.15000), (0.00000, 0.00000, 3.15000), (0.00000, -0.00200, 3.15000),
    (0.00200, 0.00000, 3.15000), (0.80000, 0.00000, 3.15000), (0.80000, -0.45000, 3.15000),
    (0.45000, -0.80000, 3.15000), (0.00000, -0.80000, 3.15000), (0.00000, 0.00000, 2.85000),
    (0.20000, 0.00000, 2.70000), (0.20000, -0.11200, 2.70000), (0.11200, -0.20000, 2.70000),
    (0.00000, -0.20000, 2.70000), (0.40000, 0.00000, 2.55000), (0.40000, -0.22400, 2.55000),
    (0.22400, -0.40000, 2.55000), (0.00000, -0.40000, 2.55000), (1.30000, 0.00000, 2.55000),
    (1.30000, -0.72800, 2.55000), (0.72800, -1.30000, 2.55000), (0.00000, -1.30000, 2.55000),
    (1.30000, 0.00000, 2.40000), (1.30000, -0.72800, 2.40000), (0.72800, -1.30000, 2.40000),
    (0.00000, -1.30000, 2.40000), (0.00000, 0.00000, 0.00000), (0.00000, -1.42500, 0.00000),
    (0.79800, -1.42500, 0.00000), (1.42500, -0.79800, 0.00000), (1.42500, 0.00000, 0.00000),
    (0.00000, -1.50000, 0.07500), (0.84000, -1.50000, 0.07500), (1.50000, -0.84000, 0.07500),
    (1.50000, 0.00000, 0.07500), (-1.60000, 0.00000, 2.02500), (-1.60000, -0.30000, 2.02500),
    (-1.50000, -0.30000, 2.25000), (-1.50000, 0.00000, 2.25000), (-2.30000, 0.00000, 2.02500),
    (-2.30000, -0.30000, 2.02500), (-2.50000, -0.30000, 2.25000), (-2.50000, 0.00000, 2.25000),
    (-2.70000, 0.00000, 2.02500), (-2.70000, -0.30000, 2.02500), (-3.00000, -0.30000, 2.25000),
    (-3.00000, 0.00000, 2.25000), (-2.70000, 0.00000, 1.80000), (-2.70000, -0.30000, 1.80000),
    (-3.00000, -0.30000, 1.80000), (-3.00000, 0.00000, 1.80000), (-2.70000, 0.00000, 1.57500),
    (-2.70000, -0.30000, 1.57500), (-3.00000, -0.30000, 1.35000), (-3.00000, 0.00000, 1.35000),
    (-2.50000, 0.00000, 1.12500), (-2.50000, -0.30000, 1.12500), (-2.65000, -0.30000, 0.93750),
    (-2.65000, 0.00000, 0.93750), (-2.00000, 0.00000, 0.90000), (-2.00000, -0.30000, 0.90000),
    (-1.90000, -0.30000, 0.60000), (-1.90000, 0.00000, 0.60000), (1.70000, 0.00000, 1.42500),
    (1.70000, -0.66000, 1.42500), (1.70000, -0.66000, 0.60000), (1.70000, 0.00000, 0.60000),
    (2.60000, 0.00000, 1.42500), (2.60000, -0.66000, 1.42500), (3.10000, -0.66000, 0.82500),
    (3.10000, 0.00000, 0.82500), (2.30000, 0.00000, 2.10000), (2.30000, -0.25000, 2.10000),
    (2.40000, -0.25000, 2.02500), (2.40000, 0.00000, 2.02500), (2.70000, 0.00000, 2.40000),
    (2.70000, -0.25000, 2.40000), (3.30000, -0.25000, 2.40000), (3.30000, 0.00000, 2.40000),
    (2.80000, 0.00000, 2.47500), (2.80000, -0.25000, 2.47500), (3.52500, -0.25000, 2.49375),
    (3.52500, 0.00000, 2.49375), (2.90000, 0.00000, 2.47500), (2.90000, -0.15000, 2.47500),
    (3.45000, -0.15000, 2.51250), (3.45000, 0.00000, 2.51250), (2.80000, 0.00000, 2.40000),
    (2.80000, -0.15000, 2.40000), (3.20000, -0.15000, 2.40000), (3.20000, 0.00000, 2.40000),
], dtype=np.float32)


def _bernstein(n_subdivs):
    """pregenBernstein: Bernstein values and first derivatives, float arithmetic."""
    b0 = np.zeros((n_subdivs, 4), np.float32)
    b1 = np.zeros((n_subdivs, 4), np.float32)
    three, six = F(3), F(6)
    for s in range(n_subdivs):
        x = F(s) / F(n_subdivs - 1.0)
        invx = F(1) - x
        temp = invx * invx
        b0[s, 0], b1[s, 0] = invx * temp, F(-3) * temp
        b0[s, 1], b1[s, 1] = three * x * temp, three * temp - six * x * invx
        temp = x * x
        b0[s, 2], b1[s, 2] = three * temp * invx, six * x * invx - three * temp
        b0[s, 3], b1[s, 3] = x * temp, three * temp
    return b0, b1


def _rot_or_reflect(flag, vals):
    """vals: (n, n, 3) for one patch -> the flag copies, in freeglut's order."""
    if flag == 4:
        x, y, z = vals[..., 0], vals[..., 1], vals[..., 2]
        return [vals, np.stack([z, y, -x], -1), np.stack([-x, y, -z], -1), np.stack([-z, y, x], -1)]
    if flag == 2:
        flipped = vals[::-1].copy()   # reverse row order to keep the winding
        flipped[..., 2] = -flipped[..., 2]
        return [vals, flipped]
    return [vals]


def _eval_bezier(cp, b0, b1, with_normals):
    """evalBezierWithNorm / evalBezier for one patch, same summation order (float32)."""
    n = b0.shape[0]
    verts = np.zeros((n, n, 3), np.float32)   # [u, v]
    tan1 = np.zeros((n, n, 3), np.float32)
    tan2 = np.zeros((n, n, 3), np.float32)
    for i in range(4):
        vert_0 = np.zeros((n, 3), np.float32)   # [v]
        vert_1 = np.zeros((n, 3), np.float32)
        for j in range(4):
            vert_0 = vert_0 + b0[:, j, None] * cp[i, j]
            vert_1 = vert_1 + b1[:, j, None] * cp[i, j]
        verts = verts + b0[:, i, None, None] * vert_0[None]
        if with_normals:
            tan1 = tan1 + b0[:, i, None, None] * vert_1[None]
            tan2 = tan2 + b1[:, i, None, None] * vert_0[None]
    if not with_normals:
        return verts, None
    t1x, t1y, t1z = tan1[..., 0], tan1[..., 1], tan1[..., 2]
    t2x, t2y, t2z = tan2[..., 0], tan2[..., 1], tan2[..., 2]
    nx, ny, nz = t1y * t2z - t1z * t2y, t1z * t2x - t1x * t2z, t1x * t2y - t1y * t2x
    length = np.sqrt(nx * nx + ny * ny + nz * nz)   # correctly rounded, like (float)sqrt(double)
    with np.errstate(invalid="ignore", divide="ignore"):
        norms = np.stack([nx / length, ny / length, nz / length], -1)
    return verts, norms


class _Teaset:
    """One of freeglut's teapot caches (solid or wire)."""

    def __init__(self, cpdata, patchdata, n_subdivs, need_normal_fix, rot_flip, z_offset, wire):
        self.cpdata, self.patchdata, self.n = cpdata, patchdata, n_subdivs
        self.need_normal_fix, self.rot_flip, self.z_offset = need_normal_fix, rot_flip, F(z_offset)
        self.wire = wire
        self.inited, self.last_scale = False, F(0)
        self.verts = self.norms = self.texcs = self.idx = None
        self.b0 = self.b1 = None

    def _control_points(self, p, scale):
        two = F(2)
        pts = self.cpdata[self.patchdata[p]]          # (16, 3)
        cp = np.stack([pts[:, 0] * scale / two,
                       (pts[:, 2] - self.z_offset) * scale / two,
                       -pts[:, 1] * scale / two], -1)
        return cp.reshape(4, 4, 3)

    def draw(self, scale):
        self.prepare(scale)
        n = self.n
        if self.wire:
            n_patches = len(self.verts) // (n * n)
            _draw_wire(self.verts, self.norms, self.idx, n_patches * n * 2, n, _GL_LINE_STRIP)
        else:
            _draw_solid(self.verts, self.norms, self.texcs, self.idx, 1, len(self.idx))

    def prepare(self, scale):
        """Evaluate the patches for `scale` (freeglut caches them, normals from the first call)."""
        scale = F(scale)
        n = self.n
        if not self.inited or scale != self.last_scale:
            if not self.inited:
                self.b0, self.b1 = _bernstein(n)
            verts, norms = [], []
            for p in range(len(self.patchdata)):
                flag = (4 if p < 6 else 2) if self.rot_flip else 1
                normal_fix = (1 if p == 3 else 2 if p == 5 else 0) if self.need_normal_fix else 0
                v, nrm = _eval_bezier(self._control_points(p, scale), self.b0, self.b1, not self.inited)
                verts += _rot_or_reflect(flag, v)
                if not self.inited:
                    if normal_fix:
                        # the whole first row is degenerate (lid top, bottom centre)
                        nrm = nrm.copy()
                        nrm[0] = (0.0, 1.0 if normal_fix == 1 else -1.0, 0.0)
                    norms += _rot_or_reflect(flag, nrm)
            self.verts = _f32(np.concatenate([v.reshape(-1, 3) for v in verts]))
            if not self.inited:
                self.norms = _f32(np.concatenate([v.reshape(-1, 3) for v in norms]))
            self.last_scale = scale
            if not self.inited:
                self._build_indices()
                self.inited = True

    def _build_indices(self):
        n = self.n
        n_patches = len(self.verts) // (n * n)
        if self.wire:
            idx = []
            for p in range(n_patches):      # strips along increasing u, constant v
                base = n * n * p
                idx += [base + r * n + c for c in range(n) for r in range(n)]
            for p in range(n_patches):      # then along increasing v, constant u
                base = n * n * p
                idx += [base + r * n + c for r in range(n) for c in range(n)]
            self.idx = _u16(idx)
            return
        uv = [(F(r) / F(n - 1.0), F(c) / F(n - 1.0)) for r in range(n) for c in range(n)]
        self.texcs = _f32(np.tile(np.array(uv, np.float32), (n_patches, 1)))
        idx = []
        for p in range(n_patches):
            base = n * n * p
            for r in range(n - 1):
                for c in range(n - 1):
                    row1 = base + r * n + c
                    row2 = row1 + n
                    idx += [row1, row2, row2 + 1, row1, row2 + 1, row1 + 1]
        self.idx = _u16(idx)


_TEAPOT_SOLID = _Teaset(_CPDATA_TEAPOT, _PATCHDATA_TEAPOT, _SOLID_N_SUBDIV, True, True, 1.575, False)
_TEAPOT_WIRE = _Teaset(_CPDATA_TEAPOT, _PATCHDATA_TEAPOT, _WIRE_N_SUBDIV, True, True, 1.575, True)


def glutSolidTeapot(size):
    _TEAPOT_SOLID.draw(size)


def glutWireTeapot(size):
    _TEAPOT_WIRE.draw(size)


def teapot_mesh(size):
    """The triangles glutSolidTeapot(size) draws: positions (N, 3), normals (N, 3), texcoords
    (N, 2) float32 and triangles (M, 3) uint32 (for models that ray-cast the same mesh)."""
    _TEAPOT_SOLID.prepare(size)
    teaset = _TEAPOT_SOLID
    return (teaset.verts.copy(), teaset.norms.copy(), teaset.texcs.copy(),
            np.asarray(teaset.idx, np.uint32).reshape(-1, 3))
