"""The values of the built-in uniforms a translated shader uses, from glenv's State at a draw.

Each value is what Mesa's state tracker (`_mesa_fetch_state`, st_atom_constbuf) gives the
same uniform: matrices from the stacks' tops, light positions and directions in eye space
as glLight stored them, products of light and material colours, the texgen planes as
glTexGen stored them. Names are the translated ones (`glenv_LightSource[0].ambient`).
"""
import math
import re

import numpy as np

from .. import enums as E
from ..matrix import safe_inverse
from .translate import MAX_CLIP_PLANES, MAX_LIGHTS, MAX_TEXTURE_COORDS

_IDENTITY = np.eye(4)


def _matrices(state):
    """Math-layout base matrices by GLSL stem."""
    modelview = np.asarray(state.modelview.top, dtype=np.float64)
    projection = np.asarray(state.projection.top, dtype=np.float64)
    return {"ModelView": modelview, "Projection": projection, "ModelViewProjection": projection @ modelview}


def _variants(m, suffix):
    if suffix == "":
        return m
    if suffix == "Transpose":
        return m.T
    inverse = safe_inverse(m)
    return inverse if suffix == "Inverse" else inverse.T


def _indices(used_elements, base):
    if used_elements is None:
        return range(MAX_LIGHTS)
    return [i for i in used_elements.get(base, ()) if i < MAX_LIGHTS]


def _material(state, front):
    """The material as the shader sees it: GL_COLOR_MATERIAL makes the tracked properties the current colour."""
    material = state.front_material if front else state.back_material
    values = {"emission": material.emission, "ambient": material.ambient, "diffuse": material.diffuse,
              "specular": material.specular, "shininess": material.shininess}
    if state.enables.get(E.GL_COLOR_MATERIAL):
        face = state.color_material_face
        if face == E.GL_FRONT_AND_BACK or (face == E.GL_FRONT) == front:
            tracked = {E.GL_AMBIENT_AND_DIFFUSE: ("ambient", "diffuse"), E.GL_AMBIENT: ("ambient",),
                       E.GL_DIFFUSE: ("diffuse",), E.GL_SPECULAR: ("specular",),
                       E.GL_EMISSION: ("emission",)}[state.color_material_mode]
            for name in tracked:
                values[name] = state.color
    return values


def _light(light):
    position = np.asarray(light.position, dtype=np.float64)
    # Mesa's STATE_LIGHT_HALF_VECTOR: normalize(normalize(position.xyz) + (0, 0, 1)), w = 1
    half = _normalized(_normalized(position[:3]) + (0.0, 0.0, 1.0))
    return {"ambient": light.ambient, "diffuse": light.diffuse, "specular": light.specular,
            "position": light.position, "halfVector": (*half, 1.0), "spotDirection": light.spot_direction,
            "spotExponent": light.spot_exponent, "spotCutoff": light.spot_cutoff,
            "spotCosCutoff": math.cos(math.radians(light.spot_cutoff)),
            "constantAttenuation": light.attenuation[0], "linearAttenuation": light.attenuation[1],
            "quadraticAttenuation": light.attenuation[2]}


def _normalized(v):
    v = np.asarray(v, dtype=np.float64)
    length = np.linalg.norm(v)
    return v / length if length > 0 else v


def _product(a, b):
    return tuple(float(x) * float(y) for x, y in zip(a, b))


def elements(names):
    """{struct array: the element indices the program reads} from its uniform names
    ("glenv_LightSource[0].position" → LightSource: {0}), so values() computes only those."""
    out = {}
    for name in names:
        match = _ELEMENT.match(name)
        if match:
            out.setdefault(match.group(1), set()).add(int(match.group(2)))
    return {base: sorted(indices) for base, indices in out.items()}


_ELEMENT = re.compile(r"glenv_(\w+)\[(\d+)\]\.")


