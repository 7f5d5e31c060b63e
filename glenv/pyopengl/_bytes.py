"""`OpenGL._bytes`: PyOpenGL's text/bytes helpers, with its behaviour."""
import sys

STR_IS_BYTES = False
STR_IS_UNICODE = True
bytes = bytes
unicode = str
long = int
integer_types = (int,)
maxsize = sys.maxsize
_NULL_8_BYTE = b"\000"


def as_8_bit(x, encoding="utf-8"):
    """`x` as bytes: text is encoded, bytes kept, anything else str()-ed then encoded."""
    if isinstance(x, str):
        return x.encode(encoding)
    if isinstance(x, bytes):
        return x
    return str(x).encode(encoding)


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
