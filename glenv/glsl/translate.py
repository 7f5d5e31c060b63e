"""GLSL 1.10 / 1.20 (compatibility built-ins) → `#version 330 core`, one stage at a time.

A token-level rewriter, not a parser: legacy shaders differ from core ones in names
(gl_Vertex, gl_ModelViewMatrix, texture2D, attribute / varying) far more than in grammar,
and every such name is a token. The tokenizer keeps comments and newlines, so the user's
code keeps its line structure; a `#line` before it makes the driver's messages name the
user's own lines. (tree-sitter-glsl was weighed: it parses without a preprocessor and
accepts broken code silently, so it would add a dependency without removing the need for
the driver's own diagnostics.)

What the rewrite does:
- built-in attributes become inputs named as glenv's fixed-function batches name them
  (gl_Vertex → a_position…), so the renderer's vertex arrays feed both kinds of program;
- built-in uniforms become uniforms `glenv_<name>` of the same types (structs in a
  prelude), declared only when the shader uses them; builtins.py fills them at each draw;
- built-in varyings become globals that a generated `main` copies to or from the
  interface ff.vert / ff.frag use (v_color, v_texcoordN…), which is what lets a
  vertex-only or fragment-only program combine with fixed function;
- the user's `main` becomes `glenv_main`; gl_FragColor / gl_FragData become outputs;
- texture1D/2D/3D/Cube, shadow1D/2D and their Proj / Lod forms become small helpers over
  texture() / textureProj() / textureLod(), declared only where used;
- identifiers that are reserved in 330 (or collide with glenv's interface names) are
  renamed `glenv_id_<name>`; `user_name()` maps an active name back.
Refusals raise TranslationError with a log in Mesa's format ("0:line(column): error: …").
"""
import functools
import re
from dataclasses import dataclass, field

from ..state import FOG_COORD_SLOT, MAX_TEXTURE_UNITS, SECONDARY_COLOR_SLOT

MAX_LIGHTS = 8
MAX_CLIP_PLANES = 8
MAX_TEXTURE_COORDS = 8  # gl_TexCoord[] and gl_MultiTexCoord0-7 as Mesa declares them
MAX_DRAW_BUFFERS = 8
RENAMED = "glenv_id_"

VERTEX, FRAGMENT = "vertex", "fragment"

_TOKEN = re.compile(r"""
 (?P<comment>//[^\n]*|/\*.*?\*/)
|(?P<unterminated>/\*)
|(?P<newline>\n)
|(?P<space>(?:[ \t\r\f\v]|\\\r?\n)+)
|(?P<ident>[A-Za-z_][A-Za-z0-9_]*)
|(?P<number>0[xX][0-9a-fA-F]+[uU]?|(?:\d+\.\d*|\.\d+|\d+)(?:[eE][+-]?\d+)?[fFuU]?)
|(?P<punct>\#\#|<<=|>>=|\+\+|--|<<|>>|&&|\|\||\^\^|[-+*/%&|^!=<>]=?|[][(){}.,;:?~\#])
|(?P<other>.)
""", re.S | re.X)

# Words that are keywords, reserved words or built-in functions in GLSL 3.30 but were free
# identifiers in 1.10 / 1.20 code (precision qualifiers and sampler2DRect stay: old code
# uses them as the keywords they already were under extensions).
_RESERVED_330 = frozenset("""
flat smooth noperspective layout patch sample subroutine switch case default uint uvec2 uvec3 uvec4
common partition active filter resource
isampler1D isampler2D isampler3D isamplerCube isampler1DArray isampler2DArray usampler1D usampler2D
usampler3D usamplerCube usampler1DArray usampler2DArray sampler1DArray sampler2DArray samplerCubeShadow
sampler1DArrayShadow sampler2DArrayShadow isampler2DRect usampler2DRect samplerBuffer isamplerBuffer
usamplerBuffer sampler2DMS isampler2DMS usampler2DMS sampler2DMSArray isampler2DMSArray usampler2DMSArray
texture textureProj textureLod textureOffset textureProjOffset textureLodOffset textureProjLod
textureProjLodOffset textureGrad textureGradOffset textureProjGrad textureProjGradOffset texelFetch
texelFetchOffset textureSize round roundEven trunc sinh cosh tanh asinh acosh atanh isnan isinf
floatBitsToInt floatBitsToUint intBitsToFloat uintBitsToFloat determinant inverse packUnorm2x16
""".split())

