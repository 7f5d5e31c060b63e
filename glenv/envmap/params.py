"""Environment-map parameterizations: direction <-> texture coordinates, vectorized numpy.

Shared conventions (every class):
- Directions are (..., 3) arrays, world space, need not be unit length (only the ray matters);
  returned directions are unit length.
- (u, v) are image coordinates in [0, 1]: u to the right, v **down**, (0, 0) the top-left corner
  of row 0 of the array (image/file order). Texel (row i, col j) has its centre at
  ((j + 0.5) / W, (i + 0.5) / H).
- Arithmetic stays in the input dtype (float32 in, float32 out) and uses forms that are safe
  in float32 (no 1 - cos, no asin near the poles, the 3-term sphere-map form).
- Multi-face maps (cube: 6 faces, dual paraboloid: 2) return (face, uv) from to_uv and take
  to_direction(uv, face); single-face maps return uv and ignore face.
- Texels outside a map's domain (the corners around a disc) get the direction of the nearest
  domain point, so they hold finite values that bilinear filtering at the rim can use.

This module imports numpy only: glenv.reference uses it as the float64 yardstick.
"""
import numpy as np

__all__ = [
    "Parameterization", "CubeMap", "SphereMap", "MirrorBall", "AngularMap", "LatLong",
    "DualParaboloid", "Octahedral", "Cylindrical", "PARAMETERIZATIONS", "get",
    "sphere_map_st", "cube_face_st", "look_rotation",
]

FACE_NAMES = ("+X", "-X", "+Y", "-Y", "+Z", "-Z")


def _float(a):
    a = np.asarray(a)
    return a if a.dtype in (np.float32, np.float64) else a.astype(np.float64)


def _normalize(d):
    n = np.sqrt(np.sum(d * d, axis=-1, keepdims=True))
    # The zero vector has no direction; callers decide what it maps to, this only avoids 0/0.
    return d / np.where(n > 0, n, 1).astype(d.dtype)


def _neg_sign(x):
    """True where x is negative, -0.0 included (the sign bit, as llvmpipe's face selection)."""
    return np.signbit(x)


def look_rotation(forward, up=(0.0, 1.0, 0.0)):
    """3x3 world->eye rotation of a camera looking along `forward` (eye space looks along -z)."""
    f = _normalize(np.asarray(forward, np.float64))
    s = np.cross(f, np.asarray(up, np.float64))
    if np.linalg.norm(s) < 1e-12:
        raise ValueError(f"up {up} is parallel to the view direction {forward}")
    s = _normalize(s)
    return np.stack([s, np.cross(s, f), -f])


class Parameterization:
    """Base: `faces` square-or-not images of aspect `aspect` (width / height) per face."""

    name = ""
    faces = 1
    aspect = 1.0
    # Wrap rule of the texel grid at the image border, used by the samplers:
    # "clamp", "latlong" (u repeats, v crosses the pole), "octahedral" (edges fold), "cube".
    wrap = "clamp"

    def to_uv(self, directions):
        face, uv = self.locate(directions)
        return uv if self.faces == 1 else (face, uv)

    def to_direction(self, uv, face=None):
        raise NotImplementedError

    def locate(self, directions):
        """(face, uv) for any parameterization: the uniform form the converters use."""
        raise NotImplementedError

    def inside(self, uv):
        """True where uv lies in the map's domain (False in the corners around a disc)."""
        return np.ones(np.shape(uv)[:-1], bool)

    def face_shape(self, size):
        """(height, width) of one face for an output of nominal size `size` (= face height)."""
        return size, int(round(size * self.aspect))

    def key(self):
        """Hashable description (name plus options) for caches and messages."""
        return (self.name,)

    def __repr__(self):
        return f"{type(self).__name__}()"


