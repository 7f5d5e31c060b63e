"""GPU conversion on moderngl: one draw per output face, the same math as sampling.convert_cpu."""
import collections

import numpy as np

from ..errors import ContextError
from . import params as P
from . import sampling as S
from .files import EnvMapError
from .shaderpath import load_source

PARAM_IDS = {"cube": 0, "sphere": 1, "mirrorball": 1, "angular": 2, "latlong": 3,
             "dualparaboloid": 4, "octahedral": 5, "cylindrical": 6}
WRAP_IDS = {"clamp": 0, "cube": 0, "latlong": 1, "octahedral": 2, "cylindrical": 3}
FILTER_IDS = {"nearest": 0, "bilinear": 1, "supersampled": 2, "area": 3}

_standalone = None
SOURCE_UNIT = 15  # away from the low units the fixed-function emulation binds
RGBA32F = 0x8814


def get_context(ctx=None):
    """A moderngl.Context: `ctx` itself, `ctx.mgl` (a glenv.Context), or a shared standalone
    EGL context created on first use."""
    global _standalone
    if ctx is not None:
        return getattr(ctx, "mgl", ctx)
    if _standalone is None:
        import moderngl  # only the GPU path needs it

        try:
            _standalone = moderngl.create_standalone_context(require=330, backend="egl")
        except Exception as e:  # moderngl raises a bare Exception when EGL finds nothing
            raise ContextError(f"no EGL context for the GPU converter ({e}); use device='cpu'") from e
    return _standalone


class Converter:
    """Compiled programs (one per #define set) and kept textures for one moderngl context."""

    _per_context = {}

    def __init__(self, ctx):
        self.ctx = ctx
        self.programs = {}
        # Kept between calls: llvmpipe spends ~70 ms allocating a 100 MB texture and ~7 ms
        # writing it, so recent source textures and framebuffers are reused (see release()).
        # Four entries: a round trip (lat-long -> cube -> lat-long) keeps two of each.
        self.kept = collections.OrderedDict()  # key -> tuple of moderngl objects

    @classmethod
    def for_context(cls, ctx):
        mgl = get_context(ctx)
        conv = cls._per_context.get(id(mgl))
        if conv is None or conv.ctx is not mgl:
            conv = cls._per_context[id(mgl)] = cls(mgl)
        return conv

    def program(self, src, dst, filter, samples, jitter):
        rotated = tuple(getattr(p, "rotation", None) is not None for p in (src, dst))
        key = (src.name, dst.name, filter, samples, jitter, rotated)
        if key not in self.programs:
            defines = {"SRC_PARAM": PARAM_IDS[src.name], "DST_PARAM": PARAM_IDS[dst.name],
                       "SRC_WRAP": WRAP_IDS[src.wrap], "FILTER": FILTER_IDS[filter],
                       "SAMPLES": samples, "JITTER": int(jitter), "SRC_FACES": src.faces,
                       "SRC_ROTATED": int(rotated[0]), "DST_ROTATED": int(rotated[1]),
                       # locating a ray needs its length only in the sphere map's 3-term form
                       "DIRECTION_UNNORMALIZED": int(PARAM_IDS[src.name] != 1)}
            self.programs[key] = self.ctx.program(
                vertex_shader=load_source("convert.vert"),
                fragment_shader=load_source("convert.frag", defines))
        return self.programs[key]

    def upload_source(self, data, src, filter):
        import moderngl

        f, h, w, c = data.shape
        data = np.ascontiguousarray(data, np.float32)
        cube, padded = src.faces == 6, src.faces != 6 and filter != "area"
        kind = "cube" if cube else ("stacked" if padded else "array")
        size = {"cube": (w, h), "stacked": (w + 2, (h + 2) * f), "array": (w, h, f)}[kind]
        tex = self.texture((kind, size, c, filter == "area"))
        if cube:
            for face in range(6):
                tex.write(face, data[face])
        elif padded:  # mip levels cannot carry a wrap ring (see convert.frag)
            self.write_padded(tex, data, src)
        else:
            tex.write(data)
        if not cube:
            tex.repeat_x = filter == "area" and src.wrap in ("latlong", "cylindrical")
            tex.repeat_y = False
        if filter == "area":
            tex.build_mipmaps()
            tex.filter = (moderngl.LINEAR_MIPMAP_LINEAR, moderngl.LINEAR)
        elif filter == "nearest":
            tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
        else:
            tex.filter = (moderngl.LINEAR, moderngl.LINEAR)
        return tex

    KEEP = 4

    def keep(self, key, make):
        """The objects `make()` builds for `key`, reused while among the KEEP most recent."""
        if key in self.kept:
            self.kept.move_to_end(key)
        else:
            self.kept[key] = make()
            while len(self.kept) > self.KEEP:
                for obj in self.kept.popitem(last=False)[1]:
                    obj.release()
        return self.kept[key]

    def texture(self, key):
        kind, size, c, _ = key

        def make():
            if kind == "cube":
                return (self.ctx.texture_cube(size, c, dtype="f4"),)
            if kind == "array":
                return (self.ctx.texture_array(size, c, dtype="f4"),)
            # RGB data in an RGBA32F texture: llvmpipe samples 4-channel float texels ~25% faster
            # here and converts on upload for ~5 ms per 100 MB (no gain measured for cubes).
            fmt = {"internal_format": RGBA32F} if c == 3 else {}
            return (self.ctx.texture(size, c, dtype="f4", **fmt),)

        return self.keep(("source",) + key, make)[0]

    def release(self):
        """Free the kept textures and framebuffers (they are rebuilt on the next call)."""
        while self.kept:
            for obj in self.kept.popitem()[1]:
                obj.release()

    def write_padded(self, tex, data, src):
        """The faces with their wrap ring (sampling.pad_faces), stacked top to bottom, written in
        place: the face data goes up as it is, without a padded copy of it."""
        f, h, w, c = data.shape
        top, bottom, left, right = (np.ascontiguousarray(a, np.float32) for a in S.ring_texels(data, src))
        for face in range(f):
            y = face * (h + 2)
            tex.write(data[face], viewport=(1, y + 1, w, h))
            tex.write(top[face], viewport=(0, y, w + 2, 1))
            tex.write(bottom[face], viewport=(0, y + h + 1, w + 2, 1))
            tex.write(left[face], viewport=(0, y + 1, 1, h))
            tex.write(right[face], viewport=(w + 1, y + 1, 1, h))

    def run(self, data, src, dst, size, filter, samples, jitter, seed, progress):
        ctx = self.ctx
        c = data.shape[3]
        dh, dw = dst.face_shape(size)
        limit = ctx.info["GL_MAX_TEXTURE_SIZE"]
        f, h, w = data.shape[:3]
        needed = max(dw, dh, w + 2, (h + 2) * (f if f != 6 else 1))
        if needed > limit:
            raise EnvMapError(f"{needed} texels exceed this GPU's texture size limit {limit}; "
                              "use device='cpu' (--device cpu) or a smaller size")
        k = samples if filter == "supersampled" else 1
        jitter = bool(jitter and k > 1)
        prog = self.program(src, dst, filter, k, jitter)
        tex = self.upload_source(data, src, filter)
        fbo = self.framebuffer(dw, dh)
        vao = ctx.vertex_array(prog, [])
        out = np.empty((dst.faces, dh, dw, c), np.float32)
        name = "src_cube" if src.faces == 6 else "src_tex"
        if name in prog:
            prog[name].value = SOURCE_UNIT
        uniforms = {
            "src_rot": _rot(src), "dst_rot": _rot(dst),
            "src_height": getattr(src, "height", 2.0), "dst_height": getattr(dst, "height", 2.0),
            "src_size": (data.shape[2], data.shape[1]), "dst_size": (dw, dh),
            "seed": int(seed) & 0xFFFFFFFF,
            "max_lod": float(len(S.build_mips_shapes(data.shape)) - 1),
        }
        for key, value in uniforms.items():
            if key in prog:  # the compiler drops uniforms a variant does not use
                prog[key].value = value
        fbo.viewport = (0, 0, dw, dh)
        # The scope restores the caller's framebuffer and enable flags (a glenv.Context may be
        # mid-frame with depth test or blending on); the source sits on a unit of its own.
        with ctx.scope(fbo, enable_only=0):
            tex.use(SOURCE_UNIT)
            try:
                for face in range(dst.faces):
                    if "dst_face" in prog:
                        prog["dst_face"].value = face
                    vao.render(mode=ctx.TRIANGLES, vertices=3)
                    # Framebuffer row 0 is gl_FragCoord.y = 0.5, which the shader made texel row 0.
                    fbo.read_into(out[face], components=c, dtype="f4")
                    if progress:
                        progress(face + 1, dst.faces)
            finally:
                vao.release()
        return out

    def framebuffer(self, w, h):
        def make():
            tex = self.ctx.texture((w, h), 4, dtype="f4")
            return self.ctx.framebuffer(color_attachments=[tex]), tex

        return self.keep(("target", w, h), make)[0]