# of those, the ones GLSL 1.30 did not have yet (a 1.30 shader uses the others as GLSL 1.30 does)
_RESERVED_AFTER_130 = frozenset("""
layout patch sample subroutine resource samplerBuffer isamplerBuffer usamplerBuffer sampler2DMS isampler2DMS
usampler2DMS sampler2DMSArray isampler2DMSArray usampler2DMSArray isampler2DRect usampler2DRect
determinant inverse floatBitsToInt floatBitsToUint intBitsToFloat uintBitsToFloat packUnorm2x16
""".split())

# glenv's own interface names (ff.vert / ff.frag attributes, varyings, uniforms): a user
# identifier of that shape is renamed so the two can link in one program.
_INTERNAL = re.compile(r"(a|v|u)_\w+|out_color\Z")

# -- built-in uniforms: the GLSL 1.20 spec's declarations, under glenv_ names --------------
_STRUCTS = {
    "gl_PointParameters": ("float size; float sizeMin; float sizeMax; float fadeThresholdSize; "
                           "float distanceConstantAttenuation; float distanceLinearAttenuation; "
                           "float distanceQuadraticAttenuation;"),
    "gl_MaterialParameters": "vec4 emission; vec4 ambient; vec4 diffuse; vec4 specular; float shininess;",
    "gl_LightSourceParameters": ("vec4 ambient; vec4 diffuse; vec4 specular; vec4 position; vec4 halfVector; "
                                 "vec3 spotDirection; float spotExponent; float spotCutoff; float spotCosCutoff; "
                                 "float constantAttenuation; float linearAttenuation; float quadraticAttenuation;"),
    "gl_LightModelParameters": "vec4 ambient;",
    "gl_LightModelProducts": "vec4 sceneColor;",
    "gl_LightProducts": "vec4 ambient; vec4 diffuse; vec4 specular;",
    "gl_FogParameters": "vec4 color; float density; float start; float end; float scale;",
}


def _matrix_uniforms():
    out = {}
    for base, size in (("ModelView", None), ("Projection", None), ("ModelViewProjection", None),
                       ("Texture", MAX_TEXTURE_COORDS)):
        for suffix in ("", "Inverse", "Transpose", "InverseTranspose"):
            out[f"gl_{base}Matrix{suffix}"] = ("mat4", size)
    return out


# name -> (type, array size or None)
UNIFORMS = {
    **_matrix_uniforms(),
    "gl_NormalMatrix": ("mat3", None),
    "gl_NormalScale": ("float", None),
    "gl_ClipPlane": ("vec4", MAX_CLIP_PLANES),
    "gl_Point": ("gl_PointParameters", None),
    "gl_FrontMaterial": ("gl_MaterialParameters", None),
    "gl_BackMaterial": ("gl_MaterialParameters", None),
    "gl_LightSource": ("gl_LightSourceParameters", MAX_LIGHTS),
    "gl_LightModel": ("gl_LightModelParameters", None),
    "gl_FrontLightModelProduct": ("gl_LightModelProducts", None),
    "gl_BackLightModelProduct": ("gl_LightModelProducts", None),
    "gl_FrontLightProduct": ("gl_LightProducts", MAX_LIGHTS),
    "gl_BackLightProduct": ("gl_LightProducts", MAX_LIGHTS),
    "gl_TextureEnvColor": ("vec4", MAX_TEXTURE_UNITS),
    "gl_Fog": ("gl_FogParameters", None),
    **{f"gl_{kind}Plane{c}": ("vec4", MAX_TEXTURE_COORDS) for kind in ("Eye", "Object") for c in "STRQ"},
}

CONSTANTS = {"gl_MaxLights": MAX_LIGHTS, "gl_MaxClipPlanes": MAX_CLIP_PLANES,
             "gl_MaxTextureUnits": MAX_TEXTURE_UNITS, "gl_MaxTextureCoords": MAX_TEXTURE_COORDS,
             "gl_MaxVaryingFloats": 128}

