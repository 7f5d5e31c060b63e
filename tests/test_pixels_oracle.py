"""Pixel rectangles against Mesa: the raster position (lit, textured, clipped), glBitmap,
glDrawPixels in each format with zoom and pixel transfer, glCopyPixels, and display lists.

Each scene runs as the body of draw() on Mesa's fixed-function pipeline and on glenv; frames
agree within RMS <= 2 and <= 0.5% of pixels off by more than 8 levels, and what the scene
record()s through glGet (the raster position, colour, texcoords, validity) is equal.
"""
import textwrap

import pytest

from test_core_oracle import check

pytestmark = pytest.mark.usefixtures("needs_oracle")

PIXEL_PRELUDE = '''
    def window2d():
        glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
        glMatrixMode(GL_MODELVIEW); glLoadIdentity()
    def checker(w, h, channels, dtype=np.uint8):
        y, x = np.mgrid[0:h, 0:w]
        planes = [(x * 37 + y * 11) % 256, (x * 5 + y * 53) % 256, (x * y * 7) % 256, 128 + 0 * x][:channels]
        image = np.stack(planes, axis=-1).astype(np.float64)
        return (image / 255.0).astype(np.float32) if dtype == np.float32 else image.astype(dtype)
    def record_raster(name):
        record(name + '-pos', glGetFloatv(GL_CURRENT_RASTER_POSITION))
        record(name + '-valid', glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID))
        record(name + '-color', glGetFloatv(GL_CURRENT_RASTER_COLOR))
        record(name + '-tex', glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS))
    F = bytes([0xff, 0xc0, 0xff, 0xc0, 0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xfc, 0x00,
               0xfc, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00])[::-1]
'''