def cube_face_st(r):
    """GL's cube-map lookup (REFERENCE §3): face index (+X,-X,+Y,-Y,+Z,-Z = 0..5) and (s, t).

    Major axis: largest magnitude; ties prefer z over y over x and the sign bit picks the
    face (-0.0 -> negative face), as llvmpipe does; the zero vector gives the centre of +Z.
    """
    r = _float(r)
    x, y, z = r[..., 0], r[..., 1], r[..., 2]
    ax, ay, az = np.abs(x), np.abs(y), np.abs(z)
    zmaj = (az >= ay) & (az >= ax)
    ymaj = ~zmaj & (ay >= ax)
    xmaj = ~zmaj & ~ymaj
    nx, ny, nz = _neg_sign(x), _neg_sign(y), _neg_sign(z)
    face = np.where(zmaj, np.where(nz, 5, 4), np.where(ymaj, np.where(ny, 3, 2), np.where(nx, 1, 0)))
    # sc, tc, ma per face, straight from the table.
    sc = np.select([face == 0, face == 1, face == 2, face == 3, face == 4], [-z, z, x, x, x], -x)
    tc = np.select([face == 0, face == 1, face == 2, face == 3, face == 4], [-y, -y, z, -z, -y], -y)
    ma = np.select([xmaj, ymaj], [ax, ay], az)
    zero = ma == 0
    inv = 1 / np.where(zero, 1, ma).astype(r.dtype)
    half = r.dtype.type(0.5)
    s = np.where(zero, half, (sc * inv + 1) * half)
    t = np.where(zero, half, (tc * inv + 1) * half)
    face = np.where(zero, 4, face)
    return face.astype(np.int64), s, t


class CubeMap(Parameterization):
    """OpenGL cube map: faces +X,-X,+Y,-Y,+Z,-Z; (u, v) = GL's (s, t) from REFERENCE §3 (v = t)."""

    name = "cube"
    faces = 6
    wrap = "cube"

    # Per face: (direction of the face centre, direction of +s, direction of +t), from the table.
    AXES = np.array([
        [(1, 0, 0), (0, 0, -1), (0, -1, 0)],
        [(-1, 0, 0), (0, 0, 1), (0, -1, 0)],
        [(0, 1, 0), (1, 0, 0), (0, 0, 1)],
        [(0, -1, 0), (1, 0, 0), (0, 0, -1)],
        [(0, 0, 1), (1, 0, 0), (0, -1, 0)],
        [(0, 0, -1), (-1, 0, 0), (0, -1, 0)],
    ], dtype=np.float64)

    def locate(self, directions):
        face, s, t = cube_face_st(directions)
        return face, np.stack([s, t], axis=-1)

    def to_direction(self, uv, face=None):
        uv = _float(uv)
        axes = self.AXES.astype(uv.dtype)[np.asarray(face)]
        sc = (2 * uv[..., 0:1] - 1)
        tc = (2 * uv[..., 1:2] - 1)
        # uv outside [0, 1] (a filter tap past the edge) gives a point on the face's plane
        # beyond the edge: its direction lands on the neighbouring face, which is the point.
        return _normalize(axes[..., 0, :] + sc * axes[..., 1, :] + tc * axes[..., 2, :])


def sphere_map_st(r):
    """GL_SPHERE_MAP (s, t) of an eye-space reflection vector r (REFERENCE §2, 3-term form).

    m = 2 sqrt(rx^2 + ry^2 + (rz+1)^2); r = (0,0,-1), where m = 0, gives (0.5, 0.5) (Mesa's TNL).
    """
    r = _float(r)
    x, y, z = r[..., 0], r[..., 1], r[..., 2]
    # 3-term form: near r = (0,0,-1), x^2 + y^2 keeps the distance from the pole that z + 1
    # loses in float32 (the 2-term 2(z+1) form does not, REFERENCE §2).
    m = 2 * np.sqrt(x * x + y * y + (z + 1) * (z + 1))
    zero = m == 0
    inv = 1 / np.where(zero, 1, m).astype(r.dtype)
    half = r.dtype.type(0.5)
    s = np.where(zero, half, x * inv + half)
    t = np.where(zero, half, y * inv + half)
    return s, t


class _Rotated(Parameterization):
    """A parameterization with an optional 3x3 world->local rotation (view or probe frame)."""

    def __init__(self, rotation=None):
        self.rotation = None if rotation is None else np.asarray(rotation, np.float64)

    def _to_local(self, d):
        d = _float(d)
        return d if self.rotation is None else d @ self.rotation.T.astype(d.dtype)

    def _to_world(self, d):
        return d if self.rotation is None else d @ self.rotation.astype(d.dtype)

    def key(self):
        rot = None if self.rotation is None else tuple(np.round(self.rotation, 12).ravel())
        return (self.name, rot)

    def __repr__(self):
        return f"{type(self).__name__}()" if self.rotation is None else f"{type(self).__name__}(rotation=...)"