# vertex attributes: built-in -> (input name the renderer's batches use, type); the fog
# coordinate and the secondary colour ride in the batches' texture-coordinate slots after the units'
# (state.FOG_COORD_SLOT, SECONDARY_COLOR_SLOT)
ATTRIBUTES = {"gl_Vertex": ("a_position", "vec4"), "gl_Normal": ("a_normal", "vec3"),
              "gl_Color": ("a_color", "vec4"), "gl_SecondaryColor": (f"a_texcoord{SECONDARY_COLOR_SLOT}", "vec4"),
              "gl_FogCoord": (f"a_texcoord{FOG_COORD_SLOT}", "vec4"),
              **{f"gl_MultiTexCoord{i}": (f"a_texcoord{i}", "vec4") for i in range(MAX_TEXTURE_COORDS)}}
_ATTRIBUTE_READS = {"gl_FogCoord": f"a_texcoord{FOG_COORD_SLOT}.x"}  # a float built-in in a vec4 slot

# built-in varyings: vertex-stage name -> interface name, type (gl_TexCoord is an array)
_VERTEX_OUTPUTS = {"gl_FrontColor": "v_color", "gl_BackColor": "v_back_color",
                   "gl_FrontSecondaryColor": "v_secondary_color",
                   "gl_BackSecondaryColor": "v_back_secondary_color", "gl_FogFragCoord": "v_fog_coord"}
_COLOR_VARYINGS = {"v_color", "v_back_color", "v_secondary_color", "v_back_secondary_color"}
_VERTEX_ONLY = {"gl_ClipVertex"}

# legacy texture lookups: name -> (sampler, coordinate types, core function, shadow result)
_LOOKUPS = {}
for _dim, _sampler, _coord, _proj in (("1D", "sampler1D", "float", ("vec2", "vec4")),
                                      ("2D", "sampler2D", "vec2", ("vec3", "vec4")),
                                      ("3D", "sampler3D", "vec3", ("vec4",)),
                                      ("Cube", "samplerCube", "vec3", ())):
    _LOOKUPS[f"texture{_dim}"] = (_sampler, (_coord,), "texture", False)
    _LOOKUPS[f"texture{_dim}Lod"] = (_sampler, (_coord,), "textureLod", False)
    if _proj:
        _LOOKUPS[f"texture{_dim}Proj"] = (_sampler, _proj, "textureProj", False)
        _LOOKUPS[f"texture{_dim}ProjLod"] = (_sampler, _proj, "textureProjLod", False)
for _dim in ("1D", "2D"):
    _LOOKUPS[f"shadow{_dim}"] = (f"sampler{_dim}Shadow", ("vec3",), "texture", True)
    _LOOKUPS[f"shadow{_dim}Lod"] = (f"sampler{_dim}Shadow", ("vec3",), "textureLod", True)
    _LOOKUPS[f"shadow{_dim}Proj"] = (f"sampler{_dim}Shadow", ("vec4",), "textureProj", True)
    _LOOKUPS[f"shadow{_dim}ProjLod"] = (f"sampler{_dim}Shadow", ("vec4",), "textureProjLod", True)

_ALPHA_TESTS = {0x0200: "false", 0x0201: "a < r", 0x0202: "a == r", 0x0203: "a <= r", 0x0204: "a > r",
                0x0205: "a != r", 0x0206: "a >= r"}


class TranslationError(Exception):
    """A shader this translator cannot (or GLSL does not) accept; `log` reads like Mesa's."""

    def __init__(self, message, line=1, column=1, kind="error"):
        super().__init__(message)
        self.message, self.line, self.column, self.kind = message, line, column, kind

    @property
    def log(self):
        return f"0:{self.line}({self.column}): {self.kind}: {self.message}\n"


@dataclass(frozen=True)
class StageKey:
    """The GL state a translated stage is specialized for (the key bits its built-ins need)."""

    two_side: bool = False  # GL_VERTEX_PROGRAM_TWO_SIDE: gl_Color is the back colour on back faces
    flat: bool = False  # GL_FLAT: the colour varyings are not interpolated
    alpha_func: int = 0  # GL_ALPHA_TEST's function (0 = off): GL 2.x still tests after the shader
    clip_planes: int = 0  # enabled user clip planes (bit i): gl_ClipVertex is tested against them
    point_snap: bool = False  # drawing points: centre them as legacy (non-sprite) GL points, as ff.vert does
    program_point_size: bool = False  # GL_VERTEX_PROGRAM_POINT_SIZE: gl_PointSize sets the size
    polygon_stipple: bool = False  # GL_POLYGON_STIPPLE applies to a fragment shader's polygons too


