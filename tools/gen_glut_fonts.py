"""Write glenv/data/glut_fonts.json: freeglut's bitmap and stroke font tables.

    python tools/gen_glut_fonts.py [path/to/libglut.so.3]

The glyphs are freeglut's own (fg_font_data.c, fg_stroke_roman.c, fg_stroke_mono_roman.c;
freeglut is MIT/X-licensed, Copyright (c) 1999-2000 Pawel W. Olszta; the bitmap fonts are the
X Consortium's misc-fixed and Adobe's Helvetica/Times X11 bitmaps that freeglut converted).
They are read from the installed shared library, which exports the tables as data symbols
(`nm -D libglut.so.3 | grep fgFont`), through the structures of freeglut's fg_internal.h.
Run once when freeglut changes; the JSON is committed.
"""
import ctypes
import ctypes.util
import json
import sys
from pathlib import Path

import numpy as np

OUT = Path(__file__).resolve().parents[1] / "glenv" / "data" / "glut_fonts.json"

BITMAP = {  # glenv's font name -> freeglut's data symbol
    "GLUT_BITMAP_8_BY_13": "fgFontFixed8x13", "GLUT_BITMAP_9_BY_15": "fgFontFixed9x15",
    "GLUT_BITMAP_TIMES_ROMAN_10": "fgFontTimesRoman10", "GLUT_BITMAP_TIMES_ROMAN_24": "fgFontTimesRoman24",
    "GLUT_BITMAP_HELVETICA_10": "fgFontHelvetica10", "GLUT_BITMAP_HELVETICA_12": "fgFontHelvetica12",
    "GLUT_BITMAP_HELVETICA_18": "fgFontHelvetica18",
}
STROKE = {"GLUT_STROKE_ROMAN": "fgStrokeRoman", "GLUT_STROKE_MONO_ROMAN": "fgStrokeMonoRoman"}


class SFG_Font(ctypes.Structure):
    _fields_ = [("Name", ctypes.c_char_p), ("Quantity", ctypes.c_int), ("Height", ctypes.c_int),
                ("Characters", ctypes.POINTER(ctypes.POINTER(ctypes.c_ubyte))),
                ("xorig", ctypes.c_float), ("yorig", ctypes.c_float)]


class SFG_StrokeVertex(ctypes.Structure):
    _fields_ = [("X", ctypes.c_float), ("Y", ctypes.c_float)]


class SFG_StrokeStrip(ctypes.Structure):
    _fields_ = [("Number", ctypes.c_int), ("Vertices", ctypes.POINTER(SFG_StrokeVertex))]


class SFG_StrokeChar(ctypes.Structure):
    _fields_ = [("Right", ctypes.c_float), ("Number", ctypes.c_int), ("Strips", ctypes.POINTER(SFG_StrokeStrip))]


class SFG_StrokeFont(ctypes.Structure):
    _fields_ = [("Name", ctypes.c_char_p), ("Quantity", ctypes.c_int), ("Height", ctypes.c_float),
                ("Characters", ctypes.POINTER(ctypes.POINTER(SFG_StrokeChar)))]


def f32(value):
    """The shortest decimal that reads back as the same float32 (the tables are GLfloat)."""
    return float(str(np.float32(value)))


def bitmap_font(lib, symbol):
    font = SFG_Font.in_dll(lib, symbol)
    glyphs = []
    for code in range(font.Quantity):
        face = font.Characters[code]
        width = face[0]
        size = 1 + font.Height * ((width + 7) // 8)
        glyphs.append(bytes(face[i] for i in range(size)).hex())
    return {"name": font.Name.decode(), "height": font.Height, "xorig": f32(font.xorig),
            "yorig": f32(font.yorig), "glyphs": glyphs}


def stroke_font(lib, symbol):
    font = SFG_StrokeFont.in_dll(lib, symbol)
    chars = []
    for code in range(font.Quantity):
        pointer = font.Characters[code]
        if not pointer:
            chars.append(None)
            continue
        char = pointer.contents
        strips = []
        for i in range(char.Number):
            strip = char.Strips[i]
            strips.append([f32(c) for j in range(strip.Number)
                           for c in (strip.Vertices[j].X, strip.Vertices[j].Y)])
        chars.append({"right": f32(char.Right), "strips": strips})
    return {"name": font.Name.decode(), "height": f32(font.Height), "chars": chars}


def main(argv):
    path = argv[0] if argv else (ctypes.util.find_library("glut") or "libglut.so.3")
    lib = ctypes.CDLL(path)
    data = {
        "source": f"freeglut's font tables, read from {Path(path).name} (tools/gen_glut_fonts.py)",
        "license": "freeglut: MIT/X license, Copyright (c) 1999-2000 Pawel W. Olszta",
        "bitmap": {name: bitmap_font(lib, symbol) for name, symbol in BITMAP.items()},
        "stroke": {name: stroke_font(lib, symbol) for name, symbol in STROKE.items()},
    }
    OUT.write_text(json.dumps(data, separators=(",", ":")) + "\n")
    print(f"wrote {OUT} ({OUT.stat().st_size} bytes)")


if __name__ == "__main__":
    main(sys.argv[1:])