def _disc_xy(uv):
    """Image uv -> disc coordinates (x right, y up), clamped into the unit disc, and a mask of
    the points on or outside the rim (decided before clamping, which rounds)."""
    x = 2 * uv[..., 0] - 1
    y = 1 - 2 * uv[..., 1]
    rho2 = x * x + y * y
    scale = np.where(rho2 > 1, 1 / np.sqrt(np.where(rho2 > 1, rho2, 1)), 1).astype(uv.dtype)
    return x * scale, y * scale, rho2 >= 1


class _Disc:
    """Mixin for maps whose domain is the unit disc of each face."""

    def inside(self, uv):
        x, y = 2 * uv[..., 0] - 1, 1 - 2 * uv[..., 1]
        return x * x + y * y < 1


class SphereMap(_Disc, _Rotated):
    """GL_SPHERE_MAP in eye space (viewer looks along -z, up +y); u = s, v = 1 - t.

    `rotation` (world->eye, see look_rotation) builds the map for a given view direction;
    without it directions are taken as eye space. Inverse: REFERENCE §5, r = 2z(x, y, z) - (0,0,1).
    Texgen's (0,0,-1) -> (0.5, 0.5) is sphere_map_st; to_uv, which reads the stored map, gives
    that direction's rim texel (1, 0.5) instead.
    """

    name = "sphere"

    def locate(self, directions):
        r = self._to_local(directions)
        s, t = sphere_map_st(r)
        # GL texgen sends r = (0,0,-1) to the centre (sphere_map_st keeps that), but a sphere
        # map stores that direction only on its rim: reading the map, take the rim at (1, 0.5).
        away = (r[..., 0] == 0) & (r[..., 1] == 0) & (r[..., 2] < 0)
        s = np.where(away, 1, s).astype(s.dtype)
        return np.zeros(s.shape, np.int64), np.stack([s, 1 - t], axis=-1)

    def to_direction(self, uv, face=None):
        uv = _float(uv)
        x, y, outside = _disc_xy(uv)
        # On and outside the rim z is exactly 0 (the clamped point's rounding would leave a
        # sqrt(ulp)-sized z, and the direction there is that sensitive to z).
        z = np.where(outside, 0, np.sqrt(np.maximum(1 - x * x - y * y, 0))).astype(uv.dtype)
        r = np.stack([2 * z * x, 2 * z * y, 2 * z * z - 1], axis=-1)
        return self._to_world(_normalize(r))


class MirrorBall(SphereMap):
    """A chrome ball photographed orthographically by a camera looking along -z (up +y).

    The same mapping as GL_SPHERE_MAP (the disc centre sees +z, back to the camera; the rim
    sees -z); `rotation` is world->camera.
    """

    name = "mirrorball"


class AngularMap(_Disc, _Rotated):
    """Debevec's light-probe (angular) map: radius = angle from -z / pi, x right, y up.

    The centre looks along -z (forward), the rim is +z (+z itself maps to (1, 0.5)); equal
    angle per radius.
    """

    name = "angular"

    def locate(self, directions):
        d = self._to_local(directions)
        x, y, z = d[..., 0], d[..., 1], d[..., 2]
        rxy = np.sqrt(x * x + y * y)
        # atan2 instead of acos(-z): accurate at the centre and the rim in float32.
        theta = np.arctan2(rxy, -z)
        scale = np.where(rxy > 0, theta / (np.pi * np.where(rxy > 0, rxy, 1)), 0).astype(d.dtype)
        half = d.dtype.type(0.5)
        u = half + half * x * scale
        v = half - half * y * scale
        # +z itself is the whole rim: take its rightmost point (-z and 0 stay at the centre).
        back = (rxy == 0) & (z > 0)
        u = np.where(back, 1, u).astype(d.dtype)
        return np.zeros(u.shape, np.int64), np.stack([u, v], axis=-1)

    def to_direction(self, uv, face=None):
        uv = _float(uv)
        x, y, outside = _disc_xy(uv)
        rho = np.where(outside, 1, np.sqrt(x * x + y * y)).astype(uv.dtype)
        theta = np.pi * rho
        k = np.where(rho > 0, np.sin(theta) / np.where(rho > 0, rho, 1), np.pi).astype(uv.dtype)
        d = np.stack([x * k, y * k, -np.cos(theta)], axis=-1)
        return self._to_world(_normalize(d))