@dataclass
class Translation:
    source: str
    stage: str
    version: int
    uniforms: frozenset = frozenset()  # built-in uniforms used (gl_ names)
    attributes: frozenset = frozenset()  # built-in attributes used (gl_ names)
    texcoords: frozenset = frozenset()  # gl_TexCoord indices read (fragment) or written (vertex)
    outputs: frozenset = frozenset()  # interface varyings written (vertex) or read (fragment)
    builtins: frozenset = field(default_factory=frozenset)  # every gl_ name the source uses
    # the built-in uniforms Mesa counts as active (GL_ACTIVE_UNIFORMS): those named, and for
    # ftransform() the gl_ModelViewProjectionMatrix Mesa's ftransform reads
    reported_uniforms: frozenset = frozenset()
    has_main: bool = True  # the source defines (or at least names) main


def user_name(name):
    """The user's spelling of an active uniform / attribute name of a translated program."""
    return re.sub(r"\b" + RENAMED, "", name)  # once per identifier: glenv_id_glenv_x is glenv_x


def glsl_name(name, version=110):
    """The translated spelling of a user's uniform / attribute name (inverse of user_name)."""
    return re.sub(r"[A-Za-z_]\w*", lambda m: _renamed(m.group(), version), name)


def _renamed(word, version=110):
    reserved = _RESERVED_330 if version < 130 else _RESERVED_AFTER_130
    if word in reserved or _INTERNAL.match(word) or word.startswith("glenv_"):
        return RENAMED + word
    return word


class _Token:
    __slots__ = ("kind", "text", "line", "column")

    def __init__(self, kind, text, line, column):
        self.kind, self.text, self.line, self.column = kind, text, line, column


def tokenize(source):
    tokens = []
    line, line_start = 1, 0
    for match in _TOKEN.finditer(source):
        kind, text = match.lastgroup, match.group()
        column = match.start() - line_start + 1
        if kind == "unterminated":
            # Mesa's glcpp reports the column after the opening "/*"
            raise TranslationError("Unterminated comment", line, column + 2, "preprocessor error")
        tokens.append(_Token(kind, text, line, column))
        newlines = text.count("\n")
        if newlines:
            line += newlines
            line_start = match.start() + text.rfind("\n") + 1
    return tokens


def _directives(tokens):
    """(first, end) token ranges of preprocessor lines: a `#` first on its line, to the newline."""
    out = []
    at_line_start = True
    i = 0
    while i < len(tokens):
        t = tokens[i]
        if t.kind == "newline" or (t.kind == "comment" and "\n" in t.text):
            at_line_start = True
        elif t.kind not in ("space", "comment"):  # whitespace keeps a line's start
            if t.text == "#" and at_line_start:
                end = i
                while end < len(tokens) and tokens[end].kind != "newline":
                    end += 1
                out.append((i, end))
                i = end
                continue
            at_line_start = False
        i += 1
    return out


def _significant(tokens, start, end):
    return [k for k in range(start, end) if tokens[k].kind not in ("space", "comment", "newline")]


def translate(source, stage, key=StageKey()):
    """Translate one stage (VERTEX or FRAGMENT); raises TranslationError."""
    if isinstance(source, bytes):
        source = source.decode("utf-8", "replace")
    tokens = tokenize(source)
    directives = _directives(tokens)
    in_directive = {}
    for first, end in directives:
        for k in range(first, end):
            in_directive[k] = first
    code = [k for k in _significant(tokens, 0, len(tokens)) if k not in in_directive]
    first_code = code[0] if code else len(tokens)

    version, profile = 110, ""
    hoisted = []
    conditional_depth = 0
    for first, end in directives:
        words = _significant(tokens, first + 1, end)
        name = tokens[words[0]].text if words else ""
        if name == "version":
            if _significant(tokens, 0, first):
                raise TranslationError("#version must be the first directive", tokens[first].line,
                                       tokens[first].column)
            args = [tokens[k].text for k in words[1:]]
            try:
                version = int(args[0])
            except (IndexError, ValueError):
                raise TranslationError("#version needs a number", tokens[first].line, tokens[first].column) from None
            profile = args[1] if len(args) > 1 else ""
            _blank(tokens, first, end)
        elif name in ("if", "ifdef", "ifndef"):
            conditional_depth += 1
        elif name == "endif":
            conditional_depth -= 1
        elif name == "extension" and first < first_code and conditional_depth == 0:
            hoisted.append("".join(tokens[k].text for k in range(first, end)))
            _blank(tokens, first, end)
    if version >= 140 and profile != "es":
        # already a core shader: nothing to translate but gl_InstanceID (below)
        return Translation(_instance_uniform(source, version) if stage == VERTEX else source, stage, version)
    if version not in (110, 120, 130):
        raise TranslationError(f"GLSL {version}{' ' + profile if profile else ''} is not supported by glenv "
                               f"(GLSL 1.10, 1.20, 1.30 and core 1.40+ are)", 1, 1)
    return _Rewriter(tokens, directives, in_directive, stage, key, version, hoisted).run()