def release(ctx=None):
    """Free the textures glenv.envmap keeps on `ctx` between conversions."""
    conv = Converter._per_context.get(id(get_context(ctx)))
    if conv is not None:
        conv.release()


def _rot(param):
    r = getattr(param, "rotation", None)
    r = np.eye(3) if r is None else r
    # GLSL reads a mat3 column by column: these bytes make the shader's matrix equal r.
    return tuple(np.asarray(r, np.float64).T.ravel())


def convert_gpu(data, src, dst, size, filter="bilinear", samples=4, jitter=False, seed=0,
                ctx=None, progress=None):
    """GPU twin of sampling.convert_cpu; returns (F, size, width, C) float32."""
    src, dst = P.get(src), P.get(dst)
    filter = S.filter_name(filter)
    data = np.asarray(data, np.float32)
    mgl = get_context(ctx)
    conv = Converter.for_context(mgl)
    args = (data, src, dst, size, filter, samples, jitter, seed, progress)
    if ctx is None or mgl is _standalone:
        # The standalone context must be current for its own objects; leaving it current would
        # send the caller's next GL calls into it, so a glenv context current before is made
        # current again (EGL's exit does not restore it).
        from ..context import current_context

        before = current_context()
        mgl.__enter__()
        try:
            return conv.run(*args)
        finally:
            if before is not None and not before.closed:
                before.make_current()
    try:
        return conv.run(*args)
    finally:
        if hasattr(ctx, "make_current"):
            # a glenv.Context binds its framebuffer behind moderngl's back and caches GL state:
            # let it rebind and forget what this draw changed
            ctx.make_current()