class LatLong(_Rotated):
    """Equirectangular (Blinn & Newell): lon = atan2(x, -z), lat = atan2(y, sqrt(x^2+z^2)).

    u = 0.5 + lon / 2pi (centre column looks along -z, +x at u = 0.75, seam at +z),
    v = 0.5 - lat / pi (row 0 is the +y pole). At the poles u = 0.5. Aspect 2:1.
    """

    name = "latlong"
    aspect = 2.0
    wrap = "latlong"

    def locate(self, directions):
        d = self._to_local(directions)
        x, y, z = d[..., 0], d[..., 1], d[..., 2]
        rxz = np.sqrt(x * x + z * z)
        pole = rxz == 0
        half = d.dtype.type(0.5)
        # atan2(0, -0) is pi and atan2(0, 0) is 0: define the pole as u = 0.5 instead.
        lon = np.where(pole, 0, np.arctan2(x, -z)).astype(d.dtype)
        lat = np.arctan2(y, rxz)
        u = half + lon * d.dtype.type(0.5 / np.pi)
        v = half - lat * d.dtype.type(1 / np.pi)
        return np.zeros(u.shape, np.int64), np.stack([u, v], axis=-1)

    def to_direction(self, uv, face=None):
        uv = _float(uv)
        lon = (uv[..., 0] - 0.5) * (2 * np.pi)
        lat = (0.5 - uv[..., 1]) * np.pi
        c = np.cos(lat)
        d = np.stack([c * np.sin(lon), np.sin(lat), -c * np.cos(lon)], axis=-1).astype(uv.dtype)
        return self._to_world(_normalize(d))


class DualParaboloid(_Disc, _Rotated):
    """Heidrich & Seidel paraboloids: face 0 the +z hemisphere, face 1 the -z one (sign bit).

    Each disc is seen from the centre (x right when looking along -z, so face 0 has -x right):
    face 0 (px, py) = (-x, y)/(1+z), face 1 (px, py) = (x, y)/(1-z); u = (px+1)/2, v = (1-py)/2.
    Stored side by side (face 0 left) as one 2:1 image.
    """

    name = "dualparaboloid"
    faces = 2

    def locate(self, directions):
        d = _normalize(self._to_local(directions))
        x, y, z = d[..., 0], d[..., 1], d[..., 2]
        back = _neg_sign(z)
        denom = 1 + np.abs(z)
        px = np.where(back, x, -x) / denom
        py = y / denom
        half = d.dtype.type(0.5)
        return back.astype(np.int64), np.stack([half + half * px, half - half * py], axis=-1)

    def to_direction(self, uv, face=None):
        uv = _float(uv)
        px, py, outside = _disc_xy(uv)
        back = np.asarray(face) == 1
        # On the paraboloid z = (1 - px^2 - py^2)/2 the point (px, py, z) is along the direction.
        zz = np.where(outside, 0, (1 - px * px - py * py) * uv.dtype.type(0.5)).astype(uv.dtype)
        d = np.stack([np.where(back, px, -px), py, np.where(back, -zz, zz)], axis=-1)
        return self._to_world(_normalize(d))


def _sign_not_zero(x):
    return np.where(_neg_sign(x), -1, 1).astype(x.dtype)


