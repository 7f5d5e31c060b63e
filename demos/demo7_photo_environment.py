"""Demo 7: a real photograph as the environment.

Environment mapping took off when a photograph was used as the map: here the photos that
scikit-image ships inside its wheel (skimage.data, the `demos` extra: pip install
'glenv[demos]'). Three uses:
  1. a square photo used directly as a sphere map (GL_SPHERE_MAP on the teapot, glenv.gl);
  2. a photo widened into a 2:1 latitude-longitude panorama (mirrored copy beside it, so the
     seam matches), reflected with the lat-long mapping (glenv.render);
  3. a mirror-ball image made from that panorama (what a chrome ball photographed from far
     away would show: glenv.envmap's mirrorball parameterization), written as a PNG, read
     back through the mirror-ball parameterization (glenv.envmap.load(..., layout="mirrorball"))
     and reflected again: the round trip a light probe photo takes.

    python demos/demo7_photo_environment.py
"""
import tempfile
from pathlib import Path

import numpy as np

from common import *  # noqa: F401,F403
from glenv import render
from glenv.glut import glutSolidTeapot

EYE = (0.0, 0.9, 3.0)


def photos():
    """(square photo, wide photo) as float RGB in [0, 1], top row first. ImportError without
    scikit-image."""
    from skimage import data

    return data.astronaut()[..., :3] / 255.0, data.coffee()[..., :3] / 255.0


def resize(image, width, height):
    from PIL import Image

    return np.asarray(Image.fromarray(to_uint8(image)).resize((width, height), Image.LANCZOS)) / 255.0


def panorama(photo, height=256):
    """A 2:1 lat-long image: the photo and its mirror image side by side, stretched."""
    wide = np.concatenate([photo, photo[:, ::-1]], axis=1)
    return resize(wide, 2 * height, height)


def as_sphere_map(photo, width, height):
    image = resize(photo, 256, 256)[::-1]  # GL rows: t = 0 first

    def draw():
        start_view(width, height)
        gluLookAt(0.0, 1.4, 4.6, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
        texture_2d(image, wrap=GL_CLAMP_TO_EDGE)
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
        glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
        glEnable(GL_TEXTURE_GEN_S)
        glEnable(GL_TEXTURE_GEN_T)
        glEnable(GL_TEXTURE_2D)
        glutSolidTeapot(1.1)
    return frame(width, height, draw)


def scene(environment, width, height, mapping="latlong"):
    return render.Scene(object="teapot", environment=environment, mapping=mapping, size=(width, height),
                        supersampling=2, camera=render.Camera(eye=EYE), output="unused.png")


def mirror_ball_round_trip(latlong, size=256):
    """Write the mirror-ball image of `latlong` to a PNG and read it back as a mirror ball."""
    from glenv.envmap import load

    ball = latlong.convert("mirrorball", size=size, device="cpu", filter="supersampled", samples=2)
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "mirrorball.png"
        ball.save(path)
        back = load(path, layout="mirrorball")
    return ball, back


def make(width=240, height=180, pano_height=256):
    from glenv.envmap import EnvMap

    square, wide = photos()
    latlong = EnvMap(panorama(wide, pano_height).astype(np.float32), "latlong")
    ball, back = mirror_ball_round_trip(latlong)
    return {
        "square": square, "latlong": latlong, "ball": ball, "ball_read": back,
        "sphere_map": as_sphere_map(square, width, height),
        "latlong_teapot": render.render_scene(scene(latlong, width, height)).image,
        "ball_teapot": render.render_scene(scene(back, width, height, mapping="cube")).image,
    }


def main():
    result = make()
    h = result["sphere_map"].shape[0]
    images = [resize(result["square"], h, h), result["sphere_map"], resize(result["latlong"].data[0], 2 * h, h),
              result["latlong_teapot"], resize(result["ball"].data[0], h, h), result["ball_teapot"]]
    labels = ["photo (skimage astronaut)", "as a sphere map", "photo as a lat-long panorama",
              "lat-long reflection", "its mirror-ball image", "mirror ball read back"]
    path = save(panels(images, labels, columns=2), "demo7_photo_environment")
    print(path)


if __name__ == "__main__":
    main()
