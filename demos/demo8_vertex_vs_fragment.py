"""Demo 8: the per-vertex versus per-fragment trade, with the error heat map.

GL evaluates GL_SPHERE_MAP per vertex and interpolates (s, t) linearly across each triangle;
glenv can also evaluate the same formula per fragment (glHint(GLENV_TEXGEN_HINT, GL_NICEST),
or Context(texgen="fragment")). The same sphere-mapped sphere is drawn at several
tessellations in both modes. On one mesh the per-fragment frame is the formula itself, so
|vertex - fragment| (the heat maps) is the interpolation error of per-vertex texgen: large on
a coarse mesh, shrinking with the tessellation, and at fine tessellations left only near the
silhouette, where rim vertices all map toward (0, 0, -1) and a triangle interpolates through
the disc instead of along the rim. Both modes share the mesh's geometric error against a
fine sphere (192 slices, "vs fine" in the labels): per-fragment evaluation removes the
texgen interpolation, not the facets. On a sphere, per-vertex texgen is even the closer one
inside the silhouette: s = r_x/m + 1/2 is nearly linear in the normal for the directions
that face the viewer, and the linearly interpolated vertex normals of a facet are the facet
point itself, whose screen position matches the true sphere's; the per-fragment formula
normalizes that interpolated normal and bends the reflection outward on coarse facets.

    python demos/demo8_vertex_vs_fragment.py
"""
import numpy as np

from common import *  # noqa: F401,F403
from glenv.glut import glutSolidSphere

EYE = (0.0, 0.0, 3.2)
TESSELLATIONS = (6, 12, 24, 48)
REFERENCE_SLICES = 192


def sphere_frame(size, slices, mode, image):
    def draw():
        glEnable(GL_DEPTH_TEST)
        glHint(GLENV_TEXGEN_HINT, GL_NICEST if mode == "fragment" else GL_FASTEST)
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        gluPerspective(45.0, 1.0, 1.0, 10.0)
        glMatrixMode(GL_MODELVIEW)
        glLoadIdentity()
        look(EYE)
        texture_2d(image, wrap=GL_CLAMP_TO_EDGE)
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
        glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
        glEnable(GL_TEXTURE_GEN_S)
        glEnable(GL_TEXTURE_GEN_T)
        glEnable(GL_TEXTURE_2D)
        glutSolidSphere(1.0, slices, max(3, slices // 2))
    return frame(size, size, draw)


def interior(size):
    """Pixels well inside the sphere's silhouette (facing > 0.5), where every tessellation
    covers the pixel: the error there is the texgen evaluation's alone."""
    hit, _, _, facing = mirror_sphere(camera_rays(size, size, 45.0, EYE), EYE)
    return hit & (facing > 0.5)


def error(a, b):
    return np.abs(a[..., :3].astype(np.float64) - b[..., :3]).max(-1)


def make(size=200, tessellations=TESSELLATIONS, map_size=256):
    image = sphere_map(studio, map_size, render.look_at(EYE, (0, 0, 0), (0, 1, 0))[:3, :3].T)
    reference = sphere_frame(size, REFERENCE_SLICES, "fragment", image)
    frames = {(mode, n): sphere_frame(size, n, mode, image) for mode in ("vertex", "fragment") for n in tessellations}
    mask = interior(size)
    hit, _, _, facing = mirror_sphere(camera_rays(size, size, 45.0, EYE), EYE)
    rim = hit & (facing < 0.3)
    errors = {key: float(error(f, reference)[mask].mean()) for key, f in frames.items()}
    interpolation = {n: error(frames[("vertex", n)], frames[("fragment", n)]) for n in tessellations}
    return {"reference": reference, "frames": frames, "errors": errors, "mask": mask, "rim": rim,
            "interpolation": interpolation,
            "interpolation_interior": {n: float(e[mask].mean()) for n, e in interpolation.items()},
            "interpolation_rim": {n: float(e[rim].mean()) for n, e in interpolation.items()}}


def main():
    result = make()
    images, labels = [], []
    for mode in ("vertex", "fragment"):
        for n in TESSELLATIONS:
            images.append(result["frames"][(mode, n)])
            labels.append(f"{mode}, {n} slices (vs fine: {result['errors'][(mode, n)]:.1f})")
    for n in TESSELLATIONS:
        images.append(heat(result["interpolation"][n], vmax=64))
        labels.append(f"|vertex - fragment| {n}: {result['interpolation_interior'][n]:.1f}")
    path = save(panels(images, labels, columns=len(TESSELLATIONS)), "demo8_vertex_vs_fragment")
    print(path)
    for n in TESSELLATIONS:
        print(f"{n:3d} slices: |vertex - fragment| interior {result['interpolation_interior'][n]:.2f}, "
              f"rim {result['interpolation_rim'][n]:.2f}; vs fine sphere: vertex "
              f"{result['errors'][('vertex', n)]:.2f}, fragment {result['errors'][('fragment', n)]:.2f} levels")


if __name__ == "__main__":
    main()