def values(state, uniforms, used_elements=None):
    """{translated uniform name: value} for the built-in uniforms `uniforms` (gl_ names).

    `used_elements` (from elements()) limits arrays of structs to the elements read.
    Matrices come in math layout (the caller writes them column-major); arrays of structs
    are spelled per element and member, arrays of vectors and matrices as one stacked value,
    as moderngl lists them.
    """
    out = {}
    need = set(uniforms)
    base = None
    for name in need:
        stem, _, suffix = name[3:].partition("Matrix")
        if stem in ("ModelView", "Projection", "ModelViewProjection") and _:
            base = base or _matrices(state)
            out["glenv_" + name[3:]] = _variants(base[stem], suffix)
        elif name.startswith("gl_TextureMatrix"):
            suffix = name[len("gl_TextureMatrix"):]
            stacks = state.texture_matrices
            out[f"glenv_TextureMatrix{suffix}"] = np.stack([
                _variants(np.asarray(stacks[i].top if i < len(stacks) else _IDENTITY, dtype=np.float64), suffix)
                for i in range(MAX_TEXTURE_COORDS)])
    if need & {"gl_NormalMatrix", "gl_NormalScale"}:
        inverse = safe_inverse(np.asarray(state.modelview.top, dtype=np.float64))
        out["glenv_NormalMatrix"] = inverse[:3, :3].T
        row = inverse[2, :3]
        length2 = float(row @ row)
        out["glenv_NormalScale"] = 1.0 / math.sqrt(length2) if length2 >= 1e-12 else 1.0
    for side, front in (("Front", True), ("Back", False)):
        material = None
        if f"gl_{side}Material" in need or f"gl_{side}LightProduct" in need or f"gl_{side}LightModelProduct" in need:
            material = _material(state, front)
        if f"gl_{side}Material" in need:
            for member, value in material.items():
                out[f"glenv_{side}Material.{member}"] = value
        if f"gl_{side}LightModelProduct" in need:
            # Mesa's STATE_LIGHTMODEL_SCENECOLOR: emission + model ambient * ambient, alpha of the diffuse
            scene = np.add(material["emission"], _product(state.light_model_ambient, material["ambient"]))
            out[f"glenv_{side}LightModelProduct.sceneColor"] = (*scene[:3], material["diffuse"][3])
        if f"gl_{side}LightProduct" in need:
            for i in _indices(used_elements, f"{side}LightProduct"):
                light = state.lights[i]
                for member, attr in (("ambient", light.ambient), ("diffuse", light.diffuse),
                                     ("specular", light.specular)):
                    out[f"glenv_{side}LightProduct[{i}].{member}"] = _product(attr, material[member])
    if "gl_LightSource" in need:
        for i in _indices(used_elements, "LightSource"):
            for member, value in _light(state.lights[i]).items():
                out[f"glenv_LightSource[{i}].{member}"] = value
    if "gl_LightModel" in need:
        out["glenv_LightModel.ambient"] = state.light_model_ambient
    if "gl_Fog" in need:
        span = state.fog_end - state.fog_start
        out.update({"glenv_Fog.color": state.fog_color, "glenv_Fog.density": state.fog_density,
                    "glenv_Fog.start": state.fog_start, "glenv_Fog.end": state.fog_end,
                    "glenv_Fog.scale": 1.0 / span if span else 1.0})
    if "gl_TextureEnvColor" in need:
        out["glenv_TextureEnvColor"] = [unit.env_color for unit in state.units]
    for kind, attr in (("Eye", "eye_plane"), ("Object", "object_plane")):
        for c, coord in enumerate("STRQ"):
            if f"gl_{kind}Plane{coord}" in need:
                planes = [getattr(unit.texgen[c], attr) for unit in state.units]
                planes += [(0.0, 0.0, 0.0, 0.0)] * (MAX_TEXTURE_COORDS - len(planes))
                out[f"glenv_{kind}Plane{coord}"] = planes
    if "gl_ClipPlane" in need:
        planes = getattr(state, "clip_planes", None) or [(0.0, 0.0, 0.0, 0.0)] * MAX_CLIP_PLANES
        out["glenv_ClipPlane"] = list(planes[:MAX_CLIP_PLANES])
    if "gl_Point" in need:
        out.update({"glenv_Point.size": state.point_size, "glenv_Point.sizeMin": 0.0,
                    "glenv_Point.sizeMax": 255.0, "glenv_Point.fadeThresholdSize": 1.0,
                    "glenv_Point.distanceConstantAttenuation": 1.0,
                    "glenv_Point.distanceLinearAttenuation": 0.0,
                    "glenv_Point.distanceQuadraticAttenuation": 0.0})
    return out