# glenv's own names (not user uniforms or attributes, not built-in ones)
INSTANCE_UNIFORM = "u_instance_id"
VERTEX_ID_ATTRIBUTE, VERTEX_ID_SLOT = "a_vertex_id", 16  # the batch's generic slot past the user's 0-15
_INSTANCE_ID = re.compile(r"\bgl_InstanceID\b")
_VERTEX_ID = re.compile(r"\bgl_VertexID\b")
_HEAD = re.compile(r"\A(?:[ \t]*(?:#[ \t]*(?:version|extension)[^\n]*)?\n)*")


def uses_vertex_id(source):
    return bool(_VERTEX_ID.search(source))


def _instance_uniform(source, version):
    """gl_InstanceID as a uniform and gl_VertexID as an attribute: glenv draws an instanced call
    one instance at a time (glenv.gl.arrays), each with its instance number there, from
    de-indexed, re-ordered vertices that carry their array index along. The declarations go
    after the #version and #extension lines, and a #line keeps the user's line numbers."""
    declarations = ""
    if _INSTANCE_ID.search(source):
        declarations += f"uniform int {INSTANCE_UNIFORM};\n"
    if _VERTEX_ID.search(source):
        declarations += f"in float {VERTEX_ID_ATTRIBUTE};\n"
    if not declarations:
        return source
    head = _HEAD.match(source).group()
    lines = head.count("\n")
    following = lines + 1 if version >= 330 else lines  # GLSL 3.30 made #line name the next line
    body = _INSTANCE_ID.sub(INSTANCE_UNIFORM, source[len(head):])
    body = _VERTEX_ID.sub(f"int({VERTEX_ID_ATTRIBUTE})", body)
    return head + declarations + f"#line {following}\n" + body


@functools.lru_cache(maxsize=512)
def translated(source, stage, key=StageKey()):
    """translate(), cached: draws ask for the same (source, stage, key) again and again."""
    return translate(source, stage, key)


def _blank(tokens, first, end):
    for k in range(first, end):
        if tokens[k].kind != "newline":
            tokens[k].text = "\n" * tokens[k].text.count("\n")