class Octahedral(_Rotated):
    """Octahedral map (Engelhardt & Dachsbacher; Cigolle et al. 2014): the +z half in the inner
    diamond, the -z half folded into the corners; px right = +x, py up = +y; u = (px+1)/2,
    v = (1-py)/2. Border texels fold onto the mirrored border texel.
    """

    name = "octahedral"
    wrap = "octahedral"

    def locate(self, directions):
        d = self._to_local(directions)
        x, y, z = d[..., 0], d[..., 1], d[..., 2]
        l1 = np.abs(x) + np.abs(y) + np.abs(z)
        zero = l1 == 0
        inv = 1 / np.where(zero, 1, l1).astype(d.dtype)
        px, py = x * inv, y * inv
        back = _neg_sign(z) & ~zero
        fx = (1 - np.abs(py)) * _sign_not_zero(px)
        fy = (1 - np.abs(px)) * _sign_not_zero(py)
        px, py = np.where(back, fx, px), np.where(back, fy, py)
        half = d.dtype.type(0.5)
        return np.zeros(px.shape, np.int64), np.stack([half + half * px, half - half * py], axis=-1)

    def to_direction(self, uv, face=None):
        uv = _float(uv)
        px = np.clip(2 * uv[..., 0] - 1, -1, 1)
        py = np.clip(1 - 2 * uv[..., 1], -1, 1)
        z = 1 - np.abs(px) - np.abs(py)
        back = z < 0
        fx = (1 - np.abs(py)) * _sign_not_zero(px)
        fy = (1 - np.abs(px)) * _sign_not_zero(py)
        d = np.stack([np.where(back, fx, px), np.where(back, fy, py), z], axis=-1)
        return self._to_world(_normalize(d))


class Cylindrical(_Rotated):
    """Central cylindrical projection around +y: u as LatLong, v = 0.5 - y / (height * sqrt(x^2+z^2)).

    The cylinder of radius 1 and `height` (default 2: latitudes within +-45 deg) covers a band;
    directions above or below it clamp to the top or bottom row (not invertible there).
    """

    name = "cylindrical"
    aspect = 2.0
    wrap = "cylindrical"

    def __init__(self, rotation=None, height=2.0):
        super().__init__(rotation)
        if not height > 0:
            raise ValueError(f"cylinder height must be > 0, got {height}")
        self.height = float(height)

    def key(self):
        return super().key() + (self.height,)

    def locate(self, directions):
        d = self._to_local(directions)
        x, y, z = d[..., 0], d[..., 1], d[..., 2]
        rxz = np.sqrt(x * x + z * z)
        pole = rxz == 0
        half = d.dtype.type(0.5)
        lon = np.where(pole, 0, np.arctan2(x, -z)).astype(d.dtype)
        u = half + lon * d.dtype.type(0.5 / np.pi)
        h = np.where(pole, np.where(_neg_sign(y), -1, 1) * d.dtype.type(np.inf),
                     y / np.where(pole, 1, rxz).astype(d.dtype))
        v = np.clip(half - h / d.dtype.type(self.height), 0, 1).astype(d.dtype)
        return np.zeros(u.shape, np.int64), np.stack([u, v], axis=-1)

    def to_direction(self, uv, face=None):
        uv = _float(uv)
        lon = (uv[..., 0] - 0.5) * (2 * np.pi)
        h = (0.5 - np.clip(uv[..., 1], 0, 1)) * self.height
        d = np.stack([np.sin(lon), h.astype(uv.dtype), -np.cos(lon)], axis=-1).astype(uv.dtype)
        return self._to_world(_normalize(d))


PARAMETERIZATIONS = {c.name: c for c in (CubeMap, SphereMap, MirrorBall, AngularMap, LatLong,
                                          DualParaboloid, Octahedral, Cylindrical)}
ALIASES = {"equirect": "latlong", "equirectangular": "latlong", "latlon": "latlong",
           "lightprobe": "angular", "probe": "angular", "dual": "dualparaboloid",
           "paraboloid": "dualparaboloid", "octa": "octahedral", "cylinder": "cylindrical"}


def get(name_or_param):
    """A Parameterization from an instance or a name (aliases: equirect, lightprobe, dual...)."""
    if isinstance(name_or_param, Parameterization):
        return name_or_param
    name = ALIASES.get(str(name_or_param).lower(), str(name_or_param).lower())
    if name not in PARAMETERIZATIONS:
        raise ValueError(f"unknown parameterization {name_or_param!r}; choose one of "
                         + ", ".join(sorted(PARAMETERIZATIONS)))
    return PARAMETERIZATIONS[name]()
