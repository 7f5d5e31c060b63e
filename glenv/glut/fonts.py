"""freeglut's bitmap and stroke text, drawn with the GL calls freeglut's fg_font.c makes.

The glyphs are freeglut's own tables (glenv/data/glut_fonts.json, written from the installed
libglut by tools/gen_glut_fonts.py; freeglut is MIT/X-licensed). Every function takes the GL
module to draw with (`gl`): glenv.gl in `glenv run`, PyOpenGL's GL on Mesa in the tests, so
the same code is checked pixel for pixel against real freeglut.

Bitmap text: one glBitmap per glyph at the current raster position (width, font height,
origin (xorig, yorig), advance (width, 0)), with the unpack pixel-store state set as freeglut
sets it and restored after. Stroke text: one GL_LINE_STRIP per stroke, then glTranslatef by
the glyph's advance, in the font's units (capital letters about 100 high).
"""
import json
from functools import lru_cache
from pathlib import Path

import numpy as np

from .. import enums as E

# Font handles as freeglut numbers them (freeglut_std.h); PyOpenGL's are opaque pointers that
# programs only pass back, so these small integers serve the same purpose.
GLUT_STROKE_ROMAN, GLUT_STROKE_MONO_ROMAN = 0, 1
GLUT_BITMAP_9_BY_15, GLUT_BITMAP_8_BY_13 = 2, 3
GLUT_BITMAP_TIMES_ROMAN_10, GLUT_BITMAP_TIMES_ROMAN_24 = 4, 5
GLUT_BITMAP_HELVETICA_10, GLUT_BITMAP_HELVETICA_12, GLUT_BITMAP_HELVETICA_18 = 6, 7, 8

_NAMES = {value: name for name, value in globals().items() if name.startswith(("GLUT_BITMAP", "GLUT_STROKE"))}
_DATA = Path(__file__).resolve().parent.parent / "data" / "glut_fonts.json"


class BitmapFont:
    def __init__(self, entry):
        self.name = entry["name"]
        self.height = int(entry["height"])
        self.xorig, self.yorig = float(entry["xorig"]), float(entry["yorig"])
        faces = [bytes.fromhex(h) for h in entry["glyphs"]]
        self.widths = [face[0] for face in faces]
        self.bitmaps = [np.frombuffer(face[1:], dtype=np.uint8) for face in faces]


class StrokeFont:
    def __init__(self, entry):
        self.name = entry["name"]
        self.height = float(np.float32(entry["height"]))
        self.chars = [None if c is None else
                      (np.float32(c["right"]), [np.asarray(s, np.float32).reshape(-1, 2) for s in c["strips"]])
                      for c in entry["chars"]]


@lru_cache(maxsize=None)
def _fonts():
    data = json.loads(_DATA.read_text())
    fonts = {}
    for name, entry in data["bitmap"].items():
        fonts[globals()[name]] = BitmapFont(entry)
    for name, entry in data["stroke"].items():
        fonts[globals()[name]] = StrokeFont(entry)
    return fonts


def _font(font, kind, caller):
    try:
        found = _fonts().get(int(font))
    except (TypeError, ValueError):
        found = None
    if not isinstance(found, kind):
        other = "stroke" if kind is BitmapFont else "bitmap"
        raise ValueError(f"{caller}: {font!r} is not a {'bitmap' if kind is BitmapFont else 'stroke'} font "
                         f"(use one of {', '.join(n for v, n in _NAMES.items() if isinstance(_fonts()[v], kind))};"
                         f" a {other} font goes to glut{other.capitalize()}*)")
    return found


def _codes(string):
    """The bytes of a str (latin-1, as a C string would hold them) or bytes, up to a NUL;
    None (a NULL pointer) is the empty string, as freeglut treats it."""
    if string is None:
        return b""
    if isinstance(string, str):
        string = string.encode("latin-1", "replace")
    data = bytes(string)
    end = data.find(b"\0")
    return data if end < 0 else data[:end]


def _code(character):
    if isinstance(character, (bytes, str)):
        if len(character) != 1:
            raise ValueError(f"a character must be one byte, got {character!r}")
        return _codes(character)[0] if _codes(character) else 0
    return int(character)


_UNPACK = ((E.GL_UNPACK_SWAP_BYTES, 0), (E.GL_UNPACK_LSB_FIRST, 0), (E.GL_UNPACK_ROW_LENGTH, 0),
           (E.GL_UNPACK_SKIP_ROWS, 0), (E.GL_UNPACK_SKIP_PIXELS, 0), (E.GL_UNPACK_ALIGNMENT, 1))


