"""Cube-map layouts on disk and in memory: crosses, strips, six files, lists of arrays.

Faces are always held in the OpenGL order and orientation (+X,-X,+Y,-Y,+Z,-Z, REFERENCE §3),
each an image in file order (row 0 on top), which is exactly what glTexImage2D on
GL_TEXTURE_CUBE_MAP_POSITIVE_X + i expects. Cells of the crosses (column, row, rotation in
quarter turns counter-clockwise applied when reading the cell):

    horizontal cross (4:3)        vertical cross (3:4)
        .  +Y  .   .                  .  +Y  .
       -X  +Z +X  -Z                 -X  +Z +X
        .  -Y  .   .                  .  -Y  .
                                      .  -Z  .    (-Z turned 180 degrees, so its edges meet -Y)

Strips hold the faces in GL order, left to right (6:1) or top to bottom (1:6). Tools that
mirror faces (three.js-style skyboxes, some Filament/RenderMan exports) are read with the
explicit `flip_x` / `flip_y` options; nothing is flipped unless asked.
"""
import os
import re

import numpy as np

from .files import EnvMapError

CUBE_LAYOUTS = ("cross-h", "cross-v", "strip-h", "strip-v", "faces", "list")
LAYOUT_ALIASES = {"hcross": "cross-h", "vcross": "cross-v", "cross": "cross-h", "horizontal-cross": "cross-h",
                  "vertical-cross": "cross-v", "strip": "strip-h", "6x1": "strip-h", "1x6": "strip-v",
                  "six": "faces", "files": "faces"}

# (column, row, quarter turns) per face in GL order.
CROSS_H = [(2, 1, 0), (0, 1, 0), (1, 0, 0), (1, 2, 0), (1, 1, 0), (3, 1, 0)]
CROSS_V = [(2, 1, 0), (0, 1, 0), (1, 0, 0), (1, 2, 0), (1, 1, 0), (1, 3, 2)]
GRID = {"cross-h": (4, 3, CROSS_H), "cross-v": (3, 4, CROSS_V),
        "strip-h": (6, 1, [(i, 0, 0) for i in range(6)]), "strip-v": (1, 6, [(0, i, 0) for i in range(6)])}

FACE_NAME_SETS = {
    "posx": ("posx", "negx", "posy", "negy", "posz", "negz"),
    "px": ("px", "nx", "py", "ny", "pz", "nz"),
    "right": ("right", "left", "top", "bottom", "front", "back"),
}


def layout_name(name):
    n = str(name).lower()
    return LAYOUT_ALIASES.get(n, n)


def detect_cube_layout(h, w):
    """The cube layout an image of this shape must be, or None."""
    for name, (cols, rows, _) in GRID.items():
        if w * rows == h * cols:
            return name
    return None


def _orient(face, flip_x, flip_y):
    if flip_x:
        face = face[:, ::-1]
    if flip_y:
        face = face[::-1]
    return face


def split_cube(image, layout, name="image", flip_x=False, flip_y=False):
    """(H, W, C) image in a cross or strip layout -> (6, N, N, C) GL faces."""
    cols, rows, cells = GRID[layout]
    h, w = image.shape[:2]
    if w * rows != h * cols or w % cols or h % rows:
        raise EnvMapError(f"{name}: a {layout} layout needs width:height = {cols}:{rows} with square "
                          f"faces; got {w}x{h}")
    n = w // cols
    faces = [np.rot90(image[r * n:(r + 1) * n, c * n:(c + 1) * n], k) for c, r, k in cells]
    return np.ascontiguousarray(np.stack([_orient(f, flip_x, flip_y) for f in faces]))


def join_cube(faces, layout, flip_x=False, flip_y=False):
    """(6, N, N, C) GL faces -> one image in a cross or strip layout (unused cells are 0)."""
    cols, rows, cells = GRID[layout]
    _, n, _, c = faces.shape
    image = np.zeros((rows * n, cols * n, c), faces.dtype)
    for face, (col, row, k) in zip(faces, cells):
        image[row * n:(row + 1) * n, col * n:(col + 1) * n] = np.rot90(_orient(face, flip_x, flip_y), -k)
    return image


