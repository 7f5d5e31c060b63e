"""`OpenGL._bytes`: PyOpenGL's text/bytes helpers, with its behaviour."""
import sys

from ..gl._entry import as_8_bit, bytes, unicode  # noqa: F401 (the one conversion glenv.gl uses too)

STR_IS_BYTES = False
STR_IS_UNICODE = True
long = int
integer_types = (int,)
maxsize = sys.maxsize
_NULL_8_BYTE = b"\000"


def as_str(x, encoding="utf-8"):
    """`x` as str: bytes are decoded."""
    if isinstance(x, str):
        return x
    if isinstance(x, bytes):
        return x.decode(encoding)
    return str(x)


def as_unicode(x, encoding="utf-8"):
    """`x` as str: bytes decoded (latin-1 when not valid in `encoding`)."""
    if isinstance(x, str):
        return x
    if isinstance(x, bytes):
        try:
            return x.decode(encoding)
        except UnicodeDecodeError:
            return x.decode("latin-1")
    return str(x)