class _Rewriter:
    def __init__(self, tokens, directives, in_directive, stage, key, version, hoisted):
        self.tokens, self.directives, self.in_directive = tokens, directives, in_directive
        self.stage, self.key, self.version, self.hoisted = stage, key, version, hoisted
        self.used = set()  # gl_ names and helpers used
        self.lookups = set()
        self.texcoords = set()
        self.texcoord_dynamic = False
        self.named = set()  # gl_ names written in the source itself
        self.has_main = False

    def error(self, token, message):
        raise TranslationError(message, token.line, token.column)

    def next_significant(self, k):
        k += 1
        while k < len(self.tokens) and self.tokens[k].kind in ("space", "comment", "newline"):
            k += 1
        return k

    def prev_significant(self, k):
        k -= 1
        while k >= 0 and self.tokens[k].kind in ("space", "comment", "newline"):
            k -= 1
        return k

    def run(self):
        tokens = self.tokens
        self._drop_redeclarations()
        for first, end in self.directives:
            words = _significant(tokens, first + 1, end)
            name = tokens[words[0]].text if words else ""
            if name in ("define", "undef", "if", "ifdef", "ifndef", "elif"):
                for k in words[1:]:
                    if tokens[k].kind == "ident":
                        self.rewrite_identifier(k)
            elif name == "line" and len(words) > 1 and tokens[words[1]].kind == "number":
                # before GLSL 3.30, `#line n` names the line after it n + 1
                tokens[words[1]].text = str(int(tokens[words[1]].text, 0) + 1)
        for k, t in enumerate(tokens):
            if t.kind == "ident" and k not in self.in_directive:
                self.rewrite_identifier(k)
        if "gl_FragColor" in self.used and "gl_FragData" in self.used:
            # Mesa finds this after parsing: its message has no position
            raise TranslationError("fragment shader writes to both `gl_FragColor' and `gl_FragData'", 0, 0)
        return self.assemble()

    def _drop_redeclarations(self):
        """`varying vec4 gl_TexCoord[n];` (sizing the array) and `invariant gl_FrontColor;`
        declare built-ins glenv declares itself: blank them (invariance is not modelled)."""
        tokens = self.tokens
        for k, t in enumerate(tokens):
            if t.kind != "ident" or not t.text.startswith("gl_") or k in self.in_directive:
                continue
            start = self.prev_significant(k)
            if t.text == "gl_TexCoord" and start >= 0 and tokens[start].text == "vec4":
                start = self.prev_significant(start)
                while start >= 0 and tokens[start].text in ("varying", "in", "out", "centroid", "invariant"):
                    start = self.prev_significant(start)
                start += 1
            elif not (start >= 0 and tokens[start].text == "invariant" and t.text in _VERTEX_OUTPUTS):
                continue
            end = k
            while end < len(tokens) and tokens[end].text != ";":
                end += 1
            _blank(tokens, start, end + 1)

    def rewrite_identifier(self, k):
        t = self.tokens[k]
        word = t.text
        vertex = self.stage == VERTEX
        if word.startswith("gl_"):
            self.rewrite_builtin(k)
        elif word == "attribute":
            if not vertex:
                self.error(t, "`attribute' variables may not be declared in the fragment shader")
            t.text = "in"
        elif word == "varying":
            t.text = "out" if vertex else "in"
        elif word == "main":
            t.text = "glenv_main"
            self.has_main = True
        elif word == "__VERSION__":
            t.text = str(self.version)
        elif word == "ftransform":
            if not vertex:
                self.error(t, "no function with name 'ftransform'")
            self.used.update(("ftransform", "gl_Vertex", "gl_ModelViewMatrix", "gl_ProjectionMatrix"))
            t.text = "glenv_ftransform"
        elif word in _LOOKUPS:
            self.lookups.add(word)
            t.text = "glenv_" + word
        else:
            t.text = _renamed(word, self.version)

    def rewrite_builtin(self, k):
        t = self.tokens[k]
        word = t.text
        vertex = self.stage == VERTEX
        if word in UNIFORMS or word in CONSTANTS or word in _STRUCTS:
            self.used.add(word)
            self.named.add(word)
            t.text = "glenv_" + word[3:]
        elif vertex and word in ATTRIBUTES:
            self.used.add(word)
            t.text = _ATTRIBUTE_READS.get(word, ATTRIBUTES[word][0])
        elif word == "gl_TexCoord":
            self.used.add(word)
            t.text = "glenv_TexCoord"
            bracket = self.next_significant(k)
            index = self.next_significant(bracket)
            close = self.next_significant(index)
            if (close < len(self.tokens) and self.tokens[bracket].text == "[" and
                    self.tokens[index].kind == "number" and self.tokens[close].text == "]"):
                value = int(self.tokens[index].text.rstrip("uU"), 0)
                if value >= MAX_TEXTURE_COORDS:
                    self.error(t, f"`gl_TexCoord' array size cannot be larger than gl_MaxTextureCoords "
                                  f"({MAX_TEXTURE_COORDS})")
                self.texcoords.add(value)
            else:
                self.texcoord_dynamic = True
        elif vertex and (word in _VERTEX_OUTPUTS or word in _VERTEX_ONLY):
            self.used.add(word)
            t.text = "glenv_" + word[3:]
        elif not vertex and word in ("gl_Color", "gl_SecondaryColor", "gl_FogFragCoord",
                                     "gl_FragColor", "gl_FragData"):
            self.used.add(word)
            t.text = "glenv_" + word[3:]
        # anything else (gl_Position, gl_FragCoord, gl_DepthRange…) is core GLSL, or undeclared
        # there and reported by the driver with the user's line

    # -- output -----------------------------------------------------------------------
    def texcoord_indices(self):
        return frozenset(range(MAX_TEXTURE_COORDS)) if self.texcoord_dynamic else frozenset(self.texcoords)

    def assemble(self):
        vertex = self.stage == VERTEX
        used = self.used
        head = ["#version 330 core"] + self.hoisted
        structs = set()
        for name in used:
            declared = UNIFORMS.get(name, (None,))[0]
            if declared in _STRUCTS:
                structs.add(declared)
            if name in _STRUCTS:
                structs.add(name)
        for name in sorted(structs):
            head.append(f"struct glenv_{name[3:]} {{ {_STRUCTS[name]} }};")
        for name in sorted(used & set(CONSTANTS)):
            head.append(f"const int glenv_{name[3:]} = {CONSTANTS[name]};")
        for name in sorted(used & set(UNIFORMS)):
            kind, size = UNIFORMS[name]
            kind = "glenv_" + kind[3:] if kind in _STRUCTS else kind
            head.append(f"uniform {kind} glenv_{name[3:]}" + (f"[{size}];" if size else ";"))
        texcoords = self.texcoord_indices() if "gl_TexCoord" in used else frozenset()
        interp = "flat " if self.key.flat else ""
        outputs = set()
        prologue, epilogue = [], []
        if vertex:
            for name in sorted(used & set(ATTRIBUTES)):
                attribute, kind = ATTRIBUTES[name]
                head.append(f"in {kind} {attribute};")
            for name in sorted(used & (set(_VERTEX_OUTPUTS) | _VERTEX_ONLY)):
                kind = "float" if name == "gl_FogFragCoord" else "vec4"
                head.append(f"{kind} glenv_{name[3:]};")
                varying = _VERTEX_OUTPUTS.get(name)
                if varying:
                    outputs.add(varying)
                    qualifier = interp if varying in _COLOR_VARYINGS else ""
                    head.append(f"{qualifier}out {kind} {varying};")
                    # GL 2.x clamps the colour varyings (GL_CLAMP_VERTEX_COLOR is on by default)
                    value = f"clamp(glenv_{name[3:]}, 0.0, 1.0)" if varying in _COLOR_VARYINGS else f"glenv_{name[3:]}"
                    epilogue.append(f"    {varying} = {value};")
            if texcoords:
                head.append(f"vec4 glenv_TexCoord[{MAX_TEXTURE_COORDS}];")
                for i in sorted(texcoords):
                    head.append(f"out vec4 v_texcoord{i};")
                    epilogue.append(f"    v_texcoord{i} = glenv_TexCoord[{i}];")
                    outputs.add(f"v_texcoord{i}")
            if self.key.clip_planes:
                # the enabled user planes (eye space) against gl_ClipVertex, or, as Mesa does
                # when the shader does not write it, against gl_Position
                self.used.add("gl_ClipPlane")
                if "uniform vec4 glenv_ClipPlane" not in "\n".join(head):
                    head.append(f"uniform vec4 glenv_ClipPlane[{MAX_CLIP_PLANES}];")
                vertex_in = "glenv_ClipVertex" if "gl_ClipVertex" in used else "gl_Position"
                for i in range(MAX_CLIP_PLANES):
                    if self.key.clip_planes >> i & 1:
                        epilogue.append(f"    gl_ClipDistance[{i}] = dot({vertex_in}, glenv_ClipPlane[{i}]);")
            if self.key.point_snap:
                # legacy points are squares centred at floor(xw) + 1/2 for odd sizes and at
                # floor(xw + 1/2) for even ones (ff.vert's POINT_SNAP, with the shader's size)
                head += ["uniform vec4 u_viewport;", "uniform float u_point_size;"]
                size = "gl_PointSize" if self.key.program_point_size else "u_point_size"
                epilogue += [
                    "    if (gl_Position.w > 0.0) {",
                    "        vec2 half_size = 0.5 * u_viewport.zw;",
                    "        vec2 window = gl_Position.xy * (1.0 / gl_Position.w) * half_size + (u_viewport.xy + half_size);",
                    f"        float size = max(1.0, floor({size} + 0.5));",
                    "        window = mod(size, 2.0) > 0.5 ? floor(window) + 0.5 : floor(window + 0.5);",
                    "        gl_Position.xy = ((window - u_viewport.xy) / u_viewport.zw * 2.0 - 1.0) * gl_Position.w;",
                    "    }"]
            if "ftransform" in used:
                # the same expression as ff.vert, so multipass depth matches fixed function
                head.append("vec4 glenv_ftransform() { return glenv_ProjectionMatrix * (glenv_ModelViewMatrix * "
                            "a_position); }")
        else:
            for name, front, back in (("gl_Color", "v_color", "v_back_color"),
                                      ("gl_SecondaryColor", "v_secondary_color", "v_back_secondary_color")):
                if name not in used:
                    continue
                head.append(f"{interp}in vec4 {front};")
                head.append(f"vec4 glenv_{name[3:]};")
                outputs.add(front)
                if self.key.two_side:
                    head.append(f"{interp}in vec4 {back};")
                    outputs.add(back)
                    prologue.append(f"    glenv_{name[3:]} = gl_FrontFacing ? {front} : {back};")
                else:
                    prologue.append(f"    glenv_{name[3:]} = {front};")
            if "gl_FogFragCoord" in used:
                head += ["in float v_fog_coord;", "float glenv_FogFragCoord;"]
                prologue.append("    glenv_FogFragCoord = v_fog_coord;")
                outputs.add("v_fog_coord")
            if texcoords:
                head.append(f"vec4 glenv_TexCoord[{MAX_TEXTURE_COORDS}];")
                for i in sorted(texcoords):
                    head.append(f"in vec4 v_texcoord{i};")
                    prologue.append(f"    glenv_TexCoord[{i}] = v_texcoord{i};")
                    outputs.add(f"v_texcoord{i}")
            if self.key.polygon_stipple:
                # window-aligned, as ff.frag's: bit 31 of row y is x = 0 (mod 32)
                head.append("uniform uint u_polygon_stipple[32];")
                prologue += ["    ivec2 glenv_cell = ivec2(gl_FragCoord.xy) & 31;",
                             "    if (((u_polygon_stipple[glenv_cell.y] >> uint(31 - glenv_cell.x)) & 1u) == 0u) discard;"]
            color = None
            if "gl_FragData" in used:
                head.append(f"layout(location = 0) out vec4 glenv_FragData[{MAX_DRAW_BUFFERS}];")
                color = "glenv_FragData[0]"
            elif "gl_FragColor" in used or self.version < 130:  # GLSL 1.30 may declare its own outputs
                head.append("layout(location = 0) out vec4 glenv_FragColor;")
                color = "glenv_FragColor"
            if self.key.alpha_func and color:
                # GL 2.x runs the alpha test after the fragment shader; compared in the colour
                # buffer's 8 bits, as ff.frag does for llvmpipe
                head.append("uniform float u_alpha_ref;")
                epilogue += [f"    float a = floor(clamp({color}.a, 0.0, 1.0) * 255.0 + 0.5);",
                             "    float r = floor(clamp(u_alpha_ref, 0.0, 1.0) * 255.0 + 0.5);",
                             f"    if (!({_ALPHA_TESTS[self.key.alpha_func]})) discard;"]
        for name in sorted(self.lookups):
            head += _lookup_helpers(name, vertex)
        head.append("void glenv_main();")  # a shader without main compiles; linking it reports that
        head.append("#line 1")
        body = "".join(t.text for t in self.tokens)
        main = ["", "void main() {"] + prologue + ["    glenv_main();"] + epilogue + ["}", ""]
        return Translation(
            source="\n".join(head) + "\n" + body + "\n" + "\n".join(main),
            stage=self.stage, version=self.version,
            uniforms=frozenset(self.used & set(UNIFORMS)),
            attributes=frozenset(used & set(ATTRIBUTES)) if vertex else frozenset(),
            texcoords=texcoords, outputs=frozenset(outputs),
            builtins=frozenset(n for n in used if n.startswith("gl_")),
            has_main=self.has_main,
            reported_uniforms=frozenset(self.named & set(UNIFORMS)) | (
                {"gl_ModelViewProjectionMatrix"} if "ftransform" in used else frozenset()))


def _lookup_helpers(name, vertex):
    sampler, coords, function, shadow = _LOOKUPS[name]
    lod = function.endswith("Lod")
    out = []
    for coord in coords:
        variants = [("", "")]
        if lod:
            variants = [(", float lod", ", lod")]
        elif not vertex:
            variants.append((", float bias", ", bias"))  # bias exists in fragment shaders only
        for params, args in variants:
            call = f"{function}(s, c{args})"
            result = f"vec4({call})" if shadow else call  # shadow2D returned a vec4 before 1.30
            out.append(f"vec4 glenv_{name}({sampler} s, {coord} c{params}) {{ return {result}; }}")
    return out
