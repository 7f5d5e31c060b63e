"""Environment maps as data: parameterizations, layouts and files, GPU conversion, capture.

Everything here imports without moderngl; only the GPU converter (gpu.py) and EnvMap.upload
need it, and they import it when called.
"""
from .capture import capture_cube, cube_view_matrices, perspective_90
from .envmap import EnvMap, default_size, detect_layout, load
from .files import EnvMapError, MissingExtraError, read_image, tonemap, write_image
from .params import (PARAMETERIZATIONS, AngularMap, CubeMap, Cylindrical, DualParaboloid, LatLong,
                     MirrorBall, Octahedral, Parameterization, SphereMap, cube_face_st, look_rotation,
                     sphere_map_st)
from .params import get as parameterization
from .sampling import FILTERS, convert_cpu, evaluate


def convert(env, to, **kwargs):
    """EnvMap.convert as a function: `convert(load(path), 'cube', size=512, filter='area')`."""
    return env.convert(to, **kwargs)


__all__ = [
    "EnvMap", "EnvMapError", "MissingExtraError", "load", "convert", "convert_cpu", "evaluate",
    "capture_cube", "cube_view_matrices", "perspective_90", "read_image", "write_image", "tonemap",
    "default_size", "detect_layout", "FILTERS", "PARAMETERIZATIONS", "Parameterization", "parameterization",
    "CubeMap", "SphereMap", "MirrorBall", "AngularMap", "LatLong", "DualParaboloid", "Octahedral",
    "Cylindrical", "cube_face_st", "sphere_map_st", "look_rotation",
]