def stack_faces(arrays, name="faces", flip_x=False, flip_y=False):
    """Six (N, N[, C]) arrays in GL order -> (6, N, N, C); checks they are square and equal."""
    arrays = [np.asarray(a) for a in arrays]
    if len(arrays) != 6:
        raise EnvMapError(f"{name}: a cube map needs 6 faces, got {len(arrays)}")
    arrays = [a[..., None] if a.ndim == 2 else a for a in arrays]
    shapes = [a.shape for a in arrays]
    for i, s in enumerate(shapes):
        if s[0] != s[1]:
            raise EnvMapError(f"{name}: face {FACE_LABELS[i]} is not square ({s[1]}x{s[0]})")
    if len(set(shapes)) != 1:
        listing = ", ".join(f"{FACE_LABELS[i]} {s[1]}x{s[0]}x{s[2]}" for i, s in enumerate(shapes))
        raise EnvMapError(f"{name}: faces differ in size or channels ({listing})")
    return np.ascontiguousarray(np.stack([_orient(a, flip_x, flip_y) for a in arrays]))


FACE_LABELS = ("+X", "-X", "+Y", "-Y", "+Z", "-Z")


def _face_token_pattern():
    tokens = sorted({t for names in FACE_NAME_SETS.values() for t in names}, key=len, reverse=True)
    return re.compile(r"^(?P<pre>.*?)(?P<tok>" + "|".join(tokens) + r")(?P<post>[^a-z0-9]*)$", re.I)


def find_face_files(path):
    """Six paths in GL order for a cube given as six files.

    `path` is a folder (holding posx/negx..., px/nx... or right/left/top/bottom/front/back files),
    a pattern with '{face}' (tried with each naming scheme), or one of the six files.
    """
    path = os.fspath(path)
    candidates = []
    if "{face}" in path:
        candidates = [[path.replace("{face}", t) for t in names] for names in FACE_NAME_SETS.values()]
    elif os.path.isdir(path):
        entries = {}
        for entry in sorted(os.listdir(path)):
            stem, ext = os.path.splitext(entry)
            m = _face_token_pattern().match(stem)
            if m:
                entries.setdefault((m["pre"].lower(), m["post"].lower(), ext.lower()), {})[m["tok"].lower()] = entry
        for files in entries.values():
            for names in FACE_NAME_SETS.values():
                if all(t in files for t in names):
                    candidates.append([os.path.join(path, files[t]) for t in names])
    else:
        folder, entry = os.path.split(path)
        stem, ext = os.path.splitext(entry)
        m = _face_token_pattern().match(stem)
        if m:
            tok = m["tok"]
            for names in FACE_NAME_SETS.values():
                if tok.lower() in names:
                    case = str.upper if tok.isupper() else (str.capitalize if tok[0].isupper() else str.lower)
                    candidates.append([os.path.join(folder, m["pre"] + case(t) + m["post"] + ext) for t in names])
    for files in candidates:
        if all(os.path.isfile(f) for f in files):
            return files
    missing = [f for f in candidates[0] if not os.path.isfile(f)] if candidates else []
    hint = f" (missing: {', '.join(missing)})" if missing else ""
    raise EnvMapError(f"{path}: no six cube-face files found; name them posx/negx/posy/negy/posz/negz, "
                      f"px/nx/..., or right/left/top/bottom/front/back{hint}")


def looks_like_face_file(path):
    return bool(_face_token_pattern().match(os.path.splitext(os.path.basename(path))[0]))


def is_face_file(path):
    """True if `path` is one of six existing cube-face files (sky_posx.png and its siblings)."""
    if not os.path.isfile(path) or not looks_like_face_file(path):
        return False
    try:
        find_face_files(path)
        return True
    except EnvMapError:
        return False


def face_file_names(path, names="posx"):
    """Six output paths for `path` (a pattern with '{face}' or a folder) with a naming scheme."""
    path = os.fspath(path)
    if names not in FACE_NAME_SETS:
        raise EnvMapError(f"unknown face naming {names!r}; choose one of {', '.join(FACE_NAME_SETS)}")
    tokens = FACE_NAME_SETS[names]
    if "{face}" in path:
        return [path.replace("{face}", t) for t in tokens]
    if os.path.isdir(path):
        return [os.path.join(path, t + ".png") for t in tokens]
    raise EnvMapError(f"{path}: six-file output needs a '{{face}}' pattern (sky_{{face}}.png) or a folder")