SCENES = {
    "bitmaps-advance": """
        window2d()
        glClearColor(0.1, 0.1, 0.2, 1); glClear(GL_COLOR_BUFFER_BIT)
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
        glColor3f(1.0, 0.6, 0.1)
        glRasterPos2i(20, 30)
        glColor3f(0.0, 0.0, 1.0)  # the raster colour was latched at glRasterPos
        for i in range(12):
            glBitmap(10, 12, 0.0, 0.0, 11.0, 0.5 * i, F)
        record_raster('after')
        glRasterPos2f(40.6, 100.3)
        glBitmap(10, 12, 3.5, 2.0, 0.0, 0.0, F)
        glBitmap(0, 0, 0, 0, 25.0, -10.0, None)  # moves only
        glBitmap(10, 12, 0.0, 0.0, 0.0, 0.0, F)
        record_raster('moved')
    """,
    "bitmap-store-modes": """
        window2d()
        glClear(GL_COLOR_BUFFER_BIT)
        glColor3f(0.2, 1.0, 0.4)
        data = bytes(range(7, 7 + 4 * 16))
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4)
        glRasterPos2i(10, 10); glBitmap(27, 16, 0, 0, 0, 0, data)
        glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE)
        glRasterPos2i(60, 10); glBitmap(27, 16, 0, 0, 0, 0, data)
        glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE)
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 24); glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3)
        glPixelStorei(GL_UNPACK_SKIP_ROWS, 2)
        glRasterPos2i(110, 10); glBitmap(17, 12, 0, 0, 0, 0, data)
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0); glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0)
        glPixelStorei(GL_UNPACK_SKIP_ROWS, 0)
    """,
    "raster-lit-clipped-textured": """
        perspective()
        glClear(GL_COLOR_BUFFER_BIT)
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
        light_on(0, (1.0, 2.0, 3.0, 0.0), diffuse=(0.2, 0.9, 0.5, 1))
        glNormal3f(0.0, 0.6, 0.8)
        glRasterPos3f(-1.0, 0.5, 0.0)
        record_raster('lit')
        glBitmap(10, 12, 0, 0, 0, 0, F)
        glDisable(GL_LIGHTING)
        glColor3f(1, 1, 1)
        glRasterPos3f(100.0, 0.0, 0.0)   # outside the clip volume: invalid, nothing drawn
        record_raster('clipped')
        glBitmap(10, 12, 0, 0, 5, 5, F)
        record_raster('clipped-after')
        glMatrixMode(GL_TEXTURE); glLoadIdentity(); glTranslatef(0.25, 0.5, 0.0); glScalef(2, 2, 1)
        glMatrixMode(GL_MODELVIEW)
        glTexCoord2f(0.1, 0.2)
        glRasterPos3f(0.5, -0.5, 0.5)
        record_raster('textured')
        glRasterPos4f(0.2, 0.2, 0.0, 2.0)
        record_raster('w2')
    """,
    "drawpixels-formats": """
        window2d()
        glClearColor(0.3, 0.0, 0.0, 1); glClear(GL_COLOR_BUFFER_BIT)
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
        x = 4
        for fmt, channels in ((GL_RGB, 3), (GL_RGBA, 4), (GL_BGR, 3), (GL_BGRA, 4), (GL_LUMINANCE, 1),
                              (GL_LUMINANCE_ALPHA, 2), (GL_RED, 1), (GL_GREEN, 1)):
            glRasterPos2i(x, 8)
            glDrawPixels(17, 13, fmt, GL_UNSIGNED_BYTE, checker(17, 13, channels))
            glRasterPos2i(x, 30)
            glDrawPixels(17, 13, fmt, GL_FLOAT, checker(17, 13, channels, np.float32))
            x += 22
        glRasterPos2i(4, 60)
        glDrawPixels(15, 9, GL_RGB, GL_UNSIGNED_SHORT, (checker(15, 9, 3).astype(np.uint16) * 257))
    """,
    "drawpixels-zoom-transfer-blend": """
        window2d()
        glClearColor(0.0, 0.2, 0.3, 1); glClear(GL_COLOR_BUFFER_BIT)
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
        image = checker(13, 9, 4)
        glRasterPos2i(10, 10); glPixelZoom(3.0, 2.0)
        glDrawPixels(13, 9, GL_RGBA, GL_UNSIGNED_BYTE, image)
        glRasterPos2f(150.4, 100.6); glPixelZoom(-2.0, -1.5)
        glDrawPixels(13, 9, GL_RGBA, GL_UNSIGNED_BYTE, image)
        glPixelZoom(1.0, 1.0)
        glPixelTransferf(GL_RED_SCALE, 0.5); glPixelTransferf(GL_GREEN_BIAS, 0.25)
        glPixelTransferf(GL_ALPHA_SCALE, 0.0); glPixelTransferf(GL_ALPHA_BIAS, 0.5)
        glEnable(GL_BLEND); glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
        glRasterPos2i(60, 110)
        glDrawPixels(13, 9, GL_RGBA, GL_UNSIGNED_BYTE, image)
        record('red-scale', glGetFloatv(GL_RED_SCALE))
        record('zoom', [glGetFloatv(GL_ZOOM_X), glGetFloatv(GL_ZOOM_Y)])
        glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, (0.25, 1.0))
        record('map-f', glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R))
        record('map-ui', glGetPixelMapuiv(GL_PIXEL_MAP_R_TO_R))
        record('map-us', glGetPixelMapusv(GL_PIXEL_MAP_R_TO_R))
    """,
    "drawpixels-depth-texture-fog": """
        window2d()
        glClearColor(0.0, 0.0, 0.0, 1); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        glEnable(GL_DEPTH_TEST)
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
        glColor3f(0.2, 0.7, 0.3)
        glRasterPos3f(20, 20, 0.5)
        depth = np.linspace(0.0, 1.0, 40 * 30, dtype=np.float32).reshape(30, 40)
        glDrawPixels(40, 30, GL_DEPTH_COMPONENT, GL_FLOAT, depth)
        glColor3f(0.9, 0.2, 0.2)
        glBegin(GL_QUADS); glVertex3f(10, 10, -0.0); glVertex3f(80, 10, -0.0); glVertex3f(80, 60, -0.0); glVertex3f(10, 60, -0.0); glEnd()
        tex = glGenTextures(1)
        glBindTexture(GL_TEXTURE_2D, tex)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, checker(4, 4, 3))
        glEnable(GL_TEXTURE_2D)
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
        glTexCoord2f(0.6, 0.3)
        glRasterPos3f(100, 20, 0.0)
        glDrawPixels(30, 20, GL_RGB, GL_UNSIGNED_BYTE, checker(30, 20, 3))
        glDisable(GL_TEXTURE_2D)
        glEnable(GL_FOG); glFogi(GL_FOG_MODE, GL_LINEAR); glFogf(GL_FOG_START, 0.0); glFogf(GL_FOG_END, 1.0)
        glFogfv(GL_FOG_COLOR, (0.0, 0.0, 1.0, 1.0))
        glMatrixMode(GL_MODELVIEW); glTranslatef(0, 0, -0.5)
        glRasterPos3f(100, 80, 0.0)
        record('distance', glGetFloatv(GL_CURRENT_RASTER_DISTANCE))
        glDrawPixels(30, 20, GL_RGB, GL_UNSIGNED_BYTE, checker(30, 20, 3))
    """,
    "copypixels-list": """
        window2d()
        glClearColor(0.1, 0.1, 0.1, 1); glClear(GL_COLOR_BUFFER_BIT)
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
        rgb_quad(5, 5, 60, 50)
        glRasterPos2i(70, 5)
        glCopyPixels(5, 5, 55, 45, GL_COLOR)
        glPixelZoom(0.5, 2.0)
        glRasterPos2i(130, 5)
        glCopyPixels(5, 5, 55, 45, GL_COLOR)
        glPixelZoom(1.0, 1.0)
        lst = glGenLists(1)
        glNewList(lst, GL_COMPILE)
        glColor3f(1, 1, 0)
        glRasterPos2i(10, 120)
        glBitmap(10, 12, 0, 0, 12, 0, F)
        glBitmap(10, 12, 0, 0, 12, 0, F)
        glDrawPixels(9, 7, GL_RGB, GL_UNSIGNED_BYTE, checker(9, 7, 3))
        glEndList()
        glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE)  # the list unpacked its images already
        glCallList(lst)
        glTranslatef(60, -20, 0)
        glCallList(lst)
        record_raster('list')
    """,
}


@pytest.mark.parametrize("name", list(SCENES))
def test_pixel_rectangles(name):
    check(textwrap.dedent(PIXEL_PRELUDE) + textwrap.dedent(SCENES[name]), f"pixels-{name}")