def _with_unpack_state(gl, draw):
    """freeglut's pixel-store bracket: glPushClientAttrib where GL has it, else its own
    save-and-restore branch (fg_font.c's non-GL-1.1 code) through glGetIntegerv."""
    push = getattr(gl, "glPushClientAttrib", None)  # a null function (false) where GL lacks it, as PyOpenGL's
    saved = None
    if push:
        push(E.GL_CLIENT_PIXEL_STORE_BIT)
    else:
        saved = [(pname, int(np.asarray(gl.glGetIntegerv(pname)).reshape(-1)[0])) for pname, _ in _UNPACK]
    try:
        for pname, value in _UNPACK:
            gl.glPixelStorei(pname, value)
        draw()
    finally:
        if push:
            gl.glPopClientAttrib()
        else:
            for pname, value in saved:
                gl.glPixelStorei(pname, value)


def _bitmap(gl, font, code):
    width = font.widths[code]
    gl.glBitmap(width, font.height, font.xorig, font.yorig, float(width), 0.0, font.bitmaps[code])


def bitmap_character(gl, font, character):
    font = _font(font, BitmapFont, "glutBitmapCharacter")
    code = _code(character)
    if not 1 <= code < 256:
        return  # freeglut_return_if_fail
    _with_unpack_state(gl, lambda: _bitmap(gl, font, code))


def bitmap_string(gl, font, string):
    font = _font(font, BitmapFont, "glutBitmapString")
    codes = _codes(string)
    if not codes:
        return

    def draw():
        x = 0.0
        for code in codes:
            if code == 0x0A:  # a newline: back to the line's start, one font height down
                gl.glBitmap(0, 0, 0.0, 0.0, -x, float(-font.height), None)
                x = 0.0
            else:
                _bitmap(gl, font, code)
                x += float(font.widths[code])

    _with_unpack_state(gl, draw)


def bitmap_width(font, character):
    code = _code(character)
    font = _font(font, BitmapFont, "glutBitmapWidth")
    return font.widths[code] if 0 < code < 256 else 0


def bitmap_length(font, string):
    font = _font(font, BitmapFont, "glutBitmapLength")
    longest = line = 0
    for code in _codes(string):
        if code == 0x0A:
            longest, line = max(longest, line), 0
        else:
            line += font.widths[code]
    return max(longest, line)


def bitmap_height(font):
    return _font(font, BitmapFont, "glutBitmapHeight").height


def _stroke(gl, strips):
    for strip in strips:
        gl.glBegin(E.GL_LINE_STRIP)
        for x, y in strip:
            gl.glVertex2f(x, y)
        gl.glEnd()


def stroke_character(gl, font, character):
    font = _font(font, StrokeFont, "glutStrokeCharacter")
    code = _code(character)
    if not 0 <= code < len(font.chars) or font.chars[code] is None:
        return
    right, strips = font.chars[code]
    _stroke(gl, strips)
    gl.glTranslatef(float(right), 0.0, 0.0)


def stroke_string(gl, font, string):
    font = _font(font, StrokeFont, "glutStrokeString")
    length = np.float32(0.0)  # GLfloat, summed as freeglut sums it
    for code in _codes(string):
        if code >= len(font.chars):
            continue
        if code == 0x0A:
            gl.glTranslatef(float(-length), -float(font.height), 0.0)
            length = np.float32(0.0)
        elif font.chars[code] is not None:
            right, strips = font.chars[code]
            _stroke(gl, strips)
            length = np.float32(length + right)
            gl.glTranslatef(float(right), 0.0, 0.0)


def stroke_width_f(font, character):
    font = _font(font, StrokeFont, "glutStrokeWidth")
    code = _code(character)
    if not 0 <= code < len(font.chars) or font.chars[code] is None:
        return 0.0
    return float(font.chars[code][0])


def stroke_length_f(font, string):
    font = _font(font, StrokeFont, "glutStrokeLength")
    longest = line = np.float32(0.0)
    for code in _codes(string):
        if code >= len(font.chars):
            continue
        if code == 0x0A:
            longest, line = max(longest, line), np.float32(0.0)
        elif font.chars[code] is not None:
            line = np.float32(line + font.chars[code][0])
    return float(max(longest, line))


def stroke_height(font):
    return _font(font, StrokeFont, "glutStrokeHeight").height
